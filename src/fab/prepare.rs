//! The print-preparation pipeline: scene in metres to one placed, checked solid in mm.
//!
//! Steps, in order: import every part (repairing or rejecting bad ones) at life size in mm;
//! union them (balanced tree); orient; scale (explicit height or scale, or a default longest
//! side reduced to fit the tray); thicken walls below the printer's minimum; join floating
//! components with struts or posts to a base; place on the tray; check.

use super::check::{check_with_wall, PrintReport, StageTime, DEGENERATE_AREA_MM2};
use super::connect_parts::{strut, struts, Component};
use super::inner_shells::{drop_cavities_and_slivers, fill_cavities};
use super::manifold_io::{bounds, status_text, to_mesh, transform, with_colour};
use super::orient_place::{fits, orientation, place, quarter_turn, Orient};
use super::print_scale::{room, scale_for};
use super::thicken_walls::thicken;
use super::tiny_triangles::collapse_tiny_triangles;
use super::union_parts::{import_part, union_all, union_into};
use super::wall_thickness::{
    summarise, summarise_samples, thickness_map, thickness_map_near, ThicknessMap, WallThickness,
};
use super::walls_after_change::{changed_triangles, Walls};
use super::{PrepareError, Profile};
use crate::mesh::{Mesh, Scene, Solid, SolidMm};
use crate::units::MM_PER_M;
use manifold_rust::linalg::Vec3;
use manifold_rust::manifold::Manifold;
use manifold_rust::types::Error as EngineError;
use nalgebra::{Matrix3, Point3, Vector3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Walls under `min_wall_mm * (1 + THIN_ALLOWANCE)` are thickened (the check still compares
/// with `min_wall_mm`): 2 %, the most that the clean-up of tiny boolean triangles was seen to
/// shorten a ray across a wall (0.6 % on CMU 01_01 for the J750).
pub const THIN_ALLOWANCE: f64 = 0.02;

/// What to put under the sculpture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Base {
    /// No base where the printer does not need one (its profile's `needs_flat_base` is
    /// false), otherwise a [`Base::Plate`] (default). Floating parts are joined by struts
    /// either way.
    #[default]
    Auto,
    /// No base: floating components are joined to the main body by struts.
    None,
    /// A rectangular plate under the footprint; every component gets a post down to it.
    Plate,
    /// A round disc under the footprint; every component gets a post down to it.
    Disc,
}

/// Options of [`prepare_with`]; [`Default`] gives the documented defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PrepareOptions {
    /// Height of the print after orienting, mm. Default `None`. At most one of `height_mm`
    /// and `scale` may be given.
    pub height_mm: Option<f64>,
    /// Print size as a fraction of life size (`0.1` is 1:10; a metre becomes 100 mm).
    /// Default `None`.
    pub scale: Option<f64>,
    /// Longest side of the print when neither `height_mm` nor `scale` is given, mm; reduced
    /// (with a note) if the tray is smaller. Default 150.
    pub longest_side_mm: f64,
    /// Orientation on the tray. Default [`Orient::AsIs`].
    pub orient: Orient,
    /// Base under the sculpture. Default [`Base::Auto`].
    pub base: Base,
    /// Thicken walls thinner than the profile's `min_wall_mm`. Default `true`.
    pub thicken_walls: bool,
    /// Thin walls are grown to `min_wall_mm * wall_margin` (>= 1), so that they stay above
    /// the minimum after tessellation and printing tolerance. Default 1.1.
    pub wall_margin: f64,
    /// Thickening rounds at most (each re-measures the surface its pieces changed and
    /// dilates what is still thin). Default 5.
    pub max_thicken_rounds: usize,
    /// Join floating components (struts, or posts to a base). Default `true`.
    pub connect_floating: bool,
    /// Diameter of struts and posts, mm. Default `None`: 1.5 x max(min wall, min feature).
    pub strut_diameter_mm: Option<f64>,
}

impl Default for PrepareOptions {
    fn default() -> Self {
        PrepareOptions {
            height_mm: None,
            scale: None,
            longest_side_mm: 150.0,
            orient: Orient::AsIs,
            base: Base::Auto,
            thicken_walls: true,
            wall_margin: 1.1,
            max_thicken_rounds: 5,
            connect_floating: true,
            strut_diameter_mm: None,
        }
    }
}

