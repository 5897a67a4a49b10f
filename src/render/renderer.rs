//! The passes: shadow maps, the mirrored scene for the floor's reflection, then background,
//! floor and scene into a multisampled sRGB target that is read back as an [`RgbaImage`].
//!
//! What keeps a 470k-triangle preview cheap on a software rasteriser (lavapipe), where every
//! shaded fragment and every rasterised triangle costs CPU time: an opaque scene gets a depth
//! pre-pass (the same invariant vertex shader, no fragment shader), so the expensive material
//! and lighting shader runs once per pixel instead of once per layer of a self-overlapping
//! sculpture (the object shader never discards, which would turn early depth testing off);
//! closed, outward parts are drawn with their back faces culled in every pass; pipelines are
//! built once per renderer and kept.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use image::RgbaImage;
use nalgebra::{Matrix4, Point3, Vector3};
use wgpu::util::DeviceExt;

use super::billboards::{Billboard, BILLBOARD_VERTEX_FLOATS};
use super::camera::{bounds, Camera, CameraProjection, View};
use super::gpu::{self, Gpu};
use super::lighting::{place_lights, PlacedLight};
use super::scene_buffers::{self, SceneBuffers, VERTEX_FLOATS};
use super::style::{Background, Floor, Style};
use super::targets::{Targets, TargetsKey};
use super::{RenderError, RenderOptions};
use crate::mesh::Scene;

pub(super) const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
pub(super) const REFLECTION_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;
pub(super) const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// A device with the renderer's shaders and pipelines; reusable for many pictures.
///
/// Making one opens a device (tens to hundreds of milliseconds, more on a software
/// driver); [`Renderer::shared`] keeps one for the whole process. Safe to use from several
/// threads.
pub struct Renderer {
    pub(super) gpu: Gpu,
    shader: wgpu::ShaderModule,
    globals_layout: wgpu::BindGroupLayout,
    textures_layout: wgpu::BindGroupLayout,
    shadow_layout: wgpu::PipelineLayout,
    main_layout: wgpu::PipelineLayout,
    shadow_sampler: wgpu::Sampler,
    linear_sampler: wgpu::Sampler,
    /// Render targets kept between draws ([`super::targets`]).
    pub(super) targets: Mutex<Vec<Targets>>,
    billboard_shader: wgpu::ShaderModule,
    billboard_group_layout: wgpu::BindGroupLayout,
    billboard_layout: wgpu::PipelineLayout,
    pipelines: Mutex<HashMap<PipelineKey, Arc<wgpu::RenderPipeline>>>,
}

/// Which pipeline: what it draws, into which target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum PipelineKey {
    Shadow {
        cull: Cull,
    },
    /// Depth only, through the object vertex shader: the pre-pass that lets the opaque
    /// scene be shaded once per pixel.
    Depth {
        target: Target,
        cull: Cull,
    },
    Background {
        samples: u32,
    },
    Floor {
        samples: u32,
    },
    Object {
        target: Target,
        faces: Faces,
        /// Culling of opaque draws (see-through ones cull by [`Faces`]).
        cull: Cull,
    },
    /// Textured quads after the scene ([`super::billboards`]).
    Billboard {
        samples: u32,
    },
}

/// Which faces an opaque draw culls. The closed, outward parts of a scene (listed first in
/// its index buffer) are drawn with their back faces culled, which cannot change the
/// picture (the nearest surface of a closed solid always faces the viewer) and halves
/// the triangles rasterised; open or inconsistently wound parts are drawn two-sided.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Cull {
    /// Two-sided.
    None,
    /// Cull faces whose screen winding is clockwise (back faces of an unmirrored view).
    Back,
    /// Cull counter-clockwise faces (back faces seen in the mirrored reflection pass).
    Front,
}

impl Cull {
    fn face(self) -> Option<wgpu::Face> {
        match self {
            Cull::None => None,
            Cull::Back => Some(wgpu::Face::Back),
            Cull::Front => Some(wgpu::Face::Front),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Target {
    Main { samples: u32 },
    Reflection,
}

/// Everything that differs between the renderer's pipelines.
struct PipelineSpec<'a> {
    module: &'a wgpu::ShaderModule,
    vs: &'a str,
    fs: Option<&'a str>,
    buffers: &'a [Option<wgpu::VertexBufferLayout<'a>>],
    layout: &'a wgpu::PipelineLayout,
    samples: u32,
    format: Option<wgpu::TextureFormat>,
    blend: Option<wgpu::BlendState>,
    cull: Option<wgpu::Face>,
    depth_write: bool,
    compare: wgpu::CompareFunction,
    bias: wgpu::DepthBiasState,
}

/// Which faces an object draw keeps (winding as seen on screen).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Faces {
    /// All faces, opaque, writing depth.
    Opaque,
    /// See-through, keeping faces whose screen winding is clockwise.
    TransparentCw,
    /// See-through, keeping faces whose screen winding is counter-clockwise.
    TransparentCcw,
}

