//! Loading a robot for a command, and options shared by several commands.

use std::path::Path;

use kinodyn_codegen::functions::Kind;
use kinodyn_model::urdf::MAX_MAGNITUDE;
use kinodyn_model::{ErrorKind, Model};

use crate::error::Result;
use crate::fail;
use crate::fsio::{self, ReadError};

/// A parsed URDF and its text.
pub struct Loaded {
    /// The validated model.
    pub model: Model,
    /// The URDF text (embedded in generated code).
    pub text: String,
}

/// Reads `path` once (at most `--max-input-bytes`) and validates exactly
/// those bytes, which are the text embedded in generated code (errors are
/// the model's one-line messages).
pub fn load(path: &Path) -> Result<Loaded> {
    let shown = path.display().to_string();
    let limit = crate::limits().max_input_bytes;
    let text = match fsio::read_text(path, limit) {
        Ok(text) => text,
        Err(ReadError::TooLarge) => return Err(fsio::too_large(&shown, limit)),
        Err(ReadError::Io(e)) => {
            let message = fsio::describe(&e);
            return Err(kinodyn_model::Error::file(shown, ErrorKind::Io { message }).into());
        }
    };
    let model = Model::from_urdf_str(&text, &shown)?;
    Ok(Loaded { model, text })
}

/// The frame index of the end-effector link (the error lists the closest names).
pub fn end_effector(model: &Model, ee: &str) -> Result<usize> {
    if let Some(i) = model.frames.iter().position(|f| f.name == ee) {
        return Ok(i);
    }
    let suggestions = closest(ee, model.frames.iter().map(|f| f.name.as_str()));
    Err(model
        .error(ErrorKind::UnknownFrame {
            name: shown_name(ee),
            suggestions,
        })
        .into())
}

/// The DoF index of the joint `name` (the error lists the closest names).
pub fn dof_index(model: &Model, name: &str) -> std::result::Result<usize, ErrorKind> {
    if let Some(i) = model.dofs.iter().position(|d| d.name == name) {
        return Ok(i);
    }
    Err(ErrorKind::UnknownJoint {
        name: shown_name(name),
        suggestions: closest(name, model.dofs.iter().map(|d| d.name.as_str())),
    })
}

/// A name as shown in a message: a very long one is cut.
pub fn shown_name(name: &str) -> String {
    const MAX: usize = 120;
    if name.chars().count() <= MAX {
        return name.to_string();
    }
    let head: String = name.chars().take(MAX).collect();
    format!("{head}... ({} bytes)", name.len())
}

/// Up to three names closest to `wanted` ([`kinodyn_model::model::closest`],
/// bounded in time), long names shown cut.
pub fn closest<'a>(wanted: &str, names: impl Iterator<Item = &'a str>) -> Vec<String> {
    kinodyn_model::model::closest(wanted, names)
        .iter()
        .map(|n| shown_name(n))
        .collect()
}

/// Checks a gravity component like a URDF value: finite, magnitude at most
/// 1e50. `what` names it (`--gravity`, `in.json: gravity[2]`).
pub fn check_gravity(g: [f64; 3], what: &str) -> std::result::Result<[f64; 3], String> {
    for (i, x) in g.iter().enumerate() {
        if !x.is_finite() {
            return Err(format!("{what}[{i}] = {x} is not finite"));
        }
        if x.abs() > MAX_MAGNITUDE {
            return Err(format!(
                "{what}[{i}] = {x:e} is out of range: magnitudes above {MAX_MAGNITUDE:e} would overflow the dynamics"
            ));
        }
    }
    Ok(g)
}

/// `x,y,z` → a gravity vector (clap value parser).
pub fn parse_gravity(text: &str) -> std::result::Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!(
            "expected three comma-separated numbers such as 0,0,-9.81, found {} value{}",
            parts.len(),
            if parts.len() == 1 { "" } else { "s" }
        ));
    }
    let mut g = [0.0; 3];
    for (slot, part) in g.iter_mut().zip(&parts) {
        match part.parse::<f64>() {
            Ok(x) if x.is_finite() => *slot = x,
            _ => return Err(format!("\"{part}\" is not a finite number")),
        }
    }
    check_gravity(g, "gravity")
}

/// A `--functions` list (a newtype, so that clap takes it as one value).
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionList(pub Vec<Kind>);

/// `fk,jacobian,...` → function kinds (clap value parser).
pub fn parse_functions(text: &str) -> std::result::Result<FunctionList, String> {
    use kinodyn_codegen::registry::Group;
    let mut kinds = Vec::new();
    for name in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        if let Some(group) = Group::from_name(name) {
            kinds.extend(group.kinds());
        } else if let Some(k) = Kind::from_name(name) {
            kinds.push(k);
        } else {
            let all: Vec<&str> = Kind::ALL
                .iter()
                .map(|k| k.name())
                .chain(Group::ALL.map(Group::name))
                .collect();
            return Err(format!(
                "unknown function \"{name}\" (known: {})",
                all.join(", ")
            ));
        }
    }
    if kinds.is_empty() {
        return Err("no function named".to_string());
    }
    kinds.sort();
    kinds.dedup();
    Ok(FunctionList(kinds))
}

/// A type name: a checked Rust identifier (clap value parser).
pub fn parse_type_name(text: &str) -> std::result::Result<String, String> {
    kinodyn_codegen::text::ident(text, "Rust type name").map(|ident| ident.to_string())
}

/// Checks a `--samples`-like count.
pub fn positive(what: &str, n: usize) -> Result<usize> {
    if n == 0 {
        fail!("{what} must be at least 1");
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gravity_values() {
        assert_eq!(parse_gravity("0, 0,-9.81"), Ok([0.0, 0.0, -9.81]));
        assert!(parse_gravity("0,0").is_err());
        assert!(parse_gravity("0,0,x").is_err());
        assert!(parse_gravity("0,0,inf").is_err());
        assert_eq!(parse_gravity("0,0,1e50"), Ok([0.0, 0.0, 1e50]));
        assert_eq!(
            parse_gravity("0,-1e51,0"),
            Err("gravity[1] = -1e51 is out of range: magnitudes above 1e50 would overflow the dynamics".to_string())
        );
    }

    #[test]
    fn suggestions_match_the_model_and_stay_bounded() {
        let names = [
            "wrist_1_link",
            "wrist_2_link",
            "wrist_3_link",
            "tool0",
            "base_link",
        ];
        let ours = closest("wrist3_link", names.iter().copied());
        let model = kinodyn_model::model::closest("wrist3_link", names.iter().copied());
        assert_eq!(ours, model);
        assert_eq!(closest("tool", names.iter().copied()), ["tool0"]);
        // A 2 MB name against a 1 MB one: no table of 2e12 cells.
        let long = "a".repeat(2_000_000);
        let other = format!("{}b", "a".repeat(1_000_000));
        let start = std::time::Instant::now();
        let found = closest(&long, [other.as_str()].into_iter());
        assert!(start.elapsed().as_secs() < 5);
        assert!(found.iter().all(|n| n.len() < 200));
    }

    #[test]
    fn type_names() {
        use kinodyn_codegen::robot::type_name;
        assert_eq!(type_name("ur5_robot"), "Ur5Robot");
        assert_eq!(type_name("2dof"), "R2dof");
        assert_eq!(type_name("self"), "SelfRobot");
        assert!(parse_type_name("Ur5").is_ok());
        assert!(parse_type_name("5ur").is_err());
        assert!(parse_type_name("fn").is_err());
        assert!(parse_type_name("a-b").is_err());
    }
}
