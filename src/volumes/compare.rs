//! Comparison of another set of takes (or a single take) with a reference set's motion
//! volumes (Oshita et al., sec. 5): how far each of its samples lies outside the reference
//! volume of the same part, per part and key timing, with tubes coloured by it.
//!
//! # Measure
//!
//! The other takes are keyed and placed like the reference (on the reference's
//! [`Anchor`](super::Anchor) when the reference was aligned). For every frame of every other
//! take and every part, `distance` is the exact distance from the part's point to the nearest
//! reference trajectory of that part (trajectories as segments, as for the volume), and
//! `outside = max(0, distance - radius)` is the distance outside the reference volume before
//! smoothing (the exact surface that the marching-cubes volume approximates to a fraction of a
//! voxel). A frame belongs to the key timing nearest to it in its take (ties to the earlier).
//!
//! `mean_outside` averages `outside` over all samples (inside ones count 0);
//! `fraction_outside` is the share of samples with `outside > 0`.

use std::fmt;

use nalgebra::Point3;
use rayon::prelude::*;
use serde::Serialize;

use crate::mesh::{Mesh, Part, PartKind, PartRole, Scene};
use crate::motion::Motion;
use crate::units::m_to_mm;

use super::capsule_field::segment_distance;
use super::colours;
use super::error::VolumeError;
use super::options::VolumeOptions;
use super::placed_set::{choose_keyposes, place_set};
use super::results::MotionVolumes;
use super::scene_parts::part_label;
use super::solids::{stick_figure, tube};

/// Below this many metres outside, [`ComparisonReport`]'s `Display` calls a part inside:
/// 0.005 m.
pub const REPORT_THRESHOLD: f64 = 0.005;

/// How far a group of samples goes outside the reference volume (metres).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Deviation {
    /// Largest distance outside the volume surface.
    pub max_outside: f64,
    /// Mean distance outside over all samples of the group (inside samples count 0).
    pub mean_outside: f64,
    /// Largest distance to the nearest reference trajectory (`max_outside + radius` when
    /// outside).
    pub max_distance: f64,
    /// Share of samples outside the volume, in `[0, 1]`.
    pub fraction_outside: f64,
    /// Number of samples (frames) in the group.
    pub samples: usize,
    /// Take (from 0) of the sample with the largest distance.
    pub worst_take: usize,
    /// Frame (of that take) of the sample with the largest distance.
    pub worst_frame: usize,
}

impl Deviation {
    fn new(samples: &[(usize, usize, f64)], radius: f64) -> Deviation {
        let mut d = Deviation {
            max_outside: 0.0,
            mean_outside: 0.0,
            max_distance: 0.0,
            fraction_outside: 0.0,
            samples: samples.len(),
            worst_take: 0,
            worst_frame: 0,
        };
        let mut first = true;
        let mut outside_count = 0usize;
        for &(take, frame, dist) in samples {
            let out = (dist - radius).max(0.0);
            d.mean_outside += out;
            if out > 0.0 {
                outside_count += 1;
            }
            if first || dist > d.max_distance {
                d.max_distance = dist;
                d.worst_take = take;
                d.worst_frame = frame;
                first = false;
            }
        }
        d.max_outside = (d.max_distance - radius).max(0.0);
        if !samples.is_empty() {
            d.mean_outside /= samples.len() as f64;
            d.fraction_outside = outside_count as f64 / samples.len() as f64;
        }
        d
    }
}

/// Deviation of one part: overall and per key timing.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PartDeviation {
    /// Part slug (`right-hand`).
    pub part: String,
    /// Human name (`right hand`, `chest`).
    pub name: String,
    /// Over all samples.
    pub overall: Deviation,
    /// Per key timing (index = key from 0): the samples nearest to that key.
    pub keys: Vec<Deviation>,
}