/// A solid ready to print, in **millimetres**, placed in the tray frame (origin at a tray
/// corner, `min z = 0`, centred in x and y), with its checks.
#[derive(Clone, Debug)]
pub struct PrintJob {
    /// The solid, in millimetres (closed, outward, edge-manifold; vertex colours carried
    /// from the scene's parts).
    pub solid_mm: SolidMm,
    /// The checks and measurements.
    pub report: PrintReport,
    /// The printer profile's name.
    pub profile_name: String,
}

/// Prepares `scene` for `profile` with the default [`PrepareOptions`].
///
/// # Errors
/// See [`prepare_with`].
///
/// # Example
/// ```no_run
/// # fn demo(scene: &mosculp::mesh::Scene) -> Result<(), Box<dyn std::error::Error>> {
/// let profile = mosculp::fab::Profile::load("j750")?;
/// let job = mosculp::fab::prepare(scene, &profile)?;
/// println!("{}", job.report);
/// # Ok(()) }
/// ```
pub fn prepare(scene: &Scene, profile: &Profile) -> Result<PrintJob, PrepareError> {
    prepare_with(scene, profile, &PrepareOptions::default())
}

fn engine_ok(m: &Manifold, stage: &'static str) -> Result<(), PrepareError> {
    if m.status() == EngineError::NoError {
        Ok(())
    } else {
        Err(PrepareError::Engine {
            stage,
            status: status_text(m.status()).to_string(),
        })
    }
}

fn check_options(o: &PrepareOptions) -> Result<(), PrepareError> {
    let positive = |option: &'static str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(PrepareError::InvalidOption {
                option,
                reason: format!("must be positive, got {v}"),
            })
        }
    };
    if o.height_mm.is_some() && o.scale.is_some() {
        return Err(PrepareError::InvalidOption {
            option: "height_mm",
            reason: "and `scale` cannot both be given".into(),
        });
    }
    if let Some(h) = o.height_mm {
        positive("height_mm", h)?;
    }
    if let Some(s) = o.scale {
        positive("scale", s)?;
    }
    positive("longest_side_mm", o.longest_side_mm)?;
    if !(o.wall_margin.is_finite() && o.wall_margin >= 1.0) {
        return Err(PrepareError::InvalidOption {
            option: "wall_margin",
            reason: format!("must be at least 1, got {}", o.wall_margin),
        });
    }
    if let Some(d) = o.strut_diameter_mm {
        positive("strut_diameter_mm", d)?;
    }
    Ok(())
}

/// Wall-clock time per step, for the report.
struct Clock {
    last: Instant,
    times: Vec<StageTime>,
}

impl Clock {
    fn start() -> Clock {
        Clock {
            last: Instant::now(),
            times: Vec::new(),
        }
    }

    /// Ends the step `stage` (begun at the previous lap).
    fn lap(&mut self, stage: &'static str) {
        let now = Instant::now();
        self.times.push(StageTime {
            stage,
            seconds: (now - self.last).as_secs_f64(),
        });
        self.last = now;
    }
}

/// The base actually used.
pub(crate) fn resolve_base(base: Base, profile: &Profile) -> Base {
    match base {
        Base::Auto if profile.needs_flat_base => Base::Plate,
        Base::Auto => Base::None,
        b => b,
    }
}

/// Plate thickness and margin around the footprint, mm.
pub(crate) fn base_dims(profile: &Profile) -> (f64, f64) {
    (
        (2.0 * profile.min_wall_mm).max(2.0),
        (2.0 * profile.min_wall_mm).max(3.0),
    )
}

