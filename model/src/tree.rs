//! Element records → validated Model (placeholder until the parser lands).
use crate::error::Error;
use crate::model::Model;
use crate::urdf::Document;

/// Builds the model.
pub fn build(_doc: &Document, _path: &str, _hash: u64) -> Result<Model, Error> {
    unreachable!()
}
