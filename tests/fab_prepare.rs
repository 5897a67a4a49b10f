//! Print preparation end to end: union volumes against closed forms, floating parts joined,
//! thin walls thickened (measured independently: brute-force distance to the surface and
//! winding numbers, where `fab` uses ray casts), placement, and bad input.
//!
//! The helpers here measure meshes without the crate's own mesh metrics, so that a bug there
//! cannot hide one here.

mod common;

use common::facts::{components, signed_volume, winding_number};
use mosculp::fab::{prepare_with, union_parts, Base, PrepareError, PrepareOptions, Profile};
use mosculp::mesh::shapes::{box_mesh, cylinder, uv_sphere};
use mosculp::mesh::{Mesh, Part, Scene};
use nalgebra::{Point3, Vector3};
use std::f64::consts::PI;

// ---------- shapes (metres unless said) ----------

fn part(name: &str, mesh: Mesh) -> Part {
    Part {
        name: name.into(),
        mesh,
        colour: [0.7, 0.3, 0.2, 1.0],
        role: Default::default(),
    }
}

fn scene(meshes: Vec<Mesh>) -> Scene {
    Scene {
        parts: meshes
            .into_iter()
            .enumerate()
            .map(|(i, m)| part(&format!("part {i}"), m))
            .collect(),
    }
}

fn life_size() -> PrepareOptions {
    PrepareOptions {
        scale: Some(1.0),
        ..PrepareOptions::default()
    }
}

// ---------- independent measures ----------

/// Every undirected edge used exactly twice, once each way.
fn closed_and_consistent(m: &Mesh) -> bool {
    use std::collections::HashMap;
    let mut directed: HashMap<(u32, u32), usize> = HashMap::new();
    for t in &m.triangles {
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
        }
    }
    directed
        .iter()
        .all(|(&(a, b), &n)| n == 1 && directed.get(&(b, a)) == Some(&1))
}

fn point_triangle_distance(
    p: &Point3<f64>,
    a: &Point3<f64>,
    b: &Point3<f64>,
    c: &Point3<f64>,
) -> f64 {
    // Minimum over the plane projection (if inside) and the three edges.
    let n = (b - a).cross(&(c - a));
    let mut best = f64::INFINITY;
    if let Some(nu) = n.try_normalize(1e-300) {
        let d = (p - a).dot(&nu);
        let q = p - nu * d;
        let inside = [(a, b), (b, c), (c, a)]
            .iter()
            .all(|(u, v)| (*v - *u).cross(&(q - *u)).dot(&n) >= 0.0);
        if inside {
            best = d.abs();
        }
    }
    for (u, v) in [(a, b), (b, c), (c, a)] {
        let e = v - u;
        let t = ((p - u).dot(&e) / e.norm_squared().max(1e-300)).clamp(0.0, 1.0);
        best = best.min((p - (u + e * t)).norm());
    }
    best
}

fn distance_to_surface(m: &Mesh, p: &Point3<f64>) -> f64 {
    m.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| m.positions[i as usize]);
            point_triangle_distance(p, &a, &b, &c)
        })
        .fold(f64::INFINITY, f64::min)
}

/// Asserts that one of a report's notes mentions `word`.
#[track_caller]
fn assert_noted(notes: &[String], word: &str) {
    assert!(notes.iter().any(|n| n.contains(word)), "{notes:?}");
}

/// Asserts that `m` encloses `expected` (in the mesh's unit cubed) to within `within`.
#[track_caller]
fn assert_volume(m: &Mesh, expected: f64, within: f64) {
    let v = signed_volume(m);
    assert!((v - expected).abs() < within, "{v}");
}

