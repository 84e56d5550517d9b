//! Loading a robot for a command, and options shared by several commands.

use std::path::Path;

use kinodyn_codegen::functions::Kind;
use kinodyn_model::Model;

use crate::error::{CliError, Result};
use crate::fail;

/// A parsed URDF and its text.
pub struct Loaded {
    /// The validated model.
    pub model: Model,
    /// The URDF text (embedded in generated code).
    pub text: String,
}

/// Reads and validates `path` (errors are the model's one-line messages).
pub fn load(path: &Path) -> Result<Loaded> {
    let model = Model::from_urdf_file(path)?;
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::new(format!("{}: cannot read the file: {e}", path.display())))?;
    Ok(Loaded { model, text })
}

/// The frame index of the end-effector link (the error lists the closest names).
pub fn end_effector(model: &Model, ee: &str) -> Result<usize> {
    Ok(model.frame_index(ee)?)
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
    Ok(g)
}

/// A `--functions` list (a newtype, so that clap takes it as one value).
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionList(pub Vec<Kind>);

/// `fk,jacobian,...` → function kinds (clap value parser).
pub fn parse_functions(text: &str) -> std::result::Result<FunctionList, String> {
    let mut kinds = Vec::new();
    for name in text.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        match Kind::from_name(name) {
            Some(k) => kinds.push(k),
            None => {
                let all: Vec<&str> = Kind::ALL.iter().map(|k| k.name()).collect();
                return Err(format!(
                    "unknown function \"{name}\" (known: {})",
                    all.join(", ")
                ));
            }
        }
    }
    if kinds.is_empty() {
        return Err("no function named".to_string());
    }
    Ok(FunctionList(kinds))
}

/// A type name: a Rust identifier (clap value parser).
pub fn parse_type_name(text: &str) -> std::result::Result<String, String> {
    let mut chars = text.chars();
    let valid_start = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    if !valid_start || !chars.all(|c| c.is_ascii_alphanumeric() || c == '_') || text == "_" {
        return Err(format!(
            "\"{text}\" is not a Rust type name (letters, digits and _, not starting with a digit)"
        ));
    }
    if kinodyn_codegen::robot::is_keyword(text) {
        return Err(format!("\"{text}\" is a Rust keyword"));
    }
    Ok(text.to_string())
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
