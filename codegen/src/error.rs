//! The generator's own error: every defect of one generation, each worded as
//! `#[derive_robot]` words it and tagged with what it is about, so that the
//! macro can put it on the right token and a build script can print all of
//! them at once.
//!
//! ```
//! use kinodyn_codegen::error::{Defect, Error, Where};
//! let e = Error::new(
//!     "arm.urdf",
//!     vec![
//!         Defect::new(Where::EndEffector, "no link named \"tool\" in arm.urdf; did you mean \"tool0\"?"),
//!         Defect::new(Where::Constraint(0), "constraint `a`: index 6 is out of range 0..6"),
//!     ],
//! );
//! assert_eq!(
//!     e.to_string(),
//!     "no link named \"tool\" in arm.urdf; did you mean \"tool0\"?\n\
//!      arm.urdf: constraint `a`: index 6 is out of range 0..6"
//! );
//! // `Debug` is the same text: `.unwrap()` in a build script shows the messages.
//! assert_eq!(format!("{e:?}"), e.to_string());
//! ```
//!
//! This module depends on no other module of the crate.

use std::fmt;

use kinodyn_model::text::escape_hazards;

/// What a defect is about: the macro puts its error on that token.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Where {
    /// The URDF file: not found, unreadable, does not load, or a model
    /// error of the generator itself (the path literal).
    Urdf,
    /// The type name (the struct's name).
    Name,
    /// The end-effector link (`ee = "…"`, `Builder::end_effector`).
    EndEffector,
    /// The gravity vector.
    Gravity,
    /// The function list (`functions = […]`, `Builder::functions`).
    Functions,
    /// The task (`task = …`, `Builder::task`).
    Task,
    /// The whole constraint declaration of this index, in declaration order
    /// (`constraint(name = expr)`): e.g. the first that does not fit.
    Constraint(usize),
    /// The name of the constraint of this index.
    ConstraintName(usize),
    /// The expression of the constraint of this index.
    ConstraintExpr(usize),
    /// The control laws (`control = …`, `Builder::control`).
    Control,
    /// The lane count (`batch = L`, `Builder::batch`).
    Batch,
    /// The base option (`base = floating`, `Builder::base`).
    Base,
    /// The output file (`Builder::write`).
    Output,
}

impl Where {
    /// True when messages about it name the file themselves (a model error
    /// begins with `file:line:`, the end-effector message says `in file`),
    /// so [`Error`]'s `Display` does not prefix the file again.
    fn names_file(self) -> bool {
        matches!(self, Where::Urdf | Where::EndEffector | Where::Output)
    }
}

/// One defect.
#[derive(Clone, PartialEq)]
pub struct Defect {
    /// What it is about.
    pub at: Where,
    /// What is wrong, in a sentence a user can act on, as the macro words it.
    pub message: String,
    /// The model's error for the same defect, kept for callers of
    /// `robot::generate`, which returns [`kinodyn_model::Error`].
    model: Option<kinodyn_model::Error>,
}

impl Defect {
    /// A defect `at` something.
    pub fn new(at: Where, message: impl Into<String>) -> Defect {
        Defect {
            at,
            message: message.into(),
            model: None,
        }
    }

    /// A defect that also has the model's error (kind and all).
    pub fn with_model(
        at: Where,
        message: impl Into<String>,
        error: kinodyn_model::Error,
    ) -> Defect {
        Defect {
            at,
            message: message.into(),
            model: Some(error),
        }
    }
}

impl fmt::Debug for Defect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}: {}", self.at, self.message)
    }
}

/// Every defect found in one generation, in the order found (never empty).
#[derive(Clone, PartialEq)]
pub struct Error {
    /// The URDF file as the user named it (in messages).
    pub file: String,
    /// The defects.
    pub defects: Vec<Defect>,
}

impl Error {
    /// The defects of `file`.
    pub fn new(file: impl Into<String>, defects: Vec<Defect>) -> Error {
        Error {
            file: file.into(),
            defects,
        }
    }

    /// The defects about `at`.
    pub fn about(&self, at: Where) -> impl Iterator<Item = &Defect> {
        self.defects.iter().filter(move |d| d.at == at)
    }

    /// As a [`kinodyn_model::Error`], for `robot::generate`: one
    /// defect keeps its model error (and its kind: `UnknownFrame`,
    /// `TooLarge`, …) when it has one; several become one `Spec` error,
    /// their messages joined by `; `.
    pub fn into_model_error(mut self) -> kinodyn_model::Error {
        if self.defects.len() == 1
            && let Some(e) = self.defects[0].model.take()
        {
            return e;
        }
        let message = self
            .defects
            .iter()
            .map(|d| d.message.as_str())
            .collect::<Vec<_>>()
            .join("; ");
        kinodyn_model::Error::file(self.file, kinodyn_model::ErrorKind::Spec { message })
    }
}

impl From<kinodyn_model::Error> for Error {
    /// A URDF that does not read or load, or a model error of the pipeline.
    fn from(e: kinodyn_model::Error) -> Error {
        Error {
            file: e.file.clone(),
            defects: vec![Defect::with_model(Where::Urdf, e.to_string(), e)],
        }
    }
}

impl fmt::Display for Error {
    /// Every defect, one per line, each naming the file; names and values
    /// taken from the URDF or the options are shown escaped, so every line
    /// is one line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.defects.iter().enumerate() {
            if i > 0 {
                f.write_str("\n")?;
            }
            let line = if d.at.names_file() {
                d.message.clone()
            } else {
                format!("{}: {}", self.file, d.message)
            };
            f.write_str(&escape_hazards(&line))?;
        }
        Ok(())
    }
}

impl fmt::Debug for Error {
    /// The same text as `Display`: `.unwrap()` and `fn main() -> Result<…>`
    /// in a build script print the messages, not a struct.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl std::error::Error for Error {}
