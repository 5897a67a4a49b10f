//! What can go wrong in the viewer, shared by the OpenXR session (`session`) and
//! the Vulkan side (`vulkan`); on its own so that neither has to import the other
//! for it.

use std::path::PathBuf;

use openxr as xr;

/// The runtimes a user can install, for the message when none is found.
pub const RUNTIMES: &str = "Monado (start monado-service), SteamVR (SteamVR > Settings > \
     OpenXR > Set SteamVR as OpenXR runtime) or Meta's runtime (Meta Quest Link app > \
     Settings > General > OpenXR Runtime)";

/// Environment variable naming the OpenXR loader library to use instead of the system's
/// `libopenxr_loader.so.1` (for example the one a runtime ships).
pub const LOADER_VARIABLE: &str = "MOSCULP_XR_LOADER";

/// What can go wrong in a session.
#[derive(Debug, thiserror::Error)]
pub enum XrError {
    /// No OpenXR runtime could be loaded.
    #[error(
        "no OpenXR runtime is available ({detail}). Install and start one and make it the \
         active runtime: {RUNTIMES}; or set XR_RUNTIME_JSON to a runtime's manifest file \
         (e.g. XR_RUNTIME_JSON=/usr/share/openxr/1/openxr_monado.json)"
    )]
    NoRuntime {
        /// What the loader said.
        detail: String,
    },
    /// The Khronos OpenXR loader library could not be opened.
    #[error(
        "the OpenXR loader {library} could not be loaded ({detail}). Install it (Debian and \
         Ubuntu: apt-get install libopenxr-loader1; Arch: openxr; it also comes with SteamVR \
         and Monado) or set {LOADER_VARIABLE} to the loader library's path"
    )]
    NoLoader {
        /// The library asked for.
        library: String,
        /// What the dynamic linker said.
        detail: String,
    },
    /// The runtime lacks something this viewer needs.
    #[error(
        "the OpenXR runtime {runtime:?} does not offer {what}, which mosculp-xr needs \
         (--graphics vulkan: XR_KHR_vulkan_enable2; --graphics headless: XR_MND_headless)"
    )]
    Unsupported {
        /// Runtime name.
        runtime: String,
        /// What is missing.
        what: String,
    },
    /// An OpenXR call failed.
    #[error("OpenXR call {call} failed: {result}")]
    Call {
        /// The call.
        call: &'static str,
        /// Its result.
        result: xr::sys::Result,
    },
    /// Setting up Vulkan or a swapchain failed.
    #[error("Vulkan: {0}")]
    Vulkan(String),
    /// Rendering an eye failed.
    #[error("rendering an eye failed: {0}")]
    Render(mosculp::render::RenderError),
    /// Writing an eye picture failed.
    #[error("cannot write {path}: {detail}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The cause.
        detail: String,
    },
}

/// An OpenXR result turned into an [`XrError::Call`] naming the call.
pub(crate) trait Call<T> {
    /// The value, or the error of `call`.
    fn call(self, call: &'static str) -> Result<T, XrError>;
}

impl<T> Call<T> for xr::Result<T> {
    fn call(self, call: &'static str) -> Result<T, XrError> {
        self.map_err(|result| XrError::Call { call, result })
    }
}