fn bounds(m: &Mesh) -> (Point3<f64>, Point3<f64>) {
    let mut lo = Point3::from([f64::INFINITY; 3]);
    let mut hi = Point3::from([f64::NEG_INFINITY; 3]);
    for p in &m.positions {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    (lo, hi)
}

// ---------- union ----------

#[test]
fn union_of_overlapping_boxes_has_the_closed_form_volume() {
    // [0,2]^3 + [1,3]x[0.5,1.5]^2 + [-1,0.5]x[0,2]x[0,1]:
    // 8 + 2 + 3 - (1 * 1 * 1) - (0.5 * 2 * 1) - 0 (the last two do not meet) = 11.
    let parts = scene(vec![
        box_mesh([0.0; 3], [2.0; 3]),
        box_mesh([1.0, 0.5, 0.5], [3.0, 1.5, 1.5]),
        box_mesh([-1.0, 0.0, 0.0], [0.5, 2.0, 1.0]),
    ]);
    let u = union_parts(&parts.parts).unwrap().into_mesh();
    assert_volume(&u, 11.0, 1e-9);
    assert!(closed_and_consistent(&u));
    assert_eq!(components(&u), 1);
}

#[test]
fn union_of_overlapping_spheres_matches_the_lens_formula() {
    // Two spheres of radius 1 with centres 1 apart overlap in a lens of
    // pi (4 r + d)(2 r - d)^2 / 12. The tessellated spheres are smaller than the true ones;
    // the lens is scaled by the same ratio.
    let (r, d) = (1.0, 1.0);
    let a = uv_sphere([0.0; 3], r, 48, 96);
    let b = uv_sphere([d, 0.0, 0.0], r, 48, 96);
    let poly = signed_volume(&a);
    let ratio = poly / (4.0 / 3.0 * PI * r * r * r);
    let lens = PI * (4.0 * r + d) * (2.0 * r - d).powi(2) / 12.0 * ratio;
    let u = union_parts(&scene(vec![a, b]).parts).unwrap().into_mesh();
    let expected = 2.0 * poly - lens;
    assert!(
        (signed_volume(&u) - expected).abs() / expected < 2e-3,
        "{} vs {expected}",
        signed_volume(&u)
    );
    assert!(closed_and_consistent(&u));
}

#[test]
fn part_colours_survive_the_union() {
    let mut sc = scene(vec![
        box_mesh([0.0; 3], [2.0; 3]),
        box_mesh([1.0, 0.5, 0.5], [3.0, 1.5, 1.5]),
    ]);
    sc.parts[0].colour = [1.0, 0.0, 0.0, 1.0];
    sc.parts[1].colour = [0.0, 0.0, 1.0, 1.0];
    let u = union_parts(&sc.parts).unwrap().into_mesh();
    let colours = u.colours.as_ref().expect("colours carried");
    assert_eq!(colours.len(), u.positions.len());
    // Vertices of the first box's far corner are red, of the second's far end blue.
    for (p, c) in u.positions.iter().zip(colours) {
        if p.x < 0.5 {
            assert_eq!(*c, [1.0, 0.0, 0.0, 1.0], "{p}");
        }
        if p.x > 2.5 {
            assert_eq!(*c, [0.0, 0.0, 1.0, 1.0], "{p}");
        }
    }
}

#[test]
fn disjoint_parts_union_to_separate_components_with_summed_volume() {
    let u = union_parts(
        &scene(vec![
            box_mesh([0.0; 3], [1.0; 3]),
            box_mesh([2.0, 0.0, 0.0], [3.0, 2.0, 1.0]),
        ])
        .parts,
    )
    .unwrap()
    .into_mesh();
    assert_volume(&u, 3.0, 1e-12);
    assert_eq!(components(&u), 2);
}

// ---------- floating parts ----------

fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn twenty_disjoint_spheres_come_out_as_one_component() {
    let mut s = 7u64;
    let mut centres: Vec<[f64; 3]> = Vec::new();
    let r = 0.01;
    while centres.len() < 20 {
        let c = [0.0, 0.0, 0.0].map(|_: f64| 0.2 * lcg(&mut s));
        let ok = centres.iter().all(|o| {
            let d = ((c[0] - o[0]).powi(2) + (c[1] - o[1]).powi(2) + (c[2] - o[2]).powi(2)).sqrt();
            d > 2.0 * r + 0.004
        });
        if ok {
            centres.push(c);
        }
    }
    let sc = scene(centres.iter().map(|c| uv_sphere(*c, r, 12, 24)).collect());
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&sc, &j750, &PrepareOptions::default()).unwrap();
    let m = job.solid_mm.mesh();
    assert_eq!(components(m), 1, "{}", job.report);
    assert_eq!(job.report.components, 1);
    assert!(closed_and_consistent(m));
    assert!(signed_volume(m) > 0.0);
    // Default size: longest side 150 mm.
    let (lo, hi) = bounds(m);
    let longest = (hi - lo).max();
    assert!(longest > 140.0 && longest < 160.0, "{longest}");
    assert_noted(&job.report.notes, "struts");
}