/// The report of a comparison (serialisable for `--json`; `Display` for people).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ComparisonReport {
    /// Source names of the reference takes.
    pub reference_takes: Vec<String>,
    /// Source names of the compared takes.
    pub takes: Vec<String>,
    /// Key frames of the compared takes: `keys[take][key]`.
    pub keys: Vec<Vec<usize>>,
    /// Radius of the reference volumes (metres).
    pub radius: f64,
    /// Voxel of the reference volumes (metres).
    pub voxel: f64,
    /// Per part, in the reference's part order.
    pub parts: Vec<PartDeviation>,
}

/// Formats metres as whole centimetres (or millimetres below 1 cm).
fn length(m: f64) -> String {
    if m < 0.01 {
        format!("{:.0} mm", m_to_mm(m))
    } else {
        format!("{:.0} cm", m * 100.0)
    }
}

impl fmt::Display for ComparisonReport {
    /// One line per part and key timing that goes outside by [`REPORT_THRESHOLD`] or more,
    /// worst first within a part, e.g. `right hand 12 cm outside at key 2 (17 cm from the
    /// reference trajectories; take 1, frame 143; mean 3 cm, 40% of samples outside)`; a part that stays inside gets one line
    /// saying so. Keys and takes count from 1.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} take{} compared with {} reference take{} (volume radius {})",
            self.takes.len(),
            if self.takes.len() == 1 { "" } else { "s" },
            self.reference_takes.len(),
            if self.reference_takes.len() == 1 {
                ""
            } else {
                "s"
            },
            length(self.radius)
        )?;
        for p in &self.parts {
            if p.overall.max_outside < REPORT_THRESHOLD {
                writeln!(f, "{} inside the reference volume", p.name)?;
                continue;
            }
            let mut keys: Vec<(usize, &Deviation)> = p
                .keys
                .iter()
                .enumerate()
                .filter(|(_, d)| d.max_outside >= REPORT_THRESHOLD)
                .collect();
            keys.sort_by(|a, b| {
                b.1.max_outside
                    .total_cmp(&a.1.max_outside)
                    .then(a.0.cmp(&b.0))
            });
            for (k, d) in keys {
                writeln!(
                    f,
                    "{} {} outside at key {} ({} from the reference trajectories; take {}, \
                     frame {}; mean {}, {:.0}% of samples outside)",
                    p.name,
                    length(d.max_outside),
                    k + 1,
                    length(d.max_distance),
                    d.worst_take + 1,
                    d.worst_frame,
                    length(d.mean_outside),
                    100.0 * d.fraction_outside
                )?;
            }
        }
        Ok(())
    }
}

/// A comparison: the report, the samples and the geometry to show with the reference scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Deviation per part and key timing.
    pub report: ComparisonReport,
    /// Distance of every sample to the nearest reference trajectory:
    /// `distances[part][take][frame]` (metres; outside the volume where above the radius).
    pub distances: Vec<Vec<Vec<f64>>>,
    /// The compared set's geometry, placed like the reference: its trajectories as tubes
    /// coloured by deviation (one part per take and body part), then its primary keyposes
    /// (one per key timing), in set colour 1.
    pub scene: Scene,
}

