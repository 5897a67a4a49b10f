//! Stroboscopic motion (paper section 4.3, Figure 6): `n_s` earlier poses drawn behind the
//! pose, the one `j` steps back with opacity `alpha_0^j`.

/// One stroboscopic ghost: an earlier pose and its opacity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ghost {
    /// The ghost's frame.
    pub frame: usize,
    /// Steps back from the pose (1 the nearest).
    pub step: usize,
    /// Opacity, `alpha_0^step`.
    pub alpha: f64,
}

/// The ghosts of the pose at `pose`: frames `pose - j * step` for `j = 1..=n_s` that are at
/// or after `first` (the start of the sequence), nearest first.
pub fn ghosts(pose: usize, first: usize, n_s: usize, step: usize, alpha_0: f64) -> Vec<Ghost> {
    let step = step.max(1);
    (1..=n_s)
        .map_while(|j| {
            let back = j * step;
            (pose >= first + back).then(|| Ghost {
                frame: pose - back,
                step: j,
                alpha: alpha_0.powi(j as i32),
            })
        })
        .collect()
}

/// The step that spreads `n_s` ghosts over the `pose - first` frames before the pose (at
/// least 1 frame).
pub fn spread_step(pose: usize, first: usize, n_s: usize) -> usize {
    (pose.saturating_sub(first) / n_s.max(1)).max(1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exactly_n_s_ghosts_with_alpha_powers() {
        for n_s in [1, 4, 6, 10] {
            let step = spread_step(100, 20, n_s);
            let g = ghosts(100, 20, n_s, step, 0.45);
            assert_eq!(g.len(), n_s);
            for (j, ghost) in g.iter().enumerate() {
                assert_eq!(ghost.step, j + 1);
                assert!((ghost.alpha - 0.45f64.powi(j as i32 + 1)).abs() < 1e-15);
                assert!(ghost.frame >= 20 && ghost.frame < 100);
            }
        }
        // Not enough frames before the pose: only those that fit.
        assert_eq!(ghosts(3, 0, 6, 1, 0.3).len(), 3);
    }
}