/// A hand: a palm and five fingers, each a box overlapping the palm.
fn hand(x0: f64) -> Vec<Mesh> {
    let mut parts = vec![box_mesh([x0, 0.0, 0.0], [x0 + 0.08, 0.02, 0.09])];
    for k in 0..4 {
        let x = x0 + 0.004 + 0.019 * k as f64;
        parts.push(box_mesh([x, 0.002, 0.085], [x + 0.015, 0.018, 0.16]));
    }
    parts.push(box_mesh(
        [x0 - 0.04, 0.003, 0.02],
        [x0 + 0.005, 0.017, 0.04],
    ));
    parts
}

#[test]
fn a_sculpture_of_two_separate_hands_comes_out_as_one_component() {
    let mut meshes = hand(0.0);
    meshes.extend(hand(0.3));
    let sc = scene(meshes);
    assert_eq!(components(union_parts(&sc.parts).unwrap().mesh()), 2);
    for profile in ["j750", "prusa_mk4"] {
        let p = Profile::load(profile).unwrap();
        let job = prepare_with(&sc, &p, &PrepareOptions::default()).unwrap();
        let m = job.solid_mm.mesh();
        assert_eq!(components(m), 1, "{profile}: {}", job.report);
        assert!(closed_and_consistent(m), "{profile}");
        let (lo, _) = bounds(m);
        assert!(lo.z.abs() < 1e-9, "{profile}: min z {}", lo.z);
    }
}

// ---------- thin walls ----------

#[test]
fn a_thin_sheet_is_thickened_to_the_minimum_wall() {
    // 0.3 mm x 20 mm x 20 mm at life size, centred on the origin.
    let t = 0.0003;
    let sheet = box_mesh([-0.01, -0.01, -t / 2.0], [0.01, 0.01, t / 2.0]);
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&scene(vec![sheet]), &j750, &life_size()).unwrap();
    let m = job.solid_mm.mesh();
    assert!(closed_and_consistent(m));
    let before = job.report.wall_before.as_ref().unwrap();
    assert!((before.min_mm.unwrap() - 0.3).abs() < 1e-6, "{before:?}");
    assert!(job.report.check("min_wall").unwrap().pass, "{}", job.report);
    // Independent: every point of the original mid-plane is inside and at least 0.5 mm from
    // the surface, so a 1.0 mm ball fits there.
    let (lo, hi) = bounds(m);
    let centre = Point3::from((lo.coords + hi.coords) / 2.0);
    let mut worst = f64::INFINITY;
    for i in 0..=10 {
        for j in 0..=10 {
            let p = centre + Vector3::new(-9.5 + 1.9 * i as f64, -9.5 + 1.9 * j as f64, 0.0);
            assert!(winding_number(m, &p) > 0.5, "{p} is outside");
            worst = worst.min(distance_to_surface(m, &p));
        }
    }
    assert!(worst >= 0.5 - 1e-9, "half-thickness {worst} mm");
    // Thickness measured through the middle along z.
    assert!(hi.z - lo.z >= 1.0, "{}", hi.z - lo.z);
}

#[test]
fn a_thin_rod_is_thickened_to_the_minimum_wall() {
    // A 0.4 mm rod, 20 mm long, along z.
    let rod = cylinder(0.0002, -0.01, 0.01, 16);
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&scene(vec![rod]), &j750, &life_size()).unwrap();
    let m = job.solid_mm.mesh();
    assert!(closed_and_consistent(m));
    let before = job.report.wall_before.as_ref().unwrap();
    assert!(before.min_mm.unwrap() < 0.41, "{before:?}");
    assert!(job.report.check("min_wall").unwrap().pass, "{}", job.report);
    let (lo, hi) = bounds(m);
    let centre = Point3::from((lo.coords + hi.coords) / 2.0);
    let mut worst = f64::INFINITY;
    for k in 0..=20 {
        let p = centre + Vector3::new(0.0, 0.0, -9.5 + 0.95 * k as f64);
        assert!(winding_number(m, &p) > 0.5, "{p} is outside");
        worst = worst.min(distance_to_surface(m, &p));
    }
    assert!(worst >= 0.5 - 1e-9, "radius {worst} mm");
    assert!(hi.x - lo.x >= 1.0 && hi.y - lo.y >= 1.0);
}

// ---------- placement and size ----------

