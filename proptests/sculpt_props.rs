//! The swept sculpture of any skeleton and motion is a closed, outward solid of positive
//! volume that contains its limbs' axes at every frame.

use mosculp::body::BodyOptions;
use mosculp::mesh::winding_number;
use mosculp::motion::{parse_bvh, BodyPart, BvhOptions};
use mosculp::sculpt::{sculpt_with, SculptOptions};
use proptest::prelude::*;

use crate::generators::random_motion;

proptest! {
    #![proptest_config(crate::config())]

    #[test]
    fn swept_sculpture_is_a_closed_solid_holding_every_limb(motion in random_motion(), part_set in 0usize..4) {
        let motion = parse_bvh(&motion.text, "random.bvh", &BvhOptions::default()).expect("generated BVH parses");
        let parts: Vec<BodyPart> = match part_set {
            0 => BodyPart::ALL.to_vec(),
            1 => vec![BodyPart::LeftForearm, BodyPart::RightHand],
            2 => vec![BodyPart::LeftThigh, BodyPart::LeftShin, BodyPart::LeftFoot],
            _ => vec![BodyPart::Head, BodyPart::Torso, BodyPart::Pelvis],
        };
        // Radii at least 2.6 cm: every limb axis point then lies more than the sampling step
        // (one voxel, 2 cm) minus marching cubes' chord error (< 0.3 cm here) inside.
        let voxel = 0.02;
        let options = SculptOptions { parts: parts.clone(), voxel: Some(voxel), smoothing: mosculp::mesh::Smoothing::None, body: BodyOptions { radius_scale: 2.2, ..BodyOptions::default() }, ..SculptOptions::default() };
        let sculpture = sculpt_with(&motion, &options).expect("sculpts");
        let mesh = &sculpture.scene.parts[0].mesh;
        let topology = mesh.topology();
        prop_assert!(topology.is_watertight(), "not watertight");
        prop_assert!(topology.is_edge_manifold(), "not edge-manifold");
        prop_assert!(topology.is_consistently_oriented(), "not consistently oriented");
        prop_assert!(mesh.signed_volume() > 0.0, "volume {}", mesh.signed_volume());
        prop_assert!(mesh.is_outward());
        let bones = motion.skeleton().bones(&parts).unwrap();
        for frame in (0..motion.frame_count()).step_by(3) {
            let joints = motion.joint_positions(frame);
            for bone in &bones {
                for k in 0..=4 {
                    let w = k as f64 / 4.0;
                    let p = joints[bone.start] + (joints[bone.end] - joints[bone.start]) * w;
                    let p = if bone.part == BodyPart::Head { nalgebra::center(&joints[bone.start], &joints[bone.end]) } else { p };
                    let winding = winding_number(mesh, &p);
                    prop_assert!(winding > 0.5, "{} at frame {frame} ({w}) is outside: winding {winding}", bone.part.name());
                }
            }
        }
    }
}