/// Prepares `scene` (metres) for `profile`: one closed solid in mm on the tray, with walls at
/// least the printer's minimum, floating parts joined, and a report of every check.
///
/// # Errors
/// [`PrepareError::EmptyScene`]; [`PrepareError::BadPart`] for a part with holes (parts that
/// are non-manifold or self-intersecting are repaired, with a note in the report);
/// [`PrepareError::InvalidOption`]; [`PrepareError::DoesNotFit`] when an explicit
/// `height_mm` or `scale` makes the print larger than the tray (the message says by how
/// much); [`PrepareError::Engine`] / [`PrepareError::NotSolid`] for internal failures.
pub fn prepare_with(
    scene: &Scene,
    profile: &Profile,
    options: &PrepareOptions,
) -> Result<PrintJob, PrepareError> {
    check_options(options)?;
    if scene.parts.is_empty() {
        return Err(PrepareError::EmptyScene);
    }
    let mut notes = Vec::new();
    let mut clock = Clock::start();
    // 1. Import at life size in mm and unite.
    let imported = scene
        .parts
        .par_iter()
        .map(|p| import_part(p, MM_PER_M))
        .collect::<Result<Vec<_>, _>>()?;
    for (part, imp) in scene.parts.iter().zip(&imported) {
        if let Some(r) = &imp.repair {
            notes.push(format!("part `{}`: {r}", part.name));
        }
    }
    let mut cavities: usize = imported.iter().map(|i| i.cavities).sum();
    // Parts can enclose air together, and a repair can enclose some: only one part that
    // needed none is free of cavities already.
    let cavity_free = imported.len() == 1 && imported[0].repair.is_none();
    clock.lap("import");
    let life = union_all(imported.into_iter().map(|i| i.solid).collect());
    engine_ok(&life, "union")?;
    // Made solid before anything measures walls or counts pieces (see `inner_shells`).
    let life = if cavity_free {
        life
    } else {
        let (filled, n) = fill_cavities(life);
        cavities += n;
        filled
    };
    if cavities > 0 {
        notes.push(format!(
            "filled {cavities} enclosed cavit{} (made solid)",
            if cavities == 1 { "y" } else { "ies" }
        ));
    }
    let Some((lo, hi)) = bounds(&life) else {
        return Err(PrepareError::EmptyScene);
    };
    clock.lap("union");
    // 2. Orient.
    let band = 0.002 * (hi - lo).norm();
    let rot = orientation(&life, options.orient, band).into_inner();
    let turned = transform(&life, &rot, &Vector3::zeros());
    let Some((tlo, thi)) = bounds(&turned) else {
        return Err(PrepareError::EmptyScene);
    };
    let life_size = thi - tlo;
    // 3. Scale. Room is kept for the base and for thickening.
    let base = resolve_base(options.base, profile);
    let (plate_t, plate_margin) = base_dims(profile);
    let target_wall = profile.min_wall_mm * options.wall_margin;
    let tray = profile.tray();
    let room = room(profile, options);
    let scale = scale_for(&(life_size / MM_PER_M), profile, options);
    if let Some(shrink) = scale.shrunk {
        notes.push(format!(
            "reduced from a longest side of {:.1} mm to {:.1} mm to fit the {} tray",
            options.longest_side_mm,
            options.longest_side_mm * shrink,
            profile.name
        ));
    }
    // The solid is at life size in mm already: `k` is print over life size.
    let k = scale.mm_per_m / MM_PER_M;
    let size = life_size * k;
    let quarter = match fits(&size, &room) {
        Some(q) => q,
        None => {
            return Err(PrepareError::DoesNotFit(too_big(
                &size, &room, &tray, options,
            )))
        }
    };
    let mut linear = rot * k;
    if quarter {
        linear = quarter_turn() * linear;
        notes.push("turned a quarter about z to fit the tray".into());
    }
    let mut solid = transform(&life, &linear, &Vector3::zeros());
    engine_ok(&solid, "scaling")?;
    clock.lap("orient_scale");
    // 4. Thicken thin walls. Adding material only lengthens the inward rays of the surface
    // that stays, so after a round only the surface near its pieces is measured again.
    let mut wall_before: Option<WallThickness> = None;
    // The wall samples of the solid as it is now, while they are still valid for it.
    let mut measured: Option<Walls> = None;
    if options.thicken_walls {
        let mut mesh = cleaned_mesh(&solid, profile);
        let first_map = thickness_map(&mesh, profile.min_wall_mm);
        // The map of the last round, near its pieces.
        let mut latest: Option<ThicknessMap> = None;
        wall_before = Some(summarise(&first_map, profile.min_wall_mm));
        // Walls only just over the minimum are grown too: the clean-up after the booleans
        // turns facets near the tiny triangles it collapses, which moves a ray's exit by a
        // fraction of a percent.
        let thin_below = profile.min_wall_mm * (1.0 + THIN_ALLOWANCE);
        let mut summary = summarise(&first_map, thin_below);
        measured = Some(Walls {
            samples: first_map.samples().copied().collect(),
        });
        clock.lap("walls");
        // Every region any round changed, and the widest margin a round measured around its
        // regions again.
        let mut changed = Vec::new();
        let mut changed_margin = 0.0;
        for round in 0..options.max_thicken_rounds {
            if summary.passes() {
                break;
            }
            // What is still thin after a round is mostly where its pieces only just met the
            // surface, so pieces grow past the target (1.5x from the first round: the full CMU
            // 01_01 clip for the J750 takes 2 rounds, against 4 at 1x), and later rounds by
            // more, so that they swallow those spots.
            let grown = target_wall * (1.5 + 0.5 * round as f64);
            let map = latest.as_ref().unwrap_or(&first_map);
            let Some(t) = thicken(&solid, &mesh, map, thin_below, grown) else {
                break;
            };
            engine_ok(&t.solid, "thickening")?;
            // Pieces that meet around a pocket of air enclose it: made solid before the
            // walls are measured again or pieces are counted.
            let (filled, pockets) = fill_cavities(t.solid);
            notes.push(format!(
                "round {}: thickened {} samples under {thin_below:.2} mm (thinnest {:.3} mm) with {} pieces to {:.2} mm{}",
                round + 1,
                summary.below,
                summary.min_mm.unwrap_or(0.0),
                t.pieces,
                grown,
                if pockets > 0 {
                    format!(", filled {pockets} enclosed pocket{}", plural(pockets))
                } else {
                    String::new()
                }
            ));
            solid = filled;
            mesh = cleaned_mesh(&solid, profile);
            let map = thickness_map_near(&mesh, &t.regions, 2.0 * grown, profile.min_wall_mm);
            summary = summarise(&map, thin_below);
            latest = Some(map);
            changed.extend(t.regions);
            changed_margin = 2.0 * grown;
            clock.lap("thicken");
        }
        if !changed.is_empty() {
            measured = measured
                .map(|w| w.after_change(&mesh, &changed, changed_margin, profile.min_wall_mm));
            clock.lap("walls");
        }
    }
    // 5. Join floating components.
    let strut_d = options
        .strut_diameter_mm
        .unwrap_or(1.5 * profile.min_wall_mm.max(profile.min_feature_mm));
    // Where struts or a base added material to the solid that `measured` describes (mm).
    let mut added: Vec<BoxMm> = Vec::new();
    let mut parts = solid.decompose();
    if parts.len() > 1 {
        parts.sort_by(|a, b| b.volume().total_cmp(&a.volume()));
    }
    match base {
        Base::Plate | Base::Disc => {
            let comps: Vec<Component> = parts.into_par_iter().map(Component::new).collect();
            let (with_base, posts, boxes) = add_base(
                &solid,
                &comps,
                base,
                (plate_t, plate_margin),
                strut_d,
                options.connect_floating,
            );
            solid = with_base;
            added = boxes;
            engine_ok(&solid, "base")?;
            notes.push(format!(
                "added a {} base {plate_t:.1} mm thick{}",
                if base == Base::Plate { "plate" } else { "disc" },
                if posts > 0 {
                    format!(" with {posts} post{} {strut_d:.2} mm thick", plural(posts))
                } else {
                    String::new()
                }
            ));
        }
        _ if parts.len() > 1 && options.connect_floating => {
            let n = parts.len();
            let comps: Vec<Component> = parts.into_par_iter().map(Component::new).collect();
            let (bars, links) = struts(&comps, strut_d);
            let longest = links.iter().map(|l| l.gap).fold(0.0, f64::max);
            added = boxes_of(&bars);
            solid = union_into(&solid, bars);
            engine_ok(&solid, "struts")?;
            notes.push(format!(
                "joined {} floating component{} with {} strut{} {strut_d:.2} mm thick (longest gap {longest:.1} mm)",
                n - 1,
                plural(n - 1),
                links.len(),
                plural(links.len())
            ));
        }
        _ => {}
    }
    clock.lap("connect");
    // 6. Place on the tray.
    let (placed, _) = place(&solid, &Matrix3::identity(), &tray);
    engine_ok(&placed, "placement")?;
    let placed_mesh = to_mesh(&placed);
    // Slivers: under 5% of a cube of the printer's minimum feature.
    let (mut mesh, cavities, slivers) =
        drop_cavities_and_slivers(placed_mesh.clone(), 0.05 * profile.min_feature_mm.powi(3));
    // Tiny triangles (a few ten-thousandths of a mm across) that the booleans leave where
    // surfaces cross near a vertex would become zero-area facets in a float STL.
    let tiny = clean_up(&mut mesh, profile);
    // The engine's parallel booleans emit vertices and triangles in an order that varies
    // from run to run; the same print must be the same file. The clean-up sorted the mesh
    // already: again only when it changed it.
    if tiny > 0 {
        mesh.sort_canonically();
        notes.push(format!(
            "collapsed {tiny} tiny triangle{} left by the booleans",
            plural(tiny)
        ));
    }
    if cavities > 0 {
        notes.push(format!(
            "filled {cavities} enclosed cavit{} left by thickening (made solid)",
            if cavities == 1 { "y" } else { "ies" }
        ));
    }
    if slivers > 0 {
        notes.push(format!(
            "removed {slivers} flat zero-volume shell{} left by the booleans",
            plural(slivers)
        ));
    }
    clock.lap("place");
    // The walls measured before (or after thickening) still hold, moved with the solid,
    // except near what struts, a base or the clean-up changed (struts and bases only add
    // material, like thickening: see `walls_after_change`). They are measured during the
    // check (its step time includes them).
    let measure_wall = || {
        let walls_after = match (measured, bounds(&solid), bounds(&placed)) {
            (Some(w), Some((a, _)), Some((b, _))) => {
                let shift = b - a;
                let mut changed = changed_triangles(&placed_mesh, &mesh);
                changed.extend(added.iter().map(|(lo, hi)| (lo + shift, hi + shift)));
                // A wall's width around the clean-up's changes; around struts and posts,
                // where the new surface meets the old, two of their diameters.
                let margin = if added.is_empty() {
                    profile.min_wall_mm
                } else {
                    profile.min_wall_mm.max(2.0 * strut_d)
                };
                w.shifted(&shift)
                    .after_change(&mesh, &changed, margin, profile.min_wall_mm)
            }
            _ => Walls {
                samples: thickness_map(&mesh, profile.min_wall_mm)
                    .samples()
                    .copied()
                    .collect(),
            },
        };
        summarise_samples(walls_after.samples.iter(), profile.min_wall_mm)
    };
    let mut report = check_with_wall(&mesh, profile, measure_wall);
    clock.lap("check");
    report.wall_before = wall_before;
    report.scale = Some(k);
    report.notes.extend(notes);
    let solid_mm = SolidMm::new(Solid::new(mesh)?, 1.0)?;
    clock.lap("solid");
    report.timings = clock.times;
    Ok(PrintJob {
        solid_mm,
        report,
        profile_name: profile.name.clone(),
    })
}