/// Compares `other` with the `reference` set's volumes (see the [module docs](self)). The
/// parts, radius and placement are the reference's; keys are found in `other` with
/// `options.keys`, tubes and figures sized by `options`, and `options.outputs` says whether
/// tubes and keyposes are built.
///
/// # Errors
/// As [`super::motion_volumes`] for the takes of `other`, and [`VolumeError::BadKeys`] when
/// `other` has a different number of keys than the reference.
pub fn compare(
    reference: &MotionVolumes,
    other: &[Motion],
    options: &VolumeOptions,
) -> Result<Comparison, VolumeError> {
    options.validate()?;
    let parts: Vec<_> = reference.volumes.iter().map(|v| v.part).collect();
    let mut opts = options.clone();
    opts.alignment = reference.options.alignment;
    opts.parts.clone_from(&parts);
    // Placed on the reference's anchor (moved only when the reference was aligned).
    let set = place_set(other, &opts, &parts, Some(&reference.anchor))?;
    let ref_keys = reference.keys.first().map_or(0, Vec::len);
    if set.keys[0].len() != ref_keys {
        return Err(VolumeError::BadKeys {
            take: 0,
            source_name: other[0].source().to_string(),
            message: format!(
                "{} key timings, but the reference has {ref_keys}",
                set.keys[0].len()
            ),
        });
    }
    let radius = reference.options.radius;
    // distances[part][take][frame]
    let distances: Vec<Vec<Vec<f64>>> = reference
        .volumes
        .iter()
        .enumerate()
        .map(|(p, v)| {
            set.tracks
                .iter()
                .map(|t| {
                    t.points[p]
                        .par_iter()
                        .map(|q| nearest_distance(q, &v.trajectories))
                        .collect()
                })
                .collect()
        })
        .collect();
    let key_count = ref_keys;
    let report_parts = parts
        .iter()
        .enumerate()
        .map(|(p, &part)| {
            let mut all = Vec::new();
            let mut per_key = vec![Vec::new(); key_count];
            for (ti, t) in set.tracks.iter().enumerate() {
                for (f, &d) in distances[p][ti].iter().enumerate() {
                    all.push((ti, f, d));
                    per_key[nearest_key(&t.keys, f)].push((ti, f, d));
                }
            }
            PartDeviation {
                part: part.slug().to_string(),
                name: part_label(part).to_string(),
                overall: Deviation::new(&all, radius),
                keys: per_key.iter().map(|s| Deviation::new(s, radius)).collect(),
            }
        })
        .collect();
    let report = ComparisonReport {
        reference_takes: reference.take_names.clone(),
        takes: other.iter().map(|m| m.source().to_string()).collect(),
        keys: set.keys.clone(),
        radius,
        voxel: reference.options.voxel,
        parts: report_parts,
    };

    let mut scene = Scene::default();
    if options.outputs.tubes {
        let jobs: Vec<(usize, usize)> = (0..parts.len())
            .flat_map(|p| (0..set.tracks.len()).map(move |t| (p, t)))
            .collect();
        let tubes: Vec<Part> = jobs
            .par_iter()
            .map(|&(p, ti)| {
                let name = format!("compared tube {} take {}", part_label(parts[p]), ti + 1);
                let line = &set.tracks[ti].points[p];
                let mut mesh = tube(line, options.tube_radius, options.tube_voxel, &name)?;
                colour_by_deviation(&mut mesh, line, &distances[p][ti], radius, options);
                let role = PartRole::compared(PartKind::Tube {
                    part: parts[p].slug().to_owned(),
                    take: ti,
                });
                Ok(Part::new(name, mesh, colours::part_colour(parts[p], 1, 1.0)).with_role(role))
            })
            .collect::<Result<_, VolumeError>>()?;
        scene.parts.extend(tubes);
    }
    if options.outputs.keyposes {
        let (choices, _) = choose_keyposes(&set, &opts);
        let figures: Vec<Part> = choices
            .par_iter()
            .enumerate()
            .map(|(k, c)| {
                let name = format!("compared key {} primary take {}", k + 1, c.primary + 1);
                let t = &set.tracks[c.primary];
                stick_figure(t, t.keys[k], &opts, &name).map(|m| {
                    Part::new(name, m, colours::pose_colour(1, true)).with_role(PartRole::compared(
                        PartKind::Keypose {
                            key: k,
                            primary: true,
                            take: c.primary,
                        },
                    ))
                })
            })
            .collect::<Result<_, _>>()?;
        scene.parts.extend(figures);
    }
    Ok(Comparison {
        report,
        distances,
        scene,
    })
}

/// Distance from `q` to the nearest segment of any trajectory.
fn nearest_distance(q: &Point3<f64>, trajectories: &[Vec<Point3<f64>>]) -> f64 {
    trajectories
        .iter()
        .map(|t| super::capsule_field::polyline_distance(q, t))
        .fold(f64::INFINITY, f64::min)
}

