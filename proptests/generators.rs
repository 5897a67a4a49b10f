//! Random inputs: BVH motions of a CMU-named skeleton with random proportions, angles,
//! channel orders and frame counts.

use proptest::prelude::*;

/// Joint tree of a CMU-named body: (name, parent index, rest offset in cm, Y-up).
const JOINTS: &[(&str, Option<usize>, [f64; 3])] = &[
    ("Hips", None, [0.0, 0.0, 0.0]),
    ("LeftUpLeg", Some(0), [9.0, -5.0, 0.0]),
    ("LeftLeg", Some(1), [0.0, -42.0, 0.0]),
    ("LeftFoot", Some(2), [0.0, -41.0, 0.0]),
    ("LeftToeBase", Some(3), [0.0, -4.0, 14.0]),
    ("RightUpLeg", Some(0), [-9.0, -5.0, 0.0]),
    ("RightLeg", Some(5), [0.0, -42.0, 0.0]),
    ("RightFoot", Some(6), [0.0, -41.0, 0.0]),
    ("RightToeBase", Some(7), [0.0, -4.0, 14.0]),
    ("Spine", Some(0), [0.0, 10.0, 0.0]),
    ("Spine1", Some(9), [0.0, 22.0, 0.0]),
    ("Neck", Some(10), [0.0, 22.0, 0.0]),
    ("Head", Some(11), [0.0, 10.0, 0.0]),
    ("LeftArm", Some(10), [17.0, 18.0, 0.0]),
    ("LeftForeArm", Some(13), [28.0, 0.0, 0.0]),
    ("LeftHand", Some(14), [25.0, 0.0, 0.0]),
    ("RightArm", Some(10), [-17.0, 18.0, 0.0]),
    ("RightForeArm", Some(16), [-28.0, 0.0, 0.0]),
    ("RightHand", Some(17), [-25.0, 0.0, 0.0]),
];

/// End-site offsets (cm) of the leaves.
fn end_site(name: &str) -> [f64; 3] {
    match name {
        "LeftToeBase" | "RightToeBase" => [0.0, 0.0, 5.0],
        "Head" => [0.0, 18.0, 0.0],
        "LeftHand" => [15.0, 0.0, 0.0],
        "RightHand" => [-15.0, 0.0, 0.0],
        _ => [0.0, 5.0, 0.0],
    }
}

/// A random motion as BVH text and its frame count.
#[derive(Clone, Debug)]
pub struct RandomMotion {
    /// The file's text.
    pub text: String,
    /// Number of frames.
    pub frames: usize,
}

fn fmt3(v: [f64; 3]) -> String {
    format!("{:.6} {:.6} {:.6}", v[0], v[1], v[2])
}

/// Random BVH motions: proportions 0.7-1.3 per bone, one of six rotation orders, 1-24
/// frames at 30-120 fps, each channel a random sinusoid (up to 70 degrees), the root
/// travelling up to a metre.
pub fn random_motion() -> impl Strategy<Value = RandomMotion> {
    (
        proptest::collection::vec(0.7f64..1.3, JOINTS.len()),
        0usize..6,
        1usize..24,
        prop_oneof![Just(30.0f64), Just(60.0), Just(120.0)],
        proptest::collection::vec((0.0f64..70.0, 0.0f64..6.0, 0.0f64..6.3), JOINTS.len() * 3),
        (-100.0f64..100.0, -100.0f64..100.0),
    )
        .prop_map(|(scales, order, frames, fps, waves, travel)| {
            let orders = ["Zrotation Xrotation Yrotation", "Zrotation Yrotation Xrotation", "Xrotation Yrotation Zrotation", "Xrotation Zrotation Yrotation", "Yrotation Xrotation Zrotation", "Yrotation Zrotation Xrotation"];
            let rot = orders[order];
            let mut text = String::from("HIERARCHY\n");
            // Depth-first writing: children follow their parent.
            fn write(i: usize, depth: usize, text: &mut String, scales: &[f64], rot: &str) {
                let (name, parent, offset) = JOINTS[i];
                let pad = "  ".repeat(depth);
                let off = offset.map(|c| c * scales[i]);
                if parent.is_none() {
                    text.push_str(&format!("ROOT {name}\n{pad}{{\n{pad}  OFFSET {}\n{pad}  CHANNELS 6 Xposition Yposition Zposition {rot}\n", fmt3(off)));
                } else {
                    text.push_str(&format!("{pad}JOINT {name}\n{pad}{{\n{pad}  OFFSET {}\n{pad}  CHANNELS 3 {rot}\n", fmt3(off)));
                }
                let children: Vec<usize> = (0..JOINTS.len()).filter(|&c| JOINTS[c].1 == Some(i)).collect();
                if children.is_empty() {
                    text.push_str(&format!("{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {}\n{pad}  }}\n", fmt3(end_site(name))));
                }
                for c in children {
                    write(c, depth + 1, text, scales, rot);
                }
                text.push_str(&format!("{pad}}}\n"));
            }
            write(0, 0, &mut text, &scales, rot);
            text.push_str(&format!("MOTION\nFrames: {frames}\nFrame Time: {:.8}\n", 1.0 / fps));
            for f in 0..frames {
                let t = f as f64 / fps;
                let s = t / (frames as f64 / fps).max(1e-9);
                let mut row = vec![travel.0 * s, 95.0, travel.1 * s];
                for w in &waves {
                    row.push(w.0 * (w.1 * t + w.2).sin());
                }
                text.push_str(&row.iter().map(|v| format!("{v:.6}")).collect::<Vec<_>>().join(" "));
                text.push('\n');
            }
            RandomMotion { text, frames }
        })
}
