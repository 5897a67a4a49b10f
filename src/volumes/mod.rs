//! Motion volumes of a set of takes of one motion form (Oshita et al., "Visualizing the
//! manifold of human motions"): keyposes at the key timings, spatial and orientational volumes
//! of chosen body parts, centre trajectories, and the comparison of another set (or a single
//! take) against them.
//!
//! # Pipeline ([`motion_volumes`])
//!
//! 1. **Takes and keys.** Takes come as separate motions, or cut from one long motion by
//!    frame ranges ([`takes_from_ranges`], [`parse_take_ranges`]) or by finding the repeats
//!    of an action ([`segment_repeats`]). Every take has the same number of key timings, given
//!    or detected ([`KeySource`], [`detect_keys`], [`parse_keys`]). Takes are placed by
//!    [`Alignment`] (pelvis and heading matched at the first key by default) and lined up in
//!    time piecewise linearly between their keys (see [`part_track`]'s docs below).
//! 2. **Keyposes** ([`keypose_select`]): at each key, the primary pose (eq. 1) and `m`
//!    secondary poses (eq. 3) from the pose distance of eq. 2 ([`pose_distance()`]: mean
//!    distance of the 16 canonical segments' midpoints after Kabsch alignment).
//! 3. **Spatial volumes** (eq. 4, [`mod@capsule_field`]): all points within `radius` of any
//!    take's trajectory of a part, the trajectory taken as segments between frames, sampled on
//!    a grid of `voxel` spacing, meshed by marching cubes and smoothed ([`Smoothing`]).
//! 4. **Centre trajectory** per part: the take whose part point is nearest (summed over the
//!    keys) to the part point of each key's primary keypose; shown as a tube.
//! 5. **Flat arrows and orientational volumes** ([`flat_arrow`]): at sample phases along the
//!    centre trajectory (every key, and [`VolumeOptions::arrows_between_keys`] between
//!    consecutive keys and before the first and after the last), the centre take's arrow, and
//!    the convex hull of every take's arrow at that phase placed at the centre point.
//! 6. **Output**: a [`Scene`] with one [`Part`] per volume, keypose, tube, arrow set and hull
//!    set, coloured per part and per set ([`colours`]), plus the structured results.
//!
//! Comparison ([`compare()`]) places another set like the reference, measures each of its
//! samples against the reference volume of the same part, and reports per part and key timing
//! how far outside it goes ([`ComparisonReport`]).
//!
//! # Solids
//!
//! Every mesh in the scene is a closed, edge-manifold, outward solid so that it prints:
//! volumes, tubes and stick figures are unions of capsules meshed by marching cubes from a
//! signed distance field; arrows and hulls are convex hulls. Smoothing keeps the connectivity,
//! so volumes stay watertight; it moves vertices by well under a voxel (the default Taubin
//! smoothing keeps every input sample inside; see [`SMOOTHED_TOLERANCE`]).
//!
//! # Numbering
//!
//! Indices in the structured results (takes, keys, frames) count from 0. Human-readable text
//! (part names in the scene, [`ComparisonReport`]'s `Display`) counts keys and takes from 1.
//!
//! # Part points
//!
//! See [`part_track`] for which joint stands for each part (pelvis: midpoint of the hips;
//! chest ([`BodyPart::Torso`]): base of the neck; head: middle of the head bone; hands and
//! feet: wrist and ankle) and where its orientation comes from.

pub mod capsule_field;
pub mod colours;
pub mod compare;
mod error;
pub mod flat_arrow;
pub mod keypose_select;
pub mod keys;
pub mod part_track;
pub mod pose_distance;
pub mod takes;

use nalgebra::Point3;
use rayon::prelude::*;
use serde::Serialize;

use crate::mesh::{laplacian_smooth, marching_cubes, taubin_smooth, Mesh, Part, Scene};
use crate::motion::{BodyPart, Motion};

