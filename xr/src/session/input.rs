//! Controller state -> [`FrameInput`]: the actions synced, each hand's grab, thumbstick and
//! grip pose (in the stage, Z-up), and the buttons.

use nalgebra::Vector2;
use openxr as xr;

use super::actions::Actions;
use super::spaces::Spaces;
use crate::convert::pose_from_sys;
use crate::error::{Call, XrError};
use crate::interaction::FrameInput;

/// Syncs the actions and reads this frame's input at `time`.
pub(super) fn read_input<G: xr::Graphics>(
    session: &xr::Session<G>,
    actions: &Actions,
    spaces: &Spaces,
    time: xr::Time,
) -> Result<FrameInput, XrError> {
    session
        .sync_actions(&[xr::ActiveActionSet::new(&actions.set)])
        .call("xrSyncActions")?;
    let mut input = FrameInput::default();
    for (hand, (&path, space)) in actions.hands.iter().zip(&spaces.hands).enumerate() {
        let grab = actions
            .grab
            .state(session, path)
            .call("xrGetActionStateBoolean")?;
        let stick = actions
            .stick
            .state(session, path)
            .call("xrGetActionStateVector2f")?;
        let loc = space.locate(&spaces.stage, time).call("xrLocateSpace")?;
        let valid =
            xr::SpaceLocationFlags::POSITION_VALID | xr::SpaceLocationFlags::ORIENTATION_VALID;
        input.hands[hand].pose = loc
            .location_flags
            .contains(valid)
            .then(|| pose_from_sys(&loc.pose));
        input.hands[hand].grab = grab.is_active && grab.current_state;
        if stick.is_active {
            input.hands[hand].thumbstick = Vector2::new(
                f64::from(stick.current_state.x),
                f64::from(stick.current_state.y),
            );
        }
    }
    let button = |a: &xr::Action<bool>| -> Result<bool, XrError> {
        let s = a
            .state(session, xr::Path::NULL)
            .call("xrGetActionStateBoolean")?;
        Ok(s.is_active && s.current_state)
    };
    input.toggle_group = button(&actions.toggle)?;
    input.next_group = button(&actions.next_group)?;
    input.switch_set = button(&actions.switch_set)?;
    input.toggle_panel = button(&actions.panel)?;
    Ok(input)
}
