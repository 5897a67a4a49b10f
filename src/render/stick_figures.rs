//! Stick figures: a motion's poses at keyframes as bones (tubes) and joints (balls), one part
//! per pose coloured by time, so the input can be checked before sculpting.

use std::f64::consts::{PI, TAU};

use nalgebra::{Point3, Vector3};

use crate::mesh::{Mesh, Part, Rgba, Scene};
use crate::motion::{JointPositions, Skeleton};

/// A bone as a straight line between two world points (metres).
pub type Segment = [Point3<f64>; 2];

/// How stick figures are built.
#[derive(Clone, Debug, PartialEq)]
pub struct StickFigureOptions {
    /// Radius of a bone tube, metres. Default 0.015.
    pub bone_radius: f64,
    /// Radius of a joint ball, metres. Default 0.025.
    pub joint_radius: f64,
    /// Facets around a tube (and around a ball), at least 3. Default 12.
    pub sides: u32,
}

impl Default for StickFigureOptions {
    fn default() -> Self {
        StickFigureOptions {
            bone_radius: 0.015,
            joint_radius: 0.025,
            sides: 12,
        }
    }
}

/// The bones of one pose: a segment from each joint's parent to the joint, in joint order.
///
/// Joints whose position is missing (a `positions` shorter than the skeleton) are skipped.
pub fn skeleton_segments(skeleton: &Skeleton, positions: &JointPositions) -> Vec<Segment> {
    skeleton
        .joints
        .iter()
        .enumerate()
        .filter_map(|(i, j)| {
            let p = j.parent?;
            Some([*positions.get(p)?, *positions.get(i)?])
        })
        .collect()
}

/// A scene with one part per figure (`"figure 0"`, `"figure 1"`...), each a tube per segment
/// and a ball per distinct end point, coloured from blue (first) to red (last) in vertex
/// colours (so [`super::ColourSource::Auto`] shows time).
///
/// Degenerate (zero-length) or non-finite segments are left out.
pub fn stick_figures(figures: &[Vec<Segment>], options: &StickFigureOptions) -> Scene {
    let n = figures.len();
    let sides = options.sides.max(3);
    let parts = figures
        .iter()
        .enumerate()
        .map(|(k, segs)| {
            let t = if n > 1 {
                k as f64 / (n - 1) as f64
            } else {
                0.0
            };
            let colour = time_colour(t);
            let mut mesh = Mesh::default();
            let mut joints: Vec<Point3<f64>> = Vec::new();
            for s in segs {
                let finite = s.iter().all(|p| p.iter().all(|c| c.is_finite()));
                if !finite || (s[1] - s[0]).norm() < 1e-9 {
                    continue;
                }
                add_tube(&mut mesh, s[0], s[1], options.bone_radius, sides);
                for p in s {
                    if !joints.contains(p) {
                        joints.push(*p);
                    }
                }
            }
            for p in &joints {
                add_ball(&mut mesh, *p, options.joint_radius, sides);
            }
            mesh.colours = Some(vec![colour; mesh.positions.len()]);
            Part {
                name: format!("figure {k}"),
                mesh,
                colour,
                role: Default::default(),
            }
        })
        .collect();
    Scene { parts }
}

/// Blue -> cyan -> yellow -> red as `t` goes from 0 to 1 (linear RGB).
fn time_colour(t: f64) -> Rgba {
    let stops = [
        [0.05, 0.15, 0.85],
        [0.05, 0.65, 0.75],
        [0.95, 0.80, 0.10],
        [0.85, 0.08, 0.05],
    ];
    let x = t.clamp(0.0, 1.0) * (stops.len() - 1) as f64;
    let i = (x.floor() as usize).min(stops.len() - 2);
    let f = x - i as f64;
    let c = |j: usize| (stops[i][j] * (1.0 - f) + stops[i + 1][j] * f) as f32;
    [c(0), c(1), c(2), 1.0]
}

/// Any two unit vectors perpendicular to `d` and to each other.
fn perpendiculars(d: Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let helper = if d.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = d.cross(&helper).normalize();
    let v = d.cross(&u);
    (u, v)
}

/// A closed tube (with flat caps) from `a` to `b`, counter-clockwise seen from outside.
fn add_tube(mesh: &mut Mesh, a: Point3<f64>, b: Point3<f64>, r: f64, sides: u32) {
    let d = (b - a).normalize();
    let (u, v) = perpendiculars(d);
    let base = mesh.positions.len() as u32;
    for end in [a, b] {
        for s in 0..sides {
            let th = TAU * s as f64 / sides as f64;
            mesh.positions.push(end + (u * th.cos() + v * th.sin()) * r);
        }
    }
    mesh.positions.push(a);
    mesh.positions.push(b);
    let (ca, cb) = (base + 2 * sides, base + 2 * sides + 1);
    for s in 0..sides {
        let s1 = (s + 1) % sides;
        let (a0, a1, b0, b1) = (base + s, base + s1, base + sides + s, base + sides + s1);
        mesh.triangles.push([a0, a1, b1]);
        mesh.triangles.push([a0, b1, b0]);
        mesh.triangles.push([ca, a1, a0]);
        mesh.triangles.push([cb, b0, b1]);
    }
}