pub use capsule_field::{capsule_field, capsule_solid, Capsule, MAX_GRID_SAMPLES};
pub use compare::{
    compare, Comparison, ComparisonReport, Deviation, PartDeviation, REPORT_THRESHOLD,
};
pub use error::VolumeError;
pub use flat_arrow::{arrow_corners, convex_contains, convex_hull_mesh, ArrowSize};
pub use keypose_select::{select_keyposes, KeyposeChoice, DEFAULT_BRUTE_FORCE_LIMIT};
pub use keys::{detect_keys, parse_keys, Extremum, KeyOptions, KeySource, Signal};
pub use part_track::{Alignment, Anchor};
pub use pose_distance::{kabsch, pose_distance, pose_distance_matrix};
pub use takes::{parse_take_ranges, segment_repeats, takes_from_ranges, SegmentOptions};

use part_track::TakeTracks;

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

/// Smoothing of the spatial volumes after marching cubes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Smoothing {
    /// No smoothing: the marching-cubes surface.
    None,
    /// Laplacian (umbrella) smoothing, as in the paper; shrinks a little every iteration, so
    /// thin volumes lose their samples (see [`LAPLACIAN_TOLERANCE`]).
    Laplacian {
        /// Number of iterations.
        iterations: usize,
        /// Step factor in `(0, 1)`.
        lambda: f64,
    },
    /// Taubin's lambda/mu smoothing, which does not shrink.
    Taubin {
        /// Number of iterations (each a shrinking and an inflating step).
        iterations: usize,
        /// Shrinking factor in `(0, 1)`.
        lambda: f64,
        /// Inflating factor, negative with `|mu| > lambda`.
        mu: f64,
    },
}

impl Default for Smoothing {
    /// Taubin, 10 iterations, `lambda` 0.5, `mu` -0.53.
    fn default() -> Self {
        Smoothing::Taubin {
            iterations: 10,
            lambda: 0.5,
            mu: -0.53,
        }
    }
}

impl Smoothing {
    /// Smooths `mesh` in place.
    pub fn apply(&self, mesh: &mut Mesh) {
        match *self {
            Smoothing::None => {}
            Smoothing::Laplacian { iterations, lambda } => {
                laplacian_smooth(mesh, iterations, lambda)
            }
            Smoothing::Taubin {
                iterations,
                lambda,
                mu,
            } => taubin_smooth(mesh, iterations, lambda, mu),
        }
    }
}

/// Which kinds of geometry [`motion_volumes`] builds (the structured results are always
/// computed). All on by default.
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

/// Parameters of [`motion_volumes`] and [`compare()`]. Lengths in metres.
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
            if !(v.is_finite() && v > 0.0) {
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
    /// The phase (see [`part_track`]): `j` is key `j` (from 1), fractions lie between.
    pub phase: f64,
    /// The centre trajectory's point at that phase (world metres), where all arrows sit.
    pub point: Point3<f64>,
    /// The eight corners of each take's arrow ([`arrow_corners`]), by take.
    pub corners: Vec<[Point3<f64>; 8]>,
    /// The centre take's arrow as a solid.
    pub arrow: Mesh,
    /// The convex hull of all corners (closed, outward; empty when hulls are not built).
    pub mesh: Mesh,
}

/// Everything [`motion_volumes`] computes.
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

/// The takes of a set after keys and placement.
pub(crate) struct PlacedSet {
    pub tracks: Vec<TakeTracks>,
    pub keys: Vec<Vec<usize>>,
    pub anchor: Anchor,
}

