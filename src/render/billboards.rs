//! Billboards: flat, textured quads placed in a prepared scene and drawn after it, unlit,
//! alpha blended and depth-tested against the scene (so a sculpture in front hides them), for
//! text and pictures that float in the view, such as the head-mounted viewer's panel.
//!
//! A [`BillboardTexture`] is uploaded once and updated only when its picture changes; a
//! [`Billboard`] says where it goes for one draw ([`Renderer::render_camera_with`]). They
//! are not drawn in the floor's reflection and cast no shadows.

use image::RgbaImage;
use nalgebra::{Point3, Vector3};

use super::camera::Camera;
use super::renderer::Renderer;

/// Texture format of billboard pictures: sRGB-encoded, straight alpha (as [`RgbaImage`]s
/// from [`text_image()`](super::text_image()) are).
const BILLBOARD_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// Floats per billboard vertex: clip position (4) and texture coordinate (2).
pub(crate) const BILLBOARD_VERTEX_FLOATS: usize = 6;

/// A picture on the device for drawing as [`Billboard`]s.
pub struct BillboardTexture {
    texture: wgpu::Texture,
    pub(crate) group: wgpu::BindGroup,
    size: (u32, u32),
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

impl Renderer {
    /// Uploads a picture for drawing as billboards (sRGB, straight alpha).
    pub fn billboard_texture(&self, image: &RgbaImage) -> BillboardTexture {
        let device = &self.gpu.device;
        let size = image.dimensions();
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("billboard"),
            size: wgpu::Extent3d {
                width: size.0.max(1),
                height: size.1.max(1),
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: BILLBOARD_FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        let group = self.billboard_group(&view);
        let t = BillboardTexture {
            texture,
            group,
            size,
        };
        self.write_billboard(&t, image);
        t
    }

    /// Replaces a billboard's picture: written in place when the size is the same, else
    /// uploaded anew.
    pub fn update_billboard_texture(&self, texture: &mut BillboardTexture, image: &RgbaImage) {
        if image.dimensions() == texture.size {
            self.write_billboard(texture, image);
        } else {
            *texture = self.billboard_texture(image);
        }
    }

    fn write_billboard(&self, t: &BillboardTexture, image: &RgbaImage) {
        write_rgba(&self.gpu.queue, &t.texture, image);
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

    /// Draws a cube with a red billboard in front of it and one behind it, twice; `None`
    /// (after a notice) without a graphics adapter.
    #[test]
    fn billboards_are_unlit_depth_tested_and_targets_are_kept() {
        let renderer = match Renderer::new() {
            Ok(r) => r,
            Err(e) => {
                eprintln!("SKIPPED: {e}");
                return;
            }
        };
        let scene = crate::mesh::Scene {
            parts: vec![crate::mesh::Part::new(
                "cube",
                crate::mesh::shapes::box_mesh([0.0; 3], [1.0; 3]),
                [0.2, 0.6, 0.3, 1.0],
            )],
        };
        let style = super::super::Style::default();
        let prepared = renderer.prepare(&scene, &style).unwrap();
        let camera = Camera {
            eye: Point3::new(0.5, -3.0, 0.5),
            right: Vector3::x(),
            up: Vector3::z(),
            forward: Vector3::y(),
            projection: CameraProjection::Perspective { fov_y: 0.8 },
            aspect: 1.0,
            near: 0.1,
            far: 20.0,
        };
        let options = super::super::RenderOptions {
            samples: 1,
            shadow_map_size: 64,
            ..super::super::RenderOptions::with_size(32, 32)
        };
        let red =
            renderer.billboard_texture(&RgbaImage::from_pixel(4, 4, image::Rgba([255, 0, 0, 255])));
        let at = |y: f64| Billboard {
            texture: &red,
            centre: Point3::new(0.5, y, 0.5),
            half_right: Vector3::new(0.1, 0.0, 0.0),
            half_up: Vector3::new(0.0, 0.0, 0.1),
        };
        let draw = |b: &[Billboard<'_>]| {
            renderer
                .render_camera_with(&prepared, &camera, &options, b)
                .unwrap()
        };
        let plain = draw(&[]);
        let front = draw(&[at(-0.5)]);
        let behind = draw(&[at(1.5)]);
        // In front: exactly the picture's colour (unlit); behind the cube: hidden by it.
        assert_eq!(front.get_pixel(16, 16).0, [255, 0, 0, 255]);
        assert_eq!(behind.get_pixel(16, 16), plain.get_pixel(16, 16));
        assert_ne!(plain.get_pixel(16, 16).0, [255, 0, 0, 255]);
        // Outside the quad the pictures agree.
        assert_eq!(front.get_pixel(2, 2), plain.get_pixel(2, 2));
        // One set of targets served all three draws, and reusing it changes nothing.
        assert_eq!(draw(&[]), plain);
        assert_eq!(renderer.targets.lock().unwrap().len(), 1);
    }
}