/// Collapses the tiny triangles that booleans leave where surfaces cross near a vertex (they
/// would be zero-area facets, or close up, in a float STL): under [`DEGENERATE_AREA_MM2`],
/// or with an edge a few float ulps long at the tray's size; returns how many. Deterministic.
fn clean_up(mesh: &mut Mesh, profile: &Profile) -> usize {
    // The engine's parallel booleans emit triangles in an order that varies from run to run,
    // and which tiny triangle is collapsed first decides the result: canonical order first.
    mesh.sort_canonically();
    let f32_edge = 8.0 * f64::from(f32::EPSILON) * profile.tray().max();
    // A collapse can unblock another (or leave a new cap): a few passes, until none is left.
    let mut total = 0;
    for _ in 0..CLEAN_UP_PASSES {
        let n = collapse_tiny_triangles(
            mesh,
            DEGENERATE_AREA_MM2,
            0.1 * profile.layer_min_mm,
            f32_edge,
        );
        total += n;
        if n == 0 {
            break;
        }
    }
    total
}

/// Passes of the tiny-triangle clean-up at most.
const CLEAN_UP_PASSES: usize = 4;

/// The mesh of `solid` as it will be printed: cleaned up ([`clean_up`]), for measuring walls.
/// The clean-up turns the facets around what it collapses, which moves their inward rays'
/// exits by up to a few percent of a wall, so walls are measured after it.
fn cleaned_mesh(solid: &Manifold, profile: &Profile) -> Mesh {
    let mut mesh = to_mesh(solid);
    clean_up(&mut mesh, profile);
    mesh
}

