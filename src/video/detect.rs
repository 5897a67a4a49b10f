//! BlazePose's person detector, decoded as MediaPipe's `TensorsToDetectionsCalculator` and
//! `NonMaxSuppressionCalculator` do for pose detection: boxes and four keypoints relative to
//! the anchors, sigmoid scores, weighted non-maximum suppression.

use super::anchors::{pose_anchors, Anchor, DETECTOR_SIZE};
use super::roi::Roi;

/// Values per anchor in the detector's first output: box centre, size, 4 keypoints.
pub const DETECTOR_COORDS: usize = 12;
/// The lowest score a detection is kept with (MediaPipe's `min_score_thresh`).
pub const MIN_DETECTION_SCORE: f32 = 0.5;
/// Boxes overlapping more than this (intersection over union) are one person.
const NMS_IOU: f32 = 0.3;

/// One detected person, in image pixels.
#[derive(Debug, Clone, PartialEq)]
pub struct Detection {
    /// Probability that this is a person, `[0, 1]`.
    pub score: f32,
    /// The face-centred box's corners `[xmin, ymin, xmax, ymax]` (pixels).
    pub bbox: [f64; 4],
    /// The keypoints: middle of the hips, a point on the full-body circle, middle of the
    /// shoulders, a point on the upper-body circle (pixels).
    pub keypoints: [[f64; 2]; 4],
}

impl Detection {
    /// The region the landmark model looks at for this person (aligned hips to full-body
    /// point, MediaPipe's `pose_detection_to_roi`).
    pub fn roi(&self) -> Roi {
        Roi::from_alignment(self.keypoints[0], self.keypoints[1])
    }

    /// The box's area, square pixels.
    pub fn area(&self) -> f64 {
        (self.bbox[2] - self.bbox[0]).max(0.0) * (self.bbox[3] - self.bbox[1]).max(0.0)
    }
}

/// Decodes the detector's two outputs (`boxes`: anchors x 12, `scores`: anchors, raw
/// logits) for a frame seen through `letterbox`, into people sorted by score.
pub fn decode_detections(boxes: &[f32], scores: &[f32], letterbox: &Roi) -> Vec<Detection> {
    let anchors = pose_anchors();
    let mut found: Vec<(f32, [f32; DETECTOR_COORDS])> = Vec::new();
    for (k, anchor) in anchors.iter().enumerate() {
        let (Some(&logit), Some(raw)) = (
            scores.get(k),
            boxes.get(k * DETECTOR_COORDS..(k + 1) * DETECTOR_COORDS),
        ) else {
            break;
        };
        let score = 1.0 / (1.0 + (-logit.clamp(-100.0, 100.0)).exp());
        if score >= MIN_DETECTION_SCORE {
            found.push((score, decode_box(raw, anchor)));
        }
    }
    weighted_nms(found)
        .into_iter()
        .map(|(score, b)| {
            let px = |x: f32, y: f32| letterbox.to_image(x as f64, y as f64);
            let lo = px(b[0] - b[2] / 2.0, b[1] - b[3] / 2.0);
            let hi = px(b[0] + b[2] / 2.0, b[1] + b[3] / 2.0);
            Detection {
                score,
                bbox: [lo[0], lo[1], hi[0], hi[1]],
                keypoints: std::array::from_fn(|i| px(b[4 + 2 * i], b[5 + 2 * i])),
            }
        })
        .collect()
}

/// An anchor's raw values as normalised detector coordinates: box centre x, y, width,
/// height, then the keypoints' x, y.
fn decode_box(raw: &[f32], anchor: &Anchor) -> [f32; DETECTOR_COORDS] {
    let n = DETECTOR_SIZE as f32;
    std::array::from_fn(|i| match i {
        0 | 4 | 6 | 8 | 10 => raw[i] / n + anchor.x,
        1 | 5 | 7 | 9 | 11 => raw[i] / n + anchor.y,
        _ => raw[i] / n,
    })
}

fn iou(a: &[f32; DETECTOR_COORDS], b: &[f32; DETECTOR_COORDS]) -> f32 {
    let lo = |c: f32, s: f32| c - s / 2.0;
    let hi = |c: f32, s: f32| c + s / 2.0;
    let w = (hi(a[0], a[2]).min(hi(b[0], b[2])) - lo(a[0], a[2]).max(lo(b[0], b[2]))).max(0.0);
    let h = (hi(a[1], a[3]).min(hi(b[1], b[3])) - lo(a[1], a[3]).max(lo(b[1], b[3]))).max(0.0);
    let inter = w * h;
    let union = a[2] * a[3] + b[2] * b[3] - inter;
    if union > 0.0 {
        inter / union
    } else {
        0.0
    }
}

