#![cfg(feature = "render")]
//! Acceptance tests of the offscreen renderer (issue 6): each checks something a broken
//! renderer gets wrong. They run headless on Mesa's software Vulkan driver (lavapipe) on CI.
//!
//! The test scene is made here: a sphere resting on the floor and an upright torus beside it.

mod common;

use std::f64::consts::{PI, TAU};

use mosculp::mesh::{Mesh, Part, Scene};
use mosculp::render::{
    render_with, stick_figures, turntable_with, write_gif, Background, ColourSource, Floor, Lights,
    Material, RenderError, RenderOptions, RgbaImage, Segment, StickFigureOptions, Style, View,
};
use nalgebra::{Point3, Vector3};

const W: u32 = 320;
const H: u32 = 240;

fn opts() -> RenderOptions {
    RenderOptions {
        width: W,
        height: H,
        samples: 0,
        shadow_map_size: 1024,
    }
}

fn sphere(c: Point3<f64>, r: f64, n: u32) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..=n {
        let ph = PI * i as f64 / n as f64;
        for j in 0..2 * n {
            let th = TAU * j as f64 / (2 * n) as f64;
            m.positions
                .push(c + Vector3::new(ph.sin() * th.cos(), ph.sin() * th.sin(), ph.cos()) * r);
        }
    }
    let idx = |i: u32, j: u32| i * 2 * n + (j % (2 * n));
    for i in 0..n {
        for j in 0..2 * n {
            let (a, b, c2, d) = (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1));
            if i > 0 {
                m.triangles.push([a, b, d]);
            }
            if i + 1 < n {
                m.triangles.push([d, b, c2]);
            }
        }
    }
    m
}

/// A torus standing upright in the XZ plane (axis along Y).
fn torus(c: Point3<f64>, big: f64, small: f64, n: u32) -> Mesh {
    let mut m = Mesh::default();
    let k = n / 2;
    for i in 0..n {
        let u = TAU * i as f64 / n as f64;
        for j in 0..k {
            let v = TAU * j as f64 / k as f64;
            let rr = big + small * v.cos();
            m.positions
                .push(c + Vector3::new(rr * u.cos(), small * v.sin(), rr * u.sin()));
        }
    }
    let idx = |i: u32, j: u32| (i % n) * k + (j % k);
    for i in 0..n {
        for j in 0..k {
            let (a, b, c2, d) = (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1));
            m.triangles.push([a, c2, b]);
            m.triangles.push([a, d, c2]);
        }
    }
    m
}

fn test_scene(colour: [f32; 4]) -> Scene {
    Scene {
        parts: vec![
            Part {
                name: "ball".into(),
                mesh: sphere(Point3::new(-0.45, 0.0, 0.35), 0.35, 40),
                colour,
                role: Default::default(),
            },
            Part {
                name: "ring".into(),
                mesh: torus(Point3::new(0.5, 0.0, 0.42), 0.3, 0.12, 64),
                colour,
                role: Default::default(),
            },
        ],
    }
}

fn scene() -> Scene {
    test_scene([0.8, 0.2, 0.1, 1.0])
}

fn draw(scene: &Scene, view: &View, style: &Style) -> RgbaImage {
    render_with(scene, view, style, &opts()).expect("render")
}

fn luma(p: &image::Rgba<u8>) -> f64 {
    0.2126 * p[0] as f64 + 0.7152 * p[1] as f64 + 0.0722 * p[2] as f64
}

/// Pixels covered by the scene: rendered with no floor on a transparent background.
fn mask(scene: &Scene, view: &View) -> Vec<bool> {
    let img = draw(
        scene,
        view,
        &Style {
            floor: Floor::None,
            background: Background::Transparent,
            ..Style::default()
        },
    );
    img.pixels().map(|p| p[3] > 128).collect()
}

/// The test scene and its coverage mask seen from `view`, or `None` where no renderer is
/// available (the test is then skipped).
fn scene_seen_from(view: View) -> Option<(Scene, View, Vec<bool>)> {
    if !common::clients::renderer_available() {
        return None;
    }
    let s = scene();
    let m = mask(&s, &view);
    Some((s, view, m))
}

