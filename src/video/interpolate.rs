//! Filling the frames where a joint was not detected: linear interpolation between the
//! nearest frames on either side where it was (MoSculp interpolates missing joints before
//! the HMM), the nearest one held before the first and after the last.

/// `points` with every `None` filled; `None` when no frame has a point.
pub fn interpolate_gaps(points: &[Option<[f64; 2]>]) -> Option<Vec<[f64; 2]>> {
    let known: Vec<(usize, [f64; 2])> = points
        .iter()
        .enumerate()
        .filter_map(|(t, p)| p.map(|p| (t, p)))
        .collect();
    let (&(first_t, first), &(_, last)) = (known.first()?, known.last()?);
    let mut out = Vec::with_capacity(points.len());
    let mut next = 0; // index into `known` of the first known frame at or after t
    for t in 0..points.len() {
        while next < known.len() && known[next].0 < t {
            next += 1;
        }
        let p = match (next.checked_sub(1).map(|k| known[k]), known.get(next)) {
            (_, Some(&(tn, pn))) if tn == t => pn,
            (Some((ta, pa)), Some(&(tb, pb))) => {
                let w = (t - ta) as f64 / (tb - ta) as f64;
                [pa[0] + w * (pb[0] - pa[0]), pa[1] + w * (pb[1] - pa[1])]
            }
            (None, _) if t < first_t => first,
            _ => last,
        };
        out.push(p);
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaps_are_linear_and_ends_held() {
        let p = [None, Some([0.0, 10.0]), None, None, Some([3.0, 16.0]), None];
        let f = interpolate_gaps(&p).unwrap();
        assert_eq!(
            f,
            vec![
                [0.0, 10.0],
                [0.0, 10.0],
                [1.0, 12.0],
                [2.0, 14.0],
                [3.0, 16.0],
                [3.0, 16.0]
            ]
        );
        assert!(interpolate_gaps(&[None, None]).is_none());
        assert!(interpolate_gaps(&[]).is_none());
    }
}
