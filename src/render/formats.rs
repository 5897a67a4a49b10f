//! The texture formats the passes draw into, shared by the pipelines that draw and the
//! targets that are drawn into.

/// The picture: 8-bit sRGB with alpha.
pub(super) const COLOUR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The floor's reflection picture: linear half floats (blurred and blended on the floor).
pub(super) const REFLECTION_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
/// Every depth buffer and shadow map.
pub(super) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