/// Whether pixel (x, y) is covered, per a mask of [`mask`].
fn covered(m: &[bool]) -> impl Fn(u32, u32) -> bool + Copy + '_ {
    move |x, y| m[(y * W + x) as usize]
}

fn bbox(mask: &[bool]) -> (u32, u32, u32, u32) {
    let (mut x0, mut y0, mut x1, mut y1) = (W, H, 0, 0);
    for (i, &m) in mask.iter().enumerate() {
        if m {
            let (x, y) = (i as u32 % W, i as u32 / W);
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    (x0, y0, x1, y1)
}

/// Mean of `f` over the pixels where `keep(x, y)`.
fn mean_where(
    img: &RgbaImage,
    keep: impl Fn(u32, u32) -> bool,
    f: impl Fn(&image::Rgba<u8>) -> f64,
) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for (x, y, p) in img.enumerate_pixels() {
        if keep(x, y) {
            s += f(p);
            n += 1;
        }
    }
    assert!(n > 0, "empty region");
    s / n as f64
}

fn save(img: &RgbaImage, name: &str) {
    if let Ok(dir) = std::env::var("MOSCULP_RENDER_OUT") {
        let _ = std::fs::create_dir_all(&dir);
        img.save(std::path::Path::new(&dir).join(name)).unwrap();
    }
}

#[test]
fn object_covers_a_plausible_share_of_the_frame() {
    if !common::clients::renderer_available() {
        return;
    }
    let s = scene();
    for view in [
        "auto",
        "front",
        "side",
        "top",
        "three-quarter",
        "200,35",
        "three-quarter:ortho",
    ] {
        let v: View = view.parse().unwrap();
        let m = mask(&s, &v);
        let share = m.iter().filter(|&&b| b).count() as f64 / m.len() as f64;
        assert!((0.08..0.75).contains(&share), "{view}: covers {share}");
        // Framed: centred, and spanning most of the width or the height.
        let (x0, y0, x1, y1) = bbox(&m);
        let (cx, cy) = ((x0 + x1) as f64 / 2.0, (y0 + y1) as f64 / 2.0);
        assert!(
            (cx - W as f64 / 2.0).abs() < 0.06 * W as f64,
            "{view}: x centre {cx}"
        );
        assert!(
            (cy - H as f64 / 2.0).abs() < 0.06 * H as f64,
            "{view}: y centre {cy}"
        );
        let span = ((x1 - x0) as f64 / W as f64).max((y1 - y0) as f64 / H as f64);
        assert!(span > 0.7 && span < 0.97, "{view}: spans {span}");
    }
}

/// The floor band just below the scene's silhouette, outside it.
fn below_band(m: &[bool]) -> impl Fn(u32, u32) -> bool + '_ {
    let (x0, y0, x1, y1) = bbox(m);
    let band = ((y1 - y0) / 4).max(4);
    move |x, y| {
        x >= x0
            && x <= x1
            && y > y1.saturating_sub(band / 2)
            && y <= (y1 + band).min(H - 1)
            && !m[(y * W + x) as usize]
    }
}

#[test]
fn glossy_floor_reflects_the_scene() {
    let Some((s, v, m)) = scene_seen_from(View::default()) else {
        return;
    };
    let style = |floor| Style {
        floor,
        colour: ColourSource::Part,
        ..Style::default()
    };
    let glossy = draw(&s, &v, &style(Floor::Glossy));
    let matte = draw(&s, &v, &style(Floor::Matte));
    save(&glossy, "glossy.png");
    save(&matte, "matte.png");
    let region = below_band(&m);
    let lg = mean_where(&glossy, &region, luma);
    let lm = mean_where(&matte, &region, luma);
    assert!(lg > lm + 4.0, "glossy {lg} vs matte {lm}");
    // The reflection has the scene's colour: the floor under a red scene turns red.
    let redness = |p: &image::Rgba<u8>| p[0] as f64 - p[2] as f64;
    let rg = mean_where(&glossy, &region, redness);
    let rm = mean_where(&matte, &region, redness);
    assert!(rg > rm + 4.0, "redness glossy {rg} vs matte {rm}");
    // Far from the scene (top corners: background), nothing changes.
    let corner = |x: u32, y: u32| y < H / 8 && !(W / 8..=W - W / 8).contains(&x);
    let dg = mean_where(&glossy, corner, luma) - mean_where(&matte, corner, luma);
    assert!(dg.abs() < 1.0, "background changed by {dg}");
}

