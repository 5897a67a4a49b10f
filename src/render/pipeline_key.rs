//! Which pipeline a draw needs: what it draws, into which target, with which faces culled.
//! The key of the renderer's kept pipelines ([`super::pipelines`]).

/// Which pipeline: what it draws, into which target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum PipelineKey {
    Shadow {
        cull: Cull,
    },
    /// Depth only, through the object vertex shader: the pre-pass that lets the opaque
    /// scene be shaded once per pixel.
    Depth {
        target: Target,
        cull: Cull,
    },
    Background {
        samples: u32,
    },
    Floor {
        samples: u32,
    },
    Object {
        target: Target,
        faces: Faces,
        /// Culling of opaque draws (see-through ones cull by [`Faces`]).
        cull: Cull,
    },
    /// Textured quads after the scene ([`super::billboards`]).
    Billboard {
        samples: u32,
    },
}

impl PipelineKey {
    /// The shaded scene's pipeline: `cull` is the closed parts' culling, which only opaque
    /// draws use (see-through ones cull by `faces`).
    pub(super) fn object(target: Target, faces: Faces, cull: Cull) -> PipelineKey {
        PipelineKey::Object {
            target,
            faces,
            cull: if faces == Faces::Opaque {
                cull
            } else {
                Cull::None
            },
        }
    }
}

/// Which faces an opaque draw culls. The closed, outward parts of a scene (listed first in
/// its index buffer) are drawn with their back faces culled, which cannot change the
/// picture (the nearest surface of a closed solid always faces the viewer) and halves
/// the triangles rasterised; open or inconsistently wound parts are drawn two-sided.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Cull {
    /// Two-sided.
    None,
    /// Cull faces whose screen winding is clockwise (back faces of an unmirrored view).
    Back,
    /// Cull counter-clockwise faces (back faces seen in the mirrored reflection pass).
    Front,
}

impl Cull {
    /// The culled face in wgpu's terms (front faces are counter-clockwise).
    pub(super) fn face(self) -> Option<wgpu::Face> {
        match self {
            Cull::None => None,
            Cull::Back => Some(wgpu::Face::Back),
            Cull::Front => Some(wgpu::Face::Front),
        }
    }
}

/// Which picture a scene draw goes into.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Target {
    /// The picture, with its samples per pixel.
    Main { samples: u32 },
    /// The floor's reflection (single-sampled, [`super::formats::REFLECTION_FORMAT`]).
    Reflection,
}

/// Which faces an object draw keeps (winding as seen on screen).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(super) enum Faces {
    /// All faces, opaque, writing depth.
    Opaque,
    /// See-through, keeping faces whose screen winding is clockwise.
    TransparentCw,
    /// See-through, keeping faces whose screen winding is counter-clockwise.
    TransparentCcw,
}

impl Faces {
    /// The same faces seen in a mirror, which flips the screen winding.
    pub(super) fn mirrored(self) -> Faces {
        match self {
            Faces::TransparentCw => Faces::TransparentCcw,
            Faces::TransparentCcw => Faces::TransparentCw,
            Faces::Opaque => Faces::Opaque,
        }
    }
}
