//! Lines of text rasterised on the CPU into an [`RgbaImage`], for drawing as a
//! [`Billboard`](super::Billboard) (the head-mounted viewer's panel): light glyphs of
//! Noto Sans Mono (pre-rasterised bitmaps, so no font file and no shaping) on a dark,
//! slightly see-through card.
//!
//! Long lines are wrapped at spaces to [`TextImageOptions::max_columns`]; characters the
//! font lacks are drawn as `?`. Pixel values are sRGB-encoded with straight (not
//! premultiplied) alpha, as the renderer's billboard textures expect.

use image::RgbaImage;
use noto_sans_mono_bitmap::{get_raster, get_raster_width, FontWeight, RasterHeight};

/// The font's weight and raster height (pixels per line, glyph box included).
const WEIGHT: FontWeight = FontWeight::Regular;
const HEIGHT: RasterHeight = RasterHeight::Size24;

/// How a block of text is laid out and coloured.
#[derive(Clone, Debug, PartialEq)]
pub struct TextImageOptions {
    /// Empty border around the text, pixels. Default 12.
    pub padding_px: u32,
    /// Extra space between lines, pixels. Default 4.
    pub line_gap_px: u32,
    /// Longest line in characters; longer lines wrap at spaces (or anywhere, for one long
    /// word). Default 56.
    pub max_columns: usize,
    /// Glyph colour, sRGB with straight alpha. Default near-white `[240, 240, 235, 255]`.
    pub ink: [u8; 4],
    /// Card colour behind the text, sRGB with straight alpha. Default dark blue-grey, 90%
    /// opaque: `[18, 22, 32, 230]`.
    pub card: [u8; 4],
}

impl Default for TextImageOptions {
    fn default() -> Self {
        TextImageOptions {
            padding_px: 12,
            line_gap_px: 4,
            max_columns: 56,
            ink: [240, 240, 235, 255],
            card: [18, 22, 32, 230],
        }
    }
}

impl TextImageOptions {
    /// Height of one line of text, pixels (the font's raster height).
    pub fn line_height_px(&self) -> u32 {
        HEIGHT.val() as u32
    }

    /// Width of one character, pixels (the font is monospaced).
    pub fn char_width_px(&self) -> u32 {
        get_raster_width(WEIGHT, HEIGHT) as u32
    }

    /// The pixel row where wrapped line `i` (from 0) starts.
    pub fn line_top_px(&self, i: usize) -> u32 {
        self.padding_px + i as u32 * (self.line_height_px() + self.line_gap_px)
    }
}

/// [`text_image_with`] with the default options.
pub fn text_image<S: AsRef<str>>(lines: &[S]) -> RgbaImage {
    text_image_with(lines, &TextImageOptions::default())
}

/// Rasterises `lines` (top to bottom, each wrapped to `options.max_columns`) on a card just
/// big enough for them; an empty line leaves a blank row. No lines give an empty card of
/// one line's height.
pub fn text_image_with<S: AsRef<str>>(lines: &[S], options: &TextImageOptions) -> RgbaImage {
    let wrapped: Vec<String> = lines
        .iter()
        .flat_map(|l| wrap(l.as_ref(), options.max_columns.max(1)))
        .collect();
    let columns = wrapped.iter().map(|l| l.chars().count()).max().unwrap_or(0);
    let (cw, lh) = (options.char_width_px(), options.line_height_px());
    let width = 2 * options.padding_px + (columns as u32).max(1) * cw;
    let rows = wrapped.len().max(1) as u32;
    let height = 2 * options.padding_px + rows * lh + (rows - 1) * options.line_gap_px;
    let mut image = RgbaImage::from_pixel(width, height, image::Rgba(options.card));
    for (i, line) in wrapped.iter().enumerate() {
        let top = options.line_top_px(i);
        for (j, c) in line.chars().enumerate() {
            let glyph = get_raster(c, WEIGHT, HEIGHT)
                .or_else(|| get_raster('?', WEIGHT, HEIGHT))
                .expect("the font has '?'");
            let left = options.padding_px + j as u32 * cw;
            for (y, row) in glyph.rows().enumerate() {
                for (x, &ink) in row.iter().enumerate() {
                    if ink == 0 {
                        continue;
                    }
                    let px = image.get_pixel_mut(left + x as u32, top + y as u32);
                    px.0 = mix(options.card, options.ink, ink);
                }
            }
        }
    }
    image
}