/// Keys, forward kinematics and placement of a set. With `anchor` the takes are placed on
/// it (comparison); without, on the first take's own stance.
pub(crate) fn place_set(
    takes: &[Motion],
    options: &VolumeOptions,
    parts: &[BodyPart],
    anchor: Option<&Anchor>,
) -> Result<PlacedSet, VolumeError> {
    if takes.is_empty() {
        return Err(VolumeError::NoTakes);
    }
    if let KeySource::Explicit(k) = &options.keys {
        if k.len() != takes.len() {
            return Err(VolumeError::BadKeys {
                take: 0,
                source_name: takes[0].source().to_string(),
                message: format!("{} key lists given for {} takes", k.len(), takes.len()),
            });
        }
    }
    let build = |i: usize, a: Option<&Anchor>| {
        part_track::take_tracks(&takes[i], i, parts, &options.keys, a)
    };
    let aligned = options.alignment == Alignment::FirstKey;
    let (anchor, first) = match anchor {
        Some(a) => (*a, None),
        None => {
            let (t, own) = build(0, None)?;
            (own, Some(t))
        }
    };
    let target = aligned.then_some(&anchor);
    let skip = usize::from(first.is_some());
    let rest: Vec<TakeTracks> = (skip..takes.len())
        .into_par_iter()
        .map(|i| build(i, target).map(|(t, _)| t))
        .collect::<Result<_, _>>()?;
    let tracks: Vec<TakeTracks> = first.into_iter().chain(rest).collect();
    let count = tracks[0].keys.len();
    if let Some((i, t)) = tracks
        .iter()
        .enumerate()
        .find(|(_, t)| t.keys.len() != count)
    {
        return Err(VolumeError::BadKeys {
            take: i,
            source_name: takes[i].source().to_string(),
            message: format!("{} keys, but take 0 has {count}", t.keys.len()),
        });
    }
    let keys = tracks.iter().map(|t| t.keys.clone()).collect();
    Ok(PlacedSet {
        tracks,
        keys,
        anchor,
    })
}

/// Phases of the arrow and hull samples for `key_count` keys (see [`VolumeOptions`]).
pub(crate) fn sample_phases(key_count: usize, between: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for j in 0..=key_count {
        if j > 0 {
            out.push(j as f64);
        }
        for i in 1..=between {
            out.push(j as f64 + i as f64 / (between + 1) as f64);
        }
    }
    out
}

/// Keypose choice at every key timing, with the distance matrices.
pub(crate) fn choose_keyposes(
    set: &PlacedSet,
    options: &VolumeOptions,
) -> (Vec<KeyposeChoice>, Vec<Vec<Vec<f64>>>) {
    let key_count = set.keys[0].len();
    (0..key_count)
        .into_par_iter()
        .map(|k| {
            let poses: Vec<Vec<Point3<f64>>> = set
                .tracks
                .iter()
                .map(|t| t.pose_points(t.keys[k]))
                .collect();
            let d = pose_distance_matrix(&poses);
            let choice = select_keyposes(&d, options.secondary_count, options.brute_force_limit)
                .unwrap_or(KeyposeChoice {
                    primary: 0,
                    secondary: Vec::new(),
                    score: 0.0,
                    exact: true,
                });
            (choice, d)
        })
        .unzip()
}

/// The stick figure of one take at one frame: a capsule per bone, a ball for the head.
pub(crate) fn stick_figure(
    tracks: &TakeTracks,
    frame: usize,
    options: &VolumeOptions,
    what: &str,
) -> Result<Mesh, VolumeError> {
    let j = &tracks.joints[frame];
    let mut caps: Vec<Capsule> = tracks
        .bones
        .iter()
        .map(|&(a, b)| Capsule::new(j[a], j[b], options.figure_radius))
        .collect();
    if let Some((a, b)) = tracks.head {
        let c = Point3::from((j[a].coords + j[b].coords) * 0.5);
        caps.push(Capsule::new(c, c, options.head_radius));
    }
    capsule_solid(&caps, options.figure_voxel, what)
}

/// A tube of `radius` along a polyline.
pub(crate) fn tube(
    line: &[Point3<f64>],
    radius: f64,
    voxel: f64,
    what: &str,
) -> Result<Mesh, VolumeError> {
    let mut caps = Vec::with_capacity(line.len());
    capsule_field::polyline_capsules(line, radius, &mut caps);
    capsule_solid(&caps, voxel, what)
}

/// How far (as a fraction of the voxel) the trajectories are simplified before the spatial
/// volumes are sampled ([`capsule_field::simplify_polyline`]): 0.02 voxel (1 mm at 5 cm).
/// The field, and so the raw surface, moves by at most that much from eq. 4's; every sample
/// stays at least `radius - 0.02 voxel` inside. Comparisons measure against the exact
/// trajectories.
pub const SIMPLIFY_TOLERANCE: f64 = 0.02;

