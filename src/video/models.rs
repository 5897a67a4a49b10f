//! The two BlazePose networks (person detector, full landmark model) as ONNX models run by
//! ONNX Runtime, loaded at run time from the folder `.ci/install-video.sh` fills: the
//! converted `pose_detection.onnx` and `pose_landmark_full.onnx` and `libonnxruntime.so`.

use std::path::{Path, PathBuf};

use ort::session::Session;
use ort::value::Tensor;

use super::anchors::DETECTOR_SIZE;
use super::error::VideoError;
use super::landmarks::LANDMARK_SIZE;

/// The person detector's file name in the models folder.
pub const DETECTOR_FILE: &str = "pose_detection.onnx";
/// The landmark model's file name in the models folder.
pub const LANDMARK_FILE: &str = "pose_landmark_full.onnx";
/// ONNX Runtime's shared library in the models folder (`ORT_DYLIB_PATH` overrides it).
pub const RUNTIME_FILE: &str = "libonnxruntime.so";

/// The models folder when none is given: `$MOSCULP_VIDEO_MODELS`, else the one the set-up
/// script fills in the source tree this program was built from.
pub fn default_models_dir() -> PathBuf {
    std::env::var_os("MOSCULP_VIDEO_MODELS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/reference/video/models"
            ))
        })
}

/// The outputs of one landmark model run, flattened row-major.
#[derive(Debug, Clone)]
pub struct LandmarkOutputs {
    /// 39 landmarks x (x, y, z, visibility, presence), crop pixels and logits.
    pub landmarks: Vec<f32>,
    /// Probability that a person is in the crop.
    pub flag: f32,
    /// 64 x 64 x 39 heatmap logits.
    pub heatmap: Vec<f32>,
}

/// The loaded networks.
pub struct PoseModels {
    detector: Session,
    landmarker: Session,
    dir: PathBuf,
}

impl std::fmt::Debug for PoseModels {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PoseModels")
            .field("dir", &self.dir)
            .finish()
    }
}

fn model_error(path: &Path, e: impl std::fmt::Display) -> VideoError {
    VideoError::Model {
        path: path.to_path_buf(),
        reason: e.to_string(),
    }
}

fn session(path: &Path, threads: usize) -> Result<Session, VideoError> {
    if !path.is_file() {
        return Err(model_error(
            path,
            "missing (run `bash .ci/install-video.sh`, or name the folder with --models or \
             MOSCULP_VIDEO_MODELS)",
        ));
    }
    Session::builder()
        .and_then(|b| b.with_intra_threads(threads.max(1)))
        .and_then(|b| b.with_intra_op_spinning(false))
        .and_then(|b| b.commit_from_file(path))
        .map_err(|e| model_error(path, e))
}

impl PoseModels {
    /// Loads ONNX Runtime (once per process) and both models from `dir`, each run on
    /// `threads` threads.
    ///
    /// # Errors
    /// [`VideoError::Model`] naming the missing or unloadable file.
    pub fn load(dir: &Path, threads: usize) -> Result<PoseModels, VideoError> {
        let runtime = std::env::var_os("ORT_DYLIB_PATH")
            .map(PathBuf::from)
            .unwrap_or_else(|| dir.join(RUNTIME_FILE));
        if !runtime.is_file() {
            return Err(model_error(
                &runtime,
                "ONNX Runtime's shared library is missing (run `bash .ci/install-video.sh`)",
            ));
        }
        ort::init_from(runtime.display().to_string())
            .with_name("mosculp")
            .commit()
            .map_err(|e| model_error(&runtime, e))?;
        Ok(PoseModels {
            detector: session(&dir.join(DETECTOR_FILE), threads)?,
            landmarker: session(&dir.join(LANDMARK_FILE), threads)?,
            dir: dir.to_path_buf(),
        })
    }

    /// Runs one network on an NHWC `input` of side `size`, returning every output by name.
    fn run(
        session: &mut Session,
        path: PathBuf,
        size: usize,
        input: Vec<f32>,
    ) -> Result<Vec<(String, Vec<f32>)>, VideoError> {
        let tensor = Tensor::from_array(([1usize, size, size, 3], input))
            .map_err(|e| model_error(&path, e))?;
        let outputs = session
            .run(ort::inputs!["input_1" => tensor])
            .map_err(|e| model_error(&path, e))?;
        let mut named = Vec::new();
        for (name, value) in outputs.iter() {
            let (_, data) = value
                .try_extract_tensor::<f32>()
                .map_err(|e| model_error(&path, e))?;
            named.push((name.to_string(), data.to_vec()));
        }
        Ok(named)
    }

    /// Runs the person detector on a 224 x 224 RGB input in `[-1, 1]`, giving every output
    /// by name (`Identity`: boxes, `Identity_1`: score logits).
    ///
    /// # Errors
    /// [`VideoError::Model`] when ONNX Runtime fails.
    pub fn detector_outputs(
        &mut self,
        input: Vec<f32>,
    ) -> Result<Vec<(String, Vec<f32>)>, VideoError> {
        Self::run(
            &mut self.detector,
            self.dir.join(DETECTOR_FILE),
            DETECTOR_SIZE,
            input,
        )
    }

    /// Runs the landmark model on a 256 x 256 RGB input in `[0, 1]`, giving every output by
    /// name (`Identity`: landmarks, `Identity_1`: pose flag, `Identity_2`: segmentation,
    /// `Identity_3`: heatmap, `Identity_4`: world landmarks).
    ///
    /// # Errors
    /// [`VideoError::Model`] when ONNX Runtime fails.
    pub fn landmark_outputs(
        &mut self,
        input: Vec<f32>,
    ) -> Result<Vec<(String, Vec<f32>)>, VideoError> {
        Self::run(
            &mut self.landmarker,
            self.dir.join(LANDMARK_FILE),
            LANDMARK_SIZE,
            input,
        )
    }

    /// The detector's boxes (anchors x 12) and score logits (anchors).
    ///
    /// # Errors
    /// [`VideoError::Model`] when ONNX Runtime fails or an output is missing.
    pub fn detect(&mut self, input: Vec<f32>) -> Result<(Vec<f32>, Vec<f32>), VideoError> {
        let mut out = self.detector_outputs(input)?;
        let path = self.dir.join(DETECTOR_FILE);
        let boxes = take(&mut out, "Identity", &path)?;
        let scores = take(&mut out, "Identity_1", &path)?;
        Ok((boxes, scores))
    }

    /// The landmark model's landmarks, pose flag and heatmap.
    ///
    /// # Errors
    /// [`VideoError::Model`] when ONNX Runtime fails or an output is missing.
    pub fn landmarks(&mut self, input: Vec<f32>) -> Result<LandmarkOutputs, VideoError> {
        let mut out = self.landmark_outputs(input)?;
        let path = self.dir.join(LANDMARK_FILE);
        Ok(LandmarkOutputs {
            landmarks: take(&mut out, "Identity", &path)?,
            flag: take(&mut out, "Identity_1", &path)?
                .first()
                .copied()
                .unwrap_or(0.0),
            heatmap: take(&mut out, "Identity_3", &path)?,
        })
    }
}

fn take(out: &mut [(String, Vec<f32>)], name: &str, path: &Path) -> Result<Vec<f32>, VideoError> {
    out.iter_mut()
        .find(|(n, _)| n == name)
        .map(|(_, v)| std::mem::take(v))
        .ok_or_else(|| model_error(path, format!("the model has no output {name}")))
}