#[test]
fn placed_on_the_tray_centred_and_inside() {
    let sc = scene(vec![
        uv_sphere([0.3, -0.2, 1.0], 0.2, 16, 32),
        box_mesh([0.1, -0.3, 0.6], [0.5, -0.1, 1.1]),
    ]);
    for name in Profile::builtin_names() {
        let p = Profile::load(name).unwrap();
        let job = prepare_with(&sc, &p, &PrepareOptions::default()).unwrap();
        let m = job.solid_mm.mesh();
        let (lo, hi) = bounds(m);
        assert!(lo.z.abs() < 1e-9, "{name}: min z {}", lo.z);
        for k in 0..3 {
            assert!(
                lo[k] >= -1e-9 && hi[k] <= p.tray_mm[k] + 1e-9,
                "{name}: axis {k}"
            );
        }
        assert!(
            (0.5 * (lo.x + hi.x) - p.tray_mm[0] / 2.0).abs() < 1e-6,
            "{name}"
        );
        assert!(
            (0.5 * (lo.y + hi.y) - p.tray_mm[1] / 2.0).abs() < 1e-6,
            "{name}"
        );
        assert!(closed_and_consistent(m), "{name}");
        assert!(signed_volume(m) > 0.0, "{name}: outward");
        assert!(job.report.check("fits_tray").unwrap().pass, "{name}");
    }
}

#[test]
fn a_height_is_honoured_and_a_too_large_one_is_refused_by_how_much() {
    let sc = scene(vec![box_mesh([0.0; 3], [0.5, 0.5, 1.0])]);
    let j750 = Profile::load("j750").unwrap();
    let o = PrepareOptions {
        height_mm: Some(120.0),
        base: Base::None,
        ..PrepareOptions::default()
    };
    let job = prepare_with(&sc, &j750, &o).unwrap();
    let (lo, hi) = bounds(job.solid_mm.mesh());
    assert!((hi.z - lo.z - 120.0).abs() < 1e-6, "{}", hi.z - lo.z);
    assert!((job.report.scale.unwrap() - 0.12).abs() < 1e-12);
    let o = PrepareOptions {
        height_mm: Some(250.0),
        ..PrepareOptions::default()
    };
    match prepare_with(&sc, &j750, &o) {
        Err(PrepareError::DoesNotFit(msg)) => {
            assert!(msg.contains("too tall"), "{msg}");
            // 250 mm against 200 mm less the 1.1 mm kept for walls.
            assert!(msg.contains("51.1 mm"), "{msg}");
        }
        other => panic!("expected DoesNotFit, got {other:?}"),
    }
}

#[test]
fn a_default_size_larger_than_the_tray_is_reduced_with_a_note() {
    let sc = scene(vec![box_mesh([0.0; 3], [0.2, 0.2, 1.0])]);
    let form3 = Profile::load("form3").unwrap();
    let o = PrepareOptions {
        longest_side_mm: 400.0,
        ..PrepareOptions::default()
    };
    let job = prepare_with(&sc, &form3, &o).unwrap();
    let (lo, hi) = bounds(job.solid_mm.mesh());
    assert!(hi.z - lo.z <= 185.0 + 1e-9);
    assert_noted(&job.report.notes, "reduced");
}

// ---------- bad input ----------

#[test]
fn a_self_intersecting_part_is_repaired() {
    // Two overlapping boxes in one part: a closed, consistently wound mesh that crosses
    // itself. The repaired solid is their union.
    let mut m = box_mesh([0.0; 3], [0.02; 3]);
    let b = box_mesh([0.01, 0.005, 0.005], [0.03, 0.015, 0.015]);
    m.append(&b);
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&scene(vec![m]), &j750, &life_size()).unwrap();
    let out = job.solid_mm.mesh();
    // 20^3 + 20*10*10 - 10*10*10 mm^3.
    assert_volume(out, 9000.0, 1e-6);
    assert_eq!(job.report.self_intersections.pairs, 0);
    assert_noted(&job.report.notes, "part 0");
}

#[test]
fn an_open_part_is_repaired_and_one_with_no_inside_is_rejected() {
    // A box with one face (two triangles) missing: its hole is filled, the report says so,
    // and the print is the whole box.
    let mut m = box_mesh([0.0; 3], [0.02; 3]);
    m.triangles.truncate(10);
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&scene(vec![m]), &j750, &life_size()).unwrap();
    assert_volume(job.solid_mm.mesh(), 8000.0, 1e-6);
    assert!(
        job.report
            .notes
            .iter()
            .any(|n| n.contains("part 0") && n.contains("filled 1 hole")),
        "{:?}",
        job.report.notes
    );
    // A lone triangle encloses nothing however it is repaired: refused, naming the part.
    let mut lone = box_mesh([0.0; 3], [0.02; 3]);
    lone.triangles.truncate(1);
    match prepare_with(&scene(vec![lone]), &j750, &life_size()) {
        Err(PrepareError::BadPart { part, reason }) => {
            assert_eq!(part, "part 0");
            assert!(
                reason.contains("manifold") || reason.contains("closed"),
                "{reason}"
            );
        }
        other => panic!("expected BadPart, got {other:?}"),
    }
}

