//! What a sculpture is made of and how finely: the options of [`super::sculpt_with`].

use crate::body::human::HumanShape;
use crate::body::BodyOptions;
use crate::mesh::Smoothing;
use crate::motion::BodyPart;

/// How the motion becomes a solid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Style {
    /// The space swept by the chosen limbs (union of the moving round cones). Default.
    #[default]
    Swept,
    /// MoSculp's ribbon: each limb's back contour swept over time into a surface, thickened
    /// into a closed shell.
    Ribbon,
}

/// How the sculpture is coloured (per vertex).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ColourMode {
    /// By the time each part of the surface was made, first to last frame on the viridis
    /// map (perceptually uniform, readable in grey). Default.
    #[default]
    Time,
    /// By body part, on a categorical palette.
    Part,
}

/// Which body is swept.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Surface {
    /// Round cones along the bones (the limb model of [`BodyOptions`]). The library's
    /// default, so that code written against it keeps its output.
    #[default]
    Mannequin,
    /// The CC0 MakeHuman body, shaped to the motion's bone lengths (or to `shape`) and
    /// driven by it ([`crate::body::human`]). The command line's default.
    Human {
        /// The body's shape; `None` fits it to the skeleton's bone lengths.
        shape: Option<HumanShape>,
    },
}

/// Options of a sculpture; every field says its unit and default.
#[derive(Clone, Debug, PartialEq)]
pub struct SculptOptions {
    /// Body parts to sweep. Default: all sixteen.
    pub parts: Vec<BodyPart>,
    /// Swept or ribbon. Default swept.
    pub style: Style,
    /// Voxel edge, metres. Default `None`: the sculpture's longest side / 300, so a 150 mm
    /// print keeps 0.5 mm detail.
    pub voxel: Option<f64>,
    /// Number of keyframe figures (the body at evenly spaced frames) added as parts. Default 0.
    pub figures: usize,
    /// Radius factor of the figures relative to the swept body, so they stand out of the
    /// sweep they are part of. Default 1.15.
    pub figure_scale: f64,
    /// Colouring. Default by time.
    pub colour: ColourMode,
    /// Limb radii of the mannequin. Default [`BodyOptions::default`].
    pub body: BodyOptions,
    /// The body swept: the mannequin or the human. Default [`Surface::Mannequin`].
    pub surface: Surface,
    /// Ribbon shell thickness, metres. Default `None`: three voxels.
    pub ribbon_thickness: Option<f64>,
    /// Smoothing of the meshed surface (removes voxel facets). Default Taubin, 6 passes
    /// ([`Smoothing::taubin`]).
    pub smoothing: Smoothing,
    /// Smallest limb radius, metres: limbs thinner than this (hands and feet, tapered ends)
    /// are widened to it, so that the sculpture has no part thinner than twice it. A print
    /// sets it from the printer's minimum wall at the print's scale. Default `None`: radii
    /// as the body model gives them.
    pub min_radius: Option<f64>,
    /// Closing radius, metres: the field is closed by a ball this size before meshing
    /// ([`crate::mesh::ScalarGrid::close`]), which fills the slits, narrow gaps and thin
    /// necks where the swept body passes close to itself (gaps narrower than twice it). A
    /// print sets it from the printer's wall at the print's scale. Default `None`: no closing.
    pub closing_radius: Option<f64>,
}

impl Default for SculptOptions {
    fn default() -> Self {
        SculptOptions {
            parts: BodyPart::ALL.to_vec(),
            style: Style::Swept,
            voxel: None,
            figures: 0,
            figure_scale: 1.15,
            colour: ColourMode::Time,
            body: BodyOptions::default(),
            surface: Surface::Mannequin,
            ribbon_thickness: None,
            smoothing: Smoothing::taubin(6),
            min_radius: None,
            closing_radius: None,
        }
    }
}

/// Longest side of a sculpture divided by this gives the default voxel (150 mm / 0.5 mm).
pub const DEFAULT_VOXELS_ALONG_LONGEST_SIDE: f64 = 300.0;
