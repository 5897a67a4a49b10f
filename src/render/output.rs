//! Writing pictures: PNG, numbered PNG sequences and looping animated GIFs, atomically
//! (encoded in memory, then written through [`crate::export::write_atomic`]: a temporary
//! file in the same folder, renamed into place, with the permissions of an ordinary new file).

use std::path::{Path, PathBuf};

use image::codecs::gif::{GifEncoder, Repeat};
use image::codecs::png::PngEncoder;
use image::{Delay, Frame, ImageEncoder, RgbaImage};

use super::RenderError;
use crate::export::ExportError;

/// Encodes with `fill` into memory, then writes `path` atomically.
fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut Vec<u8>) -> Result<(), RenderError>,
) -> Result<(), RenderError> {
    let mut bytes = Vec::new();
    fill(&mut bytes)?;
    crate::export::write_atomic(path, |w| w.write_all(&bytes)).map_err(|e| RenderError::Io {
        path: path.to_path_buf(),
        source: match e {
            ExportError::Io { source, .. } => source,
            other => std::io::Error::other(other.to_string()),
        },
    })
}

/// Writes one picture as an 8-bit sRGB RGBA PNG.
///
/// # Errors
/// [`RenderError::Io`] or [`RenderError::Encode`], naming the file.
pub fn write_png(image: &RgbaImage, path: &Path) -> Result<(), RenderError> {
    write_atomic(path, |w| {
        PngEncoder::new(w)
            .write_image(
                image.as_raw(),
                image.width(),
                image.height(),
                image::ExtendedColorType::Rgba8,
            )
            .map_err(|source| RenderError::Encode {
                path: path.to_path_buf(),
                source,
            })
    })
}

/// Writes frames as `dir/STEM_0000.png`, `dir/STEM_0001.png`, ... (four digits, more when
/// needed) and returns the paths in order. The folder must exist.
///
/// # Errors
/// As [`write_png`].
pub fn write_png_sequence(
    frames: &[RgbaImage],
    dir: &Path,
    stem: &str,
) -> Result<Vec<PathBuf>, RenderError> {
    let digits = frames.len().saturating_sub(1).to_string().len().max(4);
    frames
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let path = dir.join(format!("{stem}_{k:0digits$}.png"));
            write_png(f, &path).map(|()| path)
        })
        .collect()
}

/// Writes frames as a looping animated GIF, `frame_ms` milliseconds per frame (GIF keeps
/// hundredths of a second). Colours are quantised to a palette per frame.
///
/// # Errors
/// As [`write_png`]; [`RenderError::BadSetting`] for no frames or frames of unequal sizes.
pub fn write_gif(frames: &[RgbaImage], path: &Path, frame_ms: u32) -> Result<(), RenderError> {
    let first = frames
        .first()
        .ok_or_else(|| RenderError::BadSetting("an animation needs at least one frame".into()))?;
    if frames.iter().any(|f| f.dimensions() != first.dimensions()) {
        return Err(RenderError::BadSetting(
            "animation frames differ in size".into(),
        ));
    }
    let enc = |source| RenderError::Encode {
        path: path.to_path_buf(),
        source,
    };
    write_atomic(path, |w| {
        let mut encoder = GifEncoder::new_with_speed(w, 10);
        encoder.set_repeat(Repeat::Infinite).map_err(enc)?;
        for f in frames {
            let delay = Delay::from_numer_denom_ms(frame_ms.max(10), 1);
            encoder
                .encode_frame(Frame::from_parts(f.clone(), 0, 0, delay))
                .map_err(enc)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::Rgba;

    fn frame(v: u8) -> RgbaImage {
        RgbaImage::from_pixel(8, 6, Rgba([v, 255 - v, 30, 255]))
    }

    #[test]
    fn png_round_trips_and_sequence_is_numbered() {
        let dir = tempfile::tempdir().unwrap();
        let img = frame(200);
        let p = dir.path().join("a.png");
        write_png(&img, &p).unwrap();
        let back = image::open(&p).unwrap().to_rgba8();
        assert_eq!(back, img);
        let paths = write_png_sequence(&[frame(1), frame(2), frame(3)], dir.path(), "t").unwrap();
        let names: Vec<_> = paths
            .iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["t_0000.png", "t_0001.png", "t_0002.png"]);
        assert_eq!(image::open(&paths[2]).unwrap().to_rgba8(), frame(3));
    }

    #[test]
    fn gif_has_all_frames() {
        use image::AnimationDecoder;
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.gif");
        write_gif(&[frame(0), frame(120), frame(250)], &p, 50).unwrap();
        let file = std::io::BufReader::new(std::fs::File::open(&p).unwrap());
        let dec = image::codecs::gif::GifDecoder::new(file).unwrap();
        let frames = dec.into_frames().collect_frames().unwrap();
        assert_eq!(frames.len(), 3);
        assert_eq!(frames[1].delay().numer_denom_ms(), (50, 1));
        let px = frames[2].buffer().get_pixel(3, 3).0;
        assert!(
            (px[0] as i32 - 250).abs() <= 8 && (px[1] as i32 - 5).abs() <= 8,
            "{px:?}"
        );
        assert!(write_gif(&[], &p, 50).is_err());
        assert!(write_gif(&[frame(0), RgbaImage::new(3, 3)], &p, 50).is_err());
    }

    #[test]
    fn unwritable_path_names_the_file() {
        let e = write_png(&frame(0), Path::new("/nonexistent-dir/x.png")).unwrap_err();
        assert!(e.to_string().contains("/nonexistent-dir/x.png"), "{e}");
    }
}