fn plural(n: usize) -> &'static str {
    if n == 1 {
        ""
    } else {
        "s"
    }
}

/// The "does not fit" message: size against room, by how much in each direction.
fn too_big(
    size: &Vector3<f64>,
    room: &Vector3<f64>,
    tray: &Vector3<f64>,
    o: &PrepareOptions,
) -> String {
    let what = match (o.height_mm, o.scale) {
        (Some(h), _) => format!("at a height of {h} mm"),
        (_, Some(s)) => format!("at scale {s}"),
        _ => "at the requested size".into(),
    };
    let over: Vec<String> = [("wide (x)", 0), ("deep (y)", 1), ("tall (z)", 2)]
        .iter()
        .filter(|(_, k)| size[*k] > room[*k])
        .map(|(name, k)| format!("{:.1} mm too {name}", size[*k] - room[*k]))
        .collect();
    format!(
        "{what} the print is {:.1} x {:.1} x {:.1} mm, but the tray ({:.0} x {:.0} x {:.0} mm, less room for the base and walls) holds {:.1} x {:.1} x {:.1} mm: {}",
        size.x, size.y, size.z, tray.x, tray.y, tray.z, room.x, room.y, room.z,
        if over.is_empty() { "too large even turned a quarter".to_string() } else { over.join(", ") }
    )
}

