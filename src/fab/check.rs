//! The print checks and the print report.
//!
//! [`check`] measures a mesh in millimetres against a printer profile: topology (watertight,
//! edge-manifold, outward), self-intersections, degenerate triangles, fit in the tray,
//! minimum wall and feature, components, volume. Each check carries the number it was
//! decided on. The report is `serde::Serialize` (for `--json`) and `Display` (for people).

use super::self_intersections::{self_intersections, SelfIntersections};
use super::wall_thickness::{measure_wall_thickness, WallThickness};
use super::Profile;
use crate::mesh::{Mesh, MeshReport, SolidMm};
use serde::Serialize;
use std::fmt;

/// Triangles with less area than this (mm^2) count as degenerate.
pub const DEGENERATE_AREA_MM2: f64 = 1e-8;

/// Positions may stray this far (mm) outside the tray and still count as inside.
const TRAY_TOLERANCE_MM: f64 = 1e-6;

/// One check: what was measured, against what, and whether it passed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Check {
    /// Short name (`"watertight"`, `"min_wall"`...).
    pub name: &'static str,
    /// Whether the mesh passes.
    pub pass: bool,
    /// The measured value, in `unit`.
    pub measured: f64,
    /// The limit it was compared with, in `unit`, where there is one.
    pub limit: Option<f64>,
    /// Unit of `measured` and `limit` (`"mm"`, `"open edges"`...).
    pub unit: &'static str,
    /// A sentence for people (where it failed, what the limit means).
    pub detail: String,
}

/// Everything measured about a print (lengths in mm, volumes in mm^3).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PrintReport {
    /// Printer name from the profile.
    pub printer: String,
    /// The checks, in a fixed order: watertight, edge_manifold, outward, self_intersections,
    /// degenerate_triangles, fits_tray, min_wall, min_feature, components.
    pub checks: Vec<Check>,
    /// Bounding-box size, mm.
    pub size_mm: [f64; 3],
    /// Bounding box minimum corner in the tray frame, mm.
    pub min_mm: [f64; 3],
    /// The tray, mm.
    pub tray_mm: [f64; 3],
    /// Enclosed volume, mm^3.
    pub volume_mm3: f64,
    /// Material for the solid, millilitres (= cm^3; support material not included).
    pub material_ml: f64,
    /// Surface area, mm^2.
    pub area_mm2: f64,
    /// Triangles.
    pub triangles: usize,
    /// Vertices.
    pub vertices: usize,
    /// Connected components.
    pub components: usize,
    /// Wall thickness as finally measured.
    pub wall: WallThickness,
    /// Wall thickness before thickening (set by `prepare`; `None` from `check`).
    pub wall_before: Option<WallThickness>,
    /// Crossing triangle pairs.
    pub self_intersections: SelfIntersections,
    /// Print size over life size (set by `prepare`; `None` from `check`).
    pub scale: Option<f64>,
    /// What `prepare` did (repairs, resizing, thickening, struts, base).
    pub notes: Vec<String>,
    /// Wall-clock time of each step of `prepare`, in order (empty from `check`).
    pub timings: Vec<StageTime>,
}

/// How long one step of print preparation took.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StageTime {
    /// The step (`"import"`, `"union"`, `"walls"`...).
    pub stage: &'static str,
    /// Wall-clock seconds.
    pub seconds: f64,
}

impl PrintReport {
    /// Whether every check passed.
    pub fn passes(&self) -> bool {
        self.checks.iter().all(|c| c.pass)
    }

    /// The check of that name, if any.
    pub fn check(&self, name: &str) -> Option<&Check> {
        self.checks.iter().find(|c| c.name == name)
    }

    /// The checks that failed.
    pub fn failures(&self) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(|c| !c.pass)
    }
}

/// Checks `solid` (a checked solid in millimetres, in the tray frame) against `profile`.
///
/// This measures; it changes nothing. Wall thickness is measured by inward ray casts at
/// every vertex and triangle, and inside triangles longer than the minimum wall
/// ([`super::measure_wall_thickness`]). The topology checks pass by construction here; to
/// report on a mesh that may not be a solid at all, use [`check_mesh_mm`].
pub fn check(solid: &SolidMm, profile: &Profile) -> PrintReport {
    check_mesh_mm(solid.mesh(), profile)
}

