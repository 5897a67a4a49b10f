//! The passes of one picture, in order: a shadow map per light (`shadow`), the scene mirrored
//! about the floor for the glossy floor's reflection (`reflection`), then the scene, floor,
//! backdrop and billboards into the picture (`main_pass`), which is read back (`readback`).
//! `draw` runs them; `scene_draw` draws the scene's triangles and the depth pre-pass that
//! lets an opaque scene be shaded once per pixel; `attachments` are the targets a pass
//! clears or keeps; `uniforms` fills the shader's uniform blocks.

mod attachments;
mod draw;
mod main_pass;
mod readback;
mod reflection;
mod scene_draw;
mod shadow;
mod uniforms;
