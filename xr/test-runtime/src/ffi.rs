//! C strings and the two-call idiom of OpenXR arrays.

use std::ffi::{c_char, CStr};

use openxr_sys as sys;

pub(crate) unsafe fn cstr(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    CStr::from_ptr(p).to_string_lossy().into_owned()
}

pub(crate) fn put_str(dst: &mut [c_char], s: &str) {
    let n = s.len().min(dst.len() - 1);
    for (d, b) in dst.iter_mut().zip(s.bytes().take(n)) {
        *d = b as c_char;
    }
    dst[n] = 0;
}

/// The two-call idiom's first half: `n` items counted out. `Some` is the result when that is
/// all (a count query, or a capacity too small); `None`: the caller writes the items.
pub(crate) unsafe fn count_out(cap: u32, count: *mut u32, n: usize) -> Option<sys::Result> {
    *count = n as u32;
    if cap == 0 {
        return Some(sys::Result::SUCCESS);
    }
    if (cap as usize) < n {
        return Some(sys::Result::ERROR_SIZE_INSUFFICIENT);
    }
    None
}

/// The two-call idiom: count out, then fill when capacity allows.
pub(crate) unsafe fn fill<T: Copy>(
    cap: u32,
    count: *mut u32,
    out: *mut T,
    items: &[T],
) -> sys::Result {
    if count.is_null() {
        return sys::Result::ERROR_VALIDATION_FAILURE;
    }
    if let Some(r) = count_out(cap, count, items.len()) {
        return r;
    }
    for (i, item) in items.iter().enumerate() {
        *out.add(i) = *item;
    }
    sys::Result::SUCCESS
}

/// The shell of this runtime's OpenXR entry points: each `fn name(args) { body }` becomes
/// `pub(crate) unsafe extern "system" fn name(args) -> sys::Result { body }`, the one
/// signature the loader's function table (`negotiate`) takes.
macro_rules! entry_points {
    ($($(#[$attr:meta])* fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $body:block)*) => {
        $(
            $(#[$attr])*
            pub(crate) unsafe extern "system" fn $name($($arg: $ty),*) -> sys::Result $body
        )*
    };
}
pub(crate) use entry_points;
