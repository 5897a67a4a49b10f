//! The Khronos OpenXR loader, opened at run time.

use openxr as xr;

use crate::error::{XrError, LOADER_VARIABLE};

/// Opens the Khronos OpenXR loader: the library named by [`LOADER_VARIABLE`], else the
/// system's. The loader is opened at run time rather than built in, so the workspace builds
/// with nothing but Rust and a C compiler (the static loader needs cmake and g++), and a
/// machine without OpenXR gets this clear error instead of a failed build.
///
/// # Errors
/// [`XrError::NoLoader`] when the library cannot be opened or lacks the loader's symbols.
pub fn load_entry() -> Result<xr::Entry, XrError> {
    let custom = std::env::var_os(LOADER_VARIABLE).filter(|p| !p.is_empty());
    // SAFETY: the library is the Khronos loader (or one the user named as such), which
    // defines every core OpenXR entry point as the specification requires.
    let loaded = match &custom {
        Some(path) => unsafe { xr::Entry::load_from(std::path::Path::new(path), &()) },
        None => unsafe { xr::Entry::load(&()) },
    };
    loaded.map_err(|e| XrError::NoLoader {
        library: custom.map_or_else(
            || "libopenxr_loader.so.1".to_owned(),
            |p| p.to_string_lossy().into_owned(),
        ),
        detail: e.to_string(),
    })
}
