//! Render targets kept between draws: a headset draws two eyes of one size every frame, a
//! turntable many views of one size, and making the shadow maps, depth and colour
//! targets and the readback buffer anew for each picture costs allocation and clearing of
//! tens of megabytes. A draw takes a matching set from the renderer's pool (or makes one)
//! and gives it back when the picture is read; concurrent draws each get their own.

use std::sync::Mutex;

use super::formats::{COLOUR_FORMAT, DEPTH_FORMAT, REFLECTION_FORMAT};
use super::gpu::Gpu;

/// Sets kept per renderer; the oldest is dropped beyond this (each holds the shadow maps,
/// three square depth layers of the shadow map size).
const KEPT_SETS: usize = 2;

/// What a set of targets is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct TargetsKey {
    /// Picture size, pixels.
    pub size: (u32, u32),
    /// Samples per pixel (1 or 4).
    pub samples: u32,
    /// Side of each shadow map, texels.
    pub shadow_size: u32,
    /// Size of the floor's reflection picture, pixels (1 x 1 when unused).
    pub reflection: (u32, u32),
}

/// The textures and buffer of one picture.
pub(crate) struct Targets {
    pub key: TargetsKey,
    /// Three shadow map layers, bound as one array.
    pub shadow_all: wgpu::TextureView,
    /// Each shadow map layer, to render into.
    pub shadow_layers: [wgpu::TextureView; 3],
    pub reflection: wgpu::TextureView,
    pub reflection_depth: wgpu::TextureView,
    /// Bound in place of the reflection when it is not drawn (or being drawn).
    pub no_reflection: wgpu::TextureView,
    /// The single-sample picture that is read back.
    pub resolved: wgpu::Texture,
    pub resolved_view: wgpu::TextureView,
    pub msaa_view: Option<wgpu::TextureView>,
    pub depth: wgpu::TextureView,
    pub readback: wgpu::Buffer,
    /// Bytes per row of `readback` (rows padded to wgpu's copy alignment).
    pub row_bytes: u32,
}

/// A set of targets for `key` from `pool`: a kept one, else a new one made on `gpu`.
pub(crate) fn take(pool: &Mutex<Vec<Targets>>, gpu: &Gpu, key: TargetsKey) -> Targets {
    let mut kept = pool.lock().unwrap_or_else(|e| e.into_inner());
    match kept.iter().position(|t| t.key == key) {
        Some(i) => kept.remove(i),
        None => {
            drop(kept);
            make(gpu, key)
        }
    }
}

/// Keeps a set in `pool` for the next draw of its size.
pub(crate) fn keep(pool: &Mutex<Vec<Targets>>, targets: Targets) {
    let mut kept = pool.lock().unwrap_or_else(|e| e.into_inner());
    kept.push(targets);
    if kept.len() > KEPT_SETS {
        kept.remove(0);
    }
}

/// A new set of targets for `key`.
fn make(gpu: &Gpu, key: TargetsKey) -> Targets {
    let att = wgpu::TextureUsages::RENDER_ATTACHMENT;
    let bind = wgpu::TextureUsages::TEXTURE_BINDING;
    let (w, h) = key.size;
    let s = key.shadow_size;
    let shadow = gpu.texture("shadow maps", (s, s, 3), 1, DEPTH_FORMAT, att | bind);
    let shadow_all = shadow.create_view(&wgpu::TextureViewDescriptor {
        dimension: Some(wgpu::TextureViewDimension::D2Array),
        ..Default::default()
    });
    let shadow_layers = std::array::from_fn(|i| {
        shadow.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(wgpu::TextureViewDimension::D2),
            base_array_layer: i as u32,
            array_layer_count: Some(1),
            ..Default::default()
        })
    });
    let (rw, rh) = key.reflection;
    let view = |t: wgpu::Texture| t.create_view(&Default::default());
    let reflection = view(gpu.texture("reflection", (rw, rh, 1), 1, REFLECTION_FORMAT, att | bind));
    let reflection_depth = view(gpu.texture("reflection depth", (rw, rh, 1), 1, DEPTH_FORMAT, att));
    let no_reflection = view(gpu.texture("no reflection", (1, 1, 1), 1, REFLECTION_FORMAT, bind));
    let resolved = gpu.texture(
        "picture",
        (w, h, 1),
        1,
        COLOUR_FORMAT,
        att | wgpu::TextureUsages::COPY_SRC,
    );
    let resolved_view = resolved.create_view(&Default::default());
    let msaa_view = (key.samples > 1)
        .then(|| view(gpu.texture("picture msaa", (w, h, 1), key.samples, COLOUR_FORMAT, att)));
    let depth = view(gpu.texture("depth", (w, h, 1), key.samples, DEPTH_FORMAT, att));
    let row_bytes =
        (w * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let readback = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: row_bytes as u64 * h as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    Targets {
        key,
        shadow_all,
        shadow_layers,
        reflection,
        reflection_depth,
        no_reflection,
        resolved,
        resolved_view,
        msaa_view,
        depth,
        readback,
        row_bytes,
    }
}
