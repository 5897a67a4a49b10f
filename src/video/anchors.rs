//! The SSD anchors of BlazePose's person detector: MediaPipe's `SsdAnchorsCalculator` with
//! the pose detection options (224 x 224 input, strides 8, 16, 32, 32, 32, fixed-size
//! anchors), 2254 of them, each the centre of one of the detector's boxes.

/// The detector's square input, pixels.
pub const DETECTOR_SIZE: usize = 224;

/// An anchor centre in the detector's input, normalised to `[0, 1]` (x right, y down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    /// Centre, x.
    pub x: f32,
    /// Centre, y.
    pub y: f32,
}

/// The anchors in the detector's output order: layer by layer (layers of one stride
/// together), then row, column and the anchors of one cell.
pub fn pose_anchors() -> Vec<Anchor> {
    const STRIDES: [usize; 5] = [8, 16, 32, 32, 32];
    let mut anchors = Vec::with_capacity(2254);
    let mut layer = 0;
    while layer < STRIDES.len() {
        // each layer of this stride gives two anchors per cell: aspect ratio 1 and the
        // interpolated scale (sizes do not matter: the anchors are fixed-size)
        let mut last = layer;
        while last < STRIDES.len() && STRIDES[last] == STRIDES[layer] {
            last += 1;
        }
        let per_cell = 2 * (last - layer);
        let cells = DETECTOR_SIZE.div_ceil(STRIDES[layer]);
        for y in 0..cells {
            for x in 0..cells {
                let anchor = Anchor {
                    x: (x as f32 + 0.5) / cells as f32,
                    y: (y as f32 + 0.5) / cells as f32,
                };
                anchors.extend(std::iter::repeat_n(anchor, per_cell));
            }
        }
        layer = last;
    }
    anchors
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn as_many_anchors_as_detector_boxes() {
        let a = pose_anchors();
        // 28 x 28 x 2 + 14 x 14 x 2 + 7 x 7 x 6 (the detector's output is 1 x 2254 x 12)
        assert_eq!(a.len(), 2254);
        assert_eq!(
            a[0],
            Anchor {
                x: 0.5 / 28.0,
                y: 0.5 / 28.0
            }
        );
        assert_eq!(a[1], a[0]);
        assert_eq!(
            a[1568],
            Anchor {
                x: 0.5 / 14.0,
                y: 0.5 / 14.0
            }
        );
        let last = a[2253];
        assert!((last.x - 6.5 / 7.0).abs() < 1e-6 && (last.y - 6.5 / 7.0).abs() < 1e-6);
    }
}
