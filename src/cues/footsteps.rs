//! Footsteps (paper section 4.5, Figure 11): foot plants found from height and speed (the
//! foot's lowest point near the ground and its horizontal speed low, for a few frames),
//! each a print on the ground along the foot's axis, numbered in the order the plants
//! start, a colour per foot, and arrows from each print to the same foot's next one.

use nalgebra::{Point3, Vector3};

use crate::motion::{Bone, JointPositions, Side};

/// A foot counts as planted within this height above the lowest foot point of the take.
pub const PLANT_HEIGHT: f64 = 0.05;
/// ... and below this horizontal speed, metres per second.
pub const PLANT_SPEED: f64 = 0.4;
/// Shortest plant, seconds.
pub const PLANT_SECONDS: f64 = 0.08;

/// One foot plant and its print on the ground.
#[derive(Clone, Debug, PartialEq)]
pub struct Footprint {
    /// Which foot.
    pub side: Side,
    /// Step number, 1 first, in the order the plants start.
    pub number: usize,
    /// First frame of the plant.
    pub onset: usize,
    /// One past its last frame.
    pub end: usize,
    /// The heel (ankle) on the ground, world metres, at the plant's middle frame.
    pub heel: Point3<f64>,
    /// The toe on the ground.
    pub toe: Point3<f64>,
}

impl Footprint {
    /// Centre of the print.
    pub fn centre(&self) -> Point3<f64> {
        nalgebra::center(&self.heel, &self.toe)
    }

    /// Unit direction from heel to toe (on the ground).
    pub fn axis(&self) -> Vector3<f64> {
        let d = self.toe - self.heel;
        if d.norm() > 0.0 {
            d.normalize()
        } else {
            Vector3::x()
        }
    }
}

