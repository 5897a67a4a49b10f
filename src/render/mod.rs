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
//! sources), `names` (settings given as words), [`camera`] (views, projections and framing),
//! [`lighting`] (where the lights go), `options` ([`RenderOptions`]), `error`
//! ([`RenderError`]), `gpu` (adapter and device), `renderer` (the [`Renderer`] and [`render`]),
//! `bindings` (bind group layouts, samplers, bind groups), `pipeline_key` and `pipelines`
//! (which pipelines, built once and kept), `formats` (texture formats), `scene_buffers`
//! (meshes to vertex data), `gpu_scene` (vertex data on the device), `targets` (render
//! targets kept between draws of one size), `passes` (shadow maps, reflection, the picture,
//! read-back; `shaders/scene.wgsl`), [`turntable`](mod@turntable), [`output`] (PNG and GIF),
//! [`stick_figures`](mod@stick_figures), `billboards` and `billboard_upload` (textured quads
//! after the scene, `shaders/billboard.wgsl`), [`text_image`](mod@text_image) (text to a
//! picture), `prepared` (scenes uploaded once and drawn from many cameras).

mod billboard_upload;
mod billboards;
mod bindings;
pub mod camera;
mod error;
mod formats;
mod gpu;
mod gpu_scene;
pub mod lighting;
pub mod material;
mod names;
mod options;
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

pub use billboards::{write_rgba, Billboard, BillboardTexture};
pub use camera::{Projection, View, ViewDirection};
pub use error::{RenderError, SOFTWARE_DRIVER_PACKAGES};
pub use image::RgbaImage;
pub use lighting::Lights;
pub use material::{ColourSource, Material};
pub use options::RenderOptions;
pub use output::{write_gif, write_png, write_png_sequence};
pub use prepared::PreparedScene;
pub use renderer::{render, render_with, Renderer};
pub use stick_figures::{skeleton_segments, stick_figures, Segment, StickFigureOptions};
pub use style::{Background, Floor, Style};
pub use text_image::{text_image, text_image_with, TextImageOptions};
pub use turntable::{turntable, turntable_with};