/// A scene uploaded to the device, with what framing and lighting need.
pub(crate) struct GpuScene {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
    /// The first `closed_index_count` indices are those of closed, outward parts.
    closed_index_count: u32,
    /// World positions, for framing.
    pub positions: Vec<Point3<f64>>,
    bounds: SceneBounds,
}

/// Box, centre and bounding radius of a scene (metres).
#[derive(Clone, Copy, Debug)]
struct SceneBounds {
    lo: Point3<f64>,
    hi: Point3<f64>,
    centre: Point3<f64>,
    radius: f64,
}

/// Draws the scene's triangles into a pass: `(pass, pipeline for a culling, culling of the
/// closed parts)`.
type DrawObject<'a> = dyn Fn(&mut wgpu::RenderPass<'_>, &dyn Fn(Cull) -> PipelineKey, Cull) + 'a;

static SHARED: Mutex<Option<Arc<Renderer>>> = Mutex::new(None);

impl Renderer {
    /// Opens a device and builds the shaders.
    ///
    /// # Errors
    /// [`RenderError::NoAdapter`] (with the packages to install) or [`RenderError::Device`].
    pub fn new() -> Result<Renderer, RenderError> {
        Renderer::with_gpu(gpu::open()?)
    }

    /// Builds the shaders on an open device.
    pub(crate) fn with_gpu(gpu: Gpu) -> Result<Renderer, RenderError> {
        let device = &gpu.device;
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/scene.wgsl").into()),
        });
        let uniform = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("globals"),
            entries: &[uniform(0), uniform(1)],
        });
        let textures_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("textures"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Depth,
                        view_dimension: wgpu::TextureViewDimension::D2Array,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison),
                    count: None,
                },
                filtered_texture(2),
                filtering_sampler(3),
            ],
        });
        let shadow_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("shadow"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });
        let main_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("main"),
            bind_group_layouts: &[Some(&globals_layout), Some(&textures_layout)],
            immediate_size: 0,
        });
        let shadow_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let linear_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("linear"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        let billboard_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("billboard.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/billboard.wgsl").into()),
        });
        let billboard_group_layout =
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("billboard"),
                entries: &[filtered_texture(0), filtering_sampler(1)],
            });
        let billboard_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("billboard"),
            bind_group_layouts: &[Some(&billboard_group_layout)],
            immediate_size: 0,
        });
        Ok(Renderer {
            gpu,
            shader,
            billboard_shader,
            billboard_group_layout,
            billboard_layout,
            globals_layout,
            textures_layout,
            shadow_layout,
            main_layout,
            shadow_sampler,
            linear_sampler,
            targets: Mutex::new(Vec::new()),
            pipelines: Mutex::new(HashMap::new()),
        })
    }

    /// The process-wide renderer, made on first use (a failed attempt is retried next time).
    ///
    /// # Errors
    /// As [`Renderer::new`].
    pub fn shared() -> Result<Arc<Renderer>, RenderError> {
        let mut slot = SHARED.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(r) = slot.as_ref() {
            return Ok(Arc::clone(r));
        }
        let r = Arc::new(Renderer::new()?);
        *slot = Some(Arc::clone(&r));
        Ok(r)
    }

    /// The adapter in use, e.g. `"llvmpipe (LLVM 15.0.6, 256 bits) on Vulkan"`.
    pub fn adapter(&self) -> &str {
        &self.gpu.adapter
    }

    /// Whether the adapter is a software rasteriser (Mesa's llvmpipe/lavapipe), where
    /// automatic anti-aliasing is off.
    pub fn is_software(&self) -> bool {
        self.gpu.software
    }

    /// Renders one picture (see [`super::render_with`]).
    ///
    /// # Errors
    /// As [`super::render_with`].
    pub fn render(
        &self,
        scene: &Scene,
        view: &View,
        style: &Style,
        options: &RenderOptions,
    ) -> Result<RgbaImage, RenderError> {
        self.check(view, style, options)?;
        let gpu_scene = self.upload(scene, style)?;
        let camera = view.frame(&gpu_scene.positions, aspect(options));
        self.draw(&gpu_scene, &camera, style, options, &[])
    }

    /// Validates the settings against each other and the device.
    pub(crate) fn check(
        &self,
        view: &View,
        style: &Style,
        options: &RenderOptions,
    ) -> Result<(), RenderError> {
        view.validate()?;
        style.validate()?;
        let max = self.gpu.device.limits().max_texture_dimension_2d;
        if options.width == 0 || options.height == 0 || options.width > max || options.height > max
        {
            return Err(RenderError::BadSetting(format!(
                "image size {}x{} must be between 1x1 and {max}x{max} on {}",
                options.width, options.height, self.gpu.adapter
            )));
        }
        if options.shadow_map_size < 16 || options.shadow_map_size > max {
            return Err(RenderError::BadSetting(format!(
                "shadow map size {} must be between 16 and {max}",
                options.shadow_map_size
            )));
        }
        if ![0, 1, 4].contains(&options.samples) {
            return Err(RenderError::BadSetting(format!(
                "{} samples per pixel: use 1 or 4 (or 0 for automatic)",
                options.samples
            )));
        }
        Ok(())
    }

    /// Checks and uploads a scene.
    pub(crate) fn upload(&self, scene: &Scene, style: &Style) -> Result<GpuScene, RenderError> {
        let SceneBuffers {
            vertices,
            indices,
            closed_index_count,
            positions,
        } = scene_buffers::build(scene, style.color)?;
        let device = &self.gpu.device;
        let vertices_buf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("vertices"),
            contents: bytemuck::cast_slice(&vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices_buf = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("indices"),
            contents: bytemuck::cast_slice(&indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let (lo, hi) = bounds(&positions);
        let centre = nalgebra::center(&lo, &hi);
        let radius = positions
            .iter()
            .map(|p| (p - centre).norm())
            .fold(0.0, f64::max)
            .max(1e-6);
        Ok(GpuScene {
            vertices: vertices_buf,
            indices: indices_buf,
            index_count: indices.len() as u32,
            closed_index_count: closed_index_count as u32,
            positions,
            bounds: SceneBounds {
                lo,
                hi,
                centre,
                radius,
            },
        })
    }

    fn pipeline(&self, key: PipelineKey) -> Arc<wgpu::RenderPipeline> {
        let mut map = self.pipelines.lock().unwrap_or_else(|e| e.into_inner());
        Arc::clone(
            map.entry(key)
                .or_insert_with(|| Arc::new(self.make_pipeline(key))),
        )
    }

    fn make_pipeline(&self, key: PipelineKey) -> wgpu::RenderPipeline {
        let vertex_attrs = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4];
        let object_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: (VERTEX_FLOATS * 4) as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &vertex_attrs,
        })];
        let alpha_blend = Some(wgpu::BlendState {
            color: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::SrcAlpha,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
            alpha: wgpu::BlendComponent {
                src_factor: wgpu::BlendFactor::One,
                dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                operation: wgpu::BlendOperation::Add,
            },
        });
        let billboard_attrs = wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x2];
        let billboard_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: (BILLBOARD_VERTEX_FLOATS * 4) as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &billboard_attrs,
        })];
        let spec = match key {
            PipelineKey::Billboard { samples } => PipelineSpec {
                module: &self.billboard_shader,
                vs: "vs_billboard",
                fs: Some("fs_billboard"),
                buffers: &billboard_buffers,
                layout: &self.billboard_layout,
                samples,
                format: Some(COLOR_FORMAT),
                blend: alpha_blend,
                cull: None,
                // Tested against the scene, written by nothing after it.
                depth_write: false,
                compare: wgpu::CompareFunction::LessEqual,
                bias: wgpu::DepthBiasState::default(),
            },
            PipelineKey::Shadow { cull } => PipelineSpec {
                module: &self.shader,
                vs: "vs_shadow",
                fs: None,
                buffers: &object_buffers,
                layout: &self.shadow_layout,
                samples: 1,
                format: None,
                blend: None,
                cull: cull.face(),
                depth_write: true,
                compare: wgpu::CompareFunction::LessEqual,
                bias: wgpu::DepthBiasState {
                    constant: 2,
                    slope_scale: 2.0,
                    clamp: 0.0,
                },
            },
            PipelineKey::Depth { target, cull } => PipelineSpec {
                module: &self.shader,
                vs: "vs_object",
                fs: None,
                buffers: &object_buffers,
                layout: &self.shadow_layout,
                samples: match target {
                    Target::Main { samples } => samples,
                    Target::Reflection => 1,
                },
                format: None,
                blend: None,
                cull: cull.face(),
                depth_write: true,
                compare: wgpu::CompareFunction::Less,
                bias: wgpu::DepthBiasState::default(),
            },
            PipelineKey::Background { samples } => PipelineSpec {
                module: &self.shader,
                vs: "vs_background",
                fs: Some("fs_background"),
                buffers: &[],
                layout: &self.main_layout,
                samples,
                format: Some(COLOR_FORMAT),
                blend: None,
                cull: None,
                depth_write: false,
                compare: wgpu::CompareFunction::LessEqual,
                bias: wgpu::DepthBiasState::default(),
            },
            PipelineKey::Floor { samples } => PipelineSpec {
                module: &self.shader,
                vs: "vs_floor",
                fs: Some("fs_floor"),
                buffers: &[],
                layout: &self.main_layout,
                samples,
                format: Some(COLOR_FORMAT),
                blend: alpha_blend,
                cull: None,
                depth_write: true,
                compare: wgpu::CompareFunction::LessEqual,
                bias: wgpu::DepthBiasState::default(),
            },
            PipelineKey::Object {
                target,
                faces,
                cull: opaque_cull,
            } => {
                let (samples, format) = match target {
                    Target::Main { samples } => (samples, COLOR_FORMAT),
                    Target::Reflection => (1, REFLECTION_FORMAT),
                };
                // Opaque: the depth pre-pass has written the nearest depth (the same
                // invariant vertex shader), so only the visible fragment of each pixel passes
                // and is shaded.
                let (blend, cull, write) = match faces {
                    Faces::Opaque => (None, opaque_cull.face(), false),
                    // Front face is CCW: culling Front keeps CW faces.
                    Faces::TransparentCw => (alpha_blend, Some(wgpu::Face::Front), false),
                    Faces::TransparentCcw => (alpha_blend, Some(wgpu::Face::Back), false),
                };
                PipelineSpec {
                    module: &self.shader,
                    vs: "vs_object",
                    fs: Some("fs_object"),
                    buffers: &object_buffers,
                    layout: &self.main_layout,
                    samples,
                    format: Some(format),
                    blend,
                    cull,
                    depth_write: write,
                    compare: match faces {
                        Faces::Opaque => wgpu::CompareFunction::LessEqual,
                        _ => wgpu::CompareFunction::Less,
                    },
                    bias: wgpu::DepthBiasState::default(),
                }
            }
        };
        let targets = [spec.format.map(|format| wgpu::ColorTargetState {
            format,
            blend: spec.blend,
            write_mask: wgpu::ColorWrites::ALL,
        })];
        self.gpu
            .device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(spec.vs),
                layout: Some(spec.layout),
                vertex: wgpu::VertexState {
                    module: spec.module,
                    entry_point: Some(spec.vs),
                    compilation_options: Default::default(),
                    buffers: spec.buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    front_face: wgpu::FrontFace::Ccw,
                    cull_mode: spec.cull,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(spec.depth_write),
                    depth_compare: Some(spec.compare),
                    stencil: Default::default(),
                    bias: spec.bias,
                }),
                multisample: wgpu::MultisampleState {
                    count: spec.samples,
                    ..Default::default()
                },
                fragment: spec.fs.map(|entry| wgpu::FragmentState {
                    module: spec.module,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &targets,
                }),
                multiview_mask: None,
                cache: None,
            })
    }

    pub(super) fn texture(
        &self,
        label: &str,
        size: (u32, u32, u32),
        samples: u32,
        format: wgpu::TextureFormat,
        usage: wgpu::TextureUsages,
    ) -> wgpu::Texture {
        self.gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: size.2,
            },
            mip_level_count: 1,
            sample_count: samples,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
    }

    fn uniform(&self, label: &str, data: &[f32]) -> wgpu::Buffer {
        self.gpu
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytemuck::cast_slice(data),
                usage: wgpu::BufferUsages::UNIFORM,
            })
    }

    fn globals_group(&self, globals: &wgpu::Buffer, pass: &wgpu::Buffer) -> wgpu::BindGroup {
        self.gpu
            .device
            .create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("globals"),
                layout: &self.globals_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: globals.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: pass.as_entire_binding(),
                    },
                ],
            })
    }

    fn textures_group(
        &self,
        shadow: &wgpu::TextureView,
        reflection: &wgpu::TextureView,
    ) -> wgpu::BindGroup {
        self.gpu
            .device
            .create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("textures"),
                layout: &self.textures_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(shadow),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(&self.shadow_sampler),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::TextureView(reflection),
                    },
                    wgpu::BindGroupEntry {
                        binding: 3,
                        resource: wgpu::BindingResource::Sampler(&self.linear_sampler),
                    },
                ],
            })
    }

    /// Writes the opaque scene's depth into `depth` (cleared first), for the shading pass that
    /// follows to shade only the nearest fragment of each pixel.
    fn depth_prepass(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        depth: &wgpu::TextureView,
        globals: &wgpu::BindGroup,
        target: Target,
        closed_cull: Cull,
        draw_object: &DrawObject<'_>,
    ) {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("depth pre-pass"),
            color_attachments: &[],
            depth_stencil_attachment: Some(depth_attachment(depth)),
            ..Default::default()
        });
        pass.set_bind_group(0, globals, &[]);
        draw_object(
            &mut pass,
            &|cull| PipelineKey::Depth { target, cull },
            closed_cull,
        );
    }

    /// The bind group of a billboard picture.
    pub(crate) fn billboard_group(&self, view: &wgpu::TextureView) -> wgpu::BindGroup {
        self.gpu
            .device
            .create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("billboard"),
                layout: &self.billboard_group_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(&self.linear_sampler),
                    },
                ],
            })
    }

    /// Draws an uploaded scene from a framed camera, then `billboards` over it.
    pub(crate) fn draw(
        &self,
        scene: &GpuScene,
        camera: &Camera,
        style: &Style,
        options: &RenderOptions,
        billboards: &[Billboard<'_>],
    ) -> Result<RgbaImage, RenderError> {
        let device = &self.gpu.device;
        let (w, h) = (options.width, options.height);
        let samples = match options.samples {
            0 if self.gpu.software => 1,
            0 => 4,
            n => n,
        };
        let b = scene.bounds;
        let lights = place_lights(style.lights, b.centre, b.radius, camera);
        let floor_z = b.lo.z - 1e-4 * b.radius;
        let shadows = style.shadows && style.lights.any();
        let glossy = style.floor == Floor::Glossy;

        // Uniforms.
        let light_cams: Vec<Matrix4<f64>> = lights
            .iter()
            .map(|l| light_view_proj(l, b.radius))
            .collect();
        let globals = self.uniform(
            "globals",
            &globals_data(&b, &lights, &light_cams, floor_z, style, options),
        );
        let mirror = mirror_matrix(floor_z);
        let main_pass = self.uniform(
            "main pass",
            &pass_data(&camera.view_proj(), &Matrix4::identity(), camera, None, 0.0),
        );
        let refl_pass = self.uniform(
            "reflection pass",
            &pass_data(
                &(camera.view_proj() * mirror),
                &Matrix4::identity(),
                camera,
                Some(floor_z),
                1.0,
            ),
        );
        let shadow_passes: Vec<wgpu::Buffer> = light_cams
            .iter()
            .map(|m| {
                self.uniform(
                    "shadow pass",
                    &pass_data(m, &Matrix4::identity(), camera, None, 2.0),
                )
            })
            .collect();

        // Targets, kept between draws of the same size.
        // The reflection is blurred on the floor anyway: half resolution is enough.
        let reflection = if glossy {
            (w.div_ceil(2), h.div_ceil(2))
        } else {
            (1, 1)
        };
        let targets = self.take_targets(TargetsKey {
            size: (w, h),
            samples,
            shadow_size: if shadows { options.shadow_map_size } else { 16 },
            reflection,
        });
        let Targets {
            shadow_all,
            shadow_layers,
            reflection: refl_view,
            reflection_depth: refl_depth,
            no_reflection: dummy_view,
            resolved,
            resolved_view,
            msaa_view,
            depth: depth_view,
            readback,
            row_bytes: row,
            ..
        } = &targets;
        let row = *row;

        let billboard_vertices = (!billboards.is_empty()).then(|| {
            let mut v = Vec::with_capacity(billboards.len() * 6 * BILLBOARD_VERTEX_FLOATS);
            for b in billboards {
                b.vertices(camera, &mut v);
            }
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("billboards"),
                contents: bytemuck::cast_slice(&v),
                usage: wgpu::BufferUsages::VERTEX,
            })
        });

        let mut encoder = device.create_command_encoder(&Default::default());
        let (closed_n, all_n) = (scene.closed_index_count, scene.index_count);
        // Draws the scene: the closed parts with `closed_cull`, the rest two-sided, each
        // with the pipeline `key` gives for its culling.
        let draw_object = |pass: &mut wgpu::RenderPass<'_>,
                           key: &dyn Fn(Cull) -> PipelineKey,
                           closed_cull: Cull| {
            pass.set_vertex_buffer(0, scene.vertices.slice(..));
            pass.set_index_buffer(scene.indices.slice(..), wgpu::IndexFormat::Uint32);
            for (range, cull) in [(0..closed_n, closed_cull), (closed_n..all_n, Cull::None)] {
                if !range.is_empty() {
                    pass.set_pipeline(&self.pipeline(key(cull)));
                    pass.draw_indexed(range, 0, 0..1);
                }
            }
        };

        // 1. Shadow maps.
        if shadows {
            for (i, light) in lights.iter().enumerate() {
                if light.intensity <= 0.0 {
                    continue;
                }
                let layer = &shadow_layers[i];
                let group = self.globals_group(&globals, &shadow_passes[i]);
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("shadow"),
                    color_attachments: &[],
                    depth_stencil_attachment: Some(depth_attachment(layer)),
                    ..Default::default()
                });
                pass.set_bind_group(0, &group, &[]);
                draw_object(&mut pass, &|cull| PipelineKey::Shadow { cull }, Cull::Back);
            }
        }

        let opaque = style.opacity >= 1.0;
        let object_faces: &[Faces] = if opaque {
            &[Faces::Opaque]
        } else {
            &[Faces::TransparentCw, Faces::TransparentCcw]
        };

        // 2. The scene mirrored about the floor, for the glossy floor to sample.
        if glossy {
            let g0 = self.globals_group(&globals, &refl_pass);
            let g1 = self.textures_group(shadow_all, dummy_view);
            if opaque {
                self.depth_prepass(
                    &mut encoder,
                    refl_depth,
                    &g0,
                    Target::Reflection,
                    Cull::Front,
                    &draw_object,
                );
            }
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("reflection"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: refl_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(depth_attachment_after(refl_depth, opaque)),
                ..Default::default()
            });
            pass.set_bind_group(0, &g0, &[]);
            pass.set_bind_group(1, &g1, &[]);
            // Mirroring flips the screen winding: back faces are now counter-clockwise.
            for &faces in object_faces {
                let faces = match faces {
                    Faces::TransparentCw => Faces::TransparentCcw,
                    Faces::TransparentCcw => Faces::TransparentCw,
                    Faces::Opaque => Faces::Opaque,
                };
                draw_object(
                    &mut pass,
                    &|cull| PipelineKey::Object {
                        target: Target::Reflection,
                        faces,
                        cull: if faces == Faces::Opaque {
                            cull
                        } else {
                            Cull::None
                        },
                    },
                    Cull::Front,
                );
            }
        }

        // 3. Background, floor, scene.
        {
            let g0 = self.globals_group(&globals, &main_pass);
            let g1 = self.textures_group(shadow_all, if glossy { refl_view } else { dummy_view });
            let (view, resolve) = match msaa_view {
                Some(m) => (m, Some(resolved_view)),
                None => (resolved_view, None),
            };
            if opaque {
                self.depth_prepass(
                    &mut encoder,
                    depth_view,
                    &g0,
                    Target::Main { samples },
                    Cull::Back,
                    &draw_object,
                );
            }
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("main"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(depth_attachment_after(depth_view, opaque)),
                ..Default::default()
            });
            pass.set_bind_group(0, &g0, &[]);
            pass.set_bind_group(1, &g1, &[]);
            // Front to back, so depth testing spares the shading of hidden pixels: opaque
            // scene, floor (which blends into the backdrop itself), backdrop where nothing
            // else is, and see-through scenes last.
            let object = |pass: &mut wgpu::RenderPass<'_>, faces| {
                draw_object(
                    pass,
                    &|cull| PipelineKey::Object {
                        target: Target::Main { samples },
                        faces,
                        cull: if faces == Faces::Opaque {
                            cull
                        } else {
                            Cull::None
                        },
                    },
                    Cull::Back,
                );
            };
            if opaque {
                object(&mut pass, Faces::Opaque);
            }
            if style.floor != Floor::None {
                pass.set_pipeline(&self.pipeline(PipelineKey::Floor { samples }));
                pass.draw(0..6, 0..1);
            }
            if style.background == Background::Studio {
                pass.set_pipeline(&self.pipeline(PipelineKey::Background { samples }));
                pass.draw(0..3, 0..1);
            }
            if !opaque {
                object(&mut pass, Faces::TransparentCw);
                object(&mut pass, Faces::TransparentCcw);
            }
            // Last, over the scene and through its depth: unlit, see-through pictures.
            if let Some(buffer) = &billboard_vertices {
                pass.set_pipeline(&self.pipeline(PipelineKey::Billboard { samples }));
                pass.set_vertex_buffer(0, buffer.slice(..));
                for (i, b) in billboards.iter().enumerate() {
                    pass.set_bind_group(0, &b.texture.group, &[]);
                    let first = 6 * i as u32;
                    pass.draw(first..first + 6, 0..1);
                }
            }
        }

        // 4. Read back.
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: resolved,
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
        let submission = self.gpu.queue.submit([encoder.finish()]);
        let slice = readback.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        device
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
        self.keep_targets(targets);
        if style.background == Background::Transparent {
            unpremultiply(&mut pixels);
        }
        RgbaImage::from_raw(w, h, pixels)
            .ok_or_else(|| RenderError::Internal("picture buffer has the wrong size".into()))
    }
}

