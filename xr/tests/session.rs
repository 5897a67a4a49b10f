//! Acceptance: `mosculp-xr` runs a few hundred frames against the scripted test runtime
//! through the real Khronos loader with the core validation layer on.

mod common;

use mosculp::export::{write_glb, GlbMetadata};
use mosculp::mesh::Scene;
use mosculp::render::{Renderer, RgbaImage, Style};
use mosculp_xr::eyes::{eye_camera, panel_billboard, EyeView};
use mosculp_xr::panel::PanelQuad;
use nalgebra::{Isometry3, Matrix4, Similarity3, Translation3, UnitQuaternion, Vector3};

/// Head looking 40 degrees down; right hand grabs at frame 50, moves 10 cm right and 10 cm
/// up while turning 45 degrees about the vertical by frame 60, lets go at 80, then moves
/// away (no effect); A at 120 hides the selected group (volumes); thumbstick right at 150
/// steps to key 1; both hands grab at frame 170 and move apart from 40 cm to 60 cm by 180
/// (scale 1.5 about their midpoint), letting go at 190.
/// (The start, frame 0, is [`common::script`]'s.)
const INPUT: &str = "\
at 50 /user/hand/right/input/squeeze/value 1
at 60 /user/hand/right/input/grip/pose 0.3 1.1 -0.4  0 0.38268343 0 0.92387953
at 80 /user/hand/right/input/squeeze/value 0
at 90 /user/hand/right/input/grip/pose 0.0 0.9 -0.2  0 0 0 1
at 120 /user/hand/right/input/a/click 1
at 125 /user/hand/right/input/a/click 0
at 150 /user/hand/right/input/thumbstick 0.9 0
at 155 /user/hand/right/input/thumbstick 0 0
at 160 /user/hand/right/input/grip/pose 0.2 1.0 -0.4  0 0 0 1
at 170 /user/hand/right/input/squeeze/value 1
at 170 /user/hand/left/input/squeeze/value 1
at 180 /user/hand/right/input/grip/pose 0.3 1.0 -0.4  0 0 0 1
at 180 /user/hand/left/input/grip/pose -0.3 1.0 -0.4  0 0 0 1
at 190 /user/hand/right/input/squeeze/value 0
at 190 /user/hand/left/input/squeeze/value 0
";

fn matrix(v: &serde_json::Value) -> Matrix4<f64> {
    let m: Vec<f64> = serde_json::from_value(v.clone()).unwrap();
    Matrix4::from_column_slice(&m)
}

fn strings(v: &serde_json::Value) -> Vec<String> {
    serde_json::from_value(v.clone()).unwrap()
}

#[test]
fn scripted_headless_session_grabs_toggles_and_ends_cleanly() {
    scripted_session("headless");
}

#[test]
fn scripted_vulkan_session_draws_into_swapchains() {
    scripted_session("vulkan");
}

/// The acceptance run, in a headless or a Vulkan session.
fn scripted_session(graphics: &str) {
    let Some(h) = common::harness() else { return };
    let dir = tempfile::tempdir().unwrap();
    let s = run_scripted(&h, dir.path(), graphics);
    check_states(&s, graphics);
    let got = check_model(&s);
    check_toggles(&s);
    check_eyes(&s, dir.path(), got);
}

/// Runs the viewer on [`INPUT`] in `dir`; the layer must have been loaded and said
/// nothing; returns the summary.
fn run_scripted(h: &common::Harness, dir: &std::path::Path, graphics: &str) -> serde_json::Value {
    let glb = dir.join("volumes.glb");
    let meta = GlbMetadata {
        title: "test volumes".into(),
        ..Default::default()
    };
    write_glb(&common::volumes_scene(), &glb, &meta).unwrap();
    let out = h.run(
        dir,
        &common::script(300, INPUT),
        &[
            "volumes.glb",
            "--render-every",
            "100",
            "--eye-size",
            "96x96",
            "--eyes-dir",
            "eyes",
            "--graphics",
            graphics,
        ],
    );
    assert_eq!(out.code, 0, "{}\n{}", out.stderr, out.runtime_log);
    // The layer was loaded and said nothing against us.
    assert!(
        format!("{}{}", out.stdout, out.stderr)
            .contains("succeeded loading layer XR_APILAYER_LUNARG_core_validation"),
        "validation layer not loaded: {}{}",
        out.stdout,
        out.stderr
    );
    out.assert_no_validation_errors();
    out.summary.expect("summary written")
}

