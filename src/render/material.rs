//! The six procedural materials of MoSculp's renderings, and where a surface takes its colour.
//!
//! Each material is a WGSL function of the world position (no texture files): solid noise for
//! marble veins, wood rings and leather grain, a tile grid and a woven tarpaulin projected
//! on the dominant axis, brushed metal with a studio reflection.

use std::fmt;
use std::str::FromStr;

use super::names::parse_word;
use super::RenderError;

/// A procedural surface material.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Material {
    /// Dark brown grained leather, low sheen.
    Leather,
    /// White marble with grey veins, polished.
    #[default]
    Marble,
    /// Brushed steel, metallic reflection.
    Metal,
    /// Blue woven tarpaulin, plastic sheen.
    Tarp,
    /// Glazed square tiles (10 cm) with grout lines.
    Tiles,
    /// Light wood with growth rings.
    Wood,
}

impl Material {
    /// All materials, in the order of their names.
    pub const ALL: [Material; 6] = [
        Material::Leather,
        Material::Marble,
        Material::Metal,
        Material::Tarp,
        Material::Tiles,
        Material::Wood,
    ];

    /// The lower-case name used on the command line (`"marble"`).
    pub fn name(self) -> &'static str {
        match self {
            Material::Leather => "leather",
            Material::Marble => "marble",
            Material::Metal => "metal",
            Material::Tarp => "tarp",
            Material::Tiles => "tiles",
            Material::Wood => "wood",
        }
    }

    /// The index the shader switches on (must match `scene.wgsl`).
    pub(crate) fn shader_index(self) -> u32 {
        match self {
            Material::Leather => 0,
            Material::Marble => 1,
            Material::Metal => 2,
            Material::Tarp => 3,
            Material::Tiles => 4,
            Material::Wood => 5,
        }
    }
}

impl fmt::Display for Material {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Material {
    type Err = RenderError;

    /// Parses a material name, case-insensitively.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let words = Material::ALL.map(|m| (m.name(), m));
        let expected = Material::ALL.map(Material::name).join(", ");
        parse_word(s, "material", &words, &expected)
    }
}

/// Where a surface's colour comes from; the material's pattern still modulates it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum ColourSource {
    /// Vertex colours where a mesh has them (colour by time or part), else the material's
    /// own colours. The default.
    #[default]
    Auto,
    /// The material's own colours (white marble, brown leather...), ignoring scene colours.
    Material,
    /// The mesh's vertex colours; parts without them use their part colour.
    Vertex,
    /// Each part's colour, ignoring vertex colours.
    Part,
}

impl FromStr for ColourSource {
    type Err = RenderError;

    /// Parses `auto`, `material`, `vertex` (or `time`) and `part`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let words = [
            ("auto", ColourSource::Auto),
            ("material", ColourSource::Material),
            ("vertex", ColourSource::Vertex),
            ("time", ColourSource::Vertex),
            ("part", ColourSource::Part),
        ];
        let expected = "auto, material, vertex (or time), part";
        parse_word(s, "colour source", &words, expected)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_indices_are_distinct() {
        let mut seen = std::collections::HashSet::new();
        for m in Material::ALL {
            assert_eq!(m.name().parse::<Material>().unwrap(), m);
            assert_eq!(m.to_string().to_uppercase().parse::<Material>().unwrap(), m);
            assert!(seen.insert(m.shader_index()));
            assert!(m.shader_index() < 6);
        }
    }

    #[test]
    fn unknown_material_names_the_choices() {
        let e = "granite".parse::<Material>().unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("granite") && msg.contains("marble") && msg.contains("wood"));
        assert!("".parse::<Material>().is_err());
        assert!("time".parse::<ColourSource>().is_ok());
        assert!("times".parse::<ColourSource>().is_err());
    }
}
