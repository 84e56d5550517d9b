//! The `kinodyn eval --input` file: parsing and validation against the model.
//!
//! ```json
//! {"joint_names": ["j1", ...],            optional: the order of every vector
//!  "gravity": [0, 0, -9.81],              optional: root frame, m/s²
//!  "samples": [{"q": [...], "qd": [...], "qdd": [...], "tau": [...] (optional)}]}
//! ```
//!
//! Unknown keys are ignored (so a fixture's samples can be fed as they are);
//! `null` counts as absent for the optional keys. Every defect is one line
//! naming the file and the offending key, e.g.
//! `in.json: samples[3].qd has 6 numbers, the robot has 7 DoFs`.

use serde_json::Value;

use crate::error::{CliError, Result};
use crate::fail;
use crate::fsio::ReadError;
use kinodyn_model::Model;

/// One sample, in model DoF order; on a floating or planar base the
/// base's coordinates come first (`q` has `Model::nq` entries, the others
/// `Model::nv`).
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Configuration: the base's coordinates, then the joint positions.
    pub q: Vec<f64>,
    /// Velocities (base-frame base velocity first).
    pub qd: Vec<f64>,
    /// Accelerations.
    pub qdd: Vec<f64>,
    /// Generalised forces, when given (input of forward dynamics).
    pub tau: Option<Vec<f64>>,
}

/// A validated input file.
#[derive(Clone, Debug, PartialEq)]
pub struct EvalInput {
    /// The joint order of the file (and of the output): the input's
    /// `joint_names`, or the model's DoF names when it has none.
    pub joint_names: Vec<String>,
    /// `order[k]` = model DoF index of the file's joint `k`.
    pub order: Vec<usize>,
    /// `velocity_order[k]` = index in the model's `v` of the file's entry
    /// `k` of a velocity vector: the base's coordinates first, as they are
    /// (none on a fixed base), then the joints in `order`.
    pub velocity_order: Vec<usize>,
    /// The gravity to use, when given.
    pub gravity: Option<[f64; 3]>,
    /// The samples, converted to model order.
    pub samples: Vec<Sample>,
}

/// Reads the input file (`-`: stdin) once, at most `--max-input-bytes`:
/// its text and its name in messages.
pub fn read(path: &std::path::Path) -> Result<(String, String)> {
    let limit = crate::limits().max_input_bytes;
    if path == std::path::Path::new("-") {
        let source = "<stdin>".to_string();
        let bytes = crate::fsio::read_limited(std::io::stdin().lock(), limit).map_err(|e| {
            CliError::new(format!(
                "{source}: cannot read the input: {}",
                crate::fsio::describe(&e)
            ))
        })?;
        let Some(bytes) = bytes else {
            return Err(crate::fsio::too_large(&source, limit));
        };
        return match String::from_utf8(bytes) {
            Ok(text) => Ok((text, source)),
            Err(_) => fail!("{source}: cannot read the input: stream did not contain valid UTF-8"),
        };
    }
    let source = path.display().to_string();
    match crate::fsio::read_text(path, limit) {
        Ok(text) => Ok((text, source)),
        Err(ReadError::TooLarge) => Err(crate::fsio::too_large(&source, limit)),
        Err(ReadError::Io(e)) => fail!(
            "{source}: cannot read the input file: {}",
            crate::fsio::describe(&e)
        ),
    }
}

