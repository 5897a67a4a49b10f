//! Left/right repair: the most common keypoint error is a person's left and right joints
//! swapped for a run of frames, which a per-joint smoothness prior cannot undo. Each frame
//! gets a binary state (as detected, or left and right swapped); a two-state Viterbi finds
//! the sequence whose frame-to-frame motion is least, MoSculp's sparse user labels (at
//! these frames the detection is swapped / correct) fixing the state where given, so that
//! they propagate through the runs between them (thesis 3.1.1).

use super::joints::mirror_joint;

/// A user's word on one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlipLabel {
    /// The frame's detection has left and right correct.
    Correct,
    /// The frame's detection has left and right swapped.
    Swapped,
}

/// The cost of swapping a frame without evidence, in units of the motion cost: swaps
/// need more than noise to happen.
const SWAP_PRIOR: f64 = 0.5;

/// Which frames to swap: `frames[t]` are frame `t`'s joints (pixels, in the joint order of
/// [`super::joints`]; frames without a person are `None` and keep their state from the
/// neighbours), `labels` the user's labels by frame; motion is measured in units of
/// `scale_px` (a body size, e.g. the torso's).
pub fn flips(
    frames: &[Option<Vec<[f64; 2]>>],
    labels: &[(usize, FlipLabel)],
    scale_px: f64,
) -> Vec<bool> {
    let n = frames.len();
    let mut forced = vec![None; n];
    for &(t, label) in labels {
        if t < n {
            forced[t] = Some(label == FlipLabel::Swapped);
        }
    }
    let inv = 1.0 / (scale_px * scale_px).max(f64::MIN_POSITIVE);
    let motion = |a: &[[f64; 2]], sa: bool, b: &[[f64; 2]], sb: bool| -> f64 {
        (0..a.len().min(b.len()))
            .map(|j| {
                let pa = a[if sa { mirror_joint(j) } else { j }];
                let pb = b[if sb { mirror_joint(j) } else { j }];
                (pa[0] - pb[0]).powi(2) + (pa[1] - pb[1]).powi(2)
            })
            .sum::<f64>()
            * inv
    };
    let unary = |t: usize, s: bool| match forced[t] {
        Some(f) if f != s => f64::INFINITY,
        _ => {
            if s {
                SWAP_PRIOR
            } else {
                0.0
            }
        }
    };
    let mut cost = [0.0f64; 2];
    let mut last: Option<usize> = None;
    let mut back = vec![[0usize; 2]; n];
    for t in 0..n {
        let Some(cur) = &frames[t] else {
            // a frame without a person keeps the state of the path through it (a label
            // there has nothing to say)
            back[t] = [0, 1];
            continue;
        };
        let mut next = [0.0; 2];
        for s in 0..2 {
            let (best, arg) = match last.and_then(|l| frames[l].as_ref()) {
                None => (cost[s], s),
                Some(prev) => {
                    let c0 = cost[0] + motion(prev, false, cur, s == 1);
                    let c1 = cost[1] + motion(prev, true, cur, s == 1);
                    if c0 <= c1 {
                        (c0, 0)
                    } else {
                        (c1, 1)
                    }
                }
            };
            next[s] = best + unary(t, s == 1);
            back[t][s] = arg;
        }
        cost = next;
        last = Some(t);
    }
    let mut state = usize::from(cost[1] < cost[0]);
    let mut out = vec![false; n];
    for t in (0..n).rev() {
        out[t] = state == 1;
        state = back[t][state];
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::video::joints::JOINT_COUNT;

    /// A body walking right: left joints 20 px above their right twins, all moving 3 px a
    /// frame.
    fn walk(n: usize) -> Vec<[[f64; 2]; JOINT_COUNT]> {
        (0..n)
            .map(|t| {
                std::array::from_fn(|j| {
                    let side = match mirror_joint(j) {
                        m if m == j => 0.0,
                        m if m > j => -10.0,
                        _ => 10.0,
                    };
                    [3.0 * t as f64 + j as f64, 100.0 + side + 5.0 * j as f64]
                })
            })
            .collect()
    }

    fn swapped(p: &[[f64; 2]; JOINT_COUNT]) -> Vec<[f64; 2]> {
        (0..JOINT_COUNT).map(|j| p[mirror_joint(j)]).collect()
    }

    #[test]
    fn a_swapped_run_inside_the_clip_is_found_without_labels() {
        let truth = walk(40);
        let frames: Vec<_> = truth
            .iter()
            .enumerate()
            .map(|(t, p)| {
                Some(if (10..20).contains(&t) || t == 30 {
                    swapped(p)
                } else {
                    p.to_vec()
                })
            })
            .collect();
        let f = flips(&frames, &[], 40.0);
        let expected: Vec<bool> = (0..40).map(|t| (10..20).contains(&t) || t == 30).collect();
        assert_eq!(f, expected);
    }

    #[test]
    fn labels_settle_a_run_that_touches_the_start() {
        // frames 0..15 swapped: from motion alone, either half may be the swapped one
        let truth = walk(50);
        let mut frames: Vec<_> = truth
            .iter()
            .enumerate()
            .map(|(t, p)| Some(if t < 15 { swapped(p) } else { p.to_vec() }))
            .collect();
        frames[22] = None; // a frame without a person
                           // one label (2 % of 50 frames): frame 5 is swapped
        let f = flips(&frames, &[(5, FlipLabel::Swapped)], 40.0);
        assert_eq!(f, (0..50).map(|t| t < 15).collect::<Vec<_>>());
        // the opposite label makes the other half the swapped one
        let g = flips(&frames, &[(40, FlipLabel::Swapped)], 40.0);
        assert_eq!(g, (0..50).map(|t| t >= 15).collect::<Vec<_>>());
    }
}
