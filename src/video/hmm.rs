//! MoSculp's temporal model of one joint (thesis eq. 3.1): a hidden Markov model whose
//! states at frame `t` are the places the heatmap proposes for the joint (its peaks), whose
//! emission probability is the heatmap's confidence there, and whose transition
//! probability is an isotropic bivariate Gaussian of standard deviation `sigma` pixels
//! around the previous place. The most probable sequence of places is found by Viterbi.

use super::landmarks::Candidate;

/// The smallest emission probability, so that a zero heatmap value is a large finite cost.
const MIN_EMISSION: f64 = 1e-6;

/// The index of the chosen candidate in each frame: the most probable path through
/// `frames` (each frame's candidates; a frame without any keeps index 0 and does not
/// break the path) under Gaussian transitions of standard deviation `sigma_px` pixels.
pub fn viterbi(frames: &[Vec<Candidate>], sigma_px: f64) -> Vec<usize> {
    let emission = |c: &Candidate| -(c.score as f64).max(MIN_EMISSION).ln();
    let inv = 1.0 / (2.0 * sigma_px * sigma_px);
    // cost[k]: the least negative log-probability of a path ending at candidate k
    let mut cost: Vec<f64> = Vec::new();
    let mut prev: Option<&Vec<Candidate>> = None;
    let mut back: Vec<Vec<usize>> = Vec::with_capacity(frames.len());
    for cands in frames {
        if cands.is_empty() {
            back.push(Vec::new());
            continue;
        }
        let mut next = Vec::with_capacity(cands.len());
        let mut from = Vec::with_capacity(cands.len());
        for c in cands {
            let (best, arg) = match prev {
                None => (0.0, 0),
                Some(p) => p
                    .iter()
                    .zip(&cost)
                    .enumerate()
                    .map(|(j, (q, &cq))| {
                        let d2 = (c.x - q.x).powi(2) + (c.y - q.y).powi(2);
                        (cq + d2 * inv, j)
                    })
                    .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a }),
            };
            next.push(best + emission(c));
            from.push(arg);
        }
        cost = next;
        prev = Some(cands);
        back.push(from);
    }
    // trace back from the cheapest end
    let mut path = vec![0; frames.len()];
    let mut k = cost
        .iter()
        .enumerate()
        .fold(
            (0, f64::INFINITY),
            |a, (i, &c)| if c < a.1 { (i, c) } else { a },
        )
        .0;
    for t in (0..frames.len()).rev() {
        if back[t].is_empty() {
            continue;
        }
        path[t] = k;
        k = back[t][k];
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(x: f64, y: f64, score: f32) -> Candidate {
        Candidate { x, y, score }
    }

    #[test]
    fn a_strong_outlier_in_one_frame_loses_to_the_smooth_path() {
        // a joint moving right 2 px a frame; at frame 2 the heatmap prefers a peak 40 px
        // away (the other hand), the true place a close second
        let frames = vec![
            vec![c(0.0, 0.0, 0.9)],
            vec![c(2.0, 0.0, 0.9), c(40.0, 0.0, 0.3)],
            vec![c(44.0, 0.0, 0.95), c(4.0, 0.0, 0.6)],
            vec![],
            vec![c(8.0, 0.0, 0.9)],
        ];
        assert_eq!(viterbi(&frames, 3.0), vec![0, 0, 1, 0, 0]);
    }

    #[test]
    fn the_emission_decides_when_transitions_tie() {
        // the single-frame choice between two places equally far from both neighbours
        let frames = vec![
            vec![c(0.0, 0.0, 0.9)],
            vec![c(0.0, 5.0, 0.2), c(0.0, -5.0, 0.8)],
            vec![c(0.0, 0.0, 0.9)],
        ];
        assert_eq!(viterbi(&frames, 3.0), vec![0, 1, 0]);
        assert!(viterbi(&[], 3.0).is_empty());
    }

    /// The Viterbi path is the cheapest of all paths (brute force on a small random case).
    #[test]
    fn matches_brute_force() {
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as f64 / (1u64 << 31) as f64
        };
        let frames: Vec<Vec<Candidate>> = (0..5)
            .map(|_| {
                (0..3)
                    .map(|_| c(rnd() * 20.0, rnd() * 20.0, rnd() as f32))
                    .collect()
            })
            .collect();
        let sigma = 4.0;
        let cost = |path: &[usize]| {
            let mut total = 0.0;
            for t in 0..path.len() {
                let a = &frames[t][path[t]];
                total -= (a.score as f64).max(MIN_EMISSION).ln();
                if t > 0 {
                    let b = &frames[t - 1][path[t - 1]];
                    total += ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)) / (2.0 * sigma * sigma);
                }
            }
            total
        };
        let mut best = (f64::INFINITY, vec![]);
        for code in 0..3usize.pow(5) {
            let path: Vec<usize> = (0..5).map(|t| code / 3usize.pow(t) % 3).collect();
            let v = cost(&path);
            if v < best.0 {
                best = (v, path);
            }
        }
        assert_eq!(viterbi(&frames, sigma), best.1);
    }
}