#[test]
fn bad_options_and_empty_scenes_are_errors() {
    let j750 = Profile::load("j750").unwrap();
    let sc = scene(vec![box_mesh([0.0; 3], [0.1; 3])]);
    let o = PrepareOptions {
        scale: Some(-1.0),
        ..PrepareOptions::default()
    };
    assert!(matches!(
        prepare_with(&sc, &j750, &o),
        Err(PrepareError::InvalidOption {
            option: "scale",
            ..
        })
    ));
    let o = PrepareOptions {
        scale: Some(0.1),
        height_mm: Some(10.0),
        ..PrepareOptions::default()
    };
    assert!(prepare_with(&sc, &j750, &o).is_err());
    assert!(matches!(
        prepare_with(&Scene::default(), &j750, &PrepareOptions::default()),
        Err(PrepareError::EmptyScene)
    ));
}

#[test]
fn the_two_hands_of_the_bundled_jump_come_out_as_one_component() {
    use mosculp::motion::{default_motion, BodyPart};
    // A motion sculpture of the two hands alone: spheres along each hand bone (wrist to
    // finger tip), every 6th frame of the CMU jump. The hands never meet.
    let motion = default_motion();
    let frames = motion.all_joint_positions();
    let mut meshes = Vec::new();
    for part in [BodyPart::LeftHand, BodyPart::RightHand] {
        let bone = motion.skeleton().bone(part).unwrap();
        for pose in frames.iter().step_by(6) {
            let (a, b) = (pose[bone.start], pose[bone.end]);
            for k in 0..3 {
                let c = a + (b - a) * (k as f64 / 2.0);
                meshes.push(uv_sphere([c.x, c.y, c.z], 0.03, 8, 16));
            }
        }
    }
    let sc = scene(meshes);
    let before = components(union_parts(&sc.parts).unwrap().mesh());
    assert!(before >= 2, "the hands' trails are apart: {before}");
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&sc, &j750, &PrepareOptions::default()).unwrap();
    let m = job.solid_mm.mesh();
    assert_eq!(components(m), 1, "{}", job.report);
    assert!(closed_and_consistent(m));
    assert!(job.report.passes(), "{}", job.report);
}

#[test]
fn a_triangle_soup_part_is_welded() {
    // An STL-like soup: every triangle has its own three vertices.
    let b = box_mesh([0.0; 3], [0.02, 0.01, 0.01]);
    let mut soup = Mesh::default();
    for t in &b.triangles {
        let n = soup.positions.len() as u32;
        soup.positions
            .extend(t.iter().map(|&v| b.positions[v as usize]));
        soup.triangles.push([n, n + 1, n + 2]);
    }
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&scene(vec![soup]), &j750, &life_size()).unwrap();
    let m = job.solid_mm.mesh();
    assert_volume(m, 2000.0, 1e-6);
    assert!(closed_and_consistent(m));
    assert_noted(&job.report.notes, "merged");
}

#[test]
fn a_part_with_an_edge_of_four_triangles_comes_out_as_one_printable_piece() {
    // Two cubes sharing one edge, with shared vertex indices: that edge has four triangles.
    let a = box_mesh([0.0; 3], [0.01; 3]);
    let b = box_mesh([0.01, 0.01, 0.0], [0.02, 0.02, 0.01]);
    let mut m = a.clone();
    let mut map = Vec::new();
    for p in &b.positions {
        match m.positions.iter().position(|q| (q - p).norm() < 1e-15) {
            Some(i) => map.push(i as u32),
            None => {
                m.positions.push(*p);
                map.push(m.positions.len() as u32 - 1);
            }
        }
    }
    m.triangles
        .extend(b.triangles.iter().map(|t| t.map(|v| map[v as usize])));
    assert_eq!(m.positions.len(), 14, "two vertices shared");
    let j750 = Profile::load("j750").unwrap();
    let job = prepare_with(&scene(vec![m]), &j750, &life_size()).unwrap();
    let out = job.solid_mm.mesh();
    assert!(closed_and_consistent(out));
    assert_eq!(components(out), 1, "{}", job.report);
    assert!(
        signed_volume(out) >= 2000.0 - 1e-6,
        "{}",
        signed_volume(out)
    );
    assert!(job.report.passes(), "{}", job.report);
}
