//! Keypose selection (Oshita et al., eqs. 1 and 3) against an exhaustive search written here:
//! on random small sets of random poses, the primary has the least summed pose distance and
//! the secondaries reach the best score over every subset of the other poses; the
//! approximation used above the brute-force bound never beats the optimum and is a local
//! optimum under single swaps. Pose distances (eq. 2) are checked to be symmetric and
//! invariant under rigid motions.

use mosculp::volumes::{
    pose_distance, pose_distance_matrix, select_keyposes, DEFAULT_BRUTE_FORCE_LIMIT,
};
use nalgebra::{Isometry3, Point3, Vector3};
use proptest::prelude::*;

/// Eq. 3, written out: distances of the set to the primary plus its pairwise distances.
fn score(d: &[Vec<f64>], primary: usize, set: &[usize]) -> f64 {
    let to_primary: f64 = set.iter().map(|&i| d[i][primary]).sum();
    let mut pairs = 0.0;
    for a in 0..set.len() {
        for b in a + 1..set.len() {
            pairs += d[set[a]][set[b]];
        }
    }
    to_primary + pairs
}

/// Every subset of size `m` of `0..n` without `primary`, by bit masks.
fn subsets(n: usize, primary: usize, m: usize) -> Vec<Vec<usize>> {
    (0u32..1 << n)
        .filter(|mask| mask.count_ones() as usize == m && mask & (1 << primary) == 0)
        .map(|mask| (0..n).filter(|&i| mask & (1 << i) != 0).collect())
        .collect()
}

fn poses() -> impl Strategy<Value = Vec<Vec<Point3<f64>>>> {
    (2usize..=9, 3usize..=6).prop_flat_map(|(n, k)| {
        prop::collection::vec(
            prop::collection::vec(
                (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
                    .prop_map(|(x, y, z)| Point3::new(x, y, z)),
                k,
            ),
            n,
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn selection_equals_exhaustive_search(poses in poses(), m in 1usize..=3) {
        let n = poses.len();
        let d = pose_distance_matrix(&poses);
        let c = select_keyposes(&d, m, DEFAULT_BRUTE_FORCE_LIMIT).unwrap();
        prop_assert!(c.exact);
        // Eq. 1: no pose has a smaller summed distance.
        let sums: Vec<f64> = d.iter().map(|r| r.iter().sum()).collect();
        let least = sums.iter().copied().fold(f64::INFINITY, f64::min);
        prop_assert!((sums[c.primary] - least).abs() <= 1e-12);
        // Eq. 3: the best over every subset of the others.
        let m = m.min(n - 1);
        prop_assert_eq!(c.secondary.len(), m);
        prop_assert!(!c.secondary.contains(&c.primary));
        let all = subsets(n, c.primary, m);
        let scores: Vec<f64> = all.iter().map(|s| score(&d, c.primary, s)).collect();
        let best = scores.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        prop_assert!((score(&d, c.primary, &c.secondary) - best).abs() <= 1e-9);
        prop_assert!((c.score - best).abs() <= 1e-9);
        // Where the optimum is unique, the very same set.
        let near_best = scores.iter().filter(|&&s| s >= best - 1e-9).count();
        if near_best == 1 {
            let i = scores.iter().position(|&s| s == best).unwrap();
            prop_assert_eq!(&c.secondary, &all[i]);
        }
    }

    #[test]
    fn approximation_is_a_local_optimum(poses in poses(), m in 1usize..=3) {
        let n = poses.len();
        let d = pose_distance_matrix(&poses);
        let exact = select_keyposes(&d, m, DEFAULT_BRUTE_FORCE_LIMIT).unwrap();
        let approx = select_keyposes(&d, m, 0).unwrap();
        prop_assert_eq!(approx.primary, exact.primary);
        let m = m.min(n - 1);
        prop_assert_eq!(approx.secondary.len(), m);
        prop_assert!(approx.score <= exact.score + 1e-9);
        if m > 0 {
            prop_assert!(!approx.exact);
            // No single swap with an unused pose improves it.
            let s0 = score(&d, approx.primary, &approx.secondary);
            for a in 0..m {
                for c in (0..n).filter(|&c| c != approx.primary && !approx.secondary.contains(&c)) {
                    let mut t = approx.secondary.clone();
                    t[a] = c;
                    prop_assert!(score(&d, approx.primary, &t) <= s0 + 1e-9);
                }
            }
        }
    }

    #[test]
    fn pose_distance_is_rigid_invariant_and_symmetric(
        poses in poses(),
        axis in (-3.0f64..3.0, -3.0f64..3.0, -3.0f64..3.0),
        shift in (-5.0f64..5.0, -5.0f64..5.0, -5.0f64..5.0),
    ) {
        let (a, b) = (&poses[0], &poses[1]);
        let t = Isometry3::new(Vector3::new(shift.0, shift.1, shift.2), Vector3::new(axis.0, axis.1, axis.2));
        let b_moved: Vec<Point3<f64>> = b.iter().map(|p| t * p).collect();
        let a_moved: Vec<Point3<f64>> = a.iter().map(|p| t * p).collect();
        let dab = pose_distance(a, b);
        prop_assert!((pose_distance(a, &b_moved) - dab).abs() <= 1e-9);
        prop_assert!((pose_distance(&a_moved, b) - dab).abs() <= 1e-9);
        prop_assert!((pose_distance(b, a) - dab).abs() <= 1e-9);
        prop_assert!(pose_distance(a, &a_moved) <= 1e-9);
    }
}
