//! Billboards: flat, textured quads placed in a prepared scene and drawn after it, unlit,
//! alpha blended and depth-tested against the scene (so a sculpture in front hides them), for
//! text and pictures that float in the view, such as the head-mounted viewer's panel.
//!
//! A [`BillboardTexture`] is uploaded once and updated only when its picture changes; a
//! [`Billboard`] says where it goes for one draw
//! ([`Renderer::render_camera_with`](super::Renderer::render_camera_with)). They are not drawn
//! in the floor's reflection and cast no shadows. Uploading is in `billboard_upload`.

use image::RgbaImage;
use nalgebra::{Point3, Vector3};

use super::camera::Camera;

/// Texture format of billboard pictures: sRGB-encoded, straight alpha (as [`RgbaImage`]s
/// from [`text_image()`](super::text_image()) are).
pub(super) const BILLBOARD_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// Floats per billboard vertex: clip position (4) and texture coordinate (2).
pub(crate) const BILLBOARD_VERTEX_FLOATS: usize = 6;

/// A picture on the device for drawing as [`Billboard`]s.
pub struct BillboardTexture {
    pub(super) texture: wgpu::Texture,
    pub(super) group: wgpu::BindGroup,
    pub(super) size: (u32, u32),
}

impl BillboardTexture {
    /// The picture's size, pixels (width, height).
    pub fn size(&self) -> (u32, u32) {
        self.size
    }

    /// Height over width of the picture, for making a quad of the same shape.
    pub fn aspect(&self) -> f64 {
        self.size.1 as f64 / self.size.0.max(1) as f64
    }
}

/// Where a [`BillboardTexture`] is drawn: the parallelogram `centre ± half_right ±
/// half_up`, in the coordinates of the camera it is drawn with (the prepared scene's
/// metres). The picture's top-left corner is at `centre - half_right + half_up`; both
/// faces show it (the back mirrored).
#[derive(Clone, Copy)]
pub struct Billboard<'a> {
    /// The picture.
    pub texture: &'a BillboardTexture,
    /// Centre of the quad, metres.
    pub centre: Point3<f64>,
    /// From the centre to the middle of the right edge, metres.
    pub half_right: Vector3<f64>,
    /// From the centre to the middle of the top edge, metres.
    pub half_up: Vector3<f64>,
}

impl Billboard<'_> {
    /// Appends the quad's two triangles to `out` (see [`quad_vertices`]).
    pub(crate) fn vertices(&self, camera: &Camera, out: &mut Vec<f32>) {
        quad_vertices(self.centre, self.half_right, self.half_up, camera, out);
    }
}

/// Two triangles of [`BILLBOARD_VERTEX_FLOATS`] floats a vertex, corners projected by
/// `camera` into clip space (clipped by the device, so a quad partly behind the camera is
/// drawn right), the first vertex the top-left corner with texture coordinate (0, 0).
fn quad_vertices(
    centre: Point3<f64>,
    half_right: Vector3<f64>,
    half_up: Vector3<f64>,
    camera: &Camera,
    out: &mut Vec<f32>,
) {
    let m = camera.view_proj();
    let corner = |sx: f64, sy: f64| {
        let c = m * (centre + sx * half_right + sy * half_up).to_homogeneous();
        [c.x, c.y, c.z, c.w, (sx + 1.0) / 2.0, (1.0 - sy) / 2.0].map(|x| x as f32)
    };
    let (tl, tr, bl, br) = (
        corner(-1.0, 1.0),
        corner(1.0, 1.0),
        corner(-1.0, -1.0),
        corner(1.0, -1.0),
    );
    for v in [tl, bl, br, tl, br, tr] {
        out.extend_from_slice(&v);
    }
}

/// Writes `image` into the top-left corner of `texture` (RGBA8, at least as large), through
/// `queue`; an empty image writes nothing. For billboards, and for whoever shows a rendered
/// picture on a texture of its own (the viewer's swapchain images).
pub fn write_rgba(queue: &wgpu::Queue, texture: &wgpu::Texture, image: &RgbaImage) {
    let (w, h) = image.dimensions();
    if w == 0 || h == 0 {
        return;
    }
    queue.write_texture(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        image.as_raw(),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(4 * w),
            rows_per_image: Some(h),
        },
        wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
    );
}

#[cfg(test)]
mod tests {
    use super::super::camera::CameraProjection;
    use super::*;

    #[test]
    fn quad_corners_project_with_the_camera_and_map_the_picture_upright() {
        let camera = Camera {
            eye: Point3::origin(),
            right: Vector3::x(),
            up: Vector3::z(),
            forward: Vector3::y(),
            projection: CameraProjection::Perspective { fov_y: 1.0 },
            aspect: 1.0,
            near: 0.1,
            far: 10.0,
        };
        let centre = Point3::new(0.0, 2.0, 0.0);
        let (right, up) = (Vector3::new(0.5, 0.0, 0.0), Vector3::new(0.0, 0.0, 0.25));
        let mut v = Vec::new();
        quad_vertices(centre, right, up, &camera, &mut v);
        assert_eq!(v.len(), 6 * BILLBOARD_VERTEX_FLOATS);
        let ndc = |i: usize| {
            let c = &v[i * BILLBOARD_VERTEX_FLOATS..];
            (c[0] / c[3], c[1] / c[3], c[4], c[5])
        };
        // Top-left on screen is the picture's (0, 0); bottom-right (vertex 2) is (1, 1).
        let (x, y, u, w) = ndc(0);
        assert!(x < 0.0 && y > 0.0 && u == 0.0 && w == 0.0);
        let (x, y, u, w) = ndc(2);
        assert!(x > 0.0 && y < 0.0 && u == 1.0 && w == 1.0);
        let expected = camera.project(&(centre + right - up)).unwrap();
        assert!((x as f64 - expected.x).abs() < 1e-6 && (y as f64 - expected.y).abs() < 1e-6);
    }
}
