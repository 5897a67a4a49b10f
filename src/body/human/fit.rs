//! [`fit_shape`]: the body shape whose bone lengths best match a source skeleton's, by least
//! squares over the macro parameters with `argmin`'s Nelder-Mead (five parameters, a cheap
//! cost: only the joints are shaped), restarted once from its own result.
//!
//! Cost: `sum over parts (body length - target length)^2` (m²), evaluated at the parameters
//! clamped into `[0, 1]`, plus `OUTSIDE` times the squared distance outside that box (so the
//! simplex walks back in) and `PRIOR` times the squared distance from the average shape (so a
//! parameter the lengths do not determine stays average; 1e-8 m² per unit² moves a length by
//! far less than a millimetre).

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use nalgebra::Point3;

use super::{HumanError, HumanModel, HumanShape};
use crate::motion::{BodyPart, Motion, Skeleton};

const OUTSIDE: f64 = 1.0;
const PRIOR: f64 = 1e-8;
/// Simplex steps of the first run and of the restart, in parameter units.
const STEPS: [f64; 2] = [0.25, 0.05];
const MAX_ITERS: u64 = 3000;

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

#[derive(Clone)]
/// The problem argmin minimises: parts as (start, end, target length) on the body's joints.
struct LengthProblem<'m> {
    model: &'m HumanModel,
    parts: Vec<(BodyPart, usize, usize, f64)>,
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
        let shape = HumanShape::from_values(values);
        let inside = shape.clamped();
        let outside: f64 = (0..5)
            .map(|k| (values[k] - inside.values()[k]).powi(2))
            .sum();
        let prior: f64 = inside.values().iter().map(|v| (v - 0.5).powi(2)).sum();
        let fit: f64 = self.residuals(&inside)?.iter().map(|(_, r)| r * r).sum();
        Ok(fit + OUTSIDE * outside + PRIOR * prior)
    }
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
    let problem = LengthProblem { model, parts };
    let mut best = HumanShape::default().values().to_vec();
    for step in STEPS {
        let mut simplex = vec![best.clone()];
        for k in 0..5 {
            let mut v = best.clone();
            v[k] += if v[k] + step <= 1.0 { step } else { -step };
            simplex.push(v);
        }
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(1e-18)
            .map_err(|e| HumanError::Fit(e.to_string()))?;
        let result = Executor::new(problem.clone(), solver)
            .configure(|s| s.max_iters(MAX_ITERS))
            .run()
            .map_err(|e| HumanError::Fit(e.to_string()))?;
        if let Some(p) = result.state().get_best_param() {
            best = p.clone();
        }
    }
    let mut values = [0.0; 5];
    values.copy_from_slice(&best[..5]);
    let shape = HumanShape::from_values(values).clamped();
    let residuals = problem.residuals(&shape)?;
    let rms = (residuals.iter().map(|(_, r)| r * r).sum::<f64>() / residuals.len() as f64).sqrt();
    Ok(ShapeFit {
        shape,
        residuals,
        rms,
    })
}
