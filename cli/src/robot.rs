//! Loading a robot for a command, and options shared by several commands.

use std::path::Path;

use kinodyn_codegen::control::Law;
use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::task::TaskKind;
use kinodyn_model::urdf::MAX_MAGNITUDE;
use kinodyn_model::{BaseKind, ErrorKind, JointOrder, Model};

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
    load_ordered(path, None)
}

/// As [`load`], the DoFs in the order of `--joint-order` when given (a list
/// that does not fit the robot is reported as a bad value of the flag).
pub fn load_ordered(path: &Path, order: Option<&JointOrderArg>) -> Result<Loaded> {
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
    let Some(order) = order else {
        let model = Model::from_urdf_str(&text, &shown)?;
        return Ok(Loaded { model, text });
    };
    let model =
        Model::from_urdf_str_ordered(&text, &shown, &order.order).map_err(|e| match e.kind {
            ErrorKind::BadJointOrder { .. } => crate::error::CliError::new(format!(
                "invalid value '{}' for '--joint-order <ORDER>': {e}",
                shown_name(&order.given)
            )),
            _ => e.into(),
        })?;
    Ok(Loaded { model, text })
}

/// The model on the base of `--base`, when given ([`Model::with_base`]): a
/// base option on a URDF whose root joint is already floating or planar is
/// the model's error. `--base fixed` on a fixed robot is the robot itself.
pub fn with_base(model: Model, base: Option<BaseKind>) -> Result<Model> {
    match base {
        None => Ok(model),
        Some(kind) if kind == BaseKind::Fixed && model.base.joint.is_none() => Ok(model),
        Some(kind) => Ok(model.with_base(kind)?),
    }
}

/// The base option to hand the generator (`RobotSpec::base`) for a model
/// that [`with_base`] made: the moving base given as an option, else `None`
/// (a floating or planar root joint is the URDF's own, a fixed base the
/// default), so that one robot has one generated file.
pub fn base_option(model: &Model) -> Option<BaseKind> {
    (model.base.kind.is_moving() && model.base.joint.is_none()).then_some(model.base.kind)
}

/// How a base is named in messages and headers: `a floating base`.
pub fn base_phrase(kind: BaseKind) -> String {
    format!("a {} base", kind.name())
}

/// A `--joint-order` value.
#[derive(Clone, Debug, PartialEq)]
pub struct JointOrderArg {
    /// The order.
    pub order: JointOrder,
    /// The value as given on the command line (for messages).
    pub given: String,
}

