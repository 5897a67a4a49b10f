//! Keypose selection at one key timing (Oshita et al., eqs. 1 and 3), from the matrix of pose
//! distances between the takes' poses at that key.
//!
//! - **Primary**: the pose with the least summed distance to all others (eq. 1); the lowest
//!   index on ties.
//! - **Secondary**: the `m` other poses `S` maximising
//!   `score(S) = sum_{i in S} D(i, primary) + sum_{i < j in S} D(i, j)` (eq. 3).
//!   While the number of candidate sets `C(n - 1, m)` is at most the brute-force bound
//!   ([`DEFAULT_BRUTE_FORCE_LIMIT`] unless given), every set is scored, in lexicographic
//!   order, and the first best kept: the result is exact. Above the bound a greedy start
//!   (add the pose with the largest gain, one at a time) is refined by best-improvement
//!   single swaps until none improves the score: a local optimum, at least as good as greedy,
//!   flagged `exact: false`.
//! - With fewer than `m + 1` poses every other pose is secondary.

use serde::Serialize;

/// Default bound on the number of candidate sets scored exhaustively: 1,000,000 (about
/// 10 ms for `m = 2`). `C(n - 1, 2)` stays below it up to `n = 1415` takes, `C(n - 1, 3)` up
/// to `n = 183`.
pub const DEFAULT_BRUTE_FORCE_LIMIT: u64 = 1_000_000;

/// The keyposes chosen at one key timing.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KeyposeChoice {
    /// Take index of the primary keypose.
    pub primary: usize,
    /// Take indices of the secondary keyposes, increasing.
    pub secondary: Vec<usize>,
    /// The eq. 3 score of `secondary` (metres).
    pub score: f64,
    /// Whether `secondary` came from the exhaustive search (true) or the approximation.
    pub exact: bool,
}

/// Eq. 1: index minimising the row sum of `d`, lowest on ties. `None` for an empty matrix.
pub fn primary_keypose(d: &[Vec<f64>]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, row) in d.iter().enumerate() {
        let s: f64 = row.iter().sum();
        if best.is_none_or(|(_, b)| s < b) {
            best = Some((i, s));
        }
    }
    best.map(|(i, _)| i)
}

/// Eq. 3 score of a secondary set.
pub fn secondary_score(d: &[Vec<f64>], primary: usize, set: &[usize]) -> f64 {
    let mut s = 0.0;
    for (a, &i) in set.iter().enumerate() {
        s += d[i][primary];
        for &j in &set[a + 1..] {
            s += d[i][j];
        }
    }
    s
}

/// `C(n, k)`, or `None` above `u64::MAX`.
fn binomial(n: u64, k: u64) -> Option<u64> {
    let k = k.min(n.saturating_sub(k));
    let mut c: u64 = 1;
    for i in 0..k {
        c = c.checked_mul(n - i)? / (i + 1);
    }
    Some(c)
}

/// Selects the primary and `m` secondary keyposes from a symmetric distance matrix (see the
/// [module docs](self)); `limit` bounds the exhaustive search. `None` for an empty matrix.
pub fn select_keyposes(d: &[Vec<f64>], m: usize, limit: u64) -> Option<KeyposeChoice> {
    let primary = primary_keypose(d)?;
    let cands: Vec<usize> = (0..d.len()).filter(|&i| i != primary).collect();
    let m = m.min(cands.len());
    if m == 0 {
        return Some(KeyposeChoice {
            primary,
            secondary: Vec::new(),
            score: 0.0,
            exact: true,
        });
    }
    let exhaustive = binomial(cands.len() as u64, m as u64).is_some_and(|c| c <= limit);
    let (secondary, exact) = if exhaustive {
        (brute_force(d, primary, &cands, m), true)
    } else {
        (greedy_swap(d, primary, &cands, m), false)
    };
    let mut secondary = secondary;
    secondary.sort_unstable();
    let score = secondary_score(d, primary, &secondary);
    Some(KeyposeChoice {
        primary,
        secondary,
        score,
        exact,
    })
}

