//! The names a 3MF package uses: XML namespaces, the model relationship and part.

/// Namespace of the 3MF core specification.
pub(super) const CORE_NS: &str = "http://schemas.microsoft.com/3dmanufacturing/core/2015/02";
/// Namespace of the materials and properties extension.
pub(super) const MATERIAL_NS: &str =
    "http://schemas.microsoft.com/3dmanufacturing/material/2015/02";
/// Namespace of the production extension (its `p:path` is refused).
pub(super) const PRODUCTION_NS: &str =
    "http://schemas.microsoft.com/3dmanufacturing/production/2015/06";
/// Namespace of mosculp's vendor metadata.
pub(super) const MOSCULP_NS: &str = "urn:mosculp:3mf:metadata:2025";
/// Relationship type of the start part (the 3D model).
pub(super) const MODEL_REL_TYPE: &str =
    "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel";
/// The conventional name of the 3D model part.
pub(super) const MODEL_PART: &str = "3D/3dmodel.model";
