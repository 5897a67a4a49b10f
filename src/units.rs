//! The one place where the library's units meet: world geometry in metres, print jobs in
//! millimetres. Every metre <-> millimetre conversion goes through [`m_to_mm`] and
//! [`mm_to_m`] (or [`MM_PER_M`] where a whole mesh is scaled), so no stage writes the factor
//! itself. Also the shared check for settings that must be positive and finite.
//!
//! This is the ground floor: it imports no other module of ours.

/// Millimetres in one metre: the factor between world geometry (metres) and a print job
/// (millimetres).
pub const MM_PER_M: f64 = 1000.0;

/// A length in metres as millimetres.
pub fn m_to_mm(metres: f64) -> f64 {
    metres * MM_PER_M
}

/// A length in millimetres as metres.
pub fn mm_to_m(millimetres: f64) -> f64 {
    millimetres / MM_PER_M
}

/// Whether a setting that must be a positive, finite number is one (`NaN`, infinities, zero
/// and negatives are not). The one check behind every "must be positive" error.
pub fn is_positive_finite(value: f64) -> bool {
    value.is_finite() && value > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_are_inverse_and_scaled_by_a_thousand() {
        assert_eq!(m_to_mm(0.25), 250.0);
        assert_eq!(mm_to_m(250.0), 0.25);
        assert_eq!(mm_to_m(m_to_mm(1.7)), 1.7);
    }

    #[test]
    fn positive_finite_refuses_zero_negative_and_non_numbers() {
        assert!(is_positive_finite(1e-9));
        for v in [0.0, -1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(!is_positive_finite(v), "{v}");
        }
    }
}
