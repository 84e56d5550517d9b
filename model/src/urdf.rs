//! XML → plain URDF element records (placeholder until the parser lands).
use crate::error::{Error, ErrorKind};

/// The parsed document.
pub struct Document;

/// Parses URDF text.
pub fn parse(_text: &str, path: &str) -> Result<Document, Error> {
    Err(Error::file(path, ErrorKind::Xml { message: "parser not written yet".into() }))
}
