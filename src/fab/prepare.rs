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
use super::orient_place::{fits, orientation, place, quarter_turn};
use super::prepare_options::{base_dims, check_options, resolve_base, Base, PrepareOptions};
use super::print_scale::{room, scale_for};
use super::thicken_walls::thicken;
use super::tiny_triangles::collapse_tiny_triangles;
use super::union_parts::{import_part, union_all, union_into};
use super::wall_thickness::{
    summarise, summarise_samples, thickness_map, thickness_map_near, ThicknessMap, WallThickness,
};
use super::walls_after_change::{changed_triangles, Walls};
use super::{PrepareError, Profile};
use crate::mesh::{debug_assert_solid, Aabb, Mesh, Scene, Solid, SolidMm};
use crate::units::MM_PER_M;
use manifold_rust::linalg::Vec3;
use manifold_rust::manifold::Manifold;
use manifold_rust::types::Error as EngineError;
use nalgebra::{Matrix3, Point3, Vector3};
use rayon::prelude::*;
use std::time::Instant;

/// Walls under `min_wall_mm * (1 + THIN_ALLOWANCE)` are thickened (the check still compares
/// with `min_wall_mm`): 2 %, the most that the clean-up of tiny boolean triangles was seen to
/// shorten a ray across a wall (0.6 % on CMU 01_01 for the J750).
pub const THIN_ALLOWANCE: f64 = 0.02;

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
    let life = unite(scene, &mut notes, &mut clock)?;
    // 2. Orient; 3. scale.
    let (mut solid, k) = orient_and_scale(&life, profile, options, &mut notes)?;
    // The engine holds a whole copy of the solid per step: each is dropped as soon as the
    // next is made (the life-size union here, the solid before placement below).
    drop(life);
    clock.lap("orient_scale");
    // 4. Thicken thin walls.
    let (wall_before, measured) = if options.thicken_walls {
        let (before, walls) =
            thicken_thin_walls(&mut solid, profile, options, &mut notes, &mut clock)?;
        (Some(before), Some(walls))
    } else {
        (None, None)
    };
    // 5. Join floating components.
    let strut_d = strut_diameter(profile, options);
    let added = connect_floating(&mut solid, profile, options, strut_d, &mut notes)?;
    clock.lap("connect");
    // 6. Place on the tray.
    let before = bounds(&solid);
    let placed = place_on_tray(solid, profile, &mut notes)?;
    clock.lap("place");
    // The walls are measured during the check (its step time includes them).
    let mesh = &placed.mesh;
    let mut report = check_with_wall(mesh, profile, || {
        walls_on_tray(measured, before, &placed, &added, strut_d, profile)
    });
    clock.lap("check");
    report.wall_before = wall_before;
    report.scale = Some(k);
    report.notes.extend(notes);
    let solid_mm = SolidMm::new(Solid::new(placed.mesh)?, 1.0)?;
    clock.lap("solid");
    report.timings = clock.times;
    Ok(PrintJob {
        solid_mm,
        report,
        profile_name: profile.name.clone(),
    })
}

/// Step 1: imports every part at life size in mm (noting its repairs), unites them, and
/// fills the cavities they enclose (made solid before anything measures walls or counts
/// pieces, see `inner_shells`). Laps "import" and "union".
fn unite(
    scene: &Scene,
    notes: &mut Vec<String>,
    clock: &mut Clock,
) -> Result<Manifold, PrepareError> {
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
    if bounds(&life).is_none() {
        return Err(PrepareError::EmptyScene);
    }
    clock.lap("union");
    Ok(life)
}

