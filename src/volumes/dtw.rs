//! Dynamic time warping: the cheapest monotone alignment of two sequences, used to tell
//! repeats of an action apart from other actions ([`repeat_motifs`](super::repeat_motifs))
//! and to line up the key timings of takes ([`form_keys`](super::form_keys)).
//!
//! The classic recursion `D[i][j] = c(i, j) + min(D[i-1][j], D[i][j-1], D[i-1][j-1])` over
//! the whole `n x m` table (no band): `O(n m)` time and memory, which is small for takes of a
//! few hundred frames.

/// The cheapest warping path between a sequence of `n` and one of `m` samples, with
/// `cost(i, j)` the cost of matching sample `i` of the first with sample `j` of the second.
#[derive(Clone, Debug, PartialEq)]
pub struct Warp {
    /// Sum of the costs along the path.
    pub total: f64,
    /// The matched pairs `(i, j)`, from `(0, 0)` to `(n - 1, m - 1)`, both indices never
    /// decreasing.
    pub path: Vec<(usize, usize)>,
}

impl Warp {
    /// Mean cost per matched pair (the total over the path's length): comparable between
    /// pairs of sequences of different lengths.
    pub fn mean_cost(&self) -> f64 {
        if self.path.is_empty() {
            0.0
        } else {
            self.total / self.path.len() as f64
        }
    }

    /// The sample of the second sequence matched with sample `i` of the first (the middle
    /// one of those matched, the earlier on a tie); `None` when `i` is past the first.
    pub fn map_first_to_second(&self, i: usize) -> Option<usize> {
        let js: Vec<usize> = self
            .path
            .iter()
            .filter(|&&(a, _)| a == i)
            .map(|&(_, b)| b)
            .collect();
        js.get((js.len().max(1) - 1) / 2).copied()
    }
}

/// Aligns two sequences of `n` and `m` samples (see the [module docs](self)); `None` when
/// either is empty.
pub fn dtw(n: usize, m: usize, cost: impl Fn(usize, usize) -> f64) -> Option<Warp> {
    if n == 0 || m == 0 {
        return None;
    }
    let mut d = vec![f64::INFINITY; n * m];
    for i in 0..n {
        for j in 0..m {
            let best = if i == 0 && j == 0 {
                0.0
            } else {
                let (diag, up, left) = before(&d, m, i, j);
                diag.min(up).min(left)
            };
            d[i * m + j] = best + cost(i, j);
        }
    }
    // Walk back from the end, preferring the diagonal on ties.
    let (mut i, mut j) = (n - 1, m - 1);
    let mut path = vec![(i, j)];
    while i > 0 || j > 0 {
        let (diag, up, left) = before(&d, m, i, j);
        if diag <= up && diag <= left {
            i -= 1;
            j -= 1;
        } else if up <= left {
            i -= 1;
        } else {
            j -= 1;
        }
        path.push((i, j));
    }
    path.reverse();
    Some(Warp {
        total: d[n * m - 1],
        path,
    })
}

/// The cumulative costs of the cells before `(i, j)` of a table `m` wide: diagonal, up and
/// left (infinite off the table).
fn before(d: &[f64], m: usize, i: usize, j: usize) -> (f64, f64, f64) {
    let at = |a: Option<usize>, b: Option<usize>| match (a, b) {
        (Some(a), Some(b)) => d[a * m + b],
        _ => f64::INFINITY,
    };
    let (pi, pj) = (i.checked_sub(1), j.checked_sub(1));
    (at(pi, pj), at(pi, Some(j)), at(Some(i), pj))
}

/// Euclidean distance between row `i` of `a` and row `j` of `b`, rows of `dim` numbers laid
/// end to end: the usual cost for [`dtw`] on feature vectors.
pub fn row_distance(a: &[f64], b: &[f64], dim: usize, i: usize, j: usize) -> f64 {
    a[i * dim..(i + 1) * dim]
        .iter()
        .zip(&b[j * dim..(j + 1) * dim])
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aligns_a_stretched_copy() {
        // b is a with its middle sample repeated: the path matches a[1] twice, at no cost.
        let a: [f64; 3] = [0.0, 1.0, 3.0];
        let b: [f64; 4] = [0.0, 1.0, 1.0, 3.0];
        let w = dtw(3, 4, |i, j| (a[i] - b[j]).abs()).unwrap();
        assert_eq!(w.total, 0.0);
        assert_eq!(w.path, vec![(0, 0), (1, 1), (1, 2), (2, 3)]);
        assert_eq!(w.map_first_to_second(1), Some(1));
        assert_eq!(w.map_first_to_second(2), Some(3));
        assert!(dtw(0, 3, |_, _| 0.0).is_none());
    }

    #[test]
    fn total_is_the_cheapest_path() {
        // Brute force over all monotone paths of a 3 x 3 table.
        let c = [[1.0, 5.0, 2.0], [3.0, 1.0, 4.0], [2.0, 6.0, 1.0]];
        fn best(c: &[[f64; 3]; 3], i: usize, j: usize) -> f64 {
            if i == 0 && j == 0 {
                return c[0][0];
            }
            let mut b = f64::INFINITY;
            if i > 0 {
                b = b.min(best(c, i - 1, j));
            }
            if j > 0 {
                b = b.min(best(c, i, j - 1));
            }
            if i > 0 && j > 0 {
                b = b.min(best(c, i - 1, j - 1));
            }
            b + c[i][j]
        }
        let w = dtw(3, 3, |i, j| c[i][j]).unwrap();
        assert_eq!(w.total, best(&c, 2, 2));
        let along: f64 = w.path.iter().map(|&(i, j)| c[i][j]).sum();
        assert_eq!(along, w.total);
    }
}