/// [`check`] of any mesh in millimetres (a file brought to `mosculp check`), solid or not:
/// an open, non-manifold or inside-out mesh is measured too, and the report says what is
/// wrong with it (its job is to say so, not to refuse). Topology is read from the indices,
/// so a triangle soup (STL as read) should be welded first ([`Mesh::weld_vertices`]).
pub fn check_mesh_mm(mesh_mm: &Mesh, profile: &Profile) -> PrintReport {
    check_with_wall(mesh_mm, profile, || {
        measure_wall_thickness(mesh_mm, profile.min_wall_mm)
    })
}

/// [`check_mesh_mm`] with the wall thickness measured by `measure_wall` (which may reuse
/// earlier measurements). The wall measurement and the self-intersection test (its search
/// trees built in parallel, one per slab of triangles) run one after the other.
pub(crate) fn check_with_wall(
    mesh: &Mesh,
    profile: &Profile,
    measure_wall: impl FnOnce() -> WallThickness + Send,
) -> PrintReport {
    // One after the other: each runs in parallel inside, and side by side the wall samples
    // and the crossing test's search trees held the peak memory of a print (full CMU 01_01
    // for the J750: about 90 MB more).
    let wall = measure_wall();
    let si = self_intersections(mesh);
    let r = mesh.report();
    let degenerate = mesh.degenerate_triangles(DEGENERATE_AREA_MM2).len();
    let size = r.bbox_size.unwrap_or([0.0; 3]);
    let lo = r.bbox_min.unwrap_or([0.0; 3]);
    let mut checks = surface_checks(&r, &si, degenerate);
    checks.push(tray_check(&r, !mesh.triangles.is_empty(), profile));
    checks.extend(wall_checks(&wall, profile));
    checks.push(Check {
        name: "components",
        pass: r.components == 1,
        measured: r.components as f64,
        limit: Some(1.0),
        unit: "components",
        detail: match r.components {
            1 => "one connected piece".to_string(),
            n => format!("{n} separate pieces"),
        },
    });
    PrintReport {
        printer: profile.name.clone(),
        checks,
        size_mm: size,
        min_mm: lo,
        tray_mm: profile.tray_mm,
        volume_mm3: r.volume,
        material_ml: r.volume / MM3_PER_ML,
        area_mm2: r.area,
        triangles: r.triangles,
        vertices: r.vertices,
        components: r.components,
        wall,
        wall_before: None,
        self_intersections: si,
        scale: None,
        notes: Vec::new(),
        timings: Vec::new(),
    }
}

/// Cubic millimetres in a millilitre (a cubic centimetre).
const MM3_PER_ML: f64 = 1000.0;

/// A check that passes when the count `n` of bad elements is zero.
fn count_check(name: &'static str, n: usize, unit: &'static str, detail: String) -> Check {
    Check {
        name,
        pass: n == 0,
        measured: n as f64,
        limit: Some(0.0),
        unit,
        detail,
    }
}

/// The checks of the surface itself: watertight, edge_manifold, outward, self_intersections,
/// degenerate_triangles (`degenerate` of them).
fn surface_checks(r: &MeshReport, si: &SelfIntersections, degenerate: usize) -> Vec<Check> {
    vec![
        count_check(
            "watertight",
            r.boundary_edges,
            "open edges",
            format!("{} edges have one triangle", r.boundary_edges),
        ),
        count_check(
            "edge_manifold",
            r.non_manifold_edges,
            "non-manifold edges",
            format!(
                "{} edges have more than two triangles",
                r.non_manifold_edges
            ),
        ),
        Check {
            name: "outward",
            pass: r.outward && r.volume > 0.0,
            measured: r.volume,
            limit: Some(0.0),
            unit: "mm^3 signed volume",
            detail: format!(
                "signed volume {:.3} mm^3, {} misoriented edges",
                r.volume, r.misoriented_edges
            ),
        },
        count_check(
            "self_intersections",
            si.pairs,
            "crossing triangle pairs",
            match si.examples.first() {
                Some([a, b]) => format!("{} pairs cross, e.g. triangles {a} and {b}", si.pairs),
                None => "no triangles cross".into(),
            },
        ),
        count_check(
            "degenerate_triangles",
            degenerate,
            "triangles",
            format!("{degenerate} triangles under {DEGENERATE_AREA_MM2:e} mm^2"),
        ),
    ]
}

