//! The renderer's shaders and pipelines: each pipeline is built the first time a draw needs
//! it ([`PipelineKey`]) and kept for the renderer's life.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use super::billboards::BILLBOARD_VERTEX_FLOATS;
use super::bindings::Bindings;
use super::formats::{COLOUR_FORMAT, DEPTH_FORMAT, REFLECTION_FORMAT};
use super::pipeline_key::{Faces, PipelineKey, Target};
use super::scene_buffers::VERTEX_FLOATS;

/// Scene vertices: position, normal, tint ([`super::scene_buffers`]).
const OBJECT_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4];

/// Billboard vertices: clip position and texture coordinate ([`super::billboards`]).
const BILLBOARD_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x2];

/// The scene's one vertex buffer.
const OBJECT_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 1] =
    [Some(wgpu::VertexBufferLayout {
        array_stride: (VERTEX_FLOATS * 4) as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &OBJECT_ATTRIBUTES,
    })];

/// The billboards' one vertex buffer.
const BILLBOARD_BUFFERS: [Option<wgpu::VertexBufferLayout<'static>>; 1] =
    [Some(wgpu::VertexBufferLayout {
        array_stride: (BILLBOARD_VERTEX_FLOATS * 4) as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &BILLBOARD_ATTRIBUTES,
    })];

/// Straight alpha blended over the picture, alpha accumulated as coverage.
const ALPHA_BLEND: Option<wgpu::BlendState> = Some(wgpu::BlendState {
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

/// The shaders, pipeline layouts and the pipelines built so far.
pub(super) struct Pipelines {
    shader: wgpu::ShaderModule,
    shadow_layout: wgpu::PipelineLayout,
    main_layout: wgpu::PipelineLayout,
    billboard_shader: wgpu::ShaderModule,
    billboard_layout: wgpu::PipelineLayout,
    kept: Mutex<HashMap<PipelineKey, Arc<wgpu::RenderPipeline>>>,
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

impl Pipelines {
    /// Compiles the shaders and makes the pipeline layouts for `bindings`.
    pub(super) fn new(device: &wgpu::Device, bindings: &Bindings) -> Pipelines {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/scene.wgsl").into()),
        });
        let shadow_layout = pipeline_layout(device, "shadow", &[&bindings.globals_layout]);
        let main_layout = pipeline_layout(
            device,
            "main",
            &[&bindings.globals_layout, &bindings.textures_layout],
        );
        let billboard_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("billboard.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/billboard.wgsl").into()),
        });
        let billboard_layout = pipeline_layout(device, "billboard", &[&bindings.billboard_layout]);
        Pipelines {
            shader,
            shadow_layout,
            main_layout,
            billboard_shader,
            billboard_layout,
            kept: Mutex::new(HashMap::new()),
        }
    }

    /// The pipeline for `key`, built on `device` the first time it is asked for.
    pub(super) fn get(&self, device: &wgpu::Device, key: PipelineKey) -> Arc<wgpu::RenderPipeline> {
        let mut map = self.kept.lock().unwrap_or_else(|e| e.into_inner());
        Arc::clone(
            map.entry(key)
                .or_insert_with(|| Arc::new(build(device, &self.spec(key)))),
        )
    }

    /// What the pipeline for `key` is made of.
    fn spec(&self, key: PipelineKey) -> PipelineSpec<'_> {
        match key {
            PipelineKey::Billboard { samples } => PipelineSpec {
                module: &self.billboard_shader,
                vs: "vs_billboard",
                fs: Some("fs_billboard"),
                buffers: &BILLBOARD_BUFFERS,
                layout: &self.billboard_layout,
                samples,
                format: Some(COLOUR_FORMAT),
                blend: ALPHA_BLEND,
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
                buffers: &OBJECT_BUFFERS,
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
                buffers: &OBJECT_BUFFERS,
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
                format: Some(COLOUR_FORMAT),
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
                format: Some(COLOUR_FORMAT),
                blend: ALPHA_BLEND,
                cull: None,
                depth_write: true,
                compare: wgpu::CompareFunction::LessEqual,
                bias: wgpu::DepthBiasState::default(),
            },
            PipelineKey::Object {
                target,
                faces,
                cull,
            } => self.object_spec(target, faces, cull.face()),
        }
    }

    /// The shaded scene's pipeline: `opaque_cull` is the culling of opaque draws.
    fn object_spec(
        &self,
        target: Target,
        faces: Faces,
        opaque_cull: Option<wgpu::Face>,
    ) -> PipelineSpec<'_> {
        let (samples, format) = match target {
            Target::Main { samples } => (samples, COLOUR_FORMAT),
            Target::Reflection => (1, REFLECTION_FORMAT),
        };
        // Opaque: the depth pre-pass has written the nearest depth (the same invariant
        // vertex shader), so only the visible fragment of each pixel passes and is shaded.
        let (blend, cull, write) = match faces {
            Faces::Opaque => (None, opaque_cull, false),
            // Front face is CCW: culling Front keeps CW faces.
            Faces::TransparentCw => (ALPHA_BLEND, Some(wgpu::Face::Front), false),
            Faces::TransparentCcw => (ALPHA_BLEND, Some(wgpu::Face::Back), false),
        };
        PipelineSpec {
            module: &self.shader,
            vs: "vs_object",
            fs: Some("fs_object"),
            buffers: &OBJECT_BUFFERS,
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
}

/// A pipeline layout of bind `groups` 0, 1...
fn pipeline_layout(
    device: &wgpu::Device,
    label: &str,
    groups: &[&wgpu::BindGroupLayout],
) -> wgpu::PipelineLayout {
    let groups: Vec<Option<&wgpu::BindGroupLayout>> = groups.iter().copied().map(Some).collect();
    device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some(label),
        bind_group_layouts: &groups,
        immediate_size: 0,
    })
}

/// Builds a pipeline: triangle lists, counter-clockwise front faces, one depth buffer of
/// [`DEPTH_FORMAT`] and at most one colour target.
fn build(device: &wgpu::Device, spec: &PipelineSpec<'_>) -> wgpu::RenderPipeline {
    let targets = [spec.format.map(|format| wgpu::ColorTargetState {
        format,
        blend: spec.blend,
        write_mask: wgpu::ColorWrites::ALL,
    })];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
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
