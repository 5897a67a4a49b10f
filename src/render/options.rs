//! How big and how smooth a picture is ([`RenderOptions`]); the style and view say what is
//! in it.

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

impl RenderOptions {
    /// Width over height of the picture.
    pub(crate) fn aspect(&self) -> f64 {
        self.width as f64 / self.height.max(1) as f64
    }
}
