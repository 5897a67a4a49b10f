//! Where the eye pictures go at the end of a frame: into the runtime's swapchains as a
//! projection layer (Vulkan) or nowhere (headless, an empty frame).

use std::sync::Arc;

use mosculp::render::{Renderer, RgbaImage};
use openxr as xr;

use crate::error::{Call, XrError};

/// What ends a frame: when, how it blends, and the eyes' views and pictures (either may be
/// empty).
pub(super) struct FrameEnd<'a> {
    /// The stage space the views are in.
    pub(super) stage: &'a xr::Space,
    /// The frame's predicted display time.
    pub(super) time: xr::Time,
    /// The environment blend mode.
    pub(super) blend: xr::EnvironmentBlendMode,
    /// The eyes' views, as located.
    pub(super) views: &'a [xr::View],
    /// The eyes' pictures.
    pub(super) images: &'a [RgbaImage],
}

/// Ends the frame with no layers.
fn end_empty<G: xr::Graphics>(
    stream: &mut xr::FrameStream<G>,
    frame: &FrameEnd<'_>,
) -> Result<bool, XrError> {
    stream
        .end(frame.time, frame.blend, &[])
        .call("xrEndFrame")?;
    Ok(false)
}

/// Where the eye pictures go at the end of a frame.
pub(super) trait Present<G: xr::Graphics> {
    /// `vulkan` or `headless`.
    const KIND: &'static str;
    /// The renderer to draw with (`None`: the process's shared one).
    fn renderer(&self) -> Option<Arc<Renderer>>;
    /// Ends the frame, with the pictures when there are any; returns whether a layer was
    /// submitted.
    fn end(
        &mut self,
        stream: &mut xr::FrameStream<G>,
        frame: &FrameEnd<'_>,
    ) -> Result<bool, XrError>;
}

/// A headless session: nothing to hand over.
pub(super) struct HeadlessOut;

impl Present<xr::Headless> for HeadlessOut {
    const KIND: &'static str = "headless";

    fn renderer(&self) -> Option<Arc<Renderer>> {
        None
    }

    fn end(
        &mut self,
        stream: &mut xr::FrameStream<xr::Headless>,
        frame: &FrameEnd<'_>,
    ) -> Result<bool, XrError> {
        end_empty(stream, frame)
    }
}

/// A Vulkan session: the renderer on the runtime's device and one swapchain an eye.
pub(super) struct VulkanOut {
    pub(super) renderer: Arc<Renderer>,
    pub(super) swapchains: Vec<crate::vulkan::EyeSwapchain>,
}

impl Present<xr::Vulkan> for VulkanOut {
    const KIND: &'static str = "vulkan";

    fn renderer(&self) -> Option<Arc<Renderer>> {
        Some(self.renderer.clone())
    }

    fn end(
        &mut self,
        stream: &mut xr::FrameStream<xr::Vulkan>,
        frame: &FrameEnd<'_>,
    ) -> Result<bool, XrError> {
        let (views, images) = (frame.views, frame.images);
        if images.len() != 2 || views.len() != 2 {
            return end_empty(stream, frame);
        }
        for (chain, image) in self.swapchains.iter_mut().zip(images) {
            chain.present(&self.renderer, image)?;
        }
        let projection: Vec<xr::CompositionLayerProjectionView<'_, xr::Vulkan>> = views
            .iter()
            .zip(&self.swapchains)
            .map(|(v, chain)| {
                xr::CompositionLayerProjectionView::new()
                    .pose(v.pose)
                    .fov(v.fov)
                    .sub_image(
                        xr::SwapchainSubImage::new()
                            .swapchain(&chain.swapchain)
                            .image_array_index(0)
                            .image_rect(xr::Rect2Di {
                                offset: xr::Offset2Di { x: 0, y: 0 },
                                extent: xr::Extent2Di {
                                    width: chain.size.0 as i32,
                                    height: chain.size.1 as i32,
                                },
                            }),
                    )
            })
            .collect();
        let layer = xr::CompositionLayerProjection::new()
            .space(frame.stage)
            .views(&projection);
        stream
            .end(frame.time, frame.blend, &[&layer])
            .call("xrEndFrame")?;
        Ok(true)
    }
}
