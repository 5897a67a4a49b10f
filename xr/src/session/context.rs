//! What a session needs from the instance, gathered once when a session starts.

use openxr as xr;

use super::actions::Actions;
use super::options::RunOptions;
use crate::scene::ViewerScene;

/// What a session needs from the instance.
pub(super) struct Context<'a> {
    pub(super) instance: &'a xr::Instance,
    pub(super) props: &'a xr::InstanceProperties,
    pub(super) system_name: String,
    pub(super) view_type: xr::ViewConfigurationType,
    pub(super) config_views: &'a [xr::ViewConfigurationView],
    pub(super) blend: xr::EnvironmentBlendMode,
    pub(super) actions: &'a Actions,
    pub(super) scene: &'a ViewerScene,
    pub(super) options: &'a RunOptions,
}

/// Eye picture size in pixels: the one asked for, else the runtime's recommendation, else
/// 512 x 512.
pub(super) fn eye_size(cx: &Context<'_>) -> (u32, u32) {
    cx.options.eye_size.unwrap_or_else(|| {
        cx.config_views.first().map_or((512, 512), |v| {
            (
                v.recommended_image_rect_width.max(1),
                v.recommended_image_rect_height.max(1),
            )
        })
    })
}
