//! [`HumanShape`]: the body's macro parameters (MakeHuman's gender, muscle, weight, height and
//! proportions sliders, adult age) and the morph-target weights they give.

use super::model::{Feature, HumanModel};
use super::HumanError;

/// The body's shape as MakeHuman's macro parameters, each in `[0, 1]` (MakeHuman's slider
/// range), at adult age (25 years) with the three race targets at 1/3 each (its default).
/// [`HumanShape::default`] is MakeHuman's average adult: every parameter 0.5.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HumanShape {
    /// 0 female, 1 male; 0.5 in between.
    pub gender: f64,
    /// 0 least muscular, 0.5 average, 1 most.
    pub muscle: f64,
    /// Body mass: 0 thinnest, 0.5 average, 1 heaviest.
    pub weight: f64,
    /// 0 shortest, 0.5 average, 1 tallest: sole to skin top 1.36 / 1.73 / 2.45 m for a male
    /// of average muscle and weight, 1.22 / 1.59 / 2.31 m for a female (MakeHuman's range).
    pub height: f64,
    /// 0 uncommon, 0.5 neutral, 1 ideal (classical) proportions.
    pub proportions: f64,
}

impl Default for HumanShape {
    fn default() -> Self {
        HumanShape::from_values([0.5; 5])
    }
}

impl HumanShape {
    /// Parameter names, in the order of [`HumanShape::values`] and of the asset's features.
    pub const NAMES: [&'static str; 5] = ["gender", "muscle", "weight", "height", "proportions"];

    /// Lowest and highest value of every parameter.
    pub const RANGE: (f64, f64) = (0.0, 1.0);

    /// The parameters in [`HumanShape::NAMES`] order.
    pub fn values(&self) -> [f64; 5] {
        [
            self.gender,
            self.muscle,
            self.weight,
            self.height,
            self.proportions,
        ]
    }

    /// A shape from values in [`HumanShape::NAMES`] order (not checked; see
    /// [`HumanShape::check`]).
    pub fn from_values(v: [f64; 5]) -> HumanShape {
        HumanShape {
            gender: v[0],
            muscle: v[1],
            weight: v[2],
            height: v[3],
            proportions: v[4],
        }
    }

    /// The same shape with every parameter clamped into [`HumanShape::RANGE`].
    pub fn clamped(&self) -> HumanShape {
        HumanShape::from_values(self.values().map(|v| v.clamp(Self::RANGE.0, Self::RANGE.1)))
    }

    /// Checks that every parameter is finite and within [`HumanShape::RANGE`].
    ///
    /// # Errors
    /// [`HumanError::ShapeOutOfRange`] for the first parameter that is not.
    pub fn check(&self) -> Result<(), HumanError> {
        let (low, high) = Self::RANGE;
        for (name, value) in Self::NAMES.into_iter().zip(self.values()) {
            if !(low..=high).contains(&value) {
                return Err(HumanError::ShapeOutOfRange {
                    name,
                    value,
                    low,
                    high,
                });
            }
        }
        Ok(())
    }
}

/// Weight of anchor `i` at `value` (clamped to the anchors' range): the piecewise-linear
/// "hat" that is 1 at the anchor and falls to 0 at its neighbours, as MakeHuman's macro
/// modifiers interpolate.
fn hat(value: f64, anchors: &[f64], i: usize) -> f64 {
    let value = value.clamp(anchors[0], anchors[anchors.len() - 1]);
    if i > 0 && (anchors[i - 1]..=anchors[i]).contains(&value) {
        return (value - anchors[i - 1]) / (anchors[i] - anchors[i - 1]);
    }
    if i + 1 < anchors.len() && (anchors[i]..=anchors[i + 1]).contains(&value) {
        return (anchors[i + 1] - value) / (anchors[i + 1] - anchors[i]);
    }
    0.0
}

fn anchor_weight(features: &[Feature], anchors: &[Option<usize>], values: &[f64; 5]) -> f64 {
    features
        .iter()
        .zip(anchors)
        .zip(values)
        .map(|((f, a), &v)| a.map_or(1.0, |a| hat(v, &f.anchors, a)))
        .product()
}

impl HumanModel {
    /// The weight of every morph target for `shape` (in target order): the target's factor
    /// times the product, over the features it depends on, of its anchor's hat weight.
    pub fn target_weights(&self, shape: &HumanShape) -> Vec<f64> {
        let values = shape.values();
        self.targets
            .iter()
            .map(|t| t.factor * anchor_weight(&self.features, &t.anchors, &values))
            .collect()
    }

    /// The summed weight of every delta block for `shape` (targets sharing deltas add up).
    pub(super) fn block_weights(&self, shape: &HumanShape) -> Vec<f64> {
        let mut out = vec![0.0; self.blocks.len()];
        for (t, w) in self.targets.iter().zip(self.target_weights(shape)) {
            out[t.block] += w;
        }
        out
    }
}
