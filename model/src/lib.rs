//! URDF text → a validated kinematic tree.
//!
//! The first stage of the kinodyn pipeline:
//!
//! ```text
//! URDF text ──urdf::parse──▶ Document ──tree::build──▶ Model
//! ```
//!
//! [`urdf`] reads the XML into plain element records (with line numbers) and
//! checks every number; [`tree`] checks the topology, orders the joints
//! depth-first, merges fixed joints and resolves `<mimic>`; [`order`] puts
//! the DoFs in another order (Pinocchio's, or a list of names). Nothing here
//! panics on user input: every defect is an [`Error`] naming the file, the
//! element and what is wrong.
//!
//! ```
//! let urdf = r#"<robot name="pendulum">
//!   <link name="base"/>
//!   <link name="arm"><inertial><mass value="1"/><origin xyz="0 0 -0.5"/>
//!     <inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
//!   <joint name="hinge" type="continuous"><parent link="base"/><child link="arm"/>
//!     <axis xyz="1 0 0"/></joint>
//! </robot>"#;
//! let model = kinodyn_model::Model::from_urdf_str(urdf, "pendulum.urdf")?;
//! assert_eq!(model.dof(), 1);
//! assert_eq!(model.dof_names(), ["hinge"]);
//! # Ok::<(), kinodyn_model::Error>(())
//! ```
#![warn(missing_docs)]
// `Error` is large (file, line, element, kind) and returned by value: errors
// are produced once per failed parse or lookup, never in a hot loop, and its
// public shape is what every other crate matches on, so it is not boxed.

pub mod error;
pub mod model;
pub mod order;
pub mod pose;
pub mod text;
pub mod tree;
pub mod urdf;
#[cfg(feature = "urdf-rs")]
pub mod urdf_rs;

pub use error::{Error, ErrorKind};
pub use model::{
    Base, BaseKind, Dof, Frame, Inertia, Joint, JointKind, Limits, Model, STANDARD_GRAVITY, Source,
};
pub use order::JointOrder;
pub use pose::{Mat3, Pose, Vec3};

impl Model {
    /// Parses and validates URDF text; `path` is only used in messages and
    /// headers. The DoFs are in document order ([`JointOrder::Document`]).
    pub fn from_urdf_str(text: &str, path: &str) -> Result<Model, Error> {
        Model::from_urdf_str_ordered(text, path, &JointOrder::Document)
    }

    /// As [`Model::from_urdf_str`], the DoFs in `order`.
    pub fn from_urdf_str_ordered(
        text: &str,
        path: &str,
        order: &JointOrder,
    ) -> Result<Model, Error> {
        let document = urdf::parse(text, path)?;
        Model::from_document(&document, path, fnv1a64(text.as_bytes()), order)
    }

    /// Validates element records ([`tree::build`]) and puts the DoFs in
    /// `order`; `path` and `hash` (of the bytes the records were read from)
    /// go into [`Source`].
    pub fn from_document(
        document: &urdf::Document,
        path: &str,
        hash: u64,
        order: &JointOrder,
    ) -> Result<Model, Error> {
        let model = tree::build(document, path, hash)?;
        order.apply(model, document)
    }

    /// Reads, parses and validates a URDF file of at most [`MAX_URDF_BYTES`].
    /// Meshes it references are never opened.
    pub fn from_urdf_file(path: impl AsRef<std::path::Path>) -> Result<Model, Error> {
        let path = path.as_ref();
        let text = read_urdf(path, MAX_URDF_BYTES)?;
        Model::from_urdf_str(&text, &path.display().to_string())
    }
}

/// The default bound on a URDF file's size: 64 MiB, a hundred times the
/// largest robot description in common use (meshes are separate files).
pub const MAX_URDF_BYTES: u64 = 64 << 20;

/// Reads the text of a URDF file of at most `max_bytes` bytes, once: parse
/// and embed what this returns, so what is validated is what is used. A
/// larger file, or an endless one (`/dev/zero`, a FIFO), is refused after
/// reading `max_bytes + 1` bytes.
pub fn read_urdf(path: &std::path::Path, max_bytes: u64) -> Result<String, Error> {
    use std::io::Read;
    let shown = path.display().to_string();
    let io = |e: std::io::Error| {
        Error::file(
            shown.clone(),
            ErrorKind::Io {
                message: e.to_string(),
            },
        )
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(max_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > max_bytes {
        return Err(Error::file(
            shown,
            ErrorKind::TooLarge {
                what: format!("the file is larger than the limit of {max_bytes} bytes"),
            },
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        Error::file(
            shown.clone(),
            ErrorKind::Io {
                message: format!("not UTF-8 text: {e}"),
            },
        )
    })
}

/// FNV-1a, 64 bit: the content hash written into generated headers.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}
