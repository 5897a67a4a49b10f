//! What [`motion_volumes`](super::motion_volumes) and [`compare()`](super::compare()) are
//! asked for: the [`VolumeOptions`], which geometry to build ([`Outputs`]), the default body
//! parts, and how far smoothing may move the volumes.

use crate::mesh::Smoothing;
use crate::motion::BodyPart;
use crate::units::is_positive_finite;

use super::error::VolumeError;
use super::flat_arrow::ArrowSize;
use super::keypose_select::DEFAULT_BRUTE_FORCE_LIMIT;
use super::keys::KeySource;
use super::part_track::Alignment;

/// The parts of the paper: pelvis, chest (torso), head, both hands, both feet.
pub const DEFAULT_PARTS: [BodyPart; 7] = [
    BodyPart::Pelvis,
    BodyPart::Torso,
    BodyPart::Head,
    BodyPart::RightHand,
    BodyPart::LeftHand,
    BodyPart::RightFoot,
    BodyPart::LeftFoot,
];

/// How far outside the smoothed volume (as a fraction of the voxel) an input sample may end
/// up with the default [`Smoothing`] (Taubin): 0.1 voxel. Before smoothing every sample is
/// inside. With the default radius of one voxel the samples sit a radius deep; on CMU 01_01
/// (10 takes, 7 parts) no sample ends up outside, and the tests hold every sample to this.
pub const SMOOTHED_TOLERANCE: f64 = 0.1;

/// The same bound for [`Smoothing::Laplacian`] with 10 iterations at `lambda` 0.5: 0.6 voxel.
/// Laplacian smoothing shrinks, most where a volume is thin (one take alone, one voxel in
/// radius); on CMU 01_01 samples end up outside by up to 0.52 voxel (2.6 cm at 5 cm voxels).
pub const LAPLACIAN_TOLERANCE: f64 = 0.6;

/// Which kinds of geometry [`motion_volumes`](super::motion_volumes) builds (the structured
/// results are always computed). All on by default.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outputs {
    /// Spatial volumes (one part each).
    pub volumes: bool,
    /// Keypose stick figures (one part each).
    pub keyposes: bool,
    /// Centre-trajectory tubes (one part each).
    pub tubes: bool,
    /// Flat arrows along the centre trajectories (one part per body part).
    pub arrows: bool,
    /// Orientational volumes (one part per body part).
    pub hulls: bool,
}

impl Default for Outputs {
    fn default() -> Self {
        Outputs {
            volumes: true,
            keyposes: true,
            tubes: true,
            arrows: true,
            hulls: true,
        }
    }
}

/// Parameters of [`motion_volumes`](super::motion_volumes) and
/// [`compare()`](super::compare()). Lengths in metres.
#[derive(Clone, Debug, PartialEq)]
pub struct VolumeOptions {
    /// Body parts with volumes, tubes, arrows and hulls. Default [`DEFAULT_PARTS`].
    pub parts: Vec<BodyPart>,
    /// Key timings. Default: detected from the pelvis height (min, max, min: a jump).
    pub keys: KeySource,
    /// Placement of the takes. Default [`Alignment::FirstKey`].
    pub alignment: Alignment,
    /// Grid spacing of the spatial volumes. Default 0.05 m (the paper's).
    pub voxel: f64,
    /// Distance of the volume surface from the trajectories (eq. 4). Default 0.05 m.
    pub radius: f64,
    /// Smoothing of the volumes. Default Taubin (10, 0.5, -0.53).
    pub smoothing: Smoothing,
    /// Secondary keyposes per key timing (`m`). Default 2.
    pub secondary_count: usize,
    /// Most candidate sets scored exhaustively for the secondaries. Default
    /// [`DEFAULT_BRUTE_FORCE_LIMIT`].
    pub brute_force_limit: u64,
    /// Radius of the stick figures' bones. Default 0.02 m.
    pub figure_radius: f64,
    /// Radius of the stick figures' heads (a ball at the middle of the head bone). Default
    /// 0.09 m.
    pub head_radius: f64,
    /// Grid spacing of the stick figures. Default 0.008 m.
    pub figure_voxel: f64,
    /// Radius of the centre-trajectory tubes (and comparison tubes). Default 0.012 m.
    pub tube_radius: f64,
    /// Grid spacing of the tubes. Default 0.005 m.
    pub tube_voxel: f64,
    /// Flat-arrow size. Default [`ArrowSize::default`] (0.12 x 0.06 x 0.006 m).
    pub arrow: ArrowSize,
    /// Arrow and hull samples between consecutive key timings (and before the first and
    /// after the last); one is always placed at every key. Default 1.
    pub arrows_between_keys: usize,
    /// Distance outside the reference volume shown in full red on comparison tubes.
    /// Default 0.10 m.
    pub deviation_scale: f64,
    /// Which geometry to build. Default all.
    pub outputs: Outputs,
}

impl Outputs {
    /// Only the spatial volumes (for comparisons and measurements, which need no other
    /// geometry).
    pub fn volumes_only() -> Self {
        Outputs {
            volumes: true,
            keyposes: false,
            tubes: false,
            arrows: false,
            hulls: false,
        }
    }
}

impl Default for VolumeOptions {
    fn default() -> Self {
        VolumeOptions {
            parts: DEFAULT_PARTS.to_vec(),
            keys: KeySource::default(),
            alignment: Alignment::FirstKey,
            voxel: 0.05,
            radius: 0.05,
            smoothing: Smoothing::default(),
            secondary_count: 2,
            brute_force_limit: DEFAULT_BRUTE_FORCE_LIMIT,
            figure_radius: 0.02,
            head_radius: 0.09,
            figure_voxel: 0.008,
            tube_radius: 0.012,
            tube_voxel: 0.005,
            arrow: ArrowSize::default(),
            arrows_between_keys: 1,
            deviation_scale: 0.10,
            outputs: Outputs::default(),
        }
    }
}

impl VolumeOptions {
    /// Checks every length is finite and positive and the part list is not empty.
    ///
    /// # Errors
    /// [`VolumeError::BadOption`] naming the first bad field.
    pub fn validate(&self) -> Result<(), VolumeError> {
        let lengths = [
            ("voxel", self.voxel),
            ("radius", self.radius),
            ("figure_radius", self.figure_radius),
            ("head_radius", self.head_radius),
            ("figure_voxel", self.figure_voxel),
            ("tube_radius", self.tube_radius),
            ("tube_voxel", self.tube_voxel),
            ("arrow.length", self.arrow.length),
            ("arrow.width", self.arrow.width),
            ("arrow.thickness", self.arrow.thickness),
            ("deviation_scale", self.deviation_scale),
        ];
        for (name, v) in lengths {
            if !is_positive_finite(v) {
                return Err(VolumeError::BadOption {
                    name,
                    value: v.to_string(),
                    message: "a finite length above 0 m is needed".into(),
                });
            }
        }
        if self.parts.is_empty() {
            return Err(VolumeError::BadOption {
                name: "parts",
                value: "[]".into(),
                message: "at least one body part is needed".into(),
            });
        }
        Ok(())
    }
}