/// `pinocchio`, `document` or `joint1,joint2,…` → a joint order (clap value
/// parser); whether the names are the robot's DoFs is checked with the model.
pub fn parse_joint_order(text: &str) -> std::result::Result<JointOrderArg, String> {
    let order = match text.trim() {
        "pinocchio" => JointOrder::Pinocchio,
        "document" => JointOrder::Document,
        _ => {
            let names: Vec<&str> = text.split(',').map(str::trim).collect();
            if let Some(k) = names.iter().position(|n| n.is_empty()) {
                return Err(format!(
                    "entry {k} is empty: expected pinocchio, document, or the DoF names separated by commas (joint1,joint2,...)"
                ));
            }
            JointOrder::names(&names)
        }
    };
    Ok(JointOrderArg {
        order,
        given: text.to_string(),
    })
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

/// `f64` or `f32` → the scalar type (clap value parser), the macro's `scalar = …`.
pub fn parse_scalar(text: &str) -> std::result::Result<kinodyn_codegen::robot::Scalar, String> {
    use kinodyn_codegen::robot::Scalar;
    let name = text.trim();
    Scalar::from_name(name).ok_or_else(|| {
        format!(
            "unknown scalar type \"{}\" (f64, f32 or generic)",
            shown_name(name)
        )
    })
}

/// `auto`, `unrolled` or `looped` → the emission (clap value parser).
pub fn parse_emission(text: &str) -> std::result::Result<kinodyn_codegen::robot::Emission, String> {
    use kinodyn_codegen::robot::Emission;
    let name = text.trim();
    Emission::from_name(name).ok_or_else(|| {
        format!(
            "unknown emission \"{}\" (auto, unrolled or looped)",
            shown_name(name)
        )
    })
}

/// `fixed`, `floating` or `planar` → the base (clap value parser), the
/// macro's `base = …`.
pub fn parse_base(text: &str) -> std::result::Result<kinodyn_codegen::model::BaseKind, String> {
    let name = text.trim();
    kinodyn_codegen::model::BaseKind::from_name(name).ok_or_else(|| {
        format!(
            "unknown base \"{}\" (fixed, floating or planar)",
            shown_name(name)
        )
    })
}

/// Every task kind, in the order messages list them.
pub const TASKS: [TaskKind; 2] = [TaskKind::Position, TaskKind::Pose];

/// `position` or `pose` → the end-effector task (clap value parser), the
/// macro's `task = …`.
pub fn parse_task(text: &str) -> std::result::Result<TaskKind, String> {
    let name = text.trim();
    if let Some(kind) = TASKS.into_iter().find(|k| k.name() == name) {
        return Ok(kind);
    }
    let close = closest(name, TASKS.iter().map(|k| k.name()));
    let hint = match close.first() {
        Some(best) => format!("; did you mean \"{best}\"?"),
        None => String::new(),
    };
    Err(format!(
        "unknown task \"{}\"{hint} (position: m = 3 rows, the end-effector position; pose: m = 6 rows, position and orientation)",
        shown_name(name)
    ))
}

/// One `--constraint NAME=EXPR`, as written (checked against the model by
/// `kinodyn_codegen::options::resolve`, as the macro's `constraint(…)`).
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintArg {
    /// The name, before the first `=`.
    pub name: String,
    /// The expression, after it (the language of `kinodyn_codegen::constraint`).
    pub expr: String,
    /// The value as given on the command line (for messages).
    pub given: String,
}

/// `NAME=EXPR` → a constraint (clap value parser): split at the first `=`
/// (the expression language has no `=`); the name and the expression are
/// checked with the model.
pub fn parse_constraint(text: &str) -> std::result::Result<ConstraintArg, String> {
    const FORM: &str = "NAME=EXPR, e.g. elbow_height='pos(\"forearm_link\").z'";
    let Some((name, expr)) = text.split_once('=') else {
        return Err(format!("expected {FORM}: there is no `=`"));
    };
    let (name, expr) = (name.trim(), expr.trim());
    if name.is_empty() {
        return Err(format!("expected {FORM}: the name before `=` is empty"));
    }
    if expr.is_empty() {
        return Err(format!(
            "expected {FORM}: the expression after `=` is empty"
        ));
    }
    Ok(ConstraintArg {
        name: name.to_string(),
        expr: expr.to_string(),
        given: text.to_string(),
    })
}

/// A `--control` list (a newtype, so that clap takes it as one value).
#[derive(Clone, Debug, PartialEq)]
pub struct LawList(pub Vec<Law>);

/// `clik,task_priority` or `all` → control laws in the order written,
/// without repeats (clap value parser), the macro's `control = […]`.
pub fn parse_laws(text: &str) -> std::result::Result<LawList, String> {
    let all: Vec<&str> = Law::ALL.iter().map(|l| l.name()).collect();
    let known = format!("laws: {}; or all", all.join(", "));
    let names: Vec<&str> = text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if names == ["all"] {
        return Ok(LawList(Law::ALL.to_vec()));
    }
    if names.is_empty() {
        return Err(format!("no law named ({known})"));
    }
    let mut laws = Vec::new();
    for name in names {
        if name == "all" {
            return Err(format!(
                "`all` is every law: give it alone (--control all), not in a list ({known})"
            ));
        }
        match Law::from_name(name) {
            Some(law) if !laws.contains(&law) => laws.push(law),
            Some(_) => {}
            None => {
                let close = closest(name, all.iter().copied());
                let hint = match close.first() {
                    Some(best) => format!("; did you mean \"{best}\"?"),
                    None => String::new(),
                };
                return Err(format!(
                    "unknown control law \"{}\"{hint} ({known})",
                    shown_name(name)
                ));
            }
        }
    }
    Ok(LawList(laws))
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
    fn task_values() {
        assert_eq!(parse_task("position"), Ok(TaskKind::Position));
        assert_eq!(parse_task("pose"), Ok(TaskKind::Pose));
        let e = parse_task("poses").unwrap_err();
        assert!(
            e.starts_with("unknown task \"poses\"; did you mean \"pose\"?"),
            "{e}"
        );
    }

    #[test]
    fn constraint_values() {
        let c = parse_constraint(r#"elbow = pos("forearm_link").z"#).unwrap();
        assert_eq!(
            (c.name.as_str(), c.expr.as_str()),
            ("elbow", r#"pos("forearm_link").z"#)
        );
        assert_eq!(parse_constraint("a=q[0] ").unwrap().expr, "q[0]");
        assert!(
            parse_constraint("q[0]")
                .unwrap_err()
                .contains("there is no `=`")
        );
        assert!(
            parse_constraint("=q[0]")
                .unwrap_err()
                .contains("the name before `=` is empty")
        );
        assert!(
            parse_constraint("a=")
                .unwrap_err()
                .contains("the expression after `=` is empty")
        );
    }

    #[test]
    fn law_values() {
        assert_eq!(parse_laws("all"), Ok(LawList(Law::ALL.to_vec())));
        assert_eq!(
            parse_laws("task_priority, clik,task_priority"),
            Ok(LawList(vec![Law::TaskPriority, Law::Clik]))
        );
        for name in Law::ALL.map(Law::name) {
            assert_eq!(
                parse_laws(name),
                Ok(LawList(vec![Law::from_name(name).unwrap()]))
            );
        }
        let e = parse_laws("clik,clk").unwrap_err();
        assert!(
            e.starts_with("unknown control law \"clk\"; did you mean \"clik\"?"),
            "{e}"
        );
        assert!(
            parse_laws("clik,all")
                .unwrap_err()
                .contains("give it alone")
        );
        assert!(parse_laws(",").unwrap_err().starts_with("no law named"));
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
