//! Reference and action spaces, located in the stage, and the two eyes.

use openxr_sys as sys;
use sys::Handle;

use crate::ffi::{count_out, entry_points, fill};
use crate::pose::Pose;
use crate::state::{with_rt, SpaceSt};

/// Distance between the eyes, metres.
pub(crate) const IPD: f32 = 0.064;

/// The reference spaces there are.
const REFERENCE_SPACES: [sys::ReferenceSpaceType; 3] = [
    sys::ReferenceSpaceType::VIEW,
    sys::ReferenceSpaceType::LOCAL,
    sys::ReferenceSpaceType::STAGE,
];

entry_points! {
    fn reference_spaces(_session: sys::Session, cap: u32, count: *mut u32,
        out: *mut sys::ReferenceSpaceType) {
        fill(cap, count, out, &REFERENCE_SPACES)
    }

    fn create_reference_space(session: sys::Session, info: *const sys::ReferenceSpaceCreateInfo,
        out: *mut sys::Space) {
        let info = &*info;
        let ty = info.reference_space_type;
        if !REFERENCE_SPACES.contains(&ty) {
            return sys::Result::ERROR_REFERENCE_SPACE_UNSUPPORTED;
        }
        let offset = Pose::from_sys(&info.pose_in_reference_space);
        with_rt(|rt| {
            let h = rt.handle();
            rt.spaces
                .insert(h, (session.into_raw(), SpaceSt::Reference(ty, offset)));
            *out = sys::Space::from_raw(h);
            sys::Result::SUCCESS
        })
    }

    fn create_action_space(session: sys::Session, info: *const sys::ActionSpaceCreateInfo,
        out: *mut sys::Space) {
        let info = &*info;
        with_rt(|rt| {
            match rt.actions.get(&info.action.into_raw()) {
                Some(a) if a.ty == sys::ActionType::POSE_INPUT => {}
                Some(_) => return sys::Result::ERROR_ACTION_TYPE_MISMATCH,
                None => return sys::Result::ERROR_HANDLE_INVALID,
            }
            let h = rt.handle();
            rt.spaces.insert(
                h,
                (
                    session.into_raw(),
                    SpaceSt::Action {
                        action: info.action.into_raw(),
                        sub: info.subaction_path.into_raw(),
                        offset: Pose::from_sys(&info.pose_in_action_space),
                    },
                ),
            );
            *out = sys::Space::from_raw(h);
            sys::Result::SUCCESS
        })
    }

    fn destroy_space(space: sys::Space) {
        with_rt(|rt| {
            rt.spaces.remove(&space.into_raw());
            sys::Result::SUCCESS
        })
    }

    fn locate_space(space: sys::Space, base: sys::Space, _time: sys::Time,
        out: *mut sys::SpaceLocation) {
        with_rt(|rt| {
            if !rt.spaces.contains_key(&space.into_raw())
                || !rt.spaces.contains_key(&base.into_raw())
            {
                return sys::Result::ERROR_HANDLE_INVALID;
            }
            let o = &mut *out;
            match (
                rt.space_pose(space.into_raw()),
                rt.space_pose(base.into_raw()),
            ) {
                (Some(s), Some(b)) => {
                    o.pose = b.inverse().then(s).to_sys();
                    o.location_flags = sys::SpaceLocationFlags::ORIENTATION_VALID
                        | sys::SpaceLocationFlags::POSITION_VALID
                        | sys::SpaceLocationFlags::ORIENTATION_TRACKED
                        | sys::SpaceLocationFlags::POSITION_TRACKED;
                }
                _ => {
                    o.pose = Pose::IDENTITY.to_sys();
                    o.location_flags = sys::SpaceLocationFlags::EMPTY;
                }
            }
            sys::Result::SUCCESS
        })
    }

    fn locate_views(session: sys::Session, info: *const sys::ViewLocateInfo,
        state: *mut sys::ViewState, cap: u32, count: *mut u32, views: *mut sys::View) {
        let info = &*info;
        if info.view_configuration_type != sys::ViewConfigurationType::PRIMARY_STEREO {
            return sys::Result::ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
        }
        with_rt(|rt| {
            let Some(base) = rt.space_pose(info.space.into_raw()) else {
                return sys::Result::ERROR_HANDLE_INVALID;
            };
            if let Some(r) = count_out(cap, count, 2) {
                return r;
            }
            let head = rt.head(session.into_raw());
            for (i, dx) in [-IPD / 2.0, IPD / 2.0].into_iter().enumerate() {
                let eye = head.then(Pose {
                    q: [0.0, 0.0, 0.0, 1.0],
                    p: [dx, 0.0, 0.0],
                });
                let v = &mut *views.add(i);
                v.pose = base.inverse().then(eye).to_sys();
                v.fov = sys::Fovf {
                    angle_left: -0.8,
                    angle_right: 0.8,
                    angle_up: 0.8,
                    angle_down: -0.8,
                };
            }
            (*state).view_state_flags = sys::ViewStateFlags::ORIENTATION_VALID
                | sys::ViewStateFlags::POSITION_VALID
                | sys::ViewStateFlags::ORIENTATION_TRACKED
                | sys::ViewStateFlags::POSITION_TRACKED;
            sys::Result::SUCCESS
        })
    }

    fn bounds_rect(_session: sys::Session, _ty: sys::ReferenceSpaceType,
        bounds: *mut sys::Extent2Df) {
        *bounds = sys::Extent2Df {
            width: 0.0,
            height: 0.0,
        };
        sys::Result::SPACE_BOUNDS_UNAVAILABLE
    }
}
