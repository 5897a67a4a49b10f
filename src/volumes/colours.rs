//! Colours of motion-volume scenes: one hue per body part, one tint per set (the reference
//! set and each set compared with it), and a deviation ramp for comparison tubes. All linear
//! RGBA (see the crate conventions).

use crate::mesh::Rgba;
use crate::motion::BodyPart;

/// Base hue of a body part (left and right sides differ).
fn part_rgb(part: BodyPart) -> [f32; 3] {
    use BodyPart::*;
    match part {
        Pelvis => [0.85, 0.35, 0.05],
        Torso => [0.80, 0.60, 0.05],
        Head => [0.55, 0.10, 0.55],
        Neck => [0.45, 0.25, 0.50],
        RightHand | RightForearm | RightUpperArm => [0.80, 0.08, 0.08],
        LeftHand | LeftForearm | LeftUpperArm => [0.10, 0.55, 0.15],
        RightFoot | RightShin | RightThigh => [0.05, 0.40, 0.80],
        LeftFoot | LeftShin | LeftThigh => [0.05, 0.65, 0.65],
    }
}

/// Colour of a part's volume, tube, arrows and hulls in set `set` (0 = the reference): the
/// part's hue, washed towards grey for later sets, with the given opacity.
pub fn part_colour(part: BodyPart, set: usize, alpha: f32) -> Rgba {
    let [r, g, b] = part_rgb(part);
    let w = if set == 0 { 0.0 } else { 0.6 };
    let grey = 0.5;
    [
        r + (grey - r) * w,
        g + (grey - g) * w,
        b + (grey - b) * w,
        alpha,
    ]
}

/// Colour of a keypose figure in set `set`: blue for the reference set, white for the
/// first compared set, then green and pink; secondary poses lighter than the primary.
pub fn pose_colour(set: usize, primary: bool) -> Rgba {
    let base = match set % 4 {
        0 => [0.10, 0.25, 0.85],
        1 => [0.90, 0.90, 0.90],
        2 => [0.10, 0.65, 0.25],
        _ => [0.90, 0.40, 0.65],
    };
    let w = if primary { 0.0 } else { 0.45 };
    [
        base[0] + (1.0 - base[0]) * w,
        base[1] + (1.0 - base[1]) * w,
        base[2] + (1.0 - base[2]) * w,
        1.0,
    ]
}

/// Deviation ramp: light grey inside the reference volume (`outside <= 0`), through yellow to
/// red at `outside >= scale` metres.
pub fn deviation_colour(outside: f64, scale: f64) -> Rgba {
    let t = if scale > 0.0 {
        (outside / scale).clamp(0.0, 1.0) as f32
    } else if outside > 0.0 {
        1.0
    } else {
        0.0
    };
    if t <= 0.0 {
        return [0.8, 0.8, 0.8, 1.0];
    }
    // yellow (t small) to red (t = 1)
    [0.95, 0.85 * (1.0 - t), 0.1 * (1.0 - t), 1.0]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_are_in_range_and_distinct() {
        for p in BodyPart::ALL {
            for set in 0..3 {
                let c = part_colour(p, set, 0.5);
                assert!(c.iter().all(|v| (0.0..=1.0).contains(v)));
            }
        }
        assert_ne!(
            part_colour(BodyPart::LeftHand, 0, 1.0),
            part_colour(BodyPart::RightHand, 0, 1.0)
        );
        assert_ne!(pose_colour(0, true), pose_colour(0, false));
        assert_eq!(deviation_colour(-1.0, 0.1), [0.8, 0.8, 0.8, 1.0]);
        assert_eq!(deviation_colour(0.2, 0.1), [0.95, 0.0, 0.0, 1.0]);
    }
}
