//! What the shaders read besides vertices: the bind group layouts and samplers made once per
//! renderer and the bind groups made for each draw.

/// The bind group layouts and samplers of `scene.wgsl` and `billboard.wgsl`.
pub(super) struct Bindings {
    /// Group 0 of the scene shader: the `Globals` and `Pass` uniforms.
    pub globals_layout: wgpu::BindGroupLayout,
    /// Group 1 of the scene shader: shadow maps and the floor's reflection.
    pub textures_layout: wgpu::BindGroupLayout,
    /// The billboard shader's one group: a picture and its sampler.
    pub billboard_layout: wgpu::BindGroupLayout,
    shadow_sampler: wgpu::Sampler,
    linear_sampler: wgpu::Sampler,
}

impl Bindings {
    /// Makes the layouts and samplers on `device`.
    pub(super) fn new(device: &wgpu::Device) -> Bindings {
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
        let billboard_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("billboard"),
            entries: &[filtered_texture(0), filtering_sampler(1)],
        });
        Bindings {
            globals_layout,
            textures_layout,
            billboard_layout,
            shadow_sampler,
            linear_sampler,
        }
    }

    /// A bind group of one of the layouts, with the renderer's samplers where it has them.
    pub(super) fn group(&self, device: &wgpu::Device, group: Group<'_>) -> wgpu::BindGroup {
        use wgpu::BindingResource::{Sampler, TextureView};
        let (label, layout, resources) = match group {
            Group::Globals { globals, pass } => (
                "globals",
                &self.globals_layout,
                vec![globals.as_entire_binding(), pass.as_entire_binding()],
            ),
            Group::Textures { shadow, reflection } => (
                "textures",
                &self.textures_layout,
                vec![
                    TextureView(shadow),
                    Sampler(&self.shadow_sampler),
                    TextureView(reflection),
                    Sampler(&self.linear_sampler),
                ],
            ),
            Group::Billboard { picture } => (
                "billboard",
                &self.billboard_layout,
                vec![TextureView(picture), Sampler(&self.linear_sampler)],
            ),
        };
        bind_group(device, label, layout, resources)
    }
}

/// What a bind group holds.
pub(super) enum Group<'a> {
    /// Group 0 of a scene pass: the frame's `Globals` and this pass's `Pass` uniform.
    Globals {
        /// The `Globals` uniform.
        globals: &'a wgpu::Buffer,
        /// The `Pass` uniform.
        pass: &'a wgpu::Buffer,
    },
    /// Group 1 of a shaded pass: the shadow maps and the floor's reflection.
    Textures {
        /// All shadow map layers.
        shadow: &'a wgpu::TextureView,
        /// The reflection picture (or its stand-in).
        reflection: &'a wgpu::TextureView,
    },
    /// A billboard's picture.
    Billboard {
        /// The picture.
        picture: &'a wgpu::TextureView,
    },
}

/// A bind group of `layout` with `resources` at bindings 0, 1, 2...
fn bind_group<'a>(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::BindGroupLayout,
    resources: impl IntoIterator<Item = wgpu::BindingResource<'a>>,
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry<'a>> = resources
        .into_iter()
        .zip(0..)
        .map(|(resource, binding)| wgpu::BindGroupEntry { binding, resource })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &entries,
    })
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
