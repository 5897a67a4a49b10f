//! [`fit_shape`]: the body shape whose bone lengths best match a source skeleton's, by least
//! squares over the macro parameters with `argmin`'s Nelder-Mead (five parameters, a cheap
//! cost: only the joints are shaped). The shape is piecewise multilinear in the parameters
//! (kinks at the middle anchor 0.5 of muscle, weight, height and proportions), where a
//! simplex stalls; so the search runs in each of the 16 cells between anchors (gender over its
//! whole range), from the cell's centre, restarted from its own result with smaller simplices
//! (`STEPS`), and keeps the best.
//!
//! Cost: `sum over parts (body length - target length)^2` (m²), evaluated at the parameters
//! clamped into the cell, plus `OUTSIDE` times the squared distance outside it (so the
//! simplex walks back in) and `PRIOR` times the squared distance from the average shape (so a
//! parameter the lengths do not determine stays average; 1e-8 m² per unit² moves a length by
//! far less than a millimetre).

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use nalgebra::Point3;
use rayon::prelude::*;

use super::{HumanError, HumanModel, HumanShape};
use crate::motion::{BodyPart, Motion, Skeleton};

const OUTSIDE: f64 = 1.0;
const PRIOR: f64 = 1e-8;
/// Simplex steps of the first run and of the restarts, in parameter units.
const STEPS: [f64; 3] = [0.15, 0.04, 0.01];
const MAX_ITERS: u64 = 400;
/// Nelder-Mead stops when the simplex's costs spread less than this (m²).
const SD_TOLERANCE: f64 = 1e-15;

/// The result of [`fit_shape`].
#[derive(Clone, Debug, PartialEq)]
pub struct ShapeFit {
    /// The fitted shape (every parameter in `[0, 1]`).
    pub shape: HumanShape,
    /// Per part fitted: the body's bone length minus the target, metres.
    pub residuals: Vec<(BodyPart, f64)>,
    /// Root mean square of the residuals, metres.
    pub rms: f64,
}

/// Rest-pose length of every part that `skeleton` maps (from its bone's start to its end
/// joint), with `rest` the skeleton's rest joint positions in metres; parts not found are
/// left out.
pub fn part_lengths(skeleton: &Skeleton, rest: &[Point3<f64>]) -> Vec<(BodyPart, f64)> {
    skeleton
        .map()
        .bones
        .iter()
        .filter_map(|(part, bone)| {
            let b = bone.as_ref().ok()?;
            Some((*part, (rest.get(b.end)? - rest.get(b.start)?).norm()))
        })
        .collect()
}

/// [`part_lengths`] of a motion's skeleton at its rest pose (metres, whatever the file's unit).
pub fn source_part_lengths(motion: &Motion) -> Vec<(BodyPart, f64)> {
    part_lengths(motion.skeleton(), &motion.rest_positions())
}

/// The parts whose lengths [`fit_to_motion`] fits: the long limb bones, which every rig puts
/// at the same joints (shoulder, elbow, wrist, hip, knee, ankle). The others are left out:
/// where a rig puts its spine, neck, head-top, finger-tip and toe joints varies by tens of
/// centimetres between rigs (CMU's torso is 0.23 m, the body's 0.44 m), so fitting them
/// would fit conventions, not the performer.
pub const FIT_PARTS: [BodyPart; 8] = [
    BodyPart::LeftUpperArm,
    BodyPart::LeftForearm,
    BodyPart::RightUpperArm,
    BodyPart::RightForearm,
    BodyPart::LeftThigh,
    BodyPart::LeftShin,
    BodyPart::RightThigh,
    BodyPart::RightShin,
];

/// [`fit_shape`] to the [`FIT_PARTS`] lengths of `motion`'s skeleton at rest.
///
/// # Errors
/// As [`fit_shape`] (e.g. when the skeleton maps none of those parts).
pub fn fit_to_motion(model: &HumanModel, motion: &Motion) -> Result<ShapeFit, HumanError> {
    let targets: Vec<_> = source_part_lengths(motion)
        .into_iter()
        .filter(|(part, _)| FIT_PARTS.contains(part))
        .collect();
    fit_shape(model, &targets)
}

#[derive(Clone)]
/// The problem argmin minimises: parts as (start, end, target length) on the body's joints.
struct LengthProblem<'m> {
    model: &'m HumanModel,
    parts: Vec<(BodyPart, usize, usize, f64)>,
    /// The cell searched: lowest and highest value of each parameter.
    cell: [(f64, f64); 5],
}

