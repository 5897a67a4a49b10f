//! Cues as 3D solids for a scene (GLB, the renderer, a print): arrows as their view-facing
//! ribbons swept into thin slabs, noise-wave outlines as thin strips, footprints as flat
//! prisms on the ground, the body at the pose, its ghosts (alpha `alpha_0^j`) and the key
//! poses as meshes of the character. Every solid is closed and wound outward.

use nalgebra::{Point3, Vector3};

use super::analysis::Cues;
use super::body_drawing::body_mesh;
use super::camera::CueCamera;
use super::options::Show;
use super::ribbons::Ribbon;
use super::translation_arrows::{speed_colour, TranslationArrow};
use crate::body::BodyModel;
use crate::mesh::{Mesh, Part, PartKind, PartRole, Rgba, Scene};
use crate::motion::Side;

/// Slab thickness of arrows and strips as a fraction of the arrow width.
const THICKNESS: f64 = 0.25;
/// Sides of a footprint's outline.
const PRINT_SIDES: usize = 14;

/// Linear RGBA from sRGB components (gamma 2.2) and an alpha.
fn linear(srgb: [f64; 3], alpha: f64) -> Rgba {
    let c = |v: f64| v.clamp(0.0, 1.0).powf(2.2) as f32;
    [c(srgb[0]), c(srgb[1]), c(srgb[2]), alpha as f32]
}

/// A closed slab along a strip: centre points with unit width directions, half width `hw`,
/// thickness `th`; vertex colours `colours` (one per centre point).
fn slab(
    centre: &[Point3<f64>],
    sides: &[Vector3<f64>],
    hw: f64,
    th: f64,
    colours: &[Rgba],
) -> Mesh {
    let n = centre.len();
    let mut mesh = Mesh {
        colours: Some(Vec::new()),
        ..Mesh::default()
    };
    if n < 2 {
        return mesh;
    }
    for i in 0..n {
        let t = centre[(i + 1).min(n - 1)] - centre[i.saturating_sub(1)];
        let s = sides[i];
        let nrm = s.cross(&t).try_normalize(1e-12).unwrap_or_else(Vector3::z);
        for (a, b) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
            mesh.positions
                .push(centre[i] + s * (a * hw) + nrm * (b * th / 2.0));
        }
        if let Some(c) = mesh.colours.as_mut() {
            c.extend([colours[i]; 4]);
        }
    }
    let v = |i: usize, k: usize| (4 * i + k % 4) as u32;
    for i in 0..n - 1 {
        for k in 0..4 {
            let (a, b) = (v(i, k), v(i, k + 1));
            let (an, bn) = (v(i + 1, k), v(i + 1, k + 1));
            mesh.triangles.push([a, an, bn]);
            mesh.triangles.push([a, bn, b]);
        }
    }
    mesh.triangles.push([v(0, 0), v(0, 1), v(0, 2)]);
    mesh.triangles.push([v(0, 0), v(0, 2), v(0, 3)]);
    let l = n - 1;
    mesh.triangles.push([v(l, 0), v(l, 2), v(l, 1)]);
    mesh.triangles.push([v(l, 0), v(l, 3), v(l, 2)]);
    mesh
}

/// A closed prism over the convex polygon `poly` (at least 3 points), `th` thick across its
/// plane, centred on it, coloured `colour`.
fn prism(poly: &[Point3<f64>], th: f64, colour: Rgba) -> Mesh {
    let n = poly.len();
    let mut normal = Vector3::zeros();
    for i in 0..n {
        normal += (poly[i] - poly[0]).cross(&(poly[(i + 1) % n] - poly[0]));
    }
    let normal = normal.try_normalize(1e-15).unwrap_or_else(Vector3::z);
    let mut positions: Vec<Point3<f64>> = poly.iter().map(|p| p + normal * (th / 2.0)).collect();
    positions.extend(poly.iter().map(|p| p - normal * (th / 2.0)));
    let mut triangles = Vec::new();
    let n32 = n as u32;
    for i in 1..n32 - 1 {
        triangles.push([0, i, i + 1]);
        triangles.push([n32, n32 + i + 1, n32 + i]);
    }
    for i in 0..n32 {
        let j = (i + 1) % n32;
        triangles.push([i, n32 + i, n32 + j]);
        triangles.push([i, n32 + j, j]);
    }
    Mesh {
        colours: Some(vec![colour; positions.len()]),
        positions,
        triangles,
    }
}

/// A ribbon as a solid: the body slab and the head prism, coloured by its shade.
fn ribbon_solid(ribbon: &Ribbon, index: usize) -> Mesh {
    let colours: Vec<Rgba> = ribbon
        .shade
        .iter()
        .map(|&s| linear(speed_colour(index, s), 1.0))
        .collect();
    let th = THICKNESS * 2.0 * ribbon.half_width;
    let mut mesh = slab(
        &ribbon.centre,
        &ribbon.sides,
        ribbon.half_width,
        th,
        &colours,
    );
    let head_colour = *colours.last().unwrap_or(&[1.0; 4]);
    mesh.append(&prism(&ribbon.head, th, head_colour));
    mesh
}

