//! Linear <-> sRGB transfer (IEC 61966-2-1), for the formats that store sRGB (3MF, OBJ).

/// Linear channel in `[0, 1]` (clamped; NaN gives 0) to sRGB-encoded `[0, 1]`.
pub(crate) fn linear_to_srgb(c: f32) -> f32 {
    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// sRGB-encoded channel in `[0, 1]` (clamped; NaN gives 0) to linear `[0, 1]`.
pub(crate) fn srgb_to_linear(c: f32) -> f32 {
    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear channel to an 8-bit sRGB code, rounded to nearest.
pub(crate) fn linear_to_srgb8(c: f32) -> u8 {
    (linear_to_srgb(c) * 255.0).round() as u8
}

/// Linear RGBA to `#RRGGBB` (alpha 1 after rounding) or `#RRGGBBAA`; alpha is not gamma
/// encoded.
pub(crate) fn hex_from_linear(c: [f32; 4]) -> String {
    let [r, g, b] = [c[0], c[1], c[2]].map(linear_to_srgb8);
    let a = (if c[3].is_nan() {
        1.0
    } else {
        c[3].clamp(0.0, 1.0)
    } * 255.0)
        .round() as u8;
    if a == 255 {
        format!("#{r:02X}{g:02X}{b:02X}")
    } else {
        format!("#{r:02X}{g:02X}{b:02X}{a:02X}")
    }
}

/// `#RRGGBB` or `#RRGGBBAA` (sRGB, any hex case) to linear RGBA; `None` if malformed.
pub(crate) fn linear_from_hex(s: &str) -> Option<[f32; 4]> {
    let h = s.strip_prefix('#')?;
    if !(h.len() == 6 || h.len() == 8) || !h.bytes().all(|b| b.is_ascii_hexdigit()) {
        return None;
    }
    let byte = |i: usize| u8::from_str_radix(&h[i..i + 2], 16).ok();
    let a = if h.len() == 8 { byte(6)? } else { 255 };
    Some([
        srgb_to_linear(f32::from(byte(0)?) / 255.0),
        srgb_to_linear(f32::from(byte(2)?) / 255.0),
        srgb_to_linear(f32::from(byte(4)?) / 255.0),
        f32::from(a) / 255.0,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        // Closed-form points of the sRGB curve: linear 0.5 is sRGB 0.7354 (code 188), and
        // sRGB code 128 is linear 0.2158.
        assert_eq!(linear_to_srgb8(0.5), 188);
        assert!((srgb_to_linear(128.0 / 255.0) - 0.215_861).abs() < 1e-5);
        assert_eq!(linear_to_srgb8(0.0), 0);
        assert_eq!(linear_to_srgb8(1.0), 255);
        // The linear segment below the knee.
        assert!((linear_to_srgb(0.002) - 0.025_84).abs() < 1e-6);
    }

    #[test]
    fn every_code_survives_a_round_trip() {
        for code in 0..=255u8 {
            let lin = srgb_to_linear(f32::from(code) / 255.0);
            assert_eq!(linear_to_srgb8(lin), code);
        }
    }

    #[test]
    fn hex_forms() {
        assert_eq!(hex_from_linear([1.0, 0.0, 0.5, 1.0]), "#FF00BC");
        assert_eq!(hex_from_linear([1.0, 0.0, 0.5, 0.5]), "#FF00BC80");
        let c = linear_from_hex("#ff00bc80").unwrap();
        assert_eq!(hex_from_linear(c), "#FF00BC80");
        assert!(linear_from_hex("FF00BC").is_none());
        assert!(linear_from_hex("#FF00B").is_none());
        assert!(linear_from_hex("#GG00BC").is_none());
    }
}
