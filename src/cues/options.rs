//! The cue parameters (the paper's Table 1 and the thresholds of its sections 4.1-4.5) as
//! given ([`CueOptions`], `None` = choose from the motion) and as resolved for one motion
//! ([`ChosenParameters`], what `mosculp cues` reports).

use serde::Serialize;

use super::error::CueError;
use crate::units::is_positive_finite;

/// Cue parameters as given; `None` fields are chosen from the motion ([`ChosenParameters`]).
#[derive(Clone, Debug, PartialEq)]
pub struct CueOptions {
    /// Level of the motion hierarchy analysed (1 whole body, 2 upper/lower body, 3 torso,
    /// head and limbs, 4 limb segments). Default 3, the paper's most used level.
    pub level: usize,
    /// `gamma`: where along each node's articulated path its motion curve runs, in `[0, 1]`
    /// (0 its root joint, 1 its tip). Default 0.75.
    pub gamma: f64,
    /// `w_c`: arrow body width as a fraction of the base width (4 % of the body's size, so
    /// 1.0 is about 7 cm on an adult); head width `2 w_c`, head length `4 w_c` (the paper's
    /// `4 w_c = 2 w_h = l_h`). Default 0.6.
    pub width: f64,
    /// `phi`: arc angle drawn by rotation arrows, radians; `None` draws the measured roll.
    pub phi: Option<f64>,
    /// Smallest roll that gets a rotation arrow, radians. Default 30 degrees.
    pub roll_min: f64,
    /// `n_w`: outlines per noise wave. Default 3.
    pub n_w: usize,
    /// `epsilon`: spacing of the noise-wave outlines, in limb radii. Default 0.5.
    pub epsilon: f64,
    /// `n_s`: stroboscopic ghosts (earlier poses) drawn. Default 4.
    pub n_s: usize,
    /// `alpha_0`: the ghost `j` frames-steps back has opacity `alpha_0^j`. Default 0.4.
    pub alpha_0: f64,
    /// Frames between two ghosts; `None` spreads the `n_s` ghosts over the frames before the
    /// pose.
    pub strobe_step: Option<usize>,
    /// `th_min`, metres: motion curves whose bounding-box diagonal is below it are noise.
    /// `None`: four times the motion's frame-to-frame jitter, at least 1 cm.
    pub th_min: Option<f64>,
    /// `th_max`, metres: curves at or above it get arrows, between `th_min` and it noise
    /// waves. `None`: 8 % of the body's size (about 14 cm on an adult).
    pub th_max: Option<f64>,
    /// `t_i`: the frame of the pose drawn; `None` the middle frame.
    pub pose: Option<usize>,
    /// Number of key poses (at least 2); `None` chooses it from the motion's travel.
    pub key_poses: Option<usize>,
}

impl Default for CueOptions {
    fn default() -> Self {
        CueOptions {
            level: 3,
            gamma: 0.75,
            width: 0.6,
            phi: None,
            roll_min: 30f64.to_radians(),
            n_w: 3,
            epsilon: 0.5,
            n_s: 4,
            alpha_0: 0.4,
            strobe_step: None,
            th_min: None,
            th_max: None,
            pose: None,
            key_poses: None,
        }
    }
}

fn bad(name: &'static str, value: impl ToString, message: &str) -> CueError {
    CueError::BadOption {
        name,
        value: value.to_string(),
        message: message.to_owned(),
    }
}