fn aspect(options: &RenderOptions) -> f64 {
    options.width as f64 / options.height.max(1) as f64
}

pub(crate) fn options_aspect(options: &RenderOptions) -> f64 {
    aspect(options)
}

/// A depth attachment that keeps what a depth pre-pass wrote (`prepassed`) or starts clear.
fn depth_attachment_after(
    view: &wgpu::TextureView,
    prepassed: bool,
) -> wgpu::RenderPassDepthStencilAttachment<'_> {
    wgpu::RenderPassDepthStencilAttachment {
        view,
        depth_ops: Some(wgpu::Operations {
            load: if prepassed {
                wgpu::LoadOp::Load
            } else {
                wgpu::LoadOp::Clear(1.0)
            },
            store: wgpu::StoreOp::Store,
        }),
        stencil_ops: None,
    }
}

fn depth_attachment(view: &wgpu::TextureView) -> wgpu::RenderPassDepthStencilAttachment<'_> {
    wgpu::RenderPassDepthStencilAttachment {
        view,
        depth_ops: Some(wgpu::Operations {
            load: wgpu::LoadOp::Clear(1.0),
            store: wgpu::StoreOp::Store,
        }),
        stencil_ops: None,
    }
}

/// Reflection about the horizontal plane z = `floor_z`.
fn mirror_matrix(floor_z: f64) -> Matrix4<f64> {
    let mut m = Matrix4::identity();
    m[(2, 2)] = -1.0;
    m[(2, 3)] = 2.0 * floor_z;
    m
}

