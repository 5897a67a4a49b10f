//! The body driven by any mapped skeleton (issue 21, item 4): shaped to the source's bone
//! lengths ([`fit_to_motion`]), then its rig retargeted from the source motion
//! ([`motion::retarget`](crate::motion::retarget)): world bone directions follow the source's,
//! the root's path is scaled by the leg-length ratio, feet stay on the ground where the
//! source's do.

use thiserror::Error;

use super::{fit_to_motion, HumanBody, HumanError, HumanModel, HumanShape, ShapeFit};
use crate::motion::{
    retarget, Motion, MotionError, RetargetError, RetargetOptions, RetargetReport, TargetRig,
};

/// What can go wrong driving the body.
#[derive(Debug, Error)]
pub enum DriveError {
    /// Shaping or fitting the body failed.
    #[error(transparent)]
    Body(#[from] HumanError),
    /// The source cannot be retargeted onto the body (e.g. it is not a human skeleton).
    #[error("driving the human body from {source_name}: {error}")]
    Retarget {
        /// The source motion's name.
        source_name: String,
        /// Why.
        error: RetargetError,
    },
    /// The body's own rest motion could not be made (a bad asset).
    #[error(transparent)]
    Motion(#[from] MotionError),
}

/// The body and the motion of its rig that plays a source motion.
#[derive(Clone, Debug)]
pub struct DrivenBody<'m> {
    /// The shaped body.
    pub body: HumanBody<'m>,
    /// How the shape was found (`None` when it was given).
    pub fit: Option<ShapeFit>,
    /// The source's frames played by the body's rig ([`HumanBody::skeleton`]), metres, +Z up.
    pub motion: Motion,
    /// What retargeting matched and how closely the body's joints follow the source's.
    pub report: RetargetReport,
}

impl HumanModel {
    /// The body playing `source`: at `shape`, or at the shape fitted to the source's bone
    /// lengths when `shape` is `None`.
    ///
    /// # Errors
    /// [`DriveError::Body`] for a bad shape or a fit that fails; [`DriveError::Retarget`]
    /// when the source is not a human skeleton (no thighs or shins) or the options are bad.
    pub fn drive(
        &self,
        source: &Motion,
        shape: Option<HumanShape>,
        options: &RetargetOptions,
    ) -> Result<DrivenBody<'_>, DriveError> {
        let (shape, fit) = match shape {
            Some(shape) => (shape, None),
            None => {
                let fit = fit_to_motion(self, source)?;
                (fit.shape, Some(fit))
            }
        };
        let body = self.shaped(&shape)?;
        let rest = body.rest_motion()?;
        let retargeted = retarget(source, &TargetRig::of(&rest), options).map_err(|error| {
            DriveError::Retarget {
                source_name: source.source().to_string(),
                error,
            }
        })?;
        Ok(DrivenBody {
            body,
            fit,
            motion: retargeted.motion,
            report: retargeted.report,
        })
    }
}
