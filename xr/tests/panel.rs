//! The panel in the headset: a scripted Vulkan session through the real Khronos loader with
//! the core validation layer on shows the panel's text in the swapchain images the runtime
//! captures, where the panel's quad projects; after the panel button (left Y) the same
//! region has no text. With `MOSCULP_XR_TEST_KEEP=DIR` the two captured left eyes are saved
//! in DIR (`panel-shown.png`, `panel-hidden.png`).

mod common;

use mosculp::export::{write_glb, GlbMetadata};
use mosculp::render::RgbaImage;
use mosculp_xr::eyes::{eye_camera, EyeView};
use nalgebra::{Isometry3, Matrix4, Point3, Similarity3, Translation3, UnitQuaternion, Vector3};

/// The script's frames: head looking 40 degrees down at the table, the left controller
/// held low on the left, in view ([`common::script`]); eyes drawn at frames 10 and 20 (and
/// perhaps 0).
const FRAMES: u32 = 30;

/// Pressing and releasing left Y before frame 10 hides the panel.
const HIDE: &str = "\
at 4 /user/hand/left/input/y/click 1
at 6 /user/hand/left/input/y/click 0
";

const SIZE: u32 = 512;

/// One Vulkan run; returns the summary and the left eye's last captured swapchain image.
fn run(h: &common::Harness, dir: &std::path::Path, script: &str) -> (serde_json::Value, RgbaImage) {
    write_glb(
        &common::volumes_scene(),
        &dir.join("volumes.glb"),
        &GlbMetadata {
            title: "panel test".into(),
            ..Default::default()
        },
    )
    .unwrap();
    let size = format!("{SIZE}x{SIZE}");
    let out = h.run(
        dir,
        script,
        &[
            "volumes.glb",
            "--render-every",
            "10",
            "--eye-size",
            &size,
            "--eyes-dir",
            "eyes",
            "--graphics",
            "vulkan",
        ],
    );
    assert_eq!(out.code, 0, "{}\n{}", out.stderr, out.runtime_log);
    out.assert_no_validation_errors();
    let s = out.summary.expect("summary written");
    assert!(s["layers_submitted"].as_u64().unwrap() >= 2, "{s}");
    let captured = image::open(dir.join("captured/eye-0.pam"))
        .expect("the runtime captured the left eye")
        .to_rgba8();
    (s, captured)
}

/// Pixel box `(x0, y0, x1, y1)` (exclusive ends) that the panel quad covers in the last
/// drawn left eye.
fn panel_region(s: &serde_json::Value) -> (u32, u32, u32, u32) {
    let (_, q): (Vec<String>, [[f64; 3]; 3]) =
        serde_json::from_value(s["last_panel"].clone()).expect("the panel was drawn");
    let eye: (Vec<f64>, [f64; 4]) = serde_json::from_value(s["last_eyes"][0].clone()).unwrap();
    let m = Matrix4::from_column_slice(&eye.0);
    let pose = Isometry3::from_parts(
        Translation3::new(m[(0, 3)], m[(1, 3)], m[(2, 3)]),
        UnitQuaternion::from_matrix(&m.fixed_view::<3, 3>(0, 0).into_owned()),
    );
    let camera = eye_camera(&EyeView { pose, fov: eye.1 }, &Similarity3::identity(), 1.0);
    let (c, r, u) = (Point3::from(q[0]), Vector3::from(q[1]), Vector3::from(q[2]));
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
        let p = camera.project(&(c + sx * r + sy * u)).expect("in front");
        let (px, py) = (
            (p.x + 1.0) / 2.0 * SIZE as f64,
            (1.0 - p.y) / 2.0 * SIZE as f64,
        );
        (x0, y0, x1, y1) = (x0.min(px), y0.min(py), x1.max(px), y1.max(py));
    }
    let clamp = |v: f64| v.clamp(0.0, SIZE as f64) as u32;
    (clamp(x0), clamp(y0), clamp(x1.ceil()), clamp(y1.ceil()))
}

/// Text pixels in a region: light ones (every channel above 190) next to a dark one (every
/// channel below 70), the panel's light glyphs on its dark card.
fn text_pixels(image: &RgbaImage, (x0, y0, x1, y1): (u32, u32, u32, u32)) -> usize {
    let light = |x: u32, y: u32| image.get_pixel(x, y).0[..3].iter().all(|&c| c > 190);
    let dark = |x: u32, y: u32| image.get_pixel(x, y).0[..3].iter().all(|&c| c < 70);
    let mut n = 0;
    for y in y0.max(1)..y1.min(image.height() - 1) {
        for x in x0.max(1)..x1.min(image.width() - 1) {
            if light(x, y) && (dark(x - 1, y) || dark(x + 1, y) || dark(x, y - 1) || dark(x, y + 1))
            {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn panel_text_shows_in_the_headset_and_the_panel_button_hides_it() {
    let Some(h) = common::harness() else { return };
    let shown_dir = tempfile::tempdir().unwrap();
    let (shown, shown_eye) = run(&h, shown_dir.path(), &common::script(FRAMES, ""));
    let hidden_dir = tempfile::tempdir().unwrap();
    let (hidden, hidden_eye) = run(&h, hidden_dir.path(), &common::script(FRAMES, HIDE));

    // Shown: the panel's lines were drawn, its picture made once (the lines never changed).
    assert_eq!(shown["panel_pictures"], 1, "{shown}");
    let region = panel_region(&shown);
    let (x0, y0, x1, y1) = region;
    assert!(
        x1 - x0 >= 20 && y1 - y0 >= 8 && x1 <= SIZE / 2 + 20,
        "panel region {region:?}: too small, or not on the left where the left hand is"
    );
    if let Some(d) = std::env::var_os("MOSCULP_XR_TEST_KEEP") {
        shown_eye
            .save(std::path::Path::new(&d).join("panel-shown.png"))
            .unwrap();
        hidden_eye
            .save(std::path::Path::new(&d).join("panel-hidden.png"))
            .unwrap();
    }
    let text = text_pixels(&shown_eye, region);
    assert!(
        text >= 30,
        "{text} text pixels in the panel region {region:?}"
    );

    // Hidden by the button: the same region holds no text, and the panel was not drawn.
    let events: Vec<String> = serde_json::from_value(hidden["events"].clone()).unwrap();
    assert!(
        events.iter().any(|e| e.ends_with("panel hidden")),
        "{events:?}"
    );
    assert!(hidden["last_panel"].is_null(), "{hidden}");
    let none = text_pixels(&hidden_eye, region);
    assert!(
        none * 20 <= text,
        "{none} text-like pixels in the region with the panel hidden (shown: {text})"
    );

    // The headset's picture is the offscreen render of the same view.
    let offscreen = image::open(shown_dir.path().join("eyes/last-left.png"))
        .unwrap()
        .to_rgba8();
    let diff = common::max_channel_difference(&shown_eye, &offscreen);
    assert!(
        diff <= 2,
        "captured eye differs from the offscreen picture by {diff}"
    );
}
