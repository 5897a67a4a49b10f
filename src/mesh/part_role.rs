//! What a part of a scene shows ([`PartRole`]): typed, so that readers (the viewer, a GLB
//! reader) group, key and title parts without parsing their names.
//!
//! Indices in a role (figures, keys, takes, frames) count from 0; names shown to people
//! count from 1. Body parts are named by their slug (`right-hand`, `torso`), since this
//! ground-floor module knows nothing of skeletons.

use serde::{Deserialize, Serialize};

/// Which set of takes a part comes from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PartSet {
    /// The reference takes, or the only set. Default.
    #[default]
    Reference,
    /// The takes compared against the reference.
    Compared,
}

/// What kind of geometry a part is, with what it needs to be grouped and keyed.
///
/// Serialised (in GLB node extras) with a `"kind"` tag in kebab case and its fields in
/// snake case: `{"kind": "keypose", "key": 0, "primary": true, "take": 3}`. More kinds
/// (cues, bodies) may come; readers treat a kind they do not know as [`PartKind::Other`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
#[non_exhaustive]
pub enum PartKind {
    /// Nothing known: a part from another program, or from a file written before roles.
    /// Default.
    #[default]
    Other,
    /// A motion sculpture (the swept or ribbon solid of one motion).
    Sculpture,
    /// The body at one frame of the motion beside a sculpture.
    Figure {
        /// Which figure, from 0.
        index: usize,
        /// Frame of the motion, from 0.
        frame: usize,
        /// Time of that frame from the motion's start, seconds.
        time_s: f64,
    },
    /// The spatial volume of one body part.
    Volume {
        /// Slug of the body part.
        part: String,
    },
    /// A keypose stick figure at one key timing.
    Keypose {
        /// Key timing, from 0.
        key: usize,
        /// Whether it is the key's primary pose (else a secondary one).
        primary: bool,
        /// The take it comes from, from 0.
        take: usize,
    },
    /// A tube along one take's trajectory of a body part.
    Tube {
        /// Slug of the body part.
        part: String,
        /// The take, from 0.
        take: usize,
    },
    /// The flat arrows along a body part's centre trajectory.
    Arrows {
        /// Slug of the body part.
        part: String,
    },
    /// The orientational volumes (hulls of the arrows) of a body part.
    OrientationVolumes {
        /// Slug of the body part.
        part: String,
    },
}

/// What a part shows and which set it belongs to.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PartRole {
    /// The kind of geometry.
    #[serde(flatten)]
    pub kind: PartKind,
    /// The set of takes it comes from.
    #[serde(default, skip_serializing_if = "is_reference")]
    pub set: PartSet,
}

fn is_reference(set: &PartSet) -> bool {
    *set == PartSet::Reference
}

impl PartRole {
    /// A role of the reference set (or of a scene without sets).
    pub fn new(kind: PartKind) -> Self {
        PartRole {
            kind,
            set: PartSet::Reference,
        }
    }

    /// A role of the compared set.
    pub fn compared(kind: PartKind) -> Self {
        PartRole {
            kind,
            set: PartSet::Compared,
        }
    }

    /// Whether anything is known ([`PartKind::Other`] is not).
    pub fn is_known(&self) -> bool {
        self.kind != PartKind::Other
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roles_serialise_tagged_and_read_back() {
        let role = PartRole::compared(PartKind::Keypose {
            key: 0,
            primary: true,
            take: 3,
        });
        let s = serde_json::to_string(&role).unwrap();
        assert_eq!(
            s,
            r#"{"kind":"keypose","key":0,"primary":true,"take":3,"set":"compared"}"#
        );
        assert_eq!(serde_json::from_str::<PartRole>(&s).unwrap(), role);
        let figure = PartRole::new(PartKind::Figure {
            index: 1,
            frame: 40,
            time_s: 0.33,
        });
        let s = serde_json::to_string(&figure).unwrap();
        assert!(!s.contains("set"), "{s}");
        assert_eq!(serde_json::from_str::<PartRole>(&s).unwrap(), figure);
        assert!(serde_json::from_str::<PartRole>(r#"{"kind":"cue"}"#).is_err());
        assert!(!PartRole::default().is_known());
    }
}
