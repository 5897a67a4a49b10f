//! The 33 body landmarks of MediaPipe BlazePose, their left/right pairs and the skeleton
//! drawn over frames.

/// The names of BlazePose's 33 body landmarks, in the model's order (the keypoints file's
/// `joints`).
pub const JOINT_NAMES: [&str; JOINT_COUNT] = [
    "nose",
    "left_eye_inner",
    "left_eye",
    "left_eye_outer",
    "right_eye_inner",
    "right_eye",
    "right_eye_outer",
    "left_ear",
    "right_ear",
    "mouth_left",
    "mouth_right",
    "left_shoulder",
    "right_shoulder",
    "left_elbow",
    "right_elbow",
    "left_wrist",
    "right_wrist",
    "left_pinky",
    "right_pinky",
    "left_index",
    "right_index",
    "left_thumb",
    "right_thumb",
    "left_hip",
    "right_hip",
    "left_knee",
    "right_knee",
    "left_ankle",
    "right_ankle",
    "left_heel",
    "right_heel",
    "left_foot_index",
    "right_foot_index",
];

/// How many body landmarks a pose has (BlazePose's 33; the model's 6 auxiliary landmarks,
/// used only to place the next region of interest, are not keypoints).
pub const JOINT_COUNT: usize = 33;

/// The joint each joint becomes when left and right are swapped (nose to nose, left eye to
/// right eye, ...): an involution on `0..JOINT_COUNT`.
pub fn mirror_joint(joint: usize) -> usize {
    match joint {
        0 => 0,
        1..=3 => joint + 3,
        4..=6 => joint - 3,
        // from the ears on, left and right alternate: odd is left, even is right
        7..=32 if joint % 2 == 1 => joint + 1,
        7..=32 => joint - 1,
        _ => joint,
    }
}

/// The bones drawn between joints (pairs of joint indices): the torso, arms, legs and
/// feet, and the face's eye and mouth lines.
pub const SKELETON: [(usize, usize); 35] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 7),
    (0, 4),
    (4, 5),
    (5, 6),
    (6, 8),
    (9, 10),
    (11, 12),
    (11, 13),
    (13, 15),
    (15, 17),
    (15, 19),
    (15, 21),
    (17, 19),
    (12, 14),
    (14, 16),
    (16, 18),
    (16, 20),
    (16, 22),
    (18, 20),
    (11, 23),
    (12, 24),
    (23, 24),
    (23, 25),
    (24, 26),
    (25, 27),
    (26, 28),
    (27, 29),
    (28, 30),
    (29, 31),
    (30, 32),
    (27, 31),
    (28, 32),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_swaps_left_and_right_names() {
        for (j, name) in JOINT_NAMES.iter().enumerate() {
            let m = mirror_joint(j);
            assert_eq!(mirror_joint(m), j, "an involution");
            let expected = if name.contains("left") {
                name.replace("left", "right")
            } else {
                name.replace("right", "left")
            };
            assert_eq!(JOINT_NAMES[m], expected, "{name}");
        }
    }
}