#[test]
fn shadow_darkens_the_floor_under_the_scene() {
    let Some((s, v, m)) = scene_seen_from(View::from_angles(0.3, 0.9)) else {
        return;
    };
    let style = |shadows| Style {
        floor: Floor::Matte,
        lights: "top".parse().unwrap(),
        shadows,
        ..Style::default()
    };
    let with = draw(&s, &v, &style(true));
    let without = draw(&s, &v, &style(false));
    save(&with, "shadow.png");
    save(&without, "no_shadow.png");
    let (x0, y0, x1, y1) = bbox(&m);
    let near = |x: u32, y: u32| {
        x + 10 >= x0 && x <= x1 + 10 && y + 10 >= y0 && y <= y1 + 10 && !m[(y * W + x) as usize]
    };
    let a = mean_where(&with, near, luma);
    let b = mean_where(&without, near, luma);
    assert!(
        a < b - 6.0,
        "near the scene: shadowed {a} vs unshadowed {b}"
    );
    // Darkest floor pixel next to the scene is clearly darker with the shadow.
    let darkest = |img: &RgbaImage| {
        img.enumerate_pixels()
            .filter(|(x, y, _)| near(*x, *y))
            .map(|(_, _, p)| luma(p))
            .fold(255.0, f64::min)
    };
    assert!(darkest(&with) < darkest(&without) - 15.0);
    // The shadow is local: the picture's bottom corners are unchanged.
    let corner = |x: u32, y: u32| y > H - H / 10 && !(W / 10..=W - W / 10).contains(&x);
    let d = mean_where(&with, corner, luma) - mean_where(&without, corner, luma);
    assert!(d.abs() < 2.0, "far floor changed by {d}");
}

struct Stats {
    mean: [f64; 3],
    std: f64,
    grad: f64,
}

fn stats(img: &RgbaImage, m: &[bool]) -> Stats {
    let inside = covered(m);
    let mean = [0, 1, 2].map(|c| mean_where(img, inside, |p| p[c] as f64));
    let l = mean_where(img, inside, luma);
    let std = mean_where(img, inside, |p| (luma(p) - l).powi(2)).sqrt();
    // Texture: mean absolute difference to the right neighbour, both inside.
    let (mut gs, mut gn) = (0.0, 0usize);
    for y in 0..H {
        for x in 0..W - 1 {
            if inside(x, y) && inside(x + 1, y) {
                gs += (luma(img.get_pixel(x, y)) - luma(img.get_pixel(x + 1, y))).abs();
                gn += 1;
            }
        }
    }
    Stats {
        mean,
        std,
        grad: gs / gn as f64,
    }
}

#[test]
fn materials_differ_clearly() {
    let Some((s, v, m)) = scene_seen_from(View::from_direction(
        mosculp::render::ViewDirection::ThreeQuarter,
    )) else {
        return;
    };
    let all: Vec<(Material, Stats)> = Material::ALL
        .iter()
        .map(|&mat| {
            let img = draw(
                &s,
                &v,
                &Style {
                    material: mat,
                    colour: ColourSource::Material,
                    floor: Floor::None,
                    background: Background::Transparent,
                    ..Style::default()
                },
            );
            save(&img, &format!("material_{mat}.png"));
            (mat, stats(&img, &m))
        })
        .collect();
    for (mat, st) in &all {
        eprintln!(
            "{mat:8} mean {:6.1} {:6.1} {:6.1} std {:5.1} grad {:5.2}",
            st.mean[0], st.mean[1], st.mean[2], st.std, st.grad
        );
    }
    for (i, (ma, a)) in all.iter().enumerate() {
        for (mb, b) in &all[i + 1..] {
            let dmean = (0..3)
                .map(|c| (a.mean[c] - b.mean[c]).powi(2))
                .sum::<f64>()
                .sqrt();
            let dstd = (a.std - b.std).abs();
            let dgrad = (a.grad - b.grad).abs();
            let texture_ratio = a.grad.max(b.grad) / a.grad.min(b.grad).max(0.1);
            assert!(
                dmean > 20.0 || dstd > 10.0 || texture_ratio > 1.8,
                "{ma} and {mb} look alike: colour {dmean:.1} std {dstd:.1} texture {dgrad:.2}"
            );
        }
    }
}

