//! Billboard pictures on the device: uploaded once, written again in place when the picture
//! changes but not its size (see [`super::billboards`]).

use image::RgbaImage;

use super::billboards::{write_rgba, BillboardTexture, BILLBOARD_FORMAT};
use super::bindings::Group;
use super::renderer::Renderer;

impl Renderer {
    /// Uploads a picture for drawing as billboards (sRGB, straight alpha).
    pub fn billboard_texture(&self, image: &RgbaImage) -> BillboardTexture {
        let size = image.dimensions();
        let texture = self.gpu.texture(
            "billboard",
            (size.0.max(1), size.1.max(1), 1),
            1,
            BILLBOARD_FORMAT,
            wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        );
        let view = texture.create_view(&Default::default());
        let group = self
            .bindings
            .group(&self.gpu.device, Group::Billboard { picture: &view });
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

#[cfg(test)]
mod tests {
    use nalgebra::{Point3, Vector3};

    use super::super::billboards::Billboard;
    use super::super::camera::{Camera, CameraProjection};
    use super::*;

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