/// The fits_tray check: how far (mm) the bounding box of `r` strays outside the tray; a mesh
/// with no triangles (`has_triangles` false) fits nothing.
fn tray_check(r: &MeshReport, has_triangles: bool, profile: &Profile) -> Check {
    let size = r.bbox_size.unwrap_or([0.0; 3]);
    let lo = r.bbox_min.unwrap_or([0.0; 3]);
    let hi = r.bbox_max.unwrap_or([0.0; 3]);
    let tray = profile.tray_mm;
    let overhang = (0..3)
        .map(|k| (hi[k] - tray[k]).max(-lo[k]))
        .fold(f64::NEG_INFINITY, f64::max);
    Check {
        name: "fits_tray",
        pass: overhang <= TRAY_TOLERANCE_MM && has_triangles,
        measured: overhang.max(0.0),
        limit: Some(0.0),
        unit: "mm outside the tray",
        detail: format!(
            "size {:.1} x {:.1} x {:.1} mm from ({:.1}, {:.1}, {:.1}); tray {} x {} x {} mm",
            size[0], size[1], size[2], lo[0], lo[1], lo[2], tray[0], tray[1], tray[2]
        ),
    }
}

/// The min_wall and min_feature checks of the measured `wall`.
fn wall_checks(wall: &WallThickness, profile: &Profile) -> [Check; 2] {
    let min_wall = wall.min_mm.unwrap_or(0.0);
    let where_thin = wall
        .thin_at_mm
        .first()
        .map(|p| format!(", thinnest at ({:.1}, {:.1}, {:.1})", p[0], p[1], p[2]))
        .unwrap_or_default();
    let feature_below = wall.min_mm.is_some_and(|m| m < profile.min_feature_mm);
    [
        Check {
            name: "min_wall",
            pass: wall.passes() && wall.min_mm.is_some(),
            measured: min_wall,
            limit: Some(profile.min_wall_mm),
            unit: "mm",
            detail: format!(
                "{} of {} samples under {} mm{where_thin}",
                wall.below, wall.samples, profile.min_wall_mm
            ),
        },
        Check {
            name: "min_feature",
            pass: !feature_below && wall.min_mm.is_some(),
            measured: min_wall,
            limit: Some(profile.min_feature_mm),
            unit: "mm",
            detail: format!(
                "thinnest detail {min_wall:.3} mm; the printer resolves {} mm",
                profile.min_feature_mm
            ),
        },
    ]
}