#[test]
fn turning_lights_off_darkens_the_picture() {
    let Some((s, v, m)) = scene_seen_from(View::default()) else {
        return;
    };
    let inside = covered(&m);
    let lum = |lights: &str| {
        let img = draw(
            &s,
            &v,
            &Style {
                lights: lights.parse().unwrap(),
                ..Style::default()
            },
        );
        (
            mean_where(&img, inside, luma),
            mean_where(&img, |_, _| true, luma),
        )
    };
    let all = lum("all");
    let none = lum("none");
    assert!(
        none.0 < 0.6 * all.0,
        "scene: none {} vs all {}",
        none.0,
        all.0
    );
    assert!(none.1 < all.1, "picture: none {} vs all {}", none.1, all.1);
    for one in ["left", "right", "top", "left,right"] {
        let l = lum(one);
        assert!(
            l.0 > none.0 + 5.0 && l.0 < all.0 + 1.0,
            "{one}: {} (none {}, all {})",
            l.0,
            none.0,
            all.0
        );
    }
}

#[test]
fn same_input_gives_the_same_picture() {
    if !common::clients::renderer_available() {
        return;
    }
    let s = scene();
    let v = View::default();
    let style = Style::default();
    let a = draw(&s, &v, &style);
    let b = draw(&s, &v, &style);
    save(&a, "default.png");
    let mut worst = 0;
    let mut total = 0u64;
    for (p, q) in a.pixels().zip(b.pixels()) {
        for c in 0..4 {
            let d = (p[c] as i32 - q[c] as i32).unsigned_abs();
            worst = worst.max(d);
            total += d as u64;
        }
    }
    assert!(worst <= 2, "max channel difference {worst}");
    assert!((total as f64) / ((W * H * 4) as f64) < 0.05);
}

#[test]
fn see_through_and_specularity_change_the_picture() {
    let Some((s, v, m)) = scene_seen_from(View::default()) else {
        return;
    };
    let inside = covered(&m);
    let base = draw(&s, &v, &Style::with_material(Material::Tarp));
    let clear = draw(
        &s,
        &v,
        &Style {
            opacity: 0.3,
            ..Style::with_material(Material::Tarp)
        },
    );
    save(&clear, "transparent.png");
    // Dark blue tarp at 30 % opacity shows the light backdrop through it.
    let lb = mean_where(&base, inside, luma);
    let lc = mean_where(&clear, inside, luma);
    assert!(lc > lb + 20.0, "see-through {lc} vs opaque {lb}");
    let spec = |specularity| {
        let img = draw(
            &s,
            &v,
            &Style {
                specularity,
                ..Style::with_material(Material::Tarp)
            },
        );
        mean_where(&img, inside, luma)
    };
    let (dull, shiny) = (spec(0.0), spec(3.0));
    assert!(shiny > dull + 5.0, "specularity 3: {shiny} vs 0: {dull}");
}

#[test]
fn vertex_colours_show_time() {
    if !common::clients::renderer_available() {
        return;
    }
    let mut s = scene();
    for part in &mut s.parts {
        let zs: Vec<f64> = part.mesh.positions.iter().map(|p| p.x).collect();
        part.mesh.colours = Some(
            zs.iter()
                .map(|&x| {
                    let t = ((x + 0.8) / 1.7).clamp(0.0, 1.0) as f32;
                    [t, 0.1, 1.0 - t, 1.0]
                })
                .collect(),
        );
    }
    let v = View::from_direction(mosculp::render::ViewDirection::Front);
    let img = draw(&s, &v, &Style::default());
    save(&img, "vertex_colours.png");
    let m = &mask(&s, &v);
    let inside_half =
        |left: bool| move |x: u32, y: u32| m[(y * W + x) as usize] && ((x < W / 2) == left);
    let red_minus_blue = |p: &image::Rgba<u8>| p[0] as f64 - p[2] as f64;
    let left = mean_where(&img, inside_half(true), red_minus_blue);
    let right = mean_where(&img, inside_half(false), red_minus_blue);
    assert!(left < -20.0 && right > 20.0, "left {left} right {right}");
}