/// Runs of `true` at least `min_len` long, gaps of up to 2 frames closed, as ranges.
fn runs(flags: &[bool], min_len: usize) -> Vec<std::ops::Range<usize>> {
    let mut out: Vec<std::ops::Range<usize>> = Vec::new();
    let mut i = 0;
    while i < flags.len() {
        if !flags[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < flags.len() && flags[i] {
            i += 1;
        }
        match out.last_mut() {
            Some(last) if start - last.end <= 2 => last.end = i,
            _ => out.push(start..i),
        }
    }
    out.retain(|r| r.len() >= min_len);
    out
}

/// The footprints of `feet` (each side with its foot bone: ankle to toe tip) in `positions`
/// (one pose per frame, `frame_time` seconds apart), numbered by onset.
pub fn detect_footsteps(
    positions: &[JointPositions],
    feet: &[(Side, Bone)],
    frame_time: f64,
) -> Vec<Footprint> {
    let n = positions.len();
    if n < 2 {
        return Vec::new();
    }
    let low = |f: usize, b: &Bone| positions[f][b.start].z.min(positions[f][b.end].z);
    let ground = feet
        .iter()
        .flat_map(|(_, b)| (0..n).map(move |f| (f, b)))
        .map(|(f, b)| low(f, b))
        .fold(f64::INFINITY, f64::min);
    let min_len = ((PLANT_SECONDS / frame_time).round() as usize).max(2);
    let mut prints = Vec::new();
    for (side, b) in feet {
        let mid = |f: usize| nalgebra::center(&positions[f][b.start], &positions[f][b.end]);
        let flags: Vec<bool> = (0..n)
            .map(|f| {
                let (a, c) = (f.saturating_sub(1), (f + 1).min(n - 1));
                let d = mid(c) - mid(a);
                let speed = d.xy().norm() / ((c - a) as f64 * frame_time);
                low(f, b) - ground < PLANT_HEIGHT && speed < PLANT_SPEED
            })
            .collect();
        for r in runs(&flags, min_len) {
            let m = (r.start + r.end - 1) / 2;
            let on_ground = |p: Point3<f64>| Point3::new(p.x, p.y, ground);
            prints.push(Footprint {
                side: *side,
                number: 0,
                onset: r.start,
                end: r.end,
                heel: on_ground(positions[m][b.start]),
                toe: on_ground(positions[m][b.end]),
            });
        }
    }
    prints.sort_by_key(|p| (p.onset, p.side == Side::Right));
    for (k, p) in prints.iter_mut().enumerate() {
        p.number = k + 1;
    }
    prints
}

#[cfg(test)]
mod tests {
    use super::super::test_rig::Rig;
    use super::*;

    /// A procedural walk along -Y at 1 m/s: 1.2 s cycles, each foot 60 % on the ground, the
    /// swing eased in and out and lifted 15 cm; the take starts 15 frames into a cycle.
    /// Returns the rig and the true plant onsets (frame, side).
    fn gait(frames: usize) -> (Rig, Vec<(usize, Side)>) {
        let (period, stance) = (72.0, 0.6 * 72.0);
        let mut rig = Rig::new(frames);
        let speed = 1.0 / 60.0; // metres per frame
        let foot_y = |t: f64, offset: f64| -> (f64, f64) {
            // Cycle time of this foot; its stance starts at cycle time 0.
            let c = (t + offset).rem_euclid(period);
            let cycle = ((t + offset) / period).floor();
            let step = period * speed;
            if c < stance {
                (-(cycle * step), 0.0)
            } else {
                let p = (c - stance) / (period - stance);
                let ease = (1.0 - (std::f64::consts::PI * p).cos()) / 2.0;
                (
                    -(cycle * step + ease * step),
                    0.15 * (std::f64::consts::PI * p).sin(),
                )
            }
        };
        let mut onsets = Vec::new();
        for f in 0..frames {
            let t = f as f64 + 15.0;
            let root = [0.0, -(t * speed) + 0.6, 0.0];
            rig.set_position(f, "Hips", root);
            for (name, x, offset) in [("LeftFoot", 0.1, 0.0), ("RightFoot", -0.1, -36.0)] {
                let (y, lift) = foot_y(t, offset);
                let ankle = [x, y + 0.3, 0.11 + lift];
                let rest = [x, root[1], 1.0 - 0.89];
                rig.set_position(
                    f,
                    name,
                    [ankle[0] - rest[0], ankle[1] - rest[1], ankle[2] - rest[2]],
                );
                let c = (t + offset).rem_euclid(period);
                let side = if name.starts_with("Left") {
                    Side::Left
                } else {
                    Side::Right
                };
                if (c == 0.0) || (f == 0 && c < stance) {
                    onsets.push((f, side));
                }
            }
        }
        onsets.sort_by_key(|o| o.0);
        (rig, onsets)
    }

    #[test]
    fn a_procedural_gait_gives_its_steps_in_order() {
        let (rig, truth) = gait(216);
        let m = rig.motion();
        let feet: Vec<(Side, Bone)> = [
            (Side::Left, crate::motion::BodyPart::LeftFoot),
            (Side::Right, crate::motion::BodyPart::RightFoot),
        ]
        .iter()
        .map(|&(s, p)| (s, m.skeleton().bone(p).unwrap()))
        .collect();
        let prints = detect_footsteps(&m.all_joint_positions(), &feet, rig.frame_time);
        assert_eq!(truth.len(), 7, "{truth:?}");
        assert_eq!(prints.len(), truth.len(), "{prints:?}");
        for (k, (p, (onset, side))) in prints.iter().zip(&truth).enumerate() {
            assert_eq!(p.number, k + 1);
            assert_eq!(p.side, *side, "print {}", p.number);
            assert!(
                p.onset.abs_diff(*onset) <= 2,
                "print {}: {} vs {onset}",
                p.number,
                p.onset
            );
            assert!(
                p.axis().y < -0.99,
                "prints point along the walk: {}",
                p.axis()
            );
        }
    }
}