/// The spatial volume of one part: the raw marching-cubes surface and its smoothed copy.
/// The trajectories are simplified first by [`SIMPLIFY_TOLERANCE`] voxels.
///
/// # Errors
/// As [`capsule_field()`].
pub fn spatial_volume(
    trajectories: &[Vec<Point3<f64>>],
    radius: f64,
    voxel: f64,
    smoothing: &Smoothing,
    what: &str,
) -> Result<(Mesh, Mesh), VolumeError> {
    let mut caps = Vec::with_capacity(trajectories.iter().map(Vec::len).sum());
    for t in trajectories {
        let line = capsule_field::simplify_polyline(t, SIMPLIFY_TOLERANCE * voxel);
        capsule_field::polyline_capsules(&line, radius, &mut caps);
    }
    let grid = capsule_field(&caps, voxel, what)?;
    let raw = marching_cubes(&grid, 0.0).mesh;
    let mut smooth = raw.clone();
    smoothing.apply(&mut smooth);
    Ok((raw, smooth))
}

/// Human name of a part in scene names ("chest" for the torso, as in the paper).
pub(crate) fn part_label(part: BodyPart) -> &'static str {
    if part == BodyPart::Torso {
        "chest"
    } else {
        part.name()
    }
}

/// Builds the motion volumes of a set of takes of one motion form (see the
/// [module docs](self)).
///
/// ```no_run
/// use mosculp::motion::read_bvh;
/// use mosculp::volumes::{motion_volumes, segment_repeats, takes_from_ranges, SegmentOptions, VolumeOptions};
/// let long = read_bvh(std::path::Path::new("01_01.bvh"))?;
/// let ranges = segment_repeats(&long, &SegmentOptions::default())?;
/// let takes = takes_from_ranges(&long, &ranges)?;
/// let v = motion_volumes(&takes, &VolumeOptions::default())?;
/// println!("{} parts in the scene", v.scene.parts.len());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`VolumeError::NoTakes`] for an empty set; [`VolumeError::BadOption`] for bad options;
/// [`VolumeError::BadTake`], [`VolumeError::BadKeys`] and [`VolumeError::Part`] for takes
/// that are too short, whose keys are unusable, or whose skeleton lacks a part;
/// [`VolumeError::GridTooLarge`] when a grid would be too big for the voxel asked for;
/// [`VolumeError::Hull`] when an orientational hull cannot be built.
pub fn motion_volumes(
    takes: &[Motion],
    options: &VolumeOptions,
) -> Result<MotionVolumes, VolumeError> {
    options.validate()?;
    let parts = &options.parts;
    let set = place_set(takes, options, parts, None)?;
    let (keyposes, pose_distances) = choose_keyposes(&set, options);
    let phases = sample_phases(set.keys[0].len(), options.arrows_between_keys);
    let out = &options.outputs;

    let volumes: Vec<PartVolume> = (0..parts.len())
        .into_par_iter()
        .map(|p| part_volume(&set, &keyposes, &phases, p, parts[p], options))
        .collect::<Result<_, _>>()?;

    let mut scene = Scene::default();
    if out.volumes {
        for v in &volumes {
            scene.parts.push(Part::new(
                format!("volume {}", part_label(v.part)),
                v.mesh.clone(),
                colours::part_color(v.part, 0, 0.45),
            ));
        }
    }
    if out.keyposes {
        let jobs: Vec<(usize, usize, bool)> = keyposes
            .iter()
            .enumerate()
            .flat_map(|(k, c)| {
                std::iter::once((k, c.primary, true))
                    .chain(c.secondary.iter().map(move |&s| (k, s, false)))
            })
            .collect();
        let figures: Vec<Part> = jobs
            .par_iter()
            .map(|&(k, take, primary)| {
                let name = format!(
                    "key {} {} take {}",
                    k + 1,
                    if primary { "primary" } else { "secondary" },
                    take + 1
                );
                let t = &set.tracks[take];
                stick_figure(t, t.keys[k], options, &name)
                    .map(|m| Part::new(name, m, colours::pose_color(0, primary)))
            })
            .collect::<Result<_, _>>()?;
        scene.parts.extend(figures);
    }
    if out.tubes {
        let tubes: Vec<Part> = volumes
            .par_iter()
            .map(|v| {
                let name = format!("tube {} take {}", part_label(v.part), v.centre_take + 1);
                tube(
                    &v.trajectories[v.centre_take],
                    options.tube_radius,
                    options.tube_voxel,
                    &name,
                )
                .map(|m| Part::new(name, m, colours::part_color(v.part, 0, 1.0)))
            })
            .collect::<Result<_, _>>()?;
        scene.parts.extend(tubes);
    }
    if out.arrows {
        for v in &volumes {
            let mut m = Mesh::default();
            for h in &v.hulls {
                m.append(&h.arrow);
            }
            scene.parts.push(Part::new(
                format!("arrows {}", part_label(v.part)),
                m,
                colours::part_color(v.part, 0, 1.0),
            ));
        }
    }
    if out.hulls {
        for v in &volumes {
            let mut m = Mesh::default();
            for h in &v.hulls {
                m.append(&h.mesh);
            }
            scene.parts.push(Part::new(
                format!("orientation volumes {}", part_label(v.part)),
                m,
                colours::part_color(v.part, 0, 0.6),
            ));
        }
    }
    Ok(MotionVolumes {
        scene,
        take_names: takes.iter().map(|m| m.source().to_string()).collect(),
        keys: set.keys,
        keyposes,
        pose_distances,
        volumes,
        anchor: set.anchor,
        options: options.clone(),
    })
}

