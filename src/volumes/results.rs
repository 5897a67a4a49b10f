//! What [`motion_volumes`](super::motion_volumes) computes: the scene and the structured
//! results per part ([`PartVolume`], [`OrientationHull`]), and their serialisable digest
//! ([`VolumeSummary`]).

use nalgebra::Point3;
use serde::Serialize;

use crate::mesh::{Mesh, Scene};
use crate::motion::BodyPart;

use super::keypose_select::KeyposeChoice;
use super::options::VolumeOptions;
use super::part_track::Anchor;

/// One part's spatial and orientational results.
#[derive(Clone, Debug, PartialEq)]
pub struct PartVolume {
    /// The part.
    pub part: BodyPart,
    /// The part's point per take and frame (placed), world metres: the trajectories.
    pub trajectories: Vec<Vec<Point3<f64>>>,
    /// The marching-cubes surface at `radius` from the trajectories, before smoothing
    /// (empty when volumes are not built).
    pub raw_mesh: Mesh,
    /// The smoothed surface shown in the scene.
    pub mesh: Mesh,
    /// The take of the centre trajectory.
    pub centre_take: usize,
    /// Per take: summed distance (metres) of its part point to the primary keypose's, over
    /// the keys; `centre_take` has the least.
    pub centre_costs: Vec<f64>,
    /// Orientational volumes along the centre trajectory, in phase order.
    pub hulls: Vec<OrientationHull>,
}

/// An orientational volume at one sample of the action.
#[derive(Clone, Debug, PartialEq)]
pub struct OrientationHull {
    /// The phase (see [`part_track`](super::part_track)): `j` is key `j` (from 1), fractions
    /// lie between.
    pub phase: f64,
    /// The centre trajectory's point at that phase (world metres), where all arrows sit.
    pub point: Point3<f64>,
    /// The eight corners of each take's arrow ([`arrow_corners`](super::arrow_corners)), by take.
    pub corners: Vec<[Point3<f64>; 8]>,
    /// The centre take's arrow as a solid.
    pub arrow: Mesh,
    /// The convex hull of all corners (closed, outward; empty when hulls are not built).
    pub mesh: Mesh,
}

/// Everything [`motion_volumes`](super::motion_volumes) computes.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionVolumes {
    /// The geometry: volumes, then keyposes (key by key, primary first), tubes, arrow sets
    /// and hull sets, in [`VolumeOptions::parts`] order.
    pub scene: Scene,
    /// Source names of the takes.
    pub take_names: Vec<String>,
    /// Key frames per take: `keys[take][key]` (frames of the take).
    pub keys: Vec<Vec<usize>>,
    /// Keyposes per key timing.
    pub keyposes: Vec<KeyposeChoice>,
    /// Pose distances per key timing: `pose_distances[key][take][take]` (metres).
    pub pose_distances: Vec<Vec<Vec<f64>>>,
    /// Per part, in [`VolumeOptions::parts`] order.
    pub volumes: Vec<PartVolume>,
    /// Where the first take stood at its first key: the target of the placement.
    pub anchor: Anchor,
    /// The options used.
    pub options: VolumeOptions,
}

impl MotionVolumes {
    /// The results of one part, if it was asked for.
    pub fn part(&self, part: BodyPart) -> Option<&PartVolume> {
        self.volumes.iter().find(|v| v.part == part)
    }

    /// A serialisable digest: takes, keys, keyposes, centre takes, mesh sizes and volumes.
    pub fn summary(&self) -> VolumeSummary {
        VolumeSummary {
            takes: self.take_names.clone(),
            keys: self.keys.clone(),
            keyposes: self.keyposes.clone(),
            parts: self
                .volumes
                .iter()
                .map(|v| PartSummary {
                    part: v.part.slug().to_string(),
                    centre_take: v.centre_take,
                    triangles: v.mesh.triangle_count(),
                    volume_m3: v.mesh.signed_volume(),
                    watertight: v.mesh.is_watertight(),
                    hulls: v.hulls.len(),
                })
                .collect(),
            voxel: self.options.voxel,
            radius: self.options.radius,
        }
    }
}

/// Serialisable digest of a [`MotionVolumes`] (for `--json`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct VolumeSummary {
    /// Source names of the takes.
    pub takes: Vec<String>,
    /// Key frames per take.
    pub keys: Vec<Vec<usize>>,
    /// Keyposes per key timing (take indices from 0).
    pub keyposes: Vec<KeyposeChoice>,
    /// Per part.
    pub parts: Vec<PartSummary>,
    /// Grid spacing (metres).
    pub voxel: f64,
    /// Volume radius (metres).
    pub radius: f64,
}

/// One part in a [`VolumeSummary`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PartSummary {
    /// Part slug (`right-hand`).
    pub part: String,
    /// Take of the centre trajectory (from 0).
    pub centre_take: usize,
    /// Triangles of the smoothed volume.
    pub triangles: usize,
    /// Enclosed volume (cubic metres).
    pub volume_m3: f64,
    /// Whether the volume is closed.
    pub watertight: bool,
    /// Number of orientational hulls.
    pub hulls: usize,
}
