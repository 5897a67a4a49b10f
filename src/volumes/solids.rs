//! The solids of the scene made from capsules: stick figures, tubes along polylines, and
//! the spatial volumes (eq. 4) around a part's trajectories.

use nalgebra::Point3;

use crate::mesh::{marching_cubes, Mesh, Smoothing};

use super::capsule_field::{self, capsule_field, capsule_solid, Capsule};
use super::error::VolumeError;
use super::options::VolumeOptions;
use super::part_track::TakeTracks;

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