/// Spatial volume, centre trajectory and orientational hulls of part number `p`.
fn part_volume(
    set: &PlacedSet,
    keyposes: &[KeyposeChoice],
    phases: &[f64],
    p: usize,
    part: BodyPart,
    options: &VolumeOptions,
) -> Result<PartVolume, VolumeError> {
    let tracks = &set.tracks;
    let trajectories: Vec<Vec<Point3<f64>>> = tracks.iter().map(|t| t.points[p].clone()).collect();
    let (raw_mesh, mesh) = if options.outputs.volumes {
        spatial_volume(
            &trajectories,
            options.radius,
            options.voxel,
            &options.smoothing,
            &format!("{} volume", part_label(part)),
        )?
    } else {
        (Mesh::default(), Mesh::default())
    };
    // Centre trajectory: least summed distance to the primary keyposes' part points.
    let centre_costs: Vec<f64> = tracks
        .iter()
        .map(|t| {
            keyposes
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    let prim = &tracks[c.primary];
                    (t.points[p][t.keys[k]] - prim.points[p][prim.keys[k]]).norm()
                })
                .sum()
        })
        .collect();
    let centre_take = centre_costs
        .iter()
        .enumerate()
        .fold(
            (0, f64::INFINITY),
            |(bi, bv), (i, &v)| {
                if v < bv {
                    (i, v)
                } else {
                    (bi, bv)
                }
            },
        )
        .0;
    let centre = &tracks[centre_take];
    let want_hulls = options.outputs.hulls;
    let hulls = phases
        .iter()
        .enumerate()
        .map(|(s, &u)| {
            let (point, rot) = centre.part_at(p, centre.frame_at(u));
            let corners: Vec<[Point3<f64>; 8]> = tracks
                .iter()
                .map(|t| {
                    let (_, r) = t.part_at(p, t.frame_at(u));
                    arrow_corners(&point, &r, &t.forward, &t.up, &options.arrow)
                })
                .collect();
            let hull_err = |message: String| VolumeError::Hull {
                part,
                sample: s,
                message,
            };
            let own = arrow_corners(&point, &rot, &centre.forward, &centre.up, &options.arrow);
            let arrow = convex_hull_mesh(&own).map_err(hull_err)?;
            let mesh = if want_hulls {
                let all: Vec<Point3<f64>> = corners.iter().flatten().copied().collect();
                convex_hull_mesh(&all).map_err(hull_err)?
            } else {
                Mesh::default()
            };
            Ok(OrientationHull {
                phase: u,
                point,
                corners,
                arrow,
                mesh,
            })
        })
        .collect::<Result<Vec<_>, VolumeError>>()?;
    Ok(PartVolume {
        part,
        trajectories,
        raw_mesh,
        mesh,
        centre_take,
        centre_costs,
        hulls,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::default_motion;

    #[test]
    fn sample_phases_hit_every_key() {
        assert_eq!(sample_phases(3, 1), vec![0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]);
        assert_eq!(sample_phases(2, 0), vec![1.0, 2.0]);
    }

    #[test]
    fn options_are_checked() {
        let mut o = VolumeOptions {
            voxel: 0.0,
            ..VolumeOptions::default()
        };
        assert!(matches!(
            o.validate(),
            Err(VolumeError::BadOption { name: "voxel", .. })
        ));
        o.voxel = 0.05;
        o.parts.clear();
        assert!(o.validate().is_err());
        assert!(matches!(
            motion_volumes(&[], &VolumeOptions::default()),
            Err(VolumeError::NoTakes)
        ));
    }

    #[test]
    fn explicit_keys_are_checked() {
        let m = default_motion();
        let takes = [m.clone(), m];
        let n = takes[0].frame_count();
        for (keys, what) in [
            (vec![vec![10, 20]], "count of lists"),
            (vec![vec![10, 20], vec![10]], "count of keys"),
            (vec![vec![10, 20], vec![20, 10]], "order"),
            (vec![vec![10, n], vec![10, 20]], "range"),
        ] {
            let o = VolumeOptions {
                keys: KeySource::Explicit(keys),
                ..VolumeOptions::default()
            };
            assert!(
                matches!(motion_volumes(&takes, &o), Err(VolumeError::BadKeys { .. })),
                "{what}"
            );
        }
    }

    /// A set compared with itself is inside everywhere, at distance 0.
    #[test]
    fn a_set_matches_itself() {
        let base = default_motion();
        let s = 1.0 / base.metres_per_unit();
        // a different start place; the alignment removes it
        let other = base.map_rows(|row| row[2] += 0.3 * s).unwrap();
        let o = VolumeOptions {
            outputs: Outputs {
                volumes: true,
                keyposes: false,
                tubes: false,
                arrows: false,
                hulls: false,
            },
            ..VolumeOptions::default()
        };
        let v = motion_volumes(&[base.clone(), other.clone()], &o).unwrap();
        let c = compare(&v, &[other, base], &o).unwrap();
        for p in &c.report.parts {
            assert!(p.overall.max_distance < 1e-9, "{}: {:?}", p.name, p.overall);
            assert_eq!(p.keys.len(), 3);
        }
        assert!(c.scene.parts.is_empty());
    }

    /// Three takes of the bundled jump, two of them shifted sideways and raised a little:
    /// every sample inside its raw volume (winding number), every hull holding its corners,
    /// every solid closed.
    #[test]
    fn small_set_is_consistent() {
        let base = default_motion();
        let mut takes = vec![base.clone()];
        for (dx, dz) in [(0.08, 0.0), (-0.05, 0.03)] {
            // Root position channels are the first three values of a CMU row (file units).
            let s = 1.0 / base.metres_per_unit();
            let m = base
                .map_rows(|row| {
                    row[0] += dx * s;
                    row[1] += dz * s;
                })
                .unwrap();
            takes.push(m);
        }
        let o = VolumeOptions {
            alignment: Alignment::None,
            ..VolumeOptions::default()
        };
        let v = motion_volumes(&takes, &o).unwrap();
        assert_eq!(v.keyposes.len(), 3);
        for c in &v.keyposes {
            assert_eq!(c.secondary.len(), 2);
        }
        for pv in &v.volumes {
            assert!(
                pv.raw_mesh.is_watertight() && pv.raw_mesh.is_outward(),
                "{}",
                pv.part
            );
            for (t, traj) in pv.trajectories.iter().enumerate() {
                for (f, p) in traj.iter().enumerate().step_by(7) {
                    let w = crate::mesh::winding_number(&pv.raw_mesh, p);
                    assert!(w > 0.5, "{} take {t} frame {f}: {w}", pv.part);
                }
            }
            for h in &pv.hulls {
                for c in h.corners.iter().flatten() {
                    assert!(convex_contains(&h.mesh, c, 1e-9));
                }
            }
        }
        for part in &v.scene.parts {
            assert!(part.mesh.is_watertight(), "{}", part.name);
            assert!(part.mesh.is_outward(), "{}", part.name);
        }
    }
}
