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

/// One primitive of a random print scene, in millimetres at life size.
#[derive(Clone, Debug)]
pub enum Prim {
    /// A sphere: centre, radius.
    Sphere([f64; 3], f64),
    /// A capsule: the ends of its axis, radius (a thin rod when the radius is small).
    Capsule([f64; 3], [f64; 3], f64),
    /// A box: centre, edge lengths, rotation (Euler angles, radians); a thin sheet when one
    /// edge is small.
    Box([f64; 3], [f64; 3], [f64; 3]),
}

/// A random small scene for print preparation, and the scale to print it at.
#[derive(Clone, Debug)]
pub struct PrintScene {
    /// The primitives, one part each.
    pub prims: Vec<Prim>,
    /// `PrepareOptions::scale` (fraction of life size), or `None` for the default size.
    pub scale: Option<f64>,
}

impl PrintScene {
    /// The scene in metres: low-poly meshes (spheres and capsules of 6 bands x 8 sides).
    pub fn scene(&self) -> mosculp::mesh::Scene {
        use mosculp::mesh::shapes::{box_mesh, capsule, uv_sphere};
        use nalgebra::{Rotation3, Vector3};
        let parts = self
            .prims
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let mut mesh = match *p {
                    Prim::Sphere(c, r) => uv_sphere(c, r, 6, 8),
                    Prim::Capsule(a, b, r) => capsule(a, b, r, 6, 8),
                    Prim::Box(c, e, angles) => {
                        let mut m = box_mesh(e.map(|x| -x / 2.0), e.map(|x| x / 2.0));
                        let rot = Rotation3::from_euler_angles(angles[0], angles[1], angles[2]);
                        for q in &mut m.positions {
                            *q = rot.transform_point(q) + Vector3::from(c);
                        }
                        m
                    }
                };
                mesh.scale(1e-3);
                mosculp::mesh::Part::new(format!("prim {i}"), mesh, [0.7, 0.4, 0.2, 1.0])
            })
            .collect();
        mosculp::mesh::Scene { parts }
    }
}

fn point_mm(spread: f64) -> impl Strategy<Value = [f64; 3]> {
    [-spread..spread, -spread..spread, -spread..spread]
}

/// Random primitives: spheres (radius 1.5-6 mm), capsules (radius 0.8-3 mm), boxes (2-12 mm
/// edges), thin rods (radius 0.1-0.45 mm) and thin sheets (0.15-0.9 mm thick): the thin ones
/// are below every built-in profile's minimum wall (0.6-1.0 mm) at scale 1. Centres within
/// 12 mm of the origin, so some overlap and some float apart.
pub fn random_prim() -> impl Strategy<Value = Prim> {
    let angles = [0.0f64..6.3, 0.0f64..6.3, 0.0f64..6.3];
    prop_oneof![
        (point_mm(12.0), 1.5f64..6.0).prop_map(|(c, r)| Prim::Sphere(c, r)),
        (point_mm(12.0), point_mm(6.0), 0.8f64..3.0).prop_map(|(c, d, r)| Prim::Capsule(
            c,
            [c[0] + d[0], c[1] + d[1], c[2] + d[2]],
            r
        )),
        (
            point_mm(12.0),
            [2.0f64..12.0, 2.0f64..12.0, 2.0f64..12.0],
            angles.clone()
        )
            .prop_map(|(c, e, a)| Prim::Box(c, e, a)),
        (point_mm(12.0), point_mm(8.0), 0.1f64..0.45).prop_map(|(c, d, r)| Prim::Capsule(
            c,
            [c[0] + d[0], c[1] + d[1], c[2] + d[2]],
            r
        )),
        (
            point_mm(12.0),
            4.0f64..14.0,
            4.0f64..14.0,
            0.15f64..0.9,
            angles
        )
            .prop_map(|(c, x, y, t, a)| Prim::Box(c, [x, y, t], a)),
    ]
}

/// 1-4 random primitives, printed at life size times 0.7-1.5, or (one case in four) at the
/// default size (longest side 150 mm).
pub fn random_print_scene() -> impl Strategy<Value = PrintScene> {
    (
        proptest::collection::vec(random_prim(), 1..=4),
        prop_oneof![3 => (0.7f64..1.5).prop_map(Some), 1 => Just(None)],
    )
        .prop_map(|(prims, scale)| PrintScene { prims, scale })
}
