//! Reading the picture back: copied from the device into the kept readback buffer, waited
//! for, and unpadded into tight RGBA rows.

use super::super::gpu::Gpu;
use super::super::targets::Targets;
use super::super::RenderError;

/// Copies `targets.resolved` into `targets.readback` after the commands in `encoder`,
/// submits them, waits, and returns the picture's RGBA bytes, row by row.
///
/// # Errors
/// [`RenderError::Internal`] when the device or the mapping fails.
pub(super) fn read_back(
    gpu: &Gpu,
    mut encoder: wgpu::CommandEncoder,
    targets: &Targets,
) -> Result<Vec<u8>, RenderError> {
    let (w, h) = targets.key.size;
    let (readback, row) = (&targets.readback, targets.row_bytes);
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: &targets.resolved,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(h),
            },
        },
        wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
    );
    let submission = gpu.queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    gpu.device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(submission),
            timeout: None,
        })
        .map_err(|e| RenderError::Internal(format!("waiting for the device: {e}")))?;
    rx.recv()
        .map_err(|e| RenderError::Internal(format!("readback lost: {e}")))?
        .map_err(|e| RenderError::Internal(format!("readback failed: {e}")))?;
    let data = slice
        .get_mapped_range()
        .map_err(|e| RenderError::Internal(format!("readback not mapped: {e}")))?;
    let mut pixels = Vec::with_capacity((w * h * 4) as usize);
    for y in 0..h as usize {
        let start = y * row as usize;
        pixels.extend_from_slice(&data[start..start + (w * 4) as usize]);
    }
    drop(data);
    readback.unmap();
    Ok(pixels)
}

/// Undoes the premultiplication that blending over a transparent clear leaves.
pub(super) fn unpremultiply(pixels: &mut [u8]) {
    for px in pixels.chunks_exact_mut(4) {
        let a = px[3] as u32;
        if a > 0 && a < 255 {
            for c in &mut px[..3] {
                *c = ((*c as u32 * 255 + a / 2) / a).min(255) as u8;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unpremultiply_restores_colour() {
        let mut px = [64, 32, 0, 128, 10, 20, 30, 255, 5, 5, 5, 0];
        unpremultiply(&mut px);
        assert_eq!(px, [128, 64, 0, 128, 10, 20, 30, 255, 5, 5, 5, 0]);
    }
}