/// Parses and validates the input text (`source` names it in messages).
/// A leading UTF-8 byte order mark is skipped.
pub fn parse(text: &str, source: &str, model: &Model) -> Result<EvalInput> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let value: Value = match serde_json::from_str(text) {
        Ok(v) => v,
        Err(e) => fail!("{source}: bad JSON: {e}"),
    };
    let Value::Object(top) = value else {
        fail!(
            "{source}: expected a JSON object {{\"samples\": [...]}}, found {}",
            kind(&value)
        );
    };
    let (joint_names, order) = match top.get("joint_names") {
        None | Some(Value::Null) => (
            model.dofs.iter().map(|d| d.name.clone()).collect(),
            (0..model.dof()).collect(),
        ),
        Some(names) => joint_order(names, source, model)?,
    };
    let gravity = match top.get("gravity") {
        None | Some(Value::Null) => None,
        Some(g) => {
            let g = vector::<3>(g, source, "gravity")?;
            Some(
                crate::robot::check_gravity(g, "gravity")
                    .map_err(|e| CliError::new(format!("{source}: {e}")))?,
            )
        }
    };
    let samples = match top.get("samples") {
        None => fail!("{source}: \"samples\" is missing"),
        Some(Value::Array(samples)) => samples,
        Some(other) => fail!(
            "{source}: \"samples\" must be an array, found {}",
            kind(other)
        ),
    };
    let n = model.dof();
    let base = model.base.kind;
    let samples = samples
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let Value::Object(s) = s else {
                fail!(
                    "{source}: samples[{k}] must be an object, found {}",
                    kind(s)
                );
            };
            let field = |name: &str, required: bool| -> Result<Option<Vec<f64>>> {
                let key = format!("samples[{k}].{name}");
                match s.get(name) {
                    None | Some(Value::Null) if required => {
                        fail!("{source}: {key} is missing")
                    }
                    None | Some(Value::Null) => Ok(None),
                    Some(v) => {
                        let values = numbers(v, source, &key)?;
                        let coordinates = if name == "q" {
                            base.configuration_names()
                        } else {
                            base.velocity_names()
                        };
                        let expected = coordinates.len() + n;
                        if values.len() != expected {
                            if base.is_moving() {
                                fail!(
                                    "{source}: {key} has {} numbers; a {} base with {n} joint{} needs {expected} ({}, then the joints)",
                                    values.len(),
                                    base.name(),
                                    if n == 1 { "" } else { "s" },
                                    coordinates.join(", ")
                                );
                            }
                            fail!(
                                "{source}: {key} has {} numbers, the robot has {n} DoF{}",
                                values.len(),
                                if n == 1 { "" } else { "s" }
                            );
                        }
                        Ok(Some(to_model_order(&order, &values)))
                    }
                }
            };
            Ok(Sample {
                q: field("q", true)?.unwrap_or_default(),
                qd: field("qd", true)?.unwrap_or_default(),
                qdd: field("qdd", true)?.unwrap_or_default(),
                tau: field("tau", false)?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let base_nv = base.nv();
    let velocity_order = (0..base_nv)
        .chain(order.iter().map(|&m| base_nv + m))
        .collect();
    Ok(EvalInput {
        joint_names,
        order,
        velocity_order,
        gravity,
        samples,
    })
}

/// The input's `joint_names` and their model indices: every DoF exactly once.
fn joint_order(names: &Value, source: &str, model: &Model) -> Result<(Vec<String>, Vec<usize>)> {
    let Value::Array(items) = names else {
        fail!(
            "{source}: \"joint_names\" must be an array of strings, found {}",
            kind(names)
        );
    };
    let mut joint_names = Vec::with_capacity(items.len());
    let mut order = Vec::with_capacity(items.len());
    for (k, item) in items.iter().enumerate() {
        let Value::String(name) = item else {
            fail!(
                "{source}: joint_names[{k}] must be a string, found {}",
                kind(item)
            );
        };
        let index = match crate::robot::dof_index(model, name) {
            Ok(i) => i,
            Err(e) => {
                if let Some(joint) = model.joints.iter().find(|j| &j.name == name)
                    && let Some(target) = &joint.mimic
                {
                    fail!(
                        "{source}: joint_names[{k}]: joint \"{name}\" is a mimic of \"{target}\" and has no DoF of its own"
                    );
                }
                if model.fixed_joints.iter().any(|j| j == name) {
                    fail!("{source}: joint_names[{k}]: joint \"{name}\" is fixed and has no DoF");
                }
                fail!("{source}: joint_names[{k}]: {e}");
            }
        };
        if let Some(first) = order.iter().position(|&i| i == index) {
            fail!("{source}: joint_names[{k}]: \"{name}\" is already joint_names[{first}]");
        }
        joint_names.push(name.clone());
        order.push(index);
    }
    if order.len() != model.dof() {
        let missing: Vec<String> = model
            .dofs
            .iter()
            .enumerate()
            .filter(|(i, _)| !order.contains(i))
            .map(|(_, d)| format!("\"{}\"", d.name))
            .collect();
        fail!(
            "{source}: joint_names lacks {} (the robot has {} DoF{})",
            missing.join(", "),
            model.dof(),
            if model.dof() == 1 { "" } else { "s" }
        );
    }
    Ok((joint_names, order))
}

/// A file-order vector in model order: the base's coordinates (the entries
/// before the joints') as they are, the joints' reordered.
fn to_model_order(order: &[usize], values: &[f64]) -> Vec<f64> {
    let base = values.len() - order.len();
    let mut out = values.to_vec();
    for (k, &m) in order.iter().enumerate() {
        out[base + m] = values[base + k];
    }
    out
}

/// An array of numbers.
fn numbers(v: &Value, source: &str, key: &str) -> Result<Vec<f64>> {
    let Value::Array(items) = v else {
        fail!(
            "{source}: {key} must be an array of numbers, found {}",
            kind(v)
        );
    };
    items
        .iter()
        .enumerate()
        .map(|(i, x)| match x.as_f64() {
            Some(x) => Ok(x),
            None => fail!("{source}: {key}[{i}] is not a number but {}", kind(x)),
        })
        .collect()
}

/// An array of exactly `N` numbers.
fn vector<const N: usize>(v: &Value, source: &str, key: &str) -> Result<[f64; N]> {
    let values = numbers(v, source, key)?;
    match <[f64; N]>::try_from(values.as_slice()) {
        Ok(a) => Ok(a),
        Err(_) => fail!("{source}: {key} has {} numbers, expected {N}", values.len()),
    }
}

/// What a JSON value is, for messages.
fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> Model {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../robots/double_pendulum_continuous.urdf"
        );
        Model::from_urdf_file(path).unwrap()
    }

    #[test]
    fn maps_joint_names_onto_model_order() {
        let m = model();
        let names = m.dof_names();
        let text = format!(
            r#"{{"joint_names": ["{}", "{}"], "gravity": [1, 2, 3],
                "samples": [{{"q": [1, 2], "qd": [3, 4], "qdd": [5, 6], "tau": null, "extra": 1}}]}}"#,
            names[1], names[0]
        );
        let input = parse(&text, "in.json", &m).unwrap();
        assert_eq!(input.order, [1, 0]);
        assert_eq!(input.gravity, Some([1.0, 2.0, 3.0]));
        assert_eq!(input.samples[0].q, [2.0, 1.0]);
        assert_eq!(input.samples[0].qdd, [6.0, 5.0]);
        assert_eq!(input.samples[0].tau, None);
    }

    #[test]
    fn messages_name_the_key() {
        let m = model();
        let err = |text: &str| parse(text, "in.json", &m).unwrap_err().message;
        assert_eq!(
            err(r#"{"samples": [{"q": [1], "qd": [1, 2], "qdd": [1, 2]}]}"#),
            "in.json: samples[0].q has 1 numbers, the robot has 2 DoFs"
        );
        assert_eq!(
            err(r#"{"samples": [{"q": [1, "x"], "qd": [1, 2], "qdd": [1, 2]}]}"#),
            "in.json: samples[0].q[1] is not a number but a string"
        );
        assert_eq!(
            err(r#"{"samples": [{"q": [1, 2], "qdd": [1, 2]}]}"#),
            "in.json: samples[0].qd is missing"
        );
        assert_eq!(
            err(r#"{"gravity": [0, 0]}"#),
            "in.json: gravity has 2 numbers, expected 3"
        );
        assert!(err("{\"samples\": [").starts_with("in.json: bad JSON: EOF while parsing"));
        assert_eq!(
            err(r#"{"gravity": [0, 1e51, 0], "samples": []}"#),
            "in.json: gravity[1] = 1e51 is out of range: magnitudes above 1e50 would overflow the dynamics"
        );
        assert!(parse("\u{feff}{\"samples\": []}", "in.json", &m).is_ok());
        assert_eq!(
            err("[]"),
            "in.json: expected a JSON object {\"samples\": [...]}, found an array"
        );
    }

    #[test]
    fn floats_round_trip_exactly() {
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..100_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = f64::from_bits(x);
            if !v.is_finite() {
                continue;
            }
            let text = serde_json::to_string(&v).unwrap();
            let back: f64 = serde_json::from_str(&text).unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{text}");
        }
    }
}