impl LengthProblem<'_> {
    fn residuals(&self, shape: &HumanShape) -> Result<Vec<(BodyPart, f64)>, HumanError> {
        let joints = self.model.shaped_joints(shape)?;
        Ok(self
            .parts
            .iter()
            .map(|&(part, s, e, target)| (part, (joints[e] - joints[s]).norm() - target))
            .collect())
    }
}

impl CostFunction for LengthProblem<'_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, p: &Self::Param) -> Result<f64, argmin::core::Error> {
        let mut values = [0.0; 5];
        values.copy_from_slice(&p[..5]);
        let clamped: [f64; 5] =
            std::array::from_fn(|k| values[k].clamp(self.cell[k].0, self.cell[k].1));
        let inside = HumanShape::from_values(clamped);
        let outside: f64 = (0..5).map(|k| (values[k] - clamped[k]).powi(2)).sum();
        let prior: f64 = inside.values().iter().map(|v| (v - 0.5).powi(2)).sum();
        let fit: f64 = self.residuals(&inside)?.iter().map(|(_, r)| r * r).sum();
        Ok(fit + OUTSIDE * outside + PRIOR * prior)
    }
}

/// Nelder-Mead in `problem`'s cell from its centre, restarted with each of `STEPS`: the
/// best parameters and their cost.
fn search_cell(problem: &LengthProblem) -> Result<(Vec<f64>, f64), HumanError> {
    let fail = |e: argmin::core::Error| HumanError::Fit(e.to_string());
    let mut best: Vec<f64> = problem
        .cell
        .iter()
        .map(|(lo, hi)| (lo + hi) / 2.0)
        .collect();
    for step in STEPS {
        let mut simplex = vec![best.clone()];
        for k in 0..5 {
            let mut v = best.clone();
            v[k] += if v[k] + step <= problem.cell[k].1 {
                step
            } else {
                -step
            };
            simplex.push(v);
        }
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(SD_TOLERANCE)
            .map_err(fail)?;
        let result = Executor::new(problem.clone(), solver)
            .configure(|s| s.max_iters(MAX_ITERS))
            .run()
            .map_err(fail)?;
        if let Some(p) = result.state().get_best_param() {
            best = p.clone();
        }
    }
    let cost = problem.cost(&best).map_err(fail)?;
    Ok((best, cost))
}

/// The shape of `model` whose rest bone lengths best match `targets` (part, length in metres;
/// e.g. [`source_part_lengths`] of the source motion), by least squares from the average
/// shape. Parts the body's skeleton does not map, or with a length that is not finite and
/// positive, are left out.
///
/// # Errors
/// [`HumanError::Fit`] when no part is usable or the optimiser fails.
pub fn fit_shape(model: &HumanModel, targets: &[(BodyPart, f64)]) -> Result<ShapeFit, HumanError> {
    let body = model.shaped(&HumanShape::default())?;
    let skeleton = body.skeleton();
    let parts: Vec<_> = targets
        .iter()
        .filter(|(_, len)| crate::units::is_positive_finite(*len))
        .filter_map(|&(part, len)| {
            let bone = skeleton.bone(part).ok()?;
            Some((part, bone.start, bone.end, len))
        })
        .collect();
    if parts.is_empty() {
        return Err(HumanError::Fit("no target part length to fit".to_string()));
    }
    let found = (0..16usize)
        .into_par_iter()
        .map(|code| {
            let half = |bit: usize| match code >> bit & 1 {
                0 => (0.0, 0.5),
                _ => (0.5, 1.0),
            };
            search_cell(&LengthProblem {
                model,
                parts: parts.clone(),
                cell: [(0.0, 1.0), half(0), half(1), half(2), half(3)],
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    // The first cell with the least cost (the order is fixed, so the result is too).
    let best = found
        .into_iter()
        .fold((Vec::new(), f64::INFINITY), |best, f| {
            if f.1 < best.1 {
                f
            } else {
                best
            }
        });
    let problem = LengthProblem {
        model,
        parts,
        cell: [(0.0, 1.0); 5],
    };
    let values: [f64; 5] = best
        .0
        .try_into()
        .map_err(|_| HumanError::Fit("no finite cost in any cell".to_string()))?;
    let shape = HumanShape::from_values(values).clamped();
    let residuals = problem.residuals(&shape)?;
    let rms = (residuals.iter().map(|(_, r)| r * r).sum::<f64>() / residuals.len() as f64).sqrt();
    Ok(ShapeFit {
        shape,
        residuals,
        rms,
    })
}
