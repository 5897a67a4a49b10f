//! Where the eyes are: the runtime's views located in the stage, as OpenXR has them (for
//! the projection layer) and as [`EyeView`]s (for drawing, Z-up).

use openxr as xr;

use crate::convert::pose_from_sys;
use crate::error::{Call, XrError};
use crate::eyes::EyeView;

/// The eyes at `time` in `stage`; both empty when the runtime cannot locate them.
pub(super) fn locate_eyes<G: xr::Graphics>(
    session: &xr::Session<G>,
    view_type: xr::ViewConfigurationType,
    time: xr::Time,
    stage: &xr::Space,
) -> Result<(Vec<EyeView>, Vec<xr::View>), XrError> {
    let (flags, views) = session
        .locate_views(view_type, time, stage)
        .call("xrLocateViews")?;
    let valid = xr::ViewStateFlags::POSITION_VALID | xr::ViewStateFlags::ORIENTATION_VALID;
    if !flags.contains(valid) {
        return Ok((Vec::new(), Vec::new()));
    }
    let eye_views = views
        .iter()
        .map(|v| EyeView {
            pose: pose_from_sys(&v.pose),
            fov: [
                v.fov.angle_left,
                v.fov.angle_right,
                v.fov.angle_up,
                v.fov.angle_down,
            ]
            .map(f64::from),
        })
        .collect();
    Ok((eye_views, views))
}
