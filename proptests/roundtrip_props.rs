//! Write/read round trips keep what they carry: BVH joint positions, and the vertices,
//! triangles and colours of STL, GLB and 3MF.

use mosculp::export::{
    read_3mf, read_glb, read_stl, write_3mf, write_glb, write_stl, GlbMetadata, ThreeMfMetadata,
};
use mosculp::mesh::{marching_cubes, Mesh, Part, ScalarGrid, Scene, Solid, SolidMm};
use mosculp::motion::{parse_bvh, write_bvh, BvhOptions};
use nalgebra::Point3;
use proptest::prelude::*;

use crate::generators::random_motion;

/// A closed, coloured blob: marching cubes of up to three random spheres' union.
fn blob() -> impl Strategy<Value = Mesh> {
    proptest::collection::vec(
        ((-0.3f64..0.3, -0.3f64..0.3, -0.3f64..0.3), 0.15f64..0.35),
        1..4,
    )
    .prop_map(|spheres| {
        let grid = ScalarGrid::sample(Point3::new(-0.8, -0.8, -0.8), 0.1, [17, 17, 17], |p| {
            spheres
                .iter()
                .map(|&((x, y, z), r)| (p - Point3::new(x, y, z)).norm() - r)
                .fold(f64::INFINITY, f64::min)
        });
        let mut mesh = marching_cubes(&grid, 0.0).mesh;
        let colours = mesh
            .positions
            .iter()
            .map(|p| [(p.x + 1.0) as f32 / 2.0, (p.y + 1.0) as f32 / 2.0, 0.5, 1.0])
            .collect();
        mesh.colours = Some(colours);
        mesh
    })
}

proptest! {
    #![proptest_config(crate::config())]

    #[test]
    fn bvh_round_trip_keeps_joint_positions(motion in random_motion()) {
        let a = parse_bvh(&motion.text, "random.bvh", &BvhOptions::default()).unwrap();
        prop_assert_eq!(a.frame_count(), motion.frames);
        let mut text = Vec::new();
        write_bvh(&a, &mut text).unwrap();
        let b = parse_bvh(std::str::from_utf8(&text).unwrap(), "written.bvh", &BvhOptions::default()).unwrap();
        prop_assert_eq!(a.frame_count(), b.frame_count());
        for f in 0..a.frame_count() {
            for (p, q) in a.joint_positions(f).iter().zip(&b.joint_positions(f)) {
                prop_assert!((p - q).norm() < 1e-9, "frame {}: {} vs {}", f, p, q);
            }
        }
    }

    #[test]
    fn mesh_files_round_trip(mesh in blob()) {
        let dir = tempfile::tempdir().unwrap();
        let (v, t) = (mesh.positions.len(), mesh.triangles.len());
        // STL: a soup welded back on read; positions are f32.
        let stl = dir.path().join("m.stl");
        write_stl(&mesh, &stl).unwrap();
        let back = read_stl(&stl).unwrap();
        prop_assert_eq!((back.positions.len(), back.triangles.len()), (v, t));
        prop_assert!((back.signed_volume() - mesh.signed_volume()).abs() < 1e-5 * mesh.signed_volume().abs().max(1e-3));
        // GLB: indexed, coloured, one part.
        let glb = dir.path().join("m.glb");
        let scene = Scene { parts: vec![Part { name: "blob".into(), mesh: mesh.clone(), colour: [1.0; 4], role: Default::default(), }] };
        write_glb(&scene, &glb, &GlbMetadata::default()).unwrap();
        let back = read_glb(&glb).unwrap();
        let m = &back.parts[0].mesh;
        prop_assert_eq!((m.positions.len(), m.triangles.len()), (v, t));
        for (a, b) in m.colours.as_ref().unwrap().iter().zip(mesh.colours.as_ref().unwrap()) {
            for c in 0..4 {
                prop_assert!((a[c] - b[c]).abs() < 1e-6);
            }
        }
        // 3MF: millimetres, per-vertex sRGB colours (8 bits).
        let threemf = dir.path().join("m.3mf");
        let solid = SolidMm::new(Solid::new(mesh.clone()).unwrap(), 1.0).unwrap();
        write_3mf(&solid, &threemf, &ThreeMfMetadata::default()).unwrap();
        let back = read_3mf(&threemf).unwrap();
        prop_assert_eq!((back.positions.len(), back.triangles.len()), (v, t));
        prop_assert!(back.colours.is_some());
    }
}