/// Every `m`-subset of `cands` in lexicographic order; the first of the best.
fn brute_force(d: &[Vec<f64>], primary: usize, cands: &[usize], m: usize) -> Vec<usize> {
    let n = cands.len();
    let mut idx: Vec<usize> = (0..m).collect();
    let mut set: Vec<usize> = idx.iter().map(|&i| cands[i]).collect();
    let mut best = set.clone();
    let mut top = secondary_score(d, primary, &set);
    loop {
        // Next combination.
        let Some(pos) = (0..m).rev().find(|&p| idx[p] < n - m + p) else {
            return best;
        };
        idx[pos] += 1;
        for p in pos + 1..m {
            idx[p] = idx[p - 1] + 1;
        }
        for (s, &i) in set.iter_mut().zip(&idx) {
            *s = cands[i];
        }
        let v = secondary_score(d, primary, &set);
        if v > top {
            top = v;
            best.clone_from(&set);
        }
    }
}

/// Greedy construction, then best-improvement single swaps until no swap gains.
fn greedy_swap(d: &[Vec<f64>], primary: usize, cands: &[usize], m: usize) -> Vec<usize> {
    let gain = |set: &[usize], c: usize| d[c][primary] + set.iter().map(|&s| d[c][s]).sum::<f64>();
    let mut set: Vec<usize> = Vec::with_capacity(m);
    while set.len() < m {
        let mut best: Option<(usize, f64)> = None;
        for &c in cands {
            if set.contains(&c) {
                continue;
            }
            let g = gain(&set, c);
            if best.is_none_or(|(_, b)| g > b) {
                best = Some((c, g));
            }
        }
        match best {
            Some((c, _)) => set.push(c),
            None => break,
        }
    }
    // Each accepted swap raises the score by a positive amount, so this terminates; the
    // pass cap only guards against rounding loops.
    for _ in 0..10_000 {
        let base = secondary_score(d, primary, &set);
        let mut best: Option<(usize, usize, f64)> = None;
        for a in 0..set.len() {
            for &c in cands {
                if set.contains(&c) {
                    continue;
                }
                let mut trial = set.clone();
                trial[a] = c;
                let v = secondary_score(d, primary, &trial);
                if v > base + 1e-12 * base.abs().max(1.0) && best.is_none_or(|(_, _, b)| v > b) {
                    best = Some((a, c, v));
                }
            }
        }
        match best {
            Some((a, c, _)) => set[a] = c,
            None => break,
        }
    }
    set
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points on a line: distances are |x_i - x_j|.
    fn line(xs: &[f64]) -> Vec<Vec<f64>> {
        xs.iter()
            .map(|a| xs.iter().map(|b| (a - b).abs()).collect())
            .collect()
    }

    #[test]
    fn primary_is_the_median_and_secondaries_the_ends() {
        let d = line(&[0.0, 1.0, 2.0, 2.5, 10.0]);
        let c = select_keyposes(&d, 2, DEFAULT_BRUTE_FORCE_LIMIT).unwrap();
        assert_eq!(c.primary, 2);
        assert_eq!(c.secondary, vec![0, 4]);
        // |0-2| + |10-2| + |0-10|
        assert!((c.score - 20.0).abs() < 1e-12);
        assert!(c.exact);
    }

    #[test]
    fn approximation_matches_on_an_easy_case_and_is_flagged() {
        let d = line(&[0.0, 1.0, 2.0, 2.5, 10.0, -3.0]);
        let exact = select_keyposes(&d, 2, DEFAULT_BRUTE_FORCE_LIMIT).unwrap();
        let approx = select_keyposes(&d, 2, 0).unwrap();
        assert!(!approx.exact);
        assert_eq!(approx.secondary, exact.secondary);
    }

    #[test]
    fn small_sets_take_everyone() {
        let d = line(&[0.0, 1.0]);
        let c = select_keyposes(&d, 2, 10).unwrap();
        assert_eq!((c.primary, c.secondary.len()), (0, 1));
        assert!(select_keyposes(&[], 2, 10).is_none());
        let one = select_keyposes(&line(&[3.0]), 2, 10).unwrap();
        assert!(one.secondary.is_empty());
    }

    #[test]
    fn binomials() {
        assert_eq!(binomial(10, 3), Some(120));
        assert_eq!(binomial(7, 0), Some(1));
        assert_eq!(binomial(200, 100), None);
    }
}
