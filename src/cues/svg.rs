//! The cue picture as SVG (vector): footprints, ghosts, key poses and the body as shaded
//! round-capped limbs (far to near), noise waves as 1-pixel outlines, arrows as filled
//! ribbon segments coloured by speed with their heads, drawn last so the body never hides
//! them. Orthographic, seen by a [`CueCamera`], fitted to the picture with a 5 % margin.

use std::fmt::Write;

use nalgebra::Point3;

use super::analysis::Cues;
use super::body_drawing::body_outline;
use super::camera::CueCamera;
use super::footsteps::Footprint;
use super::geometry::{foot_colour, print_outline};
use super::options::Show;
use super::ribbons::Ribbon;
use super::translation_arrows::speed_colour;
use crate::body::BodyModel;

/// Size and contents of an SVG picture.
#[derive(Clone, Debug, PartialEq)]
pub struct SvgOptions {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// What it shows.
    pub show: Show,
    /// Title (the `<title>` element).
    pub title: String,
}

/// `#rrggbb` of sRGB components in `[0, 1]`.
fn hex(c: [f64; 3]) -> String {
    let b = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
    format!("#{:02x}{:02x}{:02x}", b(c[0]), b(c[1]), b(c[2]))
}

/// Escapes text for XML.
fn xml_text(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// World to picture: the camera and the fit.
struct Frame {
    camera: CueCamera,
    centre: (f64, f64),
    scale: f64,
    size: (f64, f64),
}

impl Frame {
    fn new(camera: CueCamera, points: &[(Point3<f64>, f64)], size: (f64, f64)) -> Frame {
        let (mut lo, mut hi) = (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for (p, r) in points {
            let (x, y, _) = camera.project(p);
            lo = (lo.0.min(x - r), lo.1.min(y - r));
            hi = (hi.0.max(x + r), hi.1.max(y + r));
        }
        if !lo.0.is_finite() {
            lo = (-1.0, -1.0);
            hi = (1.0, 1.0);
        }
        let (dx, dy) = ((hi.0 - lo.0).max(1e-6), (hi.1 - lo.1).max(1e-6));
        let scale = (0.9 * size.0 / dx).min(0.9 * size.1 / dy);
        Frame {
            camera,
            centre: ((lo.0 + hi.0) / 2.0, (lo.1 + hi.1) / 2.0),
            scale,
            size,
        }
    }

    /// Picture coordinates (pixels, y down) and depth.
    fn at(&self, p: &Point3<f64>) -> (f64, f64, f64) {
        let (x, y, d) = self.camera.project(p);
        (
            self.size.0 / 2.0 + (x - self.centre.0) * self.scale,
            self.size.1 / 2.0 - (y - self.centre.1) * self.scale,
            d,
        )
    }

    /// An SVG path through `points`, closed when `close`.
    fn path(&self, points: &[Point3<f64>], close: bool) -> String {
        let mut d = String::new();
        for (i, p) in points.iter().enumerate() {
            let (x, y, _) = self.at(p);
            let _ = write!(d, "{}{x:.2},{y:.2} ", if i == 0 { 'M' } else { 'L' });
        }
        if close {
            d.push('Z');
        }
        d
    }
}

/// The body at one frame as depth-sorted limbs inside a group of opacity `alpha`.
fn body_group(
    out: &mut String,
    f: &Frame,
    model: &BodyModel,
    joints: &[Point3<f64>],
    fill: &str,
    alpha: f64,
) {
    let mut limbs: Vec<(f64, String)> = body_outline(model, joints)
        .iter()
        .map(|c| {
            let (ax, ay, ad) = f.at(&c.a);
            let (bx, by, bd) = f.at(&c.b);
            let w = (c.radius_a + c.radius_b) * f.scale;
            let line = format!(
                "<line x1=\"{ax:.2}\" y1=\"{ay:.2}\" x2=\"{bx:.2}\" y2=\"{by:.2}\" stroke-width=\"{:.2}\"/>",
                w.max(1.0)
            );
            ((ad + bd) / 2.0, line)
        })
        .collect();
    limbs.sort_by(|a, b| b.0.total_cmp(&a.0));
    let _ = writeln!(out, "<g opacity=\"{alpha:.4}\" stroke-linecap=\"round\">");
    for (_, line) in &limbs {
        // A dark rim under a lighter core: shaded limbs.
        let rim = line.replace("stroke-width=\"", "stroke=\"#4a4a52\" stroke-width=\"");
        let _ = writeln!(out, "{rim}");
    }
    for (_, line) in &limbs {
        let core = line
            .replace("<line ", &format!("<line stroke=\"{fill}\" "))
            .replace("stroke-width=\"", "data-core=\"1\" stroke-width=\"");
        // Core 2 px narrower than the rim.
        let core = shrink_stroke(&core, 2.0);
        let _ = writeln!(out, "{core}");
    }
    let _ = writeln!(out, "</g>");
}

/// `line` with its stroke width reduced by `by` pixels (at least 0.5).
fn shrink_stroke(line: &str, by: f64) -> String {
    let key = "stroke-width=\"";
    let Some(start) = line.find(key).map(|i| i + key.len()) else {
        return line.to_owned();
    };
    let end = line[start..]
        .find('"')
        .map(|e| start + e)
        .unwrap_or(line.len());
    let w: f64 = line[start..end].parse().unwrap_or(1.0);
    format!("{}{:.2}{}", &line[..start], (w - by).max(0.5), &line[end..])
}

/// An arrow ribbon: a polygon per body segment in its speed colour, the head, an outline.
fn ribbon_paths(out: &mut String, f: &Frame, r: &Ribbon, index: usize) {
    let _ = writeln!(out, "<g class=\"arrow\">");
    for i in 0..r.centre.len().saturating_sub(1) {
        let quad = [r.left(i), r.left(i + 1), r.right(i + 1), r.right(i)];
        let c = hex(speed_colour(index, (r.shade[i] + r.shade[i + 1]) / 2.0));
        let _ = writeln!(
            out,
            "<path d=\"{}\" fill=\"{c}\" stroke=\"{c}\" stroke-width=\"0.6\"/>",
            f.path(&quad, true)
        );
    }
    let head = hex(speed_colour(index, *r.shade.last().unwrap_or(&1.0)));
    let _ = writeln!(
        out,
        "<path d=\"{}\" fill=\"{head}\"/>",
        f.path(&r.head, true)
    );
    let _ = writeln!(
        out,
        "<path d=\"{}\" fill=\"none\" stroke=\"#222\" stroke-width=\"1\" stroke-linejoin=\"round\"/>",
        f.path(&r.outline(), true)
    );
    let _ = writeln!(out, "</g>");
}

/// A footprint: its outline in the foot's colour and its step number along the foot.
fn footprint_paths(out: &mut String, f: &Frame, p: &Footprint, outline: &[Point3<f64>]) {
    let c = foot_colour(p.side);
    let rim = hex([c[0] * 0.6, c[1] * 0.6, c[2] * 0.6]);
    let _ = writeln!(
        out,
        "<path class=\"footprint\" d=\"{}\" fill=\"{}\" stroke=\"{rim}\" stroke-width=\"1\"/>",
        f.path(outline, true),
        hex(c)
    );
    let (cx, cy, _) = f.at(&p.centre());
    let (tx, ty, _) = f.at(&(p.centre() + p.axis() * 0.05));
    let angle = (ty - cy).atan2(tx - cx).to_degrees() + 90.0;
    let size = (0.06 * f.scale).clamp(8.0, 40.0);
    let _ = writeln!(
        out,
        "<text x=\"0\" y=\"0\" transform=\"translate({cx:.2} {cy:.2}) rotate({angle:.1})\" font-family=\"sans-serif\" font-size=\"{size:.1}\" text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"#111\">{}</text>",
        p.number
    );
}

/// The SVG picture of `cues` seen by `camera` (see the module doc).
pub fn cue_svg(cues: &Cues, model: &BodyModel, camera: &CueCamera, options: &SvgOptions) -> String {
    let show = options.show;
    let view = camera.view;
    let pose = cues.chosen.pose;
    let mut frames: Vec<(usize, f64)> = Vec::new();
    if show.ghosts {
        frames.extend(cues.ghosts.iter().rev().map(|g| (g.frame, g.alpha)));
    }
    if show.key_poses {
        frames.extend(cues.key_poses.iter().map(|&k| (k, 0.9)));
    }
    if show.body {
        frames.push((pose, 1.0));
    }
    let mut ribbons: Vec<(Ribbon, usize)> = Vec::new();
    if show.arrows {
        let n = cues.translation_arrows.len();
        ribbons.extend(
            cues.translation_arrows
                .iter()
                .enumerate()
                .filter_map(|(k, a)| Some((a.ribbon(&view)?, k))),
        );
        ribbons.extend(
            cues.rotation_arrows
                .iter()
                .enumerate()
                .filter_map(|(k, a)| Some((a.ribbon(&view)?, n + k))),
        );
    }
    if show.key_poses {
        ribbons.extend(
            cues.key_arrows
                .iter()
                .enumerate()
                .filter_map(|(k, a)| Some((a.ribbon(&view)?, k))),
        );
    }
    if show.footsteps {
        ribbons.extend(
            cues.foot_arrows
                .iter()
                .filter_map(|a| Some((a.ribbon(&view)?, 7))),
        );
    }
    let waves: Vec<(Vec<Point3<f64>>, f64)> = if show.waves {
        cues.noise_waves
            .iter()
            .flat_map(|w| w.outlines(&view))
            .collect()
    } else {
        Vec::new()
    };
    let prints: Vec<_> = if show.footsteps {
        cues.footprints
            .iter()
            .map(|p| (p, print_outline(&p.heel, &p.toe)))
            .collect()
    } else {
        Vec::new()
    };
    // Everything drawn, for the fit.
    let mut extent: Vec<(Point3<f64>, f64)> = Vec::new();
    for &(frame, _) in &frames {
        extent.extend(
            body_outline(model, &cues.positions[frame])
                .iter()
                .flat_map(|c| [(c.a, c.radius_a), (c.b, c.radius_b)]),
        );
    }
    extent.extend(
        ribbons
            .iter()
            .flat_map(|(r, _)| r.outline())
            .map(|p| (p, 0.0)),
    );
    extent.extend(waves.iter().flat_map(|(l, _)| l.iter().map(|p| (*p, 0.0))));
    extent.extend(prints.iter().flat_map(|(_, o)| o.iter().map(|p| (*p, 0.0))));
    let (w, h) = (options.width as f64, options.height as f64);
    let f = Frame::new(*camera, &extent, (w, h));

    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">"
    );
    let _ = writeln!(out, "<title>{}</title>", xml_text(&options.title));
    let _ = writeln!(out, "<rect width=\"{w}\" height=\"{h}\" fill=\"#fbfaf7\"/>");
    for (p, outline) in &prints {
        footprint_paths(&mut out, &f, p, outline);
    }
    for &(frame, alpha) in &frames {
        let fill = if frame == pose && show.body {
            "#dcdce2"
        } else {
            "#b8c0d0"
        };
        body_group(&mut out, &f, model, &cues.positions[frame], fill, alpha);
    }
    for (line, alpha) in &waves {
        let _ = writeln!(
            out,
            "<path class=\"wave\" d=\"{}\" fill=\"none\" stroke=\"#222\" stroke-width=\"1\" opacity=\"{alpha:.3}\"/>",
            f.path(line, false)
        );
    }
    for (r, k) in &ribbons {
        ribbon_paths(&mut out, &f, r, *k);
    }
    let _ = writeln!(out, "</svg>");
    out
}