#[test]
fn turntable_turns_and_writes_a_gif() {
    if !common::clients::renderer_available() {
        return;
    }
    let s = scene();
    let frames = turntable_with(
        &s,
        &View::default(),
        &Style::default(),
        4,
        &RenderOptions {
            width: 160,
            height: 120,
            samples: 1,
            shadow_map_size: 512,
        },
    )
    .unwrap();
    assert_eq!(frames.len(), 4);
    let diff = |a: &RgbaImage, b: &RgbaImage| {
        a.pixels()
            .zip(b.pixels())
            .map(|(p, q)| (luma(p) - luma(q)).abs())
            .sum::<f64>()
            / (160.0 * 120.0)
    };
    assert!(diff(&frames[0], &frames[1]) > 2.0);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("turn.gif");
    write_gif(&frames, &path, 80).unwrap();
    assert!(std::fs::metadata(&path).unwrap().len() > 1000);
}

#[test]
fn stick_figures_render_over_the_floor() {
    if !common::clients::renderer_available() {
        return;
    }
    let pose = |dx: f64| -> Vec<Segment> {
        let p = |x: f64, z: f64| Point3::new(x + dx, 0.0, z);
        vec![
            [p(0.0, 0.9), p(0.0, 1.5)],
            [p(0.0, 1.5), p(0.0, 1.7)],
            [p(0.0, 1.4), p(-0.3, 1.1)],
            [p(0.0, 1.4), p(0.3, 1.1)],
            [p(0.0, 0.9), p(-0.15, 0.0)],
            [p(0.0, 0.9), p(0.15, 0.0)],
        ]
    };
    let figs = stick_figures(
        &[pose(0.0), pose(0.8), pose(1.6)],
        &StickFigureOptions::default(),
    );
    let v = View::from_direction(mosculp::render::ViewDirection::Front);
    let img = draw(&figs, &v, &Style::default());
    save(&img, "stick_figures.png");
    let m = mask(&figs, &v);
    let share = m.iter().filter(|&&b| b).count() as f64 / m.len() as f64;
    assert!(share > 0.01 && share < 0.3, "{share}");
}

#[test]
fn bad_input_is_a_clear_error() {
    if !common::clients::renderer_available() {
        return;
    }
    let e = "velvet".parse::<Material>().unwrap_err();
    assert!(e.to_string().contains("marble"));
    let e = "diagonal".parse::<View>().unwrap_err();
    assert!(e.to_string().contains("three-quarter"));
    assert!("left,bottom".parse::<Lights>().is_err());
    assert!("shiny".parse::<Floor>().is_err());
    let v = View::default();
    let st = Style::default();
    assert!(matches!(
        render_with(&Scene::default(), &v, &st, &opts()),
        Err(RenderError::EmptyScene)
    ));
    let mut s = scene();
    s.parts[1].mesh.triangles.push([0, 1, 1_000_000]);
    match render_with(&s, &v, &st, &opts()) {
        Err(RenderError::BadMesh { part, detail }) => {
            assert_eq!(part, "ring");
            assert!(detail.contains("triangle"), "{detail}");
        }
        other => panic!("{other:?}"),
    }
    let too_big = RenderOptions {
        width: 1 << 20,
        ..opts()
    };
    assert!(matches!(
        render_with(&scene(), &v, &st, &too_big),
        Err(RenderError::BadSetting(_))
    ));
    let see = Style {
        opacity: 2.0,
        ..Style::default()
    };
    assert!(matches!(
        render_with(&scene(), &v, &see, &opts()),
        Err(RenderError::BadSetting(_))
    ));
}