/// Adds a plate or disc (`(thickness, margin)` in mm) under `solid` and, when `posts`, a
/// vertical post from the lowest point of every component that does not reach the plate.
/// Returns the solid, the number of posts, and the boxes of the plate and posts.
fn add_base(
    solid: &Manifold,
    comps: &[Component],
    base: Base,
    (thickness, margin): (f64, f64),
    post_d: f64,
    posts: bool,
) -> (Manifold, usize, Vec<BoxMm>) {
    let Some((lo, hi)) = bounds(solid) else {
        return (solid.clone(), 0, Vec::new());
    };
    // The sculpture's lowest point sinks a little into the plate so they weld.
    let sink = 0.25 * thickness;
    let top = lo.z + sink;
    let bottom = top - thickness;
    let colour = comps
        .first()
        .map_or([0.8, 0.8, 0.8, 1.0], |c| c.colour_near(&c.lowest()));
    let plate = match base {
        Base::Disc => {
            let centre = Point3::from((lo.coords + hi.coords) * 0.5);
            let r = 0.5 * ((hi.x - lo.x).hypot(hi.y - lo.y)) + margin;
            strut(
                &Point3::new(centre.x, centre.y, bottom),
                &Point3::new(centre.x, centre.y, top),
                2.0 * r,
                0.0,
            )
        }
        _ => Manifold::cube(
            Vec3::new(
                hi.x - lo.x + 2.0 * margin,
                hi.y - lo.y + 2.0 * margin,
                thickness,
            ),
            false,
        )
        .translate(Vec3::new(lo.x - margin, lo.y - margin, bottom)),
    };
    let mut all = vec![with_colour(&plate, colour)];
    let mut count = 0;
    if posts && comps.len() > 1 {
        for c in comps {
            let p = c.lowest();
            if p.z - top > 1e-6 {
                let bar = strut(&Point3::new(p.x, p.y, top - sink), &p, post_d, 0.5 * post_d);
                all.push(with_colour(&bar, c.colour_near(&p)));
                count += 1;
            }
        }
    }
    let boxes = boxes_of(&all);
    (union_into(solid, all), count, boxes)
}

/// An axis-aligned box `(min, max)`, mm.
type BoxMm = (Point3<f64>, Point3<f64>);

/// The bounding boxes of `solids`.
fn boxes_of(solids: &[Manifold]) -> Vec<BoxMm> {
    solids.iter().filter_map(bounds).collect()
}