impl fmt::Display for PrintReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [x, y, z] = self.size_mm;
        let [tx, ty, tz] = self.tray_mm;
        writeln!(f, "Print report for {}", self.printer)?;
        write!(
            f,
            "  size {x:.1} x {y:.1} x {z:.1} mm (tray {tx} x {ty} x {tz} mm)"
        )?;
        if let Some(s) = self.scale {
            // Print size over life size: 1:1 at life size, 1:12.5 smaller, 3.0:1 larger.
            if (s - 1.0).abs() < 1e-9 {
                write!(f, ", scale 1:1 (life size)")?;
            } else if s > 1.0 {
                write!(f, ", scale {s:.1}:1")?;
            } else if s > 0.0 {
                write!(f, ", scale 1:{:.1}", 1.0 / s)?;
            }
        }
        writeln!(f)?;
        writeln!(
            f,
            "  volume {:.1} mm^3 ({:.2} ml of material), {} triangles, {} component{}",
            self.volume_mm3,
            self.material_ml,
            self.triangles,
            self.components,
            if self.components == 1 { "" } else { "s" }
        )?;
        if let (Some(b), Some(bmin)) = (
            &self.wall_before,
            self.wall_before.as_ref().and_then(|b| b.min_mm),
        ) {
            writeln!(
                f,
                "  walls before thickening: thinnest {bmin:.3} mm, {} of {} samples under {} mm",
                b.below, b.samples, b.threshold_mm
            )?;
        }
        for c in &self.checks {
            let limit = c.limit.map(|l| format!(" (limit {l})")).unwrap_or_default();
            let measured = if c.measured.fract() == 0.0 && c.measured.abs() < 1e15 {
                format!("{}", c.measured as i64)
            } else {
                format!("{:.3}", c.measured)
            };
            writeln!(
                f,
                "  [{}] {:<21} {measured} {}{limit}: {}",
                if c.pass { "pass" } else { "FAIL" },
                c.name,
                c.unit,
                c.detail
            )?;
        }
        if !self.timings.is_empty() {
            let steps: Vec<String> = self
                .timings
                .iter()
                .map(|t| format!("{} {:.2}", t.stage, t.seconds))
                .collect();
            writeln!(f, "  time (s): {}", steps.join(", "))?;
        }
        if !self.notes.is_empty() {
            writeln!(f, "  notes:")?;
            for n in &self.notes {
                writeln!(f, "   - {n}")?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::shapes::box_mesh;

    fn j750() -> Profile {
        Profile::builtin("j750").unwrap()
    }

    #[test]
    fn a_good_box_on_the_tray_passes_every_check_with_its_numbers() {
        let m = box_mesh([10.0, 10.0, 0.0], [30.0, 20.0, 5.0]);
        let solid = SolidMm::new(crate::mesh::Solid::new(m.clone()).unwrap(), 1.0).unwrap();
        let r = check(&solid, &j750());
        assert_eq!(r, check_mesh_mm(&m, &j750()));
        assert!(r.passes(), "{r}");
        assert_eq!(r.size_mm, [20.0, 10.0, 5.0]);
        assert!((r.volume_mm3 - 1000.0).abs() < 1e-9);
        assert!((r.material_ml - 1.0).abs() < 1e-12);
        assert_eq!(r.check("min_wall").unwrap().measured, 5.0);
        assert_eq!(r.triangles, 12);
        let text = r.to_string();
        assert!(
            text.contains("[pass] min_wall") && text.contains("1.00 ml"),
            "{text}"
        );
        let json = serde_json::to_value(&r).unwrap();
        assert_eq!(json["checks"][0]["name"], "watertight");
    }

    #[test]
    fn each_defect_fails_its_own_check() {
        let p = j750();
        // One triangle missing: its three edges are open.
        let mut open = box_mesh([0.0; 3], [10.0; 3]);
        open.triangles.pop();
        let r = check_mesh_mm(&open, &p);
        assert!(!r.check("watertight").unwrap().pass);
        assert_eq!(r.check("watertight").unwrap().measured, 3.0);
        // Inside out.
        let mut inv = box_mesh([0.0; 3], [10.0; 3]);
        for t in &mut inv.triangles {
            t.swap(1, 2);
        }
        let r = check_mesh_mm(&inv, &p);
        assert!(!r.check("outward").unwrap().pass, "{r}");
        assert!(r.check("watertight").unwrap().pass);
        // Outside the tray, by 10 mm below it.
        let low = box_mesh([0.0, 0.0, -10.0], [10.0, 10.0, 0.0]);
        let r = check_mesh_mm(&low, &p);
        let fit = r.check("fits_tray").unwrap();
        assert!(!fit.pass && (fit.measured - 10.0).abs() < 1e-12, "{fit:?}");
        // Too thin for the wall, not for the feature.
        let thin = box_mesh([0.0; 3], [10.0, 10.0, 0.8]);
        let r = check_mesh_mm(&thin, &p);
        assert!(!r.check("min_wall").unwrap().pass);
        assert!(r.check("min_feature").unwrap().pass);
        // Two boxes crossing in one mesh: self-intersections and two components.
        let mut two = box_mesh([0.0; 3], [10.0; 3]);
        let b = box_mesh([5.0, 2.0, 2.0], [15.0, 8.0, 8.0]);
        let n = two.positions.len() as u32;
        two.positions.extend(b.positions);
        two.triangles
            .extend(b.triangles.iter().map(|t| t.map(|v| v + n)));
        let r = check_mesh_mm(&two, &p);
        assert!(r.check("self_intersections").unwrap().measured > 0.0);
        assert_eq!(r.check("components").unwrap().measured, 2.0);
        assert!(!r.passes());
    }
}
