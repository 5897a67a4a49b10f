//! Offscreen previews: a headless `wgpu` renderer with MoSculp's styles.
//!
//! [`render`] turns a [`Scene`] into an [`RgbaImage`] seen from a [`View`] in a [`Style`]:
//! one of six procedural [`Material`]s (no texture files), vertex or part colours, up to three
//! [`Lights`] (an area light on each side of the view and a point light on top), a glossy
//! [`Floor`] that reflects the scene (the scene is rendered mirrored about the floor plane)
//! and receives its shadows (one shadow map per light), a lightly textured background,
//! transparency and specularity. [`turntable()`] renders N views around the scene;
//! [`write_png`], [`write_png_sequence`] and [`write_gif`] save them; [`stick_figures()`]
//! turns poses into a scene of bones and joints for checking a motion before sculpting.
//! [`Billboard`]s put flat pictures into a prepared scene's view (unlit, see-through,
//! depth-tested), such as lines of text rasterised by [`text_image()`].
//!
//! The renderer needs no display and no GPU: on a CPU-only machine it runs on Mesa's software
//! Vulkan driver (lavapipe). When no adapter is found, [`RenderError::NoAdapter`] says which
//! packages to install.
//!
//! Conventions (see the crate doc): world metres, +Z up, linear RGBA colours. Lights sit
//! relative to the camera ("left" is the left of the picture), so a turntable turns the
//! scene under fixed lighting.
//!
//! Files: [`style`] (what the picture looks like), [`material`] (the six materials and colour
//! sources), [`camera`] (views and framing), [`lighting`] (where the lights go), `gpu`
//! (adapter and device), `scene_buffers` (meshes to vertex buffers), `renderer` (the passes),
//! `shaders/scene.wgsl`, [`turntable`](mod@turntable), [`output`] (PNG and GIF),
//! [`stick_figures`](mod@stick_figures), `billboards` (textured quads after the scene,
//! `shaders/billboard.wgsl`), [`text_image`](mod@text_image) (text to a picture), `targets`
//! (render targets kept between draws of one size).

mod billboard_upload;
mod billboards;
mod bindings;
pub mod camera;
mod formats;
mod gpu;
mod gpu_scene;
pub mod lighting;
pub mod material;
pub mod output;
mod passes;
mod pipeline_key;
mod pipelines;
mod prepared;
mod renderer;
mod scene_buffers;
pub mod stick_figures;
pub mod style;
mod targets;
pub mod text_image;
pub mod turntable;

use std::path::PathBuf;

pub use billboards::{write_rgba, Billboard, BillboardTexture};
pub use camera::{Projection, View, ViewDirection};
pub use image::RgbaImage;
pub use lighting::Lights;
pub use material::{ColorSource, Material};
pub use output::{write_gif, write_png, write_png_sequence};
pub use prepared::PreparedScene;
pub use renderer::Renderer;
pub use stick_figures::{skeleton_segments, stick_figures, Segment, StickFigureOptions};
pub use style::{Background, Floor, Style};
pub use text_image::{text_image, text_image_with, TextImageOptions};
pub use turntable::{turntable, turntable_with};

use crate::mesh::Scene;

/// The packages that give a machine without a GPU a software Vulkan/GL driver (Debian names).
pub const SOFTWARE_DRIVER_PACKAGES: &str = "mesa-vulkan-drivers libegl-mesa0 libgl1-mesa-dri";

/// How big and how smooth the picture is; the style and view say what is in it.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    /// Image width in pixels. Default 1024.
    pub width: u32,
    /// Image height in pixels. Default 768.
    pub height: u32,
    /// Multisample anti-aliasing: 1 (off) or 4 samples per pixel, or 0 for automatic: 4 on a
    /// GPU, 1 on a software rasteriser (where 4 samples cost about four times the time).
    /// Default 0.
    pub samples: u32,
    /// Side of each light's square shadow map, in texels. Default 2048.
    pub shadow_map_size: u32,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 1024,
            height: 768,
            samples: 0,
            shadow_map_size: 2048,
        }
    }
}

impl RenderOptions {
    /// Default options at another size, in pixels.
    pub fn with_size(width: u32, height: u32) -> Self {
        RenderOptions {
            width,
            height,
            ..RenderOptions::default()
        }
    }
}

/// What can go wrong while rendering, split by who is at fault.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No graphics adapter (GPU or software driver) could be found on this machine.
    #[error(
        "no graphics adapter found ({detail}); on a machine without a GPU install Mesa's \
         software drivers, e.g. `apt-get install {SOFTWARE_DRIVER_PACKAGES}`"
    )]
    NoAdapter {
        /// What wgpu said.
        detail: String,
    },
    /// The adapter was found but would not give a device.
    #[error("the graphics adapter {adapter} refused to open a device: {detail}")]
    Device {
        /// Adapter name.
        adapter: String,
        /// What wgpu said.
        detail: String,
    },
    /// The scene has no triangles to look at.
    #[error("nothing to render: the scene has no triangles")]
    EmptyScene,
    /// A part's mesh is malformed (non-finite positions, indices out of range, colour count).
    #[error("part {part:?}: {detail}")]
    BadMesh {
        /// The part's name.
        part: String,
        /// What is wrong, and where (vertex or triangle index).
        detail: String,
    },
    /// An option or style value is out of range.
    #[error("bad render setting: {0}")]
    BadSetting(String),
    /// A text value (material, view, lights, floor...) could not be parsed.
    #[error("unknown {what} {input:?}; expected {expected}")]
    Parse {
        /// What was being parsed ("material", "view").
        what: &'static str,
        /// The text given.
        input: String,
        /// What would have been accepted.
        expected: String,
    },
    /// Reading the picture back from the device failed (a driver problem, not the input's).
    #[error("internal rendering error: {0}")]
    Internal(String),
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// An image could not be encoded.
    #[error("cannot encode {path}: {source}")]
    Encode {
        /// The file.
        path: PathBuf,
        /// The cause.
        source: image::ImageError,
    },
}

/// Renders `scene` seen from `view` in `style` at the default size (1024x768).
///
/// Uses a renderer shared by the whole process (made on first use, see [`Renderer::shared`]).
///
/// # Example
/// ```no_run
/// use mosculp::render::{render, Style, View};
/// # let scene = mosculp::mesh::Scene::default();
/// let image = render(&scene, &View::default(), &Style::default())?;
/// image.save("preview.png").ok();
/// # Ok::<(), mosculp::render::RenderError>(())
/// ```
///
/// # Errors
/// [`RenderError::NoAdapter`] where the machine has no GPU and no software driver,
/// [`RenderError::EmptyScene`] and [`RenderError::BadMesh`] for bad input,
/// [`RenderError::BadSetting`] for an out-of-range style.
pub fn render(scene: &Scene, view: &View, style: &Style) -> Result<RgbaImage, RenderError> {
    render_with(scene, view, style, &RenderOptions::default())
}

/// [`render`] with explicit [`RenderOptions`] (size, anti-aliasing, shadow map size).
///
/// # Errors
/// As [`render`], and [`RenderError::BadSetting`] for a size the device cannot hold.
pub fn render_with(
    scene: &Scene,
    view: &View,
    style: &Style,
    options: &RenderOptions,
) -> Result<RgbaImage, RenderError> {
    Renderer::shared()?.render(scene, view, style, options)
}
