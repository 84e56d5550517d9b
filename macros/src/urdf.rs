//! Finding and loading the URDF, with errors on the literals' spans.
//!
//! A relative path is resolved like `include_str!`: against the directory of
//! the source file that holds the attribute
//! (`proc_macro::Span::call_site().local_file()`). When the compiler knows no
//! source file on disk for it (or the expansion runs outside the compiler,
//! as in this crate's tests), against `CARGO_MANIFEST_DIR`, the directory of
//! the crate's `Cargo.toml`.

use std::path::{Component, Path, PathBuf};

use kinodyn_model::Model;
use syn::LitStr;

use crate::ctxt::Ctxt;

/// A loaded URDF.
pub struct Urdf {
    /// The validated model (its `source.path` is [`Urdf::absolute`]).
    pub model: Model,
    /// The file's canonical absolute path, named in `include_bytes!` so that
    /// cargo rebuilds when the file changes.
    pub absolute: String,
    /// The text the model was parsed from (embedded as it is: read once).
    pub text: String,
    /// The path as written in the attribute, for messages.
    pub written: String,
}

/// What relative paths are resolved against.
struct Base {
    dir: PathBuf,
    /// How `dir` was found, for the not-found message.
    what: &'static str,
}

fn base() -> Base {
    let cwd = std::env::current_dir().unwrap_or_default();
    if proc_macro::is_available()
        && let Some(file) = proc_macro::Span::call_site().local_file()
        && let Some(dir) = file.parent()
    {
        // rustc may name the file relative to its working directory.
        return Base {
            dir: cwd.join(dir),
            what: "the directory of the source file holding the attribute",
        };
    }
    match std::env::var_os("CARGO_MANIFEST_DIR") {
        Some(dir) => Base {
            dir: cwd.join(dir),
            what: "the crate's directory (CARGO_MANIFEST_DIR), as no source file is known for the attribute",
        },
        None => Base {
            dir: cwd,
            what: "the compiler's working directory",
        },
    }
}

/// Reads and validates the URDF the literal names; reports a defect on the
/// literal's span.
pub fn load(lit: &LitStr, cx: &Ctxt) -> Option<Urdf> {
    let written = lit.value();
    let base = base();
    let path = base.dir.join(&written);
    let shown = lexically_normal(&path).display().to_string();
    let text = match kinodyn_model::read_urdf(&path, kinodyn_model::MAX_URDF_BYTES) {
        Ok(text) => text,
        Err(e) => {
            let relative = if Path::new(&written).is_relative() {
                format!(" (a relative path is taken from {})", base.what)
            } else {
                String::new()
            };
            let message = if !path.exists() {
                format!("URDF not found: \"{written}\" resolves to {shown}{relative}")
            } else {
                format!("cannot read the URDF {shown}: {}{relative}", e.kind)
            };
            cx.error(lit.span(), message);
            return None;
        }
    };
    let absolute = std::fs::canonicalize(&path)
        .map(|p| p.display().to_string())
        .unwrap_or(shown);
    match Model::from_urdf_str(&text, &absolute) {
        Ok(model) => Some(Urdf {
            model,
            absolute,
            written,
            text,
        }),
        Err(mut e) => {
            // The file as the user wrote it: the error points at that literal.
            e.file = written;
            cx.error(lit.span(), e);
            None
        }
    }
}

/// `a/b/../c` → `a/c`, without touching the file system (for messages about
/// files that do not exist).
fn lexically_normal(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                if !out.pop() {
                    out.push("..");
                }
            }
            other => out.push(other),
        }
    }
    out
}