/// A light's shadow camera: perspective from the light centre to the scene's bounding sphere.
fn light_view_proj(light: &PlacedLight, radius: f64) -> Matrix4<f64> {
    let d = (light.target - light.position).norm().max(1e-9);
    let forward = (light.target - light.position) / d;
    let right = forward
        .cross(&light.shadow_up)
        .try_normalize(1e-9)
        .unwrap_or_else(Vector3::x);
    let up = right.cross(&forward);
    let r = 1.1 * radius;
    let fov = 2.0 * (r / d).min(0.95).asin();
    let camera = Camera {
        eye: light.position,
        right,
        up,
        forward,
        projection: CameraProjection::Perspective { fov_y: fov },
        aspect: 1.0,
        near: (d - r).max(0.02 * d),
        far: d + 2.0 * r,
    };
    camera.view_proj()
}

fn push_matrix(out: &mut Vec<f32>, m: &Matrix4<f64>) {
    out.extend(m.as_slice().iter().map(|&x| x as f32));
}

fn push4(out: &mut Vec<f32>, v: [f64; 4]) {
    out.extend(v.map(|x| x as f32));
}

/// The `Globals` uniform of `scene.wgsl`, field by field.
fn globals_data(
    scene: &SceneBounds,
    lights: &[PlacedLight; 3],
    light_cams: &[Matrix4<f64>],
    floor_z: f64,
    style: &Style,
    options: &RenderOptions,
) -> Vec<f32> {
    let mut d = Vec::with_capacity(128);
    for m in light_cams {
        push_matrix(&mut d, m);
    }
    for l in lights {
        push4(
            &mut d,
            [l.position.x, l.position.y, l.position.z, l.intensity],
        );
    }
    for l in lights {
        let area = if l.half_u.norm() > 0.0 { 1.0 } else { 0.0 };
        push4(&mut d, [l.half_u.x, l.half_u.y, l.half_u.z, area]);
    }
    for l in lights {
        let ref_d2 = (l.target - l.position).norm_squared();
        push4(&mut d, [l.half_v.x, l.half_v.y, l.half_v.z, ref_d2]);
    }
    let (c, r) = (scene.centre, scene.radius);
    push4(&mut d, [c.x, c.y, c.z, r]);
    let half = (scene.hi - scene.lo) / 2.0;
    push4(&mut d, [half.x, half.y, 2.5 * r, floor_z]);
    push4(
        &mut d,
        [
            style.material.shader_index() as f64,
            style.specularity as f64,
            style.opacity as f64,
            style.texture_scale as f64,
        ],
    );
    let floor = match style.floor {
        Floor::None => 0.0,
        Floor::Matte => 1.0,
        Floor::Glossy => 2.0,
    };
    let shadows = if style.shadows { 1.0 } else { 0.0 };
    let background = match style.background {
        Background::Studio => 0.0,
        Background::Transparent => 1.0,
    };
    push4(
        &mut d,
        [
            floor,
            shadows,
            background,
            1.0 / options.shadow_map_size as f64,
        ],
    );
    let (w, h) = (options.width as f64, options.height as f64);
    push4(&mut d, [w, h, 1.0 / w, 1.0 / h]);
    d
}