impl CueOptions {
    /// Checks the ranges of the given values.
    ///
    /// # Errors
    /// [`CueError::BadOption`] naming the first value out of range.
    pub fn validate(&self) -> Result<(), CueError> {
        if !(1..=4).contains(&self.level) {
            return Err(bad("level", self.level, "must be 1, 2, 3 or 4"));
        }
        if !(0.0..=1.0).contains(&self.gamma) {
            return Err(bad("gamma", self.gamma, "must be in [0, 1]"));
        }
        if !is_positive_finite(self.width) {
            return Err(bad("w_c", self.width, "must be a positive number"));
        }
        if let Some(phi) = self.phi {
            if !(is_positive_finite(phi) && phi <= std::f64::consts::TAU) {
                return Err(bad("phi", phi.to_degrees(), "must be in (0, 360] degrees"));
            }
        }
        if !(self.roll_min.is_finite() && self.roll_min >= 0.0) {
            return Err(bad("roll_min", self.roll_min, "must be >= 0"));
        }
        if !is_positive_finite(self.epsilon) {
            return Err(bad("epsilon", self.epsilon, "must be a positive number"));
        }
        if !(self.alpha_0 > 0.0 && self.alpha_0 < 1.0) {
            return Err(bad("alpha_0", self.alpha_0, "must be in (0, 1)"));
        }
        if self.strobe_step == Some(0) {
            return Err(bad("strobe_step", 0, "must be at least 1 frame"));
        }
        for (name, v) in [("th_min", self.th_min), ("th_max", self.th_max)] {
            if let Some(v) = v {
                if !is_positive_finite(v) {
                    return Err(bad(name, v, "must be a positive number of metres"));
                }
            }
        }
        if let (Some(lo), Some(hi)) = (self.th_min, self.th_max) {
            if lo >= hi {
                return Err(bad("th_min", lo, "must be below th_max"));
            }
        }
        if self.key_poses.is_some_and(|k| k < 2) {
            return Err(bad(
                "key_poses",
                self.key_poses.unwrap_or(0),
                "must be at least 2",
            ));
        }
        Ok(())
    }
}

/// The parameters one analysis used: the given ones and those chosen from the motion.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ChosenParameters {
    /// Hierarchy level analysed (1..=4).
    pub level: usize,
    /// `gamma` in `[0, 1]`.
    pub gamma: f64,
    /// `w_c` (fraction of the base width).
    pub w_c: f64,
    /// Arrow body width in metres (`w_c` times the base width).
    pub arrow_width_m: f64,
    /// `phi` in degrees, or `None` for the measured roll.
    pub phi_deg: Option<f64>,
    /// Smallest roll given a rotation arrow, degrees.
    pub roll_min_deg: f64,
    /// `n_w`.
    pub n_w: usize,
    /// `epsilon` (limb radii).
    pub epsilon: f64,
    /// `n_s`.
    pub n_s: usize,
    /// `alpha_0`.
    pub alpha_0: f64,
    /// Frames between ghosts.
    pub strobe_step: usize,
    /// `th_min`, metres.
    pub th_min_m: f64,
    /// `th_max`, metres.
    pub th_max_m: f64,
    /// `t_i`, the pose's frame.
    pub pose: usize,
    /// Key poses asked for or chosen.
    pub key_poses: usize,
    /// The body's size (the largest side of its rest pose's box), metres: the scale the
    /// defaults are taken from.
    pub body_size_m: f64,
    /// Frame-to-frame jitter of the motion (median second difference of the joints), metres.
    pub jitter_m: f64,
}

/// What a cue picture or scene shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Show {
    /// The body at the pose.
    pub body: bool,
    /// Its stroboscopic ghosts.
    pub ghosts: bool,
    /// Translation and rotation arrows of the pose's sequence.
    pub arrows: bool,
    /// Noise waves.
    pub waves: bool,
    /// Key poses and the arrows between them.
    pub key_poses: bool,
    /// Footprints with their numbers and arrows.
    pub footsteps: bool,
}

impl Show {
    /// The single-pose illustration of the paper's Figure 1: body, ghosts, arrows, waves.
    pub const POSE: Show = Show {
        body: true,
        ghosts: true,
        arrows: true,
        waves: true,
        key_poses: false,
        footsteps: false,
    };
    /// The key-pose illustration of Figure 10.
    pub const KEY_POSES: Show = Show {
        body: false,
        ghosts: false,
        arrows: false,
        waves: false,
        key_poses: true,
        footsteps: false,
    };
    /// The footstep illustration of Figure 11 (with the body at the pose).
    pub const FOOTSTEPS: Show = Show {
        body: true,
        ghosts: false,
        arrows: false,
        waves: false,
        key_poses: false,
        footsteps: true,
    };
    /// Everything.
    pub const ALL: Show = Show {
        body: true,
        ghosts: true,
        arrows: true,
        waves: true,
        key_poses: true,
        footsteps: true,
    };
}