/// A UV sphere, counter-clockwise seen from outside.
fn add_ball(mesh: &mut Mesh, c: Point3<f64>, r: f64, sides: u32) {
    let rings = (sides / 2).max(2);
    let base = mesh.positions.len() as u32;
    mesh.positions.push(c + Vector3::z() * r);
    for i in 1..rings {
        let ph = PI * i as f64 / rings as f64;
        for s in 0..sides {
            let th = TAU * s as f64 / sides as f64;
            mesh.positions
                .push(c + Vector3::new(ph.sin() * th.cos(), ph.sin() * th.sin(), ph.cos()) * r);
        }
    }
    mesh.positions.push(c - Vector3::z() * r);
    let south = base + 1 + (rings - 1) * sides;
    let ring = |i: u32, s: u32| base + 1 + i * sides + (s % sides);
    for s in 0..sides {
        mesh.triangles.push([base, ring(0, s), ring(0, s + 1)]);
        for i in 0..rings - 2 {
            mesh.triangles
                .push([ring(i, s), ring(i + 1, s), ring(i + 1, s + 1)]);
            mesh.triangles
                .push([ring(i, s), ring(i + 1, s + 1), ring(i, s + 1)]);
        }
        mesh.triangles
            .push([south, ring(rings - 2, s + 1), ring(rings - 2, s)]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::Joint;

    /// Signed volume by the divergence theorem: positive for outward (CCW) closed meshes.
    fn volume(m: &Mesh) -> f64 {
        m.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| m.positions[i as usize].coords);
                a.dot(&b.cross(&c)) / 6.0
            })
            .sum()
    }

    #[test]
    fn tube_and_ball_are_closed_outward_with_the_right_volume() {
        let sides = 64;
        let mut tube = Mesh::default();
        add_tube(
            &mut tube,
            Point3::new(0.2, 0.1, 0.0),
            Point3::new(0.2, 0.1, 2.0),
            0.5,
            sides,
        );
        // Inscribed polygon area (n/2) r^2 sin(2 pi / n), times the length.
        let n = sides as f64;
        let expect = n / 2.0 * 0.25 * (TAU / n).sin() * 2.0;
        assert!((volume(&tube) - expect).abs() < 1e-9, "{}", volume(&tube));
        let mut ball = Mesh::default();
        add_ball(&mut ball, Point3::new(1.0, -2.0, 3.0), 1.0, sides);
        let v = volume(&ball);
        assert!(v > 0.0 && (v - 4.0 / 3.0 * PI).abs() < 0.03 * 4.0, "{v}");
        // Every edge used twice, once each way: closed and consistently wound.
        let mut edges = std::collections::HashMap::new();
        for t in &ball.triangles {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        assert!(edges
            .iter()
            .all(|(&(a, b), &c)| c == 1 && edges.get(&(b, a)) == Some(&1)));
    }

    #[test]
    fn figures_follow_the_skeleton_and_colour_by_time() {
        let joint = |parent| Joint {
            name: "j".into(),
            parent,
            offset: Vector3::zeros(),
            channels: vec![],
            is_end_site: false,
        };
        let sk = Skeleton {
            joints: vec![joint(None), joint(Some(0)), joint(Some(1)), joint(Some(0))],
            part_overrides: Vec::new(),
        };
        let pos = vec![
            Point3::new(0.0, 0.0, 1.0),
            Point3::new(0.0, 0.0, 1.5),
            Point3::new(0.0, 0.0, 1.8),
            Point3::new(0.2, 0.0, 0.0),
        ];
        let segs = skeleton_segments(&sk, &pos);
        assert_eq!(segs.len(), 3);
        assert_eq!(segs[1], [pos[1], pos[2]]);
        let scene = stick_figures(&[segs.clone(), segs], &StickFigureOptions::default());
        assert_eq!(scene.parts.len(), 2);
        let (a, b) = (scene.parts[0].colour, scene.parts[1].colour);
        assert!(a[2] > a[0] && b[0] > b[2], "{a:?} {b:?}");
        let m = &scene.parts[0].mesh;
        assert_eq!(m.colours.as_ref().unwrap().len(), m.positions.len());
        // 3 tubes + 4 distinct joints.
        let sides = 12;
        let tube_v = 2 * sides + 2;
        let ball_v = 2 + (sides / 2 - 1) * sides;
        assert_eq!(m.positions.len(), 3 * tube_v + 4 * ball_v);
        assert!(volume(m) > 0.0);
    }
}
