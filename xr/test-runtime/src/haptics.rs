//! Haptics: accepted and ignored (the controllers have none).

use openxr_sys as sys;

use crate::ffi::entry_points;

entry_points! {
    fn apply_haptics(_session: sys::Session, _info: *const sys::HapticActionInfo,
        _feedback: *const sys::HapticBaseHeader) {
        sys::Result::SUCCESS
    }

    fn stop_haptics(_session: sys::Session, _info: *const sys::HapticActionInfo) {
        sys::Result::SUCCESS
    }
}