/// The parts of translation arrows, named `"<prefix> <node>"`.
fn arrow_parts(arrows: &[TranslationArrow], camera: &CueCamera, first: usize) -> Vec<Part> {
    arrows
        .iter()
        .enumerate()
        .filter_map(|(k, a)| {
            let ribbon = a.ribbon(&camera.view)?;
            let mesh = ribbon_solid(&ribbon, first + k);
            let colour = linear(speed_colour(first + k, 1.0), 1.0);
            Some(Part::new(format!("arrow {}", a.node), mesh, colour))
        })
        .collect()
}

/// The footprint outline: an egg of the print's length and 40 % of it wide, on the ground.
fn footprint_outline(heel: &Point3<f64>, toe: &Point3<f64>) -> Vec<Point3<f64>> {
    let axis = toe - heel;
    let len = axis.norm().max(0.05) * 1.15;
    let u = axis.try_normalize(1e-12).unwrap_or_else(Vector3::x);
    let w = Vector3::z().cross(&u);
    let centre = nalgebra::center(heel, toe);
    (0..PRINT_SIDES)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / PRINT_SIDES as f64;
            // Wider at the toe (cos > 0) than at the heel.
            let half_width = 0.2 * len * (1.0 + 0.25 * a.cos());
            centre + u * (0.5 * len * a.cos()) + w * (half_width * a.sin())
        })
        .collect()
}

/// The colour of a foot's prints (the paper's: left blue, right yellow), sRGB.
pub fn foot_colour(side: Side) -> [f64; 3] {
    match side {
        Side::Left => [0.20, 0.45, 0.95],
        Side::Right => [0.98, 0.80, 0.15],
    }
}

/// The scene of `cues` as seen by `camera` (which the arrows face): the parts `show` asks
/// for, the body from `model`. Part names: `body`, `ghost <j>`, `key pose <frame>`,
/// `arrow <node>`, `wave <node> <k>`, `footprint <n>`.
pub fn cue_scene(cues: &Cues, model: &BodyModel, camera: &CueCamera, show: &Show) -> Scene {
    let mut parts = Vec::new();
    let figure = |frame: usize| body_mesh(model, &cues.positions[frame]);
    let role = |index: usize, frame: usize| {
        PartRole::new(PartKind::Figure {
            index,
            frame,
            time_s: frame as f64 * cues.frame_time,
        })
    };
    if show.ghosts {
        for g in cues.ghosts.iter().rev() {
            let grey = linear([0.55, 0.6, 0.7], g.alpha);
            let part = Part::new(format!("ghost {}", g.step), figure(g.frame), grey);
            parts.push(part.with_role(role(g.step, g.frame)));
        }
    }
    if show.key_poses {
        for (i, &k) in cues.key_poses.iter().enumerate() {
            let part = Part::new(
                format!("key pose {k}"),
                figure(k),
                linear([0.8, 0.8, 0.82], 1.0),
            );
            parts.push(part.with_role(role(i, k)));
        }
        parts.extend(arrow_parts(&cues.key_arrows, camera, 0));
    }
    if show.body {
        let pose = cues.chosen.pose;
        let part = Part::new("body", figure(pose), linear([0.85, 0.85, 0.88], 1.0));
        parts.push(part.with_role(role(0, pose)));
    }
    if show.arrows {
        parts.extend(arrow_parts(&cues.translation_arrows, camera, 0));
        let first = cues.translation_arrows.len();
        for (k, a) in cues.rotation_arrows.iter().enumerate() {
            if let Some(r) = a.ribbon(&camera.view) {
                let colour = linear(speed_colour(first + k, 1.0), 1.0);
                parts.push(Part::new(
                    format!("arrow {}", a.node),
                    ribbon_solid(&r, first + k),
                    colour,
                ));
            }
        }
    }
    if show.waves {
        let w = cues.chosen.arrow_width_m * 0.25;
        for wave in &cues.noise_waves {
            let mut mesh = Mesh::default();
            for (line, alpha) in wave.outlines(&camera.view) {
                let sides: Vec<Vector3<f64>> = (0..line.len())
                    .map(|i| {
                        let t = line[(i + 1).min(line.len() - 1)] - line[i.saturating_sub(1)];
                        t.cross(&camera.view)
                            .try_normalize(1e-12)
                            .unwrap_or_else(Vector3::z)
                    })
                    .collect();
                let c = vec![linear([0.1, 0.1, 0.1], alpha.max(0.05)); line.len()];
                mesh.append(&slab(&line, &sides, w / 2.0, w, &c));
            }
            if !mesh.triangles.is_empty() {
                parts.push(Part::new(
                    format!("wave {}", wave.node),
                    mesh,
                    [0.0, 0.0, 0.0, 1.0],
                ));
            }
        }
    }
    if show.footsteps {
        for p in &cues.footprints {
            let poly = footprint_outline(&p.heel, &p.toe);
            let colour = linear(foot_colour(p.side), 1.0);
            parts.push(Part::new(
                format!("footprint {}", p.number),
                prism(&poly, 0.004, colour),
                colour,
            ));
        }
        parts.extend(arrow_parts(&cues.foot_arrows, camera, 7));
    }
    Scene { parts }
}

/// The footprint outline of a print, for the SVG.
pub fn print_outline(heel: &Point3<f64>, toe: &Point3<f64>) -> Vec<Point3<f64>> {
    footprint_outline(heel, toe)
}