/// MediaPipe's weighted non-maximum suppression: the best remaining box takes all boxes
/// overlapping it by more than [`NMS_IOU`] and becomes their score-weighted mean (its own
/// score kept).
fn weighted_nms(
    mut found: Vec<(f32, [f32; DETECTOR_COORDS])>,
) -> Vec<(f32, [f32; DETECTOR_COORDS])> {
    found.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut kept = Vec::new();
    while let Some(&(top_score, top)) = found.first() {
        let (group, rest): (Vec<_>, Vec<_>) =
            found.into_iter().partition(|(_, b)| iou(&top, b) > NMS_IOU);
        let total: f32 = group.iter().map(|(s, _)| s).sum();
        let mean = std::array::from_fn(|i| {
            group.iter().map(|(s, b)| s * b[i]).sum::<f32>() / total.max(f32::MIN_POSITIVE)
        });
        kept.push((top_score, if group.is_empty() { top } else { mean }));
        found = rest;
    }
    kept
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Raw outputs with one confident box at anchor `k`, offsets in detector pixels.
    fn outputs(hits: &[(usize, [f32; DETECTOR_COORDS], f32)]) -> (Vec<f32>, Vec<f32>) {
        let mut boxes = vec![0.0; 2254 * DETECTOR_COORDS];
        let mut scores = vec![-20.0; 2254];
        for &(k, raw, logit) in hits {
            boxes[k * DETECTOR_COORDS..(k + 1) * DETECTOR_COORDS].copy_from_slice(&raw);
            scores[k] = logit;
        }
        (boxes, scores)
    }

    #[test]
    fn one_box_decodes_to_image_pixels() {
        // anchor 0 is at (4, 4) detector pixels; the box is 40 x 60, its keypoints below it
        let raw: [f32; DETECTOR_COORDS] = [
            10.0, 20.0, 40.0, 60.0, 10.0, 40.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ];
        let (b, s) = outputs(&[(0, raw, 3.0)]);
        // a 448 x 224 frame: the letterbox scales by 2 and pads 112 rows above
        let d = decode_detections(&b, &s, &Roi::letterbox(448, 224));
        assert_eq!(d.len(), 1);
        assert!((d[0].score - 1.0 / (1.0 + (-3.0f32).exp())).abs() < 1e-6);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-3;
        // centre (14, 24) detector px = (28, 48 - 112) image px
        assert!(close(d[0].bbox[0], 28.0 - 40.0) && close(d[0].bbox[2], 28.0 + 40.0));
        assert!(close(d[0].bbox[1], -64.0 - 60.0) && close(d[0].bbox[3], -64.0 + 60.0));
        assert!(close(d[0].keypoints[0][0], 28.0) && close(d[0].keypoints[0][1], 88.0 - 112.0));
        let roi = d[0].roi();
        assert!(close(roi.size, 2.0 * 80.0 * 1.25) && roi.rotation.abs() < 1e-9);
    }

    #[test]
    fn overlapping_boxes_merge_and_apart_ones_stay() {
        let raw = |dx: f32| {
            let mut r = [0.0f32; DETECTOR_COORDS];
            r[0] = dx;
            r[2] = 30.0;
            r[3] = 30.0;
            r
        };
        // anchors 0 and 1 share a centre; anchor 1567 is at the far corner
        let (b, s) = outputs(&[
            (0, raw(0.0), 4.0),
            (1, raw(2.0), 2.0),
            (1567, raw(0.0), 1.0),
        ]);
        let d = decode_detections(&b, &s, &Roi::letterbox(224, 224));
        assert_eq!(d.len(), 2);
        assert!(d[0].score > d[1].score);
        // the merged box lies between its two members, nearer the stronger one
        let cx = (d[0].bbox[0] + d[0].bbox[2]) / 2.0;
        assert!(cx > 4.0 && cx < 5.0, "{cx}");
    }

    #[test]
    fn nothing_above_threshold_is_no_person() {
        let (b, s) = outputs(&[]);
        assert!(decode_detections(&b, &s, &Roi::letterbox(64, 64)).is_empty());
        // truncated outputs are not a panic
        assert!(decode_detections(&b[..10], &s, &Roi::letterbox(64, 64)).is_empty());
    }
}
