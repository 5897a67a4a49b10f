//! The ONNX conversion of MediaPipe's BlazePose models against the originals: the golden
//! outputs in `reference/video/golden.json` were computed by `reference/video/golden.py`
//! with the .tflite models in their reference runtime (ai-edge-litert, built-in kernels);
//! here the ONNX models run through ONNX Runtime (the `ort` crate, as `mosculp track` runs
//! them) on the same formula input and must agree within 1e-3 (relative to the value where
//! it exceeds 1: the detector's box offsets and the segmentation logits are in the hundreds
//! of pixels / units).
//!
//! Needs `bash .ci/install-video.sh` (skipped without it, failed under
//! `MOSCULP_REQUIRE_CLIENTS=1`).
#![cfg(feature = "video")]

#[path = "common/skipping.rs"]
mod skipping;

use mosculp::video::{default_models_dir, PoseModels};

/// golden.py's input: t(y, x, c) in float64, then float32; `2 t - 1` for the detector.
fn pattern(size: usize, signed: bool) -> Vec<f32> {
    let mut v = Vec::with_capacity(size * size * 3);
    for y in 0..size {
        for x in 0..size {
            for c in 0..3 {
                let (xf, yf, cf) = (x as f64, y as f64, c as f64);
                let t = 0.5
                    + 0.45
                        * (0.11 * xf + 0.07 * (cf + 1.0) * yf + 1.3 * cf).sin()
                        * (0.05 * yf - 0.03 * xf).cos();
                v.push(if signed { 2.0 * t - 1.0 } else { t } as f32);
            }
        }
    }
    v
}

#[test]
fn onnx_models_match_the_tflite_golden_outputs() {
    let dir = default_models_dir();
    if !dir.join("libonnxruntime.so").exists() {
        skipping::skip_or_fail(
            &format!("{}: no converted pose models", dir.display()),
            "run `bash .ci/install-video.sh`; ",
        );
        return;
    }
    let golden: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/reference/video/golden.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let mut models = PoseModels::load(&dir, 2).unwrap();
    for name in ["pose_detection", "pose_landmark_full"] {
        let g = &golden["models"][name];
        let size = g["input"][1].as_u64().unwrap() as usize;
        let signed = g["signed"].as_bool().unwrap();
        let input = pattern(size, signed);
        let outputs = if name == "pose_detection" {
            models.detector_outputs(input).unwrap()
        } else {
            models.landmark_outputs(input).unwrap()
        };
        let expected = g["outputs"].as_object().unwrap();
        assert_eq!(outputs.len(), expected.len(), "{name}: outputs");
        for (out, values) in &outputs {
            let e = &expected[out.as_str()];
            let n: u64 = e["shape"]
                .as_array()
                .unwrap()
                .iter()
                .map(|d| d.as_u64().unwrap())
                .product();
            assert_eq!(values.len() as u64, n, "{name} {out}: size");
            let stride = e["stride"].as_u64().unwrap() as usize;
            let reference = e["values"].as_array().unwrap();
            assert_eq!(
                reference.len(),
                values.len().div_ceil(stride),
                "{name} {out}: samples"
            );
            let mut worst = 0.0f64;
            for (k, r) in reference.iter().enumerate() {
                let (a, r) = (values[k * stride] as f64, r.as_f64().unwrap());
                let err = (a - r).abs() / r.abs().max(1.0);
                worst = worst.max(err);
                assert!(
                    err <= 1e-3,
                    "{name} {out}[{}]: ONNX {a}, TFLite {r}",
                    k * stride
                );
            }
            eprintln!("{name} {out}: worst relative difference {worst:.2e}");
        }
    }
}
