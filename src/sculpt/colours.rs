//! Colour maps: time on viridis, parts on a categorical palette. Maps come from `colorous`
//! (sRGB); the library stores linear RGBA.

use crate::mesh::Rgba;

/// Linear value of one sRGB channel given as 0-255.
fn srgb_to_linear(c: u8) -> f32 {
    let c = c as f32 / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn linear(c: colorous::Color) -> Rgba {
    [
        srgb_to_linear(c.r),
        srgb_to_linear(c.g),
        srgb_to_linear(c.b),
        1.0,
    ]
}

/// Colour of relative time `t` in `[0, 1]` (0 = first frame) on viridis.
pub fn time_colour(t: f64) -> Rgba {
    linear(colorous::VIRIDIS.eval_continuous(t.clamp(0.0, 1.0)))
}

/// Colour of the `index`-th part on a 20-colour categorical palette (repeats after 20).
pub fn part_colour(index: usize) -> Rgba {
    let palette = &colorous::TABLEAU10;
    let c = palette[index % palette.len()];
    if index / palette.len() % 2 == 1 {
        // Second round: lighter tints of the same ten.
        let tint = |v: u8| (v as u16 + (255 - v as u16) / 2) as u8;
        return linear(colorous::Color {
            r: tint(c.r),
            g: tint(c.g),
            b: tint(c.b),
        });
    }
    linear(c)
}

/// The neutral base colour of a vertex-coloured sculpture (light grey).
pub const NEUTRAL: Rgba = [0.8, 0.8, 0.8, 1.0];
