//! What a picture looks like: material, colours, lights, floor, background, transparency.

use std::str::FromStr;

use super::lighting::Lights;
use super::material::{ColourSource, Material};
use super::names::parse_word;
use super::RenderError;
use crate::units::is_positive_finite;

/// The floor under the scene (a plane at the scene's lowest point).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Floor {
    /// A glossy floor: receives shadows and reflects the scene. The default.
    #[default]
    Glossy,
    /// A matte floor: receives shadows, no reflection.
    Matte,
    /// No floor; the scene floats in front of the background.
    None,
}

impl FromStr for Floor {
    type Err = RenderError;

    /// Parses `glossy`, `matte` or `none`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let words = [
            ("glossy", Floor::Glossy),
            ("matte", Floor::Matte),
            ("none", Floor::None),
            ("off", Floor::None),
        ];
        parse_word(s, "floor", &words, "glossy, matte, none")
    }
}

/// What is behind the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Background {
    /// A light studio backdrop: a soft vertical gradient with a faint paper-like grain.
    #[default]
    Studio,
    /// Fully transparent (alpha 0), for compositing; the floor fades to transparent.
    Transparent,
}

impl FromStr for Background {
    type Err = RenderError;

    /// Parses `studio` or `transparent`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let words = [
            ("studio", Background::Studio),
            ("transparent", Background::Transparent),
            ("none", Background::Transparent),
        ];
        parse_word(s, "background", &words, "studio, transparent")
    }
}

/// The look of a rendering (everything but the camera and the image size).
#[derive(Clone, Debug, PartialEq)]
pub struct Style {
    /// Surface material. Default [`Material::Marble`].
    pub material: Material,
    /// Where surface colour comes from. Default [`ColourSource::Auto`].
    pub colour: ColourSource,
    /// Which lights are on. Default all three.
    pub lights: Lights,
    /// The floor. Default [`Floor::Glossy`].
    pub floor: Floor,
    /// Whether lights cast shadows (on the floor and on the scene itself). Default `true`.
    pub shadows: bool,
    /// What is behind the scene. Default [`Background::Studio`].
    pub background: Background,
    /// Opacity of the scene's surfaces in `[0, 1]`; below 1 they are drawn see-through
    /// (back faces first). Default 1.
    pub opacity: f32,
    /// Multiplier of the material's own specular highlights, `>= 0` (0: none, 1: the
    /// material's, 2: twice as shiny). Default 1.
    pub specularity: f32,
    /// Size of the material patterns relative to their natural size (tiles 10 cm, wood rings
    /// about 2 cm...), `> 0`. Default 1.
    pub texture_scale: f32,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            material: Material::default(),
            colour: ColourSource::default(),
            lights: Lights::default(),
            floor: Floor::default(),
            shadows: true,
            background: Background::default(),
            opacity: 1.0,
            specularity: 1.0,
            texture_scale: 1.0,
        }
    }
}

impl Style {
    /// The default style in another material.
    pub fn with_material(material: Material) -> Self {
        Style {
            material,
            ..Style::default()
        }
    }

    /// Checks the numeric settings.
    ///
    /// # Errors
    /// [`RenderError::BadSetting`] naming the field out of range.
    pub fn validate(&self) -> Result<(), RenderError> {
        if !(0.0..=1.0).contains(&self.opacity) {
            return Err(RenderError::BadSetting(format!(
                "opacity {} is outside [0, 1]",
                self.opacity
            )));
        }
        if !(self.specularity.is_finite() && self.specularity >= 0.0) {
            return Err(RenderError::BadSetting(format!(
                "specularity {} must be finite and >= 0",
                self.specularity
            )));
        }
        if !is_positive_finite(self.texture_scale as f64) {
            return Err(RenderError::BadSetting(format!(
                "texture scale {} must be finite and > 0",
                self.texture_scale
            )));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floor_and_background_parse() {
        assert_eq!("Glossy".parse::<Floor>().unwrap(), Floor::Glossy);
        assert_eq!("none".parse::<Floor>().unwrap(), Floor::None);
        assert!("shiny".parse::<Floor>().is_err());
        assert_eq!(
            "transparent".parse::<Background>().unwrap(),
            Background::Transparent
        );
        assert!("black".parse::<Background>().is_err());
    }

    #[test]
    fn validate_rejects_out_of_range() {
        assert!(Style::default().validate().is_ok());
        let bad = [
            Style {
                opacity: 1.5,
                ..Style::default()
            },
            Style {
                opacity: f32::NAN,
                ..Style::default()
            },
            Style {
                specularity: -1.0,
                ..Style::default()
            },
            Style {
                texture_scale: 0.0,
                ..Style::default()
            },
        ];
        for s in bad {
            assert!(matches!(s.validate(), Err(RenderError::BadSetting(_))));
        }
    }
}
