//! 3MF: writer (core specification + materials and properties extension, for colour) built
//! with `zip` and `quick-xml`, and a reader of meshes, components, build items and colours.
//!
//! The written package has three parts: `[Content_Types].xml`, `_rels/.rels` (the StartPart
//! relationship) and `3D/3dmodel.model`. The model is in millimetres, has `xml:lang`, the
//! core metadata `Title`, `Application` and `Description`, and the source motion as the
//! vendor metadata `mosculp:source` (the core specification requires names outside its own
//! list to be namespace-qualified). Colour is one `<m:colorgroup>` of deduplicated sRGB
//! colours, referenced per vertex by each triangle's `p1`/`p2`/`p3` (one object `pid` /
//! `pindex` as the default the specification requires).
//!
//! Files: `names.rs` (namespaces and part names), `write.rs` (the writer), `read.rs` (the
//! package: zip entries and the start part), `model.rs` (the model part's XML into objects,
//! and the objects into one mesh), `xml_attrs.rs` (attributes and lines for the reader).

mod model;
mod names;
mod read;
mod write;
mod xml_attrs;

pub use read::read_3mf;
pub use write::{write_3mf, write_3mf_to, ThreeMfMetadata};
