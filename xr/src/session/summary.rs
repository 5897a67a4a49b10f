//! [`RunSummary`]: what a session did, started before the first frame and finished after
//! the last.

use std::path::PathBuf;
use std::time::Duration;

use nalgebra::Similarity3;

use super::context::Context;
use crate::interaction::{Viewer, ViewerEvent};
use crate::panel::panel_lines;
use crate::scene::ViewerScene;

/// What a session did (printed as JSON by `mosculp-xr --summary`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct RunSummary {
    /// Runtime name and version.
    pub runtime: String,
    /// System name.
    pub system: String,
    /// Interaction profile of the right hand, once known.
    pub profile: Option<String>,
    /// Session states in the order they came.
    pub states: Vec<String>,
    /// Whether the session ended through STOPPING, `xrEndSession` and EXITING.
    pub ended_cleanly: bool,
    /// Frames run (waited, begun and ended).
    pub frames: u64,
    /// Frames whose eyes were drawn.
    pub rendered_frames: u64,
    /// Mean CPU time per frame outside waiting and eye drawing (input, state, views), ms.
    pub frame_ms: f64,
    /// Mean time to draw both eyes, ms (0 when none were drawn).
    pub eyes_ms: f64,
    /// The adapter that drew the eyes.
    pub adapter: Option<String>,
    /// `vulkan` or `headless`.
    pub graphics: String,
    /// Frames that submitted a projection layer (Vulkan sessions).
    pub layers_submitted: u64,
    /// Model transform at the start, column-major 4x4 (stage metres, Z-up).
    pub initial_model: Vec<f64>,
    /// Model transform at the end.
    pub final_model: Vec<f64>,
    /// Part groups and whether each is shown at the end.
    pub groups: Vec<(String, bool)>,
    /// Names of the parts shown at the end.
    pub visible_parts: Vec<String>,
    /// What the user did: `frame: event`.
    pub events: Vec<String>,
    /// The panel's lines at the end.
    pub panel: Vec<String>,
    /// Eye pictures written.
    pub eye_images: Vec<PathBuf>,
    /// The last drawn eyes: pose (column-major 4x4, Z-up stage) and field of view.
    pub last_eyes: Vec<(Vec<f64>, [f64; 4])>,
    /// The panel in the last drawn eyes, when it was shown: its lines and its quad (centre,
    /// half right, half up; Z-up stage metres, see [`crate::panel::panel_quad`]).
    pub last_panel: Option<(Vec<String>, [[f64; 3]; 3])>,
    /// Panel pictures made (one per change of its lines while shown).
    pub panel_pictures: usize,
}

/// A transform as a column-major 4x4.
pub(super) fn matrix(m: &Similarity3<f64>) -> Vec<f64> {
    m.to_homogeneous().as_slice().to_vec()
}

impl RunSummary {
    /// The summary before the first frame: the runtime and system, the `kind` of session
    /// (`vulkan` or `headless`) and the model transform at the start.
    pub(super) fn start(cx: &Context<'_>, kind: &str, initial_model: Vec<f64>) -> RunSummary {
        let props = cx.props;
        RunSummary {
            runtime: format!("{} {}", props.runtime_name, props.runtime_version),
            system: cx.system_name.clone(),
            profile: None,
            states: Vec::new(),
            ended_cleanly: false,
            frames: 0,
            rendered_frames: 0,
            frame_ms: 0.0,
            eyes_ms: 0.0,
            adapter: None,
            graphics: kind.to_owned(),
            layers_submitted: 0,
            initial_model,
            final_model: Vec::new(),
            groups: Vec::new(),
            visible_parts: Vec::new(),
            events: Vec::new(),
            panel: Vec::new(),
            eye_images: Vec::new(),
            last_eyes: Vec::new(),
            last_panel: None,
            panel_pictures: 0,
        }
    }

    /// Fills in the means of `frame_time` (CPU per frame) and `eyes_time` (drawing the
    /// eyes) and what the viewer shows at the end.
    pub(super) fn finish(
        &mut self,
        cx: &Context<'_>,
        viewer: &Viewer,
        frame_time: Duration,
        eyes_time: Duration,
    ) {
        let scene = cx.scene;
        let frames = self.frames.max(1) as f64;
        self.frame_ms = frame_time.as_secs_f64() * 1000.0 / frames;
        self.eyes_ms = if self.rendered_frames > 0 {
            eyes_time.as_secs_f64() * 1000.0 / self.rendered_frames as f64
        } else {
            0.0
        };
        self.final_model = matrix(&viewer.model);
        self.groups = scene
            .groups
            .iter()
            .cloned()
            .zip(viewer.group_visible.iter().copied())
            .collect();
        self.visible_parts = viewer
            .visible_parts(scene)
            .into_iter()
            .map(|i| scene.parts[i].part.name.clone())
            .collect();
        self.events = viewer
            .events
            .iter()
            .map(|(f, e)| format!("{f}: {}", describe(scene, e)))
            .collect();
        self.panel = panel_lines(scene, viewer, &cx.options.deviations);
    }
}

/// A viewer event in words, for [`RunSummary::events`].
fn describe(scene: &ViewerScene, e: &ViewerEvent) -> String {
    let group = |g: &usize| scene.groups.get(*g).cloned().unwrap_or_default();
    match e {
        ViewerEvent::GrabStarted(h) => format!("grab {}", if *h == 0 { "left" } else { "right" }),
        ViewerEvent::TwoHandStarted => "two-hand grab".into(),
        ViewerEvent::Released => "released".into(),
        ViewerEvent::GroupToggled(g, shown) => {
            format!("{} {}", group(g), if *shown { "shown" } else { "hidden" })
        }
        ViewerEvent::GroupSelected(g) => format!("selected {}", group(g)),
        ViewerEvent::KeySelected(k) => match k.and_then(|k| scene.keys.get(k)) {
            Some(t) => format!("key {}", t.label),
            None => "all keys".into(),
        },
        ViewerEvent::SetShown(v) => format!("comparison {v:?}"),
        ViewerEvent::PanelShown(s) => format!("panel {}", if *s { "shown" } else { "hidden" }),
    }
}
