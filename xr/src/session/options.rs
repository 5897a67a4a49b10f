//! How a session runs: [`RunOptions`] and the kind of session, [`GraphicsChoice`].

use std::path::PathBuf;

use crate::interaction::ScaleMode;
use crate::panel::PartDeviation;

/// How a session runs.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// First placement. Default [`ScaleMode::TABLETOP`].
    pub mode: ScaleMode,
    /// Ask to leave after this many frames; `None` runs until the runtime stops the
    /// session. Default `None`.
    pub max_frames: Option<u64>,
    /// Draw the eyes every this many frames (1 = every frame, 0 = never). Default 1.
    pub render_every: u64,
    /// Eye picture size in pixels; `None` takes the runtime's recommendation. Default `None`.
    pub eye_size: Option<(u32, u32)>,
    /// Folder for the eye pictures of the first and last drawn frames. Default `None`.
    pub eyes_dir: Option<PathBuf>,
    /// Deviation figures for the panel. Default empty.
    pub deviations: Vec<PartDeviation>,
    /// Which kind of session. Default [`GraphicsChoice::Auto`].
    pub graphics: GraphicsChoice,
}

/// Which kind of session to ask the runtime for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GraphicsChoice {
    /// Vulkan when the runtime offers `XR_KHR_vulkan_enable2`, else headless.
    #[default]
    Auto,
    /// `XR_KHR_vulkan_enable2`: eyes drawn into the runtime's swapchains.
    Vulkan,
    /// `XR_MND_headless`: no swapchains; eyes drawn offscreen only.
    Headless,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            mode: ScaleMode::TABLETOP,
            max_frames: None,
            render_every: 1,
            eye_size: None,
            eyes_dir: None,
            deviations: Vec::new(),
            graphics: GraphicsChoice::Auto,
        }
    }
}