/// The `Pass` uniform of `scene.wgsl`. With `mirror_floor`, the eye and view direction are
/// mirrored about that plane (the reflection pass shades as seen from the mirrored camera).
fn pass_data(
    view_proj: &Matrix4<f64>,
    model: &Matrix4<f64>,
    camera: &Camera,
    mirror_floor: Option<f64>,
    mode: f64,
) -> Vec<f32> {
    let mut d = Vec::with_capacity(40);
    push_matrix(&mut d, view_proj);
    push_matrix(&mut d, model);
    let mut eye = camera.eye;
    let mut toward = -camera.forward;
    if let Some(f) = mirror_floor {
        eye.z = 2.0 * f - eye.z;
        toward.z = -toward.z;
    }
    push4(&mut d, [eye.x, eye.y, eye.z, mode]);
    let ortho = matches!(camera.projection, CameraProjection::Orthographic { .. });
    push4(
        &mut d,
        [toward.x, toward.y, toward.z, if ortho { 1.0 } else { 0.0 }],
    );
    d
}

/// Undoes the premultiplication that blending over a transparent clear leaves.
fn unpremultiply(pixels: &mut [u8]) {
    for px in pixels.chunks_exact_mut(4) {
        let a = px[3] as u32;
        if a > 0 && a < 255 {
            for c in &mut px[..3] {
                *c = ((*c as u32 * 255 + a / 2) / a).min(255) as u8;
            }
        }
    }
}