/// Session states, in order, ending through STOPPING; frames, graphics and profile.
fn check_states(s: &serde_json::Value, graphics: &str) {
    assert_eq!(
        strings(&s["states"]),
        [
            "IDLE",
            "READY",
            "SYNCHRONIZED",
            "VISIBLE",
            "FOCUSED",
            "VISIBLE",
            "SYNCHRONIZED",
            "STOPPING",
            "IDLE",
            "EXITING"
        ]
    );
    assert_eq!(s["ended_cleanly"], true);
    assert_eq!(s["frames"], 300);
    assert_eq!(s["graphics"], graphics);
    assert_eq!(
        s["profile"],
        "/interaction_profiles/oculus/touch_controller"
    );
}

/// The model transform at the end: the grab, then the two-hand scale; returns it.
fn check_model(s: &serde_json::Value) -> Matrix4<f64> {
    // The grab: M = H1 * H0^-1 * M0 in Z-up stage coordinates, where OpenXR (x, y, z) is
    // (x, -z, y) here and 45 degrees about OpenXR's +Y is 45 degrees about +Z.
    let m0 = matrix(&s["initial_model"]);
    let h0 = Isometry3::translation(0.2, 0.4, 1.0);
    let h1 = Isometry3::from_parts(
        Translation3::new(0.3, 0.4, 1.1),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_4),
    );
    let grabbed = (h1 * h0.inverse()).to_homogeneous() * m0;
    // Then two hands: scale 1.5 about their midpoint, OpenXR (0, 1, -0.4).
    let mid = Vector3::new(0.0, 0.4, 1.0);
    let scale = Matrix4::new_translation(&mid)
        * Matrix4::new_scaling(1.5)
        * Matrix4::new_translation(&-mid);
    let expected = scale * grabbed;
    let got = matrix(&s["final_model"]);
    assert!(
        (got - expected).abs().max() < 1e-5,
        "final model\n{got}\nexpected\n{expected}"
    );
    assert!((got - m0).abs().max() > 0.05, "the grab moved nothing");
    got
}

/// Toggling hid the volumes; the thumbstick stepped to key 1; the panel says so.
fn check_toggles(s: &serde_json::Value) {
    let events = strings(&s["events"]);
    for e in [
        "grab right",
        "released",
        "volumes hidden",
        "key key 1",
        "two-hand grab",
    ] {
        assert!(
            events.iter().any(|x| x.ends_with(e)),
            "{e:?} not in {events:?}"
        );
    }
    assert_eq!(
        s["groups"],
        serde_json::json!([["volumes", false], ["keyposes", true]])
    );
    assert_eq!(
        strings(&s["visible_parts"]),
        ["key 1 primary take 1", "compared key 1 primary take 1"]
    );
    let panel = strings(&s["panel"]);
    assert_eq!(panel[0], "test volumes");
    assert!(panel.contains(&"> volumes: hidden".to_owned()), "{panel:?}");
}

/// Eyes were drawn through mosculp::render; the last left eye matches an offscreen render
/// of the same view (model `got`), and the two eyes differ (stereo).
fn check_eyes(s: &serde_json::Value, dir: &std::path::Path, got: Matrix4<f64>) {
    assert_eq!(s["rendered_frames"], 2);
    let left = image::open(dir.join("eyes/last-left.png"))
        .unwrap()
        .to_rgba8();
    let right = image::open(dir.join("eyes/last-right.png"))
        .unwrap()
        .to_rgba8();
    assert_ne!(left, right);
    let eye: (Vec<f64>, [f64; 4]) = serde_json::from_value(s["last_eyes"][0].clone()).unwrap();
    let pose_m = Matrix4::from_column_slice(&eye.0);
    let pose = Isometry3::from_parts(
        Translation3::new(pose_m[(0, 3)], pose_m[(1, 3)], pose_m[(2, 3)]),
        UnitQuaternion::from_matrix(&pose_m.fixed_view::<3, 3>(0, 0).into_owned()),
    );
    let model: Similarity3<f64> = nalgebra::try_convert(got).expect("a similarity");
    let camera = eye_camera(&EyeView { pose, fov: eye.1 }, &model, 1.0);
    let shown = Scene {
        parts: common::volumes_scene()
            .parts
            .into_iter()
            .filter(|p| strings(&s["visible_parts"]).contains(&p.name))
            .collect(),
    };
    let renderer = Renderer::shared().unwrap();
    let prepared = renderer.prepare(&shown, &Style::default()).unwrap();
    let options = mosculp::render::RenderOptions {
        samples: 1,
        shadow_map_size: 1024,
        ..mosculp::render::RenderOptions::with_size(96, 96)
    };
    // The panel is shown (the default): drawn in the reference too, from its lines and quad.
    let (lines, quad): (Vec<String>, [[f64; 3]; 3]) =
        serde_json::from_value(s["last_panel"].clone()).expect("the panel was drawn");
    assert_eq!(lines[0], "test volumes");
    let texture = renderer.billboard_texture(&mosculp::render::text_image(&lines));
    let quad = PanelQuad {
        centre: quad[0].into(),
        half_right: quad[1].into(),
        half_up: quad[2].into(),
    };
    let billboard = panel_billboard(&quad, &model, &texture);
    let reference: RgbaImage = renderer
        .render_camera_with(&prepared, &camera, &options, &[billboard])
        .unwrap();
    let diff = common::max_channel_difference(&left, &reference);
    assert!(
        diff <= 2,
        "eye picture differs from the offscreen render by {diff}"
    );
}

