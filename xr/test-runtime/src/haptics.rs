//! Haptics: accepted and ignored (the controllers have none).

use openxr_sys as sys;

pub(crate) unsafe extern "system" fn apply_haptics(
    _session: sys::Session,
    _info: *const sys::HapticActionInfo,
    _feedback: *const sys::HapticBaseHeader,
) -> sys::Result {
    sys::Result::SUCCESS
}

pub(crate) unsafe extern "system" fn stop_haptics(
    _session: sys::Session,
    _info: *const sys::HapticActionInfo,
) -> sys::Result {
    sys::Result::SUCCESS
}
