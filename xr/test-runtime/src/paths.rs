//! Paths: checked strings <-> handles.

use std::ffi::c_char;

use openxr_sys as sys;

use crate::ffi::{cstr, entry_points, fill};
use crate::state::with_rt;

pub(crate) fn valid_path(s: &str) -> bool {
    s.starts_with('/')
        && !s.ends_with('/')
        && !s.contains("//")
        && s.bytes()
            .all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b"-_./".contains(&b))
}

entry_points! {
    fn string_to_path(_instance: sys::Instance, s: *const c_char, path: *mut sys::Path) {
        let s = cstr(s);
        if !valid_path(&s) {
            return sys::Result::ERROR_PATH_FORMAT_INVALID;
        }
        *path = sys::Path::from_raw(with_rt(|rt| rt.path(&s)));
        sys::Result::SUCCESS
    }

    fn path_to_string(_instance: sys::Instance, path: sys::Path, cap: u32, count: *mut u32,
        buffer: *mut c_char) {
        let Some(s) = with_rt(|rt| rt.path_str(path.into_raw()).map(str::to_owned)) else {
            return sys::Result::ERROR_PATH_INVALID;
        };
        let mut bytes: Vec<c_char> = s.bytes().map(|b| b as c_char).collect();
        bytes.push(0);
        fill(cap, count, buffer, &bytes)
    }
}