/// Index of the key nearest to `frame` (the earlier on ties).
fn nearest_key(keys: &[usize], frame: usize) -> usize {
    let mut best = 0;
    for (k, &f) in keys.iter().enumerate() {
        if f.abs_diff(frame) < keys[best].abs_diff(frame) {
            best = k;
        }
    }
    best
}

/// Vertex colours of a tube: each vertex takes the deviation of the nearest point of its
/// trajectory (interpolated along the nearest segment).
fn colour_by_deviation(
    mesh: &mut Mesh,
    line: &[Point3<f64>],
    distances: &[f64],
    radius: f64,
    options: &VolumeOptions,
) {
    let colours = mesh
        .positions
        .par_iter()
        .map(|v| {
            let mut best = (f64::INFINITY, 0.0);
            if line.len() == 1 {
                best = (0.0, distances[0]);
            }
            for (i, w) in line.windows(2).enumerate() {
                let d = segment_distance(v, &w[0], &w[1]);
                if d < best.0 {
                    let ab = w[1] - w[0];
                    let len2 = ab.norm_squared();
                    let t = if len2 > 0.0 {
                        ((v - w[0]).dot(&ab) / len2).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    best = (d, distances[i] * (1.0 - t) + distances[i + 1] * t);
                }
            }
            colours::deviation_colour(best.1 - radius, options.deviation_scale)
        })
        .collect();
    mesh.colours = Some(colours);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_key_splits_at_midpoints() {
        let keys = [10, 20, 40];
        assert_eq!(nearest_key(&keys, 0), 0);
        assert_eq!(nearest_key(&keys, 15), 0);
        assert_eq!(nearest_key(&keys, 16), 1);
        assert_eq!(nearest_key(&keys, 31), 2);
        assert_eq!(nearest_key(&keys, 99), 2);
    }

    #[test]
    fn deviation_statistics() {
        let s = [(0, 3, 0.02), (0, 4, 0.15), (1, 9, 0.07), (1, 10, 0.05)];
        let d = Deviation::new(&s, 0.05);
        assert!((d.max_outside - 0.10).abs() < 1e-12);
        assert!((d.max_distance - 0.15).abs() < 1e-12);
        assert!((d.mean_outside - (0.10 + 0.02) / 4.0).abs() < 1e-12);
        assert!((d.fraction_outside - 0.5).abs() < 1e-12);
        assert_eq!((d.worst_take, d.worst_frame, d.samples), (0, 4, 4));
    }

    #[test]
    fn report_reads_like_a_coach() {
        let dev = |m: f64, take: usize, frame: usize| Deviation {
            max_outside: m,
            mean_outside: m / 4.0,
            max_distance: m + 0.05,
            fraction_outside: 0.4,
            samples: 100,
            worst_take: take,
            worst_frame: frame,
        };
        let r = ComparisonReport {
            reference_takes: vec!["a".into(), "b".into()],
            takes: vec!["c".into()],
            keys: vec![vec![1, 2, 3]],
            radius: 0.05,
            voxel: 0.05,
            parts: vec![
                PartDeviation {
                    part: "right-hand".into(),
                    name: "right hand".into(),
                    overall: dev(0.12, 0, 143),
                    keys: vec![dev(0.0, 0, 0), dev(0.12, 0, 143), dev(0.03, 0, 200)],
                },
                PartDeviation {
                    part: "pelvis".into(),
                    name: "pelvis".into(),
                    overall: dev(0.0, 0, 0),
                    keys: vec![dev(0.0, 0, 0); 3],
                },
            ],
        };
        let text = r.to_string();
        assert!(
            text.contains(
                "right hand 12 cm outside at key 2 (17 cm from the reference trajectories; \
                 take 1, frame 143"
            ),
            "{text}"
        );
        assert!(text.contains("right hand 3 cm outside at key 3"), "{text}");
        assert!(
            text.contains("pelvis inside the reference volume"),
            "{text}"
        );
        assert!(text.find("key 2").unwrap() < text.find("key 3").unwrap());
        let json = serde_json::to_value(&r).unwrap();
        assert_eq!(json["parts"][0]["keys"][1]["max_outside"], 0.12);
    }
}
