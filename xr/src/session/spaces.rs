//! The spaces a session locates things in: the stage (LOCAL where the runtime has no
//! STAGE) and the two hands' grip poses.

use openxr as xr;

use super::actions::Actions;
use crate::error::{Call, XrError};

/// The stage and the hands.
pub(super) struct Spaces {
    /// Left (0) and right (1) hand poses.
    pub(super) hands: [xr::Space; 2],
    /// The space everything is located in.
    pub(super) stage: xr::Space,
}

impl Spaces {
    /// Attaches the viewer's actions to `session` and makes its spaces.
    pub(super) fn new<G: xr::Graphics>(
        session: &xr::Session<G>,
        actions: &Actions,
    ) -> Result<Spaces, XrError> {
        session
            .attach_action_sets(&[&actions.set])
            .call("xrAttachSessionActionSets")?;
        let spaces = session
            .enumerate_reference_spaces()
            .call("xrEnumerateReferenceSpaces")?;
        let base_type = if spaces.contains(&xr::ReferenceSpaceType::STAGE) {
            xr::ReferenceSpaceType::STAGE
        } else {
            xr::ReferenceSpaceType::LOCAL
        };
        let stage = session
            .create_reference_space(base_type, xr::Posef::IDENTITY)
            .call("xrCreateReferenceSpace")?;
        let hands = [
            actions
                .pose
                .create_space(session, actions.hands[0], xr::Posef::IDENTITY)
                .call("xrCreateActionSpace")?,
            actions
                .pose
                .create_space(session, actions.hands[1], xr::Posef::IDENTITY)
                .call("xrCreateActionSpace")?,
        ];
        Ok(Spaces { hands, stage })
    }
}
