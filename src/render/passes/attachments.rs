//! What a pass draws into: depth buffers that start clear or keep a pre-pass's depth, and the
//! colour passes that clear their picture to transparent.

/// A depth attachment that keeps what a depth pre-pass wrote (`prepassed`) or starts clear.
pub(super) fn depth_attachment_after(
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

/// A depth attachment cleared to the far plane.
pub(super) fn depth_attachment(
    view: &wgpu::TextureView,
) -> wgpu::RenderPassDepthStencilAttachment<'_> {
    wgpu::RenderPassDepthStencilAttachment {
        view,
        depth_ops: Some(wgpu::Operations {
            load: wgpu::LoadOp::Clear(1.0),
            store: wgpu::StoreOp::Store,
        }),
        stencil_ops: None,
    }
}

/// Begins a pass that clears `view` to transparent (resolving into `resolve_target` when
/// multisampled) over `depth`, which keeps a pre-pass's depth when `prepassed`.
pub(super) fn colour_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
    resolve_target: Option<&wgpu::TextureView>,
    depth: &wgpu::TextureView,
    prepassed: bool,
) -> wgpu::RenderPass<'e> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: Some(depth_attachment_after(depth, prepassed)),
        ..Default::default()
    })
}