/// A fragment-stage binding of a filterable 2D colour texture.
fn filtered_texture(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: true },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

/// A fragment-stage binding of a filtering sampler.
fn filtering_sampler(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
        count: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_reflects_about_the_floor() {
        let m = mirror_matrix(0.5);
        let p = m * nalgebra::Vector4::new(1.0, 2.0, 1.25, 1.0);
        assert_eq!(p, nalgebra::Vector4::new(1.0, 2.0, -0.25, 1.0));
    }

    /// Size in floats of a WGSL struct made of vec4, mat4x4 and arrays of them.
    fn wgsl_struct_floats(shader: &str, name: &str) -> usize {
        let body = shader
            .split(&format!("struct {name} {{"))
            .nth(1)
            .and_then(|s| s.split("};").next())
            .unwrap();
        body.lines()
            .map(|l| l.trim())
            .filter(|l| !l.starts_with("//") && l.contains(':'))
            .map(|l| {
                let ty = l.split_once(':').unwrap().1;
                let one = if ty.contains("mat4x4") { 16 } else { 4 };
                let count = ty
                    .split(", ")
                    .nth(1)
                    .and_then(|n| n.trim_end_matches(['>', ',']).parse().ok())
                    .unwrap_or(1);
                one * count
            })
            .sum()
    }

    #[test]
    fn uniform_layouts_match_the_shader() {
        let shader = include_str!("shaders/scene.wgsl");
        let pts = [Point3::origin(), Point3::new(1.0, 1.0, 1.0)];
        let cam = View::default().frame(&pts, 1.0);
        let pass = pass_data(&Matrix4::identity(), &Matrix4::identity(), &cam, None, 0.0);
        assert_eq!(pass.len(), wgsl_struct_floats(shader, "Pass"));
        let b = SceneBounds {
            lo: pts[0],
            hi: pts[1],
            centre: Point3::new(0.5, 0.5, 0.5),
            radius: 0.9,
        };
        let lights = place_lights(super::super::Lights::ALL, b.centre, b.radius, &cam);
        let cams: Vec<_> = lights.iter().map(|l| light_view_proj(l, 0.9)).collect();
        let g = globals_data(
            &b,
            &lights,
            &cams,
            0.0,
            &Style::default(),
            &RenderOptions::default(),
        );
        assert_eq!(g.len(), wgsl_struct_floats(shader, "Globals"));
        assert_eq!(g.len(), 104);
    }

    #[test]
    fn light_camera_sees_the_scene_centre_in_the_middle() {
        let l = PlacedLight {
            position: Point3::new(0.0, -3.0, 2.0),
            half_u: Vector3::zeros(),
            half_v: Vector3::zeros(),
            intensity: 1.0,
            target: Point3::new(0.0, 0.0, 0.5),
            shadow_up: Vector3::z(),
        };
        let m = light_view_proj(&l, 1.0);
        let c = m * nalgebra::Vector4::new(0.0, 0.0, 0.5, 1.0);
        assert!((c.x / c.w).abs() < 1e-9 && (c.y / c.w).abs() < 1e-9);
        let z = c.z / c.w;
        assert!(z > 0.0 && z < 1.0);
    }

    #[test]
    fn unpremultiply_restores_colour() {
        let mut px = [64, 32, 0, 128, 10, 20, 30, 255, 5, 5, 5, 0];
        unpremultiply(&mut px);
        assert_eq!(px, [128, 64, 0, 128, 10, 20, 30, 255, 5, 5, 5, 0]);
    }
}