#[test]
fn runs_without_the_layer_too() {
    let Some(h) = common::harness() else { return };
    let dir = tempfile::tempdir().unwrap();
    write_glb(
        &common::volumes_scene(),
        &dir.path().join("v.glb"),
        &GlbMetadata::default(),
    )
    .unwrap();
    let out = h.run_with(
        dir.path(),
        "frames 40\n",
        &["v.glb", "--render-every", "0"],
        false,
    );
    assert_eq!(out.code, 0, "{}\n{}", out.stderr, out.runtime_log);
    let s = out.summary.expect("summary written");
    assert_eq!(s["frames"], 40);
    assert_eq!(s["ended_cleanly"], true);
}

/// Runs the viewer on [`common::volumes_scene`], written to `dir`, in the environment
/// `setup` gives it.
fn run_on_scene(
    dir: &std::path::Path,
    setup: impl FnOnce(&mut std::process::Command),
) -> std::process::Output {
    let glb = dir.join("s.glb");
    write_glb(&common::volumes_scene(), &glb, &GlbMetadata::default()).unwrap();
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_mosculp-xr"));
    cmd.arg(&glb);
    setup(&mut cmd);
    cmd.output().unwrap()
}

#[test]
fn no_runtime_says_which_variable_and_runtimes() {
    if !common::loader_present() {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let out = run_on_scene(dir.path(), |cmd| {
        cmd.env("XR_RUNTIME_JSON", dir.path().join("missing.json"))
            .env("XDG_CONFIG_DIRS", dir.path())
            .env("XDG_CONFIG_HOME", dir.path())
            .env_remove("XR_ENABLE_API_LAYERS");
    });
    // What is missing and the variable that points to one; the runtimes to install.
    common::assert_clear_error(&out, &["no OpenXR runtime", "XR_RUNTIME_JSON"]);
    common::assert_clear_error(&out, &["Monado", "SteamVR", "Meta"]);
}

#[test]
fn no_loader_says_what_to_install() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("libopenxr_loader.so.1");
    let out = run_on_scene(dir.path(), |cmd| {
        cmd.env("MOSCULP_XR_LOADER", &missing);
    });
    // What is missing, where it was looked for; the package and the variable that fix it.
    common::assert_clear_error(&out, &["OpenXR loader", missing.to_str().unwrap()]);
    common::assert_clear_error(&out, &["libopenxr-loader1", "MOSCULP_XR_LOADER"]);
}

#[test]
fn unreadable_and_empty_scenes_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let garbage = dir.path().join("garbage.glb");
    std::fs::write(&garbage, b"this is not a GLB file").unwrap();
    // A valid GLB with a scene but no meshes.
    let json = br#"{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"empty"}]}"#;
    let mut padded = json.to_vec();
    while padded.len() % 4 != 0 {
        padded.push(b' ');
    }
    let mut glb = Vec::new();
    glb.extend_from_slice(b"glTF");
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&((12 + 8 + padded.len()) as u32).to_le_bytes());
    glb.extend_from_slice(&(padded.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(&padded);
    let empty = dir.path().join("empty.glb");
    std::fs::write(&empty, glb).unwrap();
    for (file, words) in [
        (&garbage, vec!["cannot read the scene", "garbage.glb"]),
        (&empty, vec!["no meshes", "empty.glb"]),
        (
            &dir.path().join("missing.glb"),
            vec!["cannot read the scene", "missing.glb"],
        ),
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_mosculp-xr"))
            .arg(file)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(4), "{err}");
        for w in words {
            assert!(err.contains(w), "{w:?} missing from {err}");
        }
        assert!(!err.contains("panicked"), "{err}");
    }
}