/// Steps 2 and 3: orients the life-size solid (mm) and scales it to the print's size, turned
/// a quarter about z where that makes it fit. Room is kept for the base and for thickening.
/// Returns the solid and `k`, print size over life size.
fn orient_and_scale(
    life: &Manifold,
    profile: &Profile,
    options: &PrepareOptions,
    notes: &mut Vec<String>,
) -> Result<(Manifold, f64), PrepareError> {
    let Some(life_box) = bounds(life) else {
        return Err(PrepareError::EmptyScene);
    };
    let band = 0.002 * life_box.diagonal();
    let rot = orientation(life, options.orient, band).into_inner();
    let turned = transform(life, &rot, &Vector3::zeros());
    let Some(turned_box) = bounds(&turned) else {
        return Err(PrepareError::EmptyScene);
    };
    let life_size = turned_box.size();
    let tray = profile.tray();
    let room = room(profile, options);
    let scale = scale_for(&(life_size / MM_PER_M), profile, options);
    if let Some(shrink) = scale.shrunk {
        // The longest side asked for: the solid's own (mm) where it keeps its size.
        let asked_mm = if options.keep_size {
            life_size.max()
        } else {
            options.longest_side_mm
        };
        notes.push(format!(
            "reduced from a longest side of {:.1} mm to {:.1} mm to fit the {} tray",
            asked_mm,
            asked_mm * shrink,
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
    let solid = transform(life, &linear, &Vector3::zeros());
    engine_ok(&solid, "scaling")?;
    Ok((solid, k))
}

/// Step 4: thickens the walls of `solid` thinner than the profile's minimum, in rounds.
/// Adding material only lengthens the inward rays of the surface that stays, so after a
/// round only the surface near its pieces is measured again. Returns the walls as first
/// measured and the wall samples of the solid as it is now. Laps "walls" and "thicken".
fn thicken_thin_walls(
    solid: &mut Manifold,
    profile: &Profile,
    options: &PrepareOptions,
    notes: &mut Vec<String>,
    clock: &mut Clock,
) -> Result<(WallThickness, Walls), PrepareError> {
    let target_wall = profile.min_wall_mm * options.wall_margin;
    let mut mesh = cleaned_mesh(solid, profile);
    // The map the next round thickens from: the first, then the last round's, near its
    // pieces (each replaces the one before, which nothing reads again).
    let mut map: ThicknessMap = thickness_map(&mesh, profile.min_wall_mm);
    let wall_before = summarise(&map, profile.min_wall_mm);
    // Walls only just over the minimum are grown too: the clean-up after the booleans
    // turns facets near the tiny triangles it collapses, which moves a ray's exit by a
    // fraction of a percent.
    let thin_below = profile.min_wall_mm * (1.0 + THIN_ALLOWANCE);
    let mut summary = summarise(&map, thin_below);
    let measured = Walls {
        samples: map.samples().copied().collect(),
    };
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
        let Some(t) = thicken(solid, &mesh, &map, thin_below, grown) else {
            break;
        };
        engine_ok(&t.solid, "thickening")?;
        // The solid before this round is not read again: dropped before the cavities are
        // filled (which copies the new one), so that three copies are never held.
        *solid = Manifold::empty();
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
        *solid = filled;
        mesh = cleaned_mesh(solid, profile);
        map = thickness_map_near(&mesh, &t.regions, 2.0 * grown, profile.min_wall_mm);
        summary = summarise(&map, thin_below);
        changed.extend(t.regions);
        changed_margin = 2.0 * grown;
        clock.lap("thicken");
    }
    if changed.is_empty() {
        return Ok((wall_before, measured));
    }
    let measured = measured.after_change(&mesh, &changed, changed_margin, profile.min_wall_mm);
    clock.lap("walls");
    Ok((wall_before, measured))
}

/// Diameter of struts and posts, mm: the option, or 1.5 x max(min wall, min feature).
fn strut_diameter(profile: &Profile, options: &PrepareOptions) -> f64 {
    options
        .strut_diameter_mm
        .unwrap_or(1.5 * profile.min_wall_mm.max(profile.min_feature_mm))
}

/// Step 5: joins the floating components of `solid`, with a base and posts (where the base
/// asks for one) or with struts `strut_d` mm thick. Returns the boxes (mm) where material
/// was added to the solid that the wall samples describe.
fn connect_floating(
    solid: &mut Manifold,
    profile: &Profile,
    options: &PrepareOptions,
    strut_d: f64,
    notes: &mut Vec<String>,
) -> Result<Vec<Aabb>, PrepareError> {
    let base = resolve_base(options.base, profile);
    let (plate_t, plate_margin) = base_dims(profile);
    let mut added: Vec<Aabb> = Vec::new();
    let mut parts = solid.decompose();
    if parts.len() > 1 {
        parts.sort_by(|a, b| b.volume().total_cmp(&a.volume()));
    }
    match base {
        Base::Plate | Base::Disc => {
            let comps: Vec<Component> = parts.into_par_iter().map(Component::new).collect();
            let (with_base, posts, boxes) = add_base(
                solid,
                &comps,
                base,
                (plate_t, plate_margin),
                strut_d,
                options.connect_floating,
            );
            *solid = with_base;
            added = boxes;
            engine_ok(solid, "base")?;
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
            *solid = union_into(solid, bars);
            engine_ok(solid, "struts")?;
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
    Ok(added)
}

/// The solid placed on the tray (step 6).
struct Placed {
    /// The bounds (mm) of the engine's solid, placed.
    bounds: Option<Aabb>,
    /// Its mesh as the engine gives it.
    engine_mesh: Mesh,
    /// The mesh to print: cavities and slivers dropped, tiny triangles collapsed.
    mesh: Mesh,
}

/// Step 6: places `solid` on the tray and cleans up its mesh: drops enclosed cavities and
/// slivers (under 5% of a cube of the printer's minimum feature) and collapses the tiny
/// triangles the booleans leave (they would become zero-area facets in a float STL).
fn place_on_tray(
    solid: Manifold,
    profile: &Profile,
    notes: &mut Vec<String>,
) -> Result<Placed, PrepareError> {
    let (placed, _) = place(&solid, &Matrix3::identity(), &profile.tray());
    drop(solid);
    engine_ok(&placed, "placement")?;
    let engine_mesh = to_mesh(&placed);
    // Only the mesh and the bounds are needed from here on.
    let placed_bounds = bounds(&placed);
    drop(placed);
    debug_assert_solid(&engine_mesh, "placement");
    let (mut mesh, cavities, slivers) =
        drop_cavities_and_slivers(engine_mesh.clone(), 0.05 * profile.min_feature_mm.powi(3));
    debug_assert_solid(&mesh, "dropping cavities and slivers");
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
    Ok(Placed {
        bounds: placed_bounds,
        engine_mesh,
        mesh,
    })
}

/// The wall thickness of the placed mesh. The walls `measured` before (or after thickening)
/// on the solid whose bounds (mm) were `before` still hold, moved with the solid, except near what struts, a base (`added`)
/// or the clean-up changed (struts and bases only add material, like thickening: see
/// `walls_after_change`); without earlier samples every wall is measured.
fn walls_on_tray(
    measured: Option<Walls>,
    before: Option<Aabb>,
    placed: &Placed,
    added: &[Aabb],
    strut_d: f64,
    profile: &Profile,
) -> WallThickness {
    let mesh = &placed.mesh;
    let walls_after = match (measured, before, placed.bounds) {
        (Some(w), Some(a), Some(b)) => {
            let shift = b.min - a.min;
            let mut changed = changed_triangles(&placed.engine_mesh, mesh);
            changed.extend(
                added
                    .iter()
                    .map(|r| Aabb::new(r.min + shift, r.max + shift)),
            );
            // A wall's width around the clean-up's changes; around struts and posts,
            // where the new surface meets the old, two of their diameters.
            let margin = if added.is_empty() {
                profile.min_wall_mm
            } else {
                profile.min_wall_mm.max(2.0 * strut_d)
            };
            w.shifted(&shift)
                .after_change(mesh, &changed, margin, profile.min_wall_mm)
        }
        _ => Walls {
            samples: thickness_map(mesh, profile.min_wall_mm)
                .samples()
                .copied()
                .collect(),
        },
    };
    summarise_samples(walls_after.samples.iter(), profile.min_wall_mm)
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
    debug_assert_solid(mesh, "the clean-up of tiny triangles");
    total
}

/// Passes of the tiny-triangle clean-up at most.
const CLEAN_UP_PASSES: usize = 4;

/// The mesh of `solid` as it will be printed: cleaned up ([`clean_up`]), for measuring walls.
/// The clean-up turns the facets around what it collapses, which moves their inward rays'
/// exits by up to a few percent of a wall, so walls are measured after it.
fn cleaned_mesh(solid: &Manifold, profile: &Profile) -> Mesh {
    let mut mesh = to_mesh(solid);
    debug_assert_solid(&mesh, "a boolean");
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
) -> (Manifold, usize, Vec<Aabb>) {
    let Some(b) = bounds(solid) else {
        return (solid.clone(), 0, Vec::new());
    };
    let (lo, size) = (b.min, b.size());
    // The sculpture's lowest point sinks a little into the plate so they weld.
    let sink = 0.25 * thickness;
    let top = lo.z + sink;
    let bottom = top - thickness;
    let colour = comps
        .first()
        .map_or([0.8, 0.8, 0.8, 1.0], |c| c.colour_near(&c.lowest()));
    let plate = match base {
        Base::Disc => {
            let centre = b.center();
            let r = 0.5 * (size.x.hypot(size.y)) + margin;
            strut(
                &Point3::new(centre.x, centre.y, bottom),
                &Point3::new(centre.x, centre.y, top),
                2.0 * r,
                0.0,
            )
        }
        _ => Manifold::cube(
            Vec3::new(size.x + 2.0 * margin, size.y + 2.0 * margin, thickness),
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

/// The bounding boxes of `solids` (mm).
fn boxes_of(solids: &[Manifold]) -> Vec<Aabb> {
    solids.iter().filter_map(bounds).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;
    use crate::mesh::{check_solid_invariants, Part};

    fn part(name: &str, mesh: Mesh) -> Part {
        Part::new(name, mesh, [0.2, 0.4, 0.6, 1.0])
    }

    /// Every stage runs its invariant check here (the crate's unit tests turn them on): a
    /// thin plate to thicken, a floating cube to join and overlapping parts to unite.
    #[test]
    fn every_stage_keeps_a_solid_and_the_job_is_one() {
        let scene = Scene {
            parts: vec![
                part("block", box_mesh([0.0; 3], [0.04, 0.04, 0.04])),
                part("plate", box_mesh([0.03, 0.0, 0.0], [0.1, 0.04, 0.0004])),
                part("float", box_mesh([0.0, 0.0, 0.07], [0.02, 0.02, 0.09])),
            ],
        };
        let j750 = Profile::builtin("j750").unwrap();
        for base in [Base::None, Base::Plate] {
            let options = PrepareOptions {
                height_mm: Some(30.0),
                base,
                ..PrepareOptions::default()
            };
            let job = prepare_with(&scene, &j750, &options).unwrap();
            check_solid_invariants(job.solid_mm.mesh()).unwrap();
            assert!(
                job.report.notes.iter().any(|n| n.contains("thickened")),
                "{}",
                job.report
            );
        }
    }
}