/// `a` blended toward `b` by `t / 255`, channel by channel.
fn mix(a: [u8; 4], b: [u8; 4], t: u8) -> [u8; 4] {
    let t = t as u32;
    std::array::from_fn(|k| ((a[k] as u32 * (255 - t) + b[k] as u32 * t + 127) / 255) as u8)
}

/// Splits a line into pieces of at most `max` characters, at spaces where it can.
fn wrap(line: &str, max: usize) -> Vec<String> {
    let mut out = Vec::new();
    let mut current = String::new();
    for word in line.split(' ') {
        let mut word: Vec<char> = word.chars().collect();
        let len = current.chars().count();
        if len > 0 && len + 1 + word.len() > max {
            out.push(std::mem::take(&mut current));
        } else if len > 0 {
            current.push(' ');
        }
        while word.len() > max {
            let rest = word.split_off(max);
            out.push(word.into_iter().collect());
            word = rest;
        }
        current.extend(word);
    }
    out.push(current);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pixels of rows `rows` that differ from the card colour.
    fn ink_in_rows(image: &RgbaImage, rows: std::ops::Range<u32>, card: [u8; 4]) -> usize {
        rows.flat_map(|y| (0..image.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| image.get_pixel(x, y).0 != card)
            .count()
    }

    #[test]
    fn ink_where_glyphs_are_and_none_in_blank_lines() {
        let o = TextImageOptions::default();
        let image = text_image_with(&["Key 2 of 3", "", "> volumes: shown"], &o);
        let lh = o.line_height_px();
        assert_eq!(image.width(), 2 * o.padding_px + 16 * o.char_width_px());
        assert_eq!(
            image.height(),
            2 * o.padding_px + 3 * lh + 2 * o.line_gap_px
        );
        let line = |i: usize| o.line_top_px(i)..o.line_top_px(i) + lh;
        let first = ink_in_rows(&image, line(0), o.card);
        assert!(first > 100, "{first} ink pixels in the first line");
        assert_eq!(ink_in_rows(&image, line(1), o.card), 0);
        assert!(ink_in_rows(&image, line(2), o.card) > 100);
        // The border and the space after "Key 2 of 3" stay blank.
        assert_eq!(ink_in_rows(&image, 0..o.padding_px, o.card), 0);
        let x0 = o.padding_px + 10 * o.char_width_px();
        let blank_tail = line(0)
            .flat_map(|y| (x0..image.width()).map(move |x| (x, y)))
            .filter(|&(x, y)| image.get_pixel(x, y).0 != o.card)
            .count();
        assert_eq!(blank_tail, 0);
        // Full ink is the ink colour.
        assert!(image.pixels().any(|p| p.0 == o.ink));
    }

    #[test]
    fn long_lines_wrap_at_spaces() {
        assert_eq!(wrap("aa bb cc", 5), ["aa bb", "cc"]);
        assert_eq!(wrap("abcdefgh", 3), ["abc", "def", "gh"]);
        assert_eq!(wrap("", 3), [""]);
        let o = TextImageOptions {
            max_columns: 10,
            ..Default::default()
        };
        let image = text_image_with(&["right hand: 12 cm outside at most"], &o);
        assert!(image.width() <= 2 * o.padding_px + 10 * o.char_width_px());
        assert!(image.height() > 3 * o.line_height_px());
    }
}
