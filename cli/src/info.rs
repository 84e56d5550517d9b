//! `kinodyn info URDF [--base fixed|floating|planar]`: the model as JSON.

use std::path::Path;

use serde::Serialize;

use crate::error::Result;

#[derive(Serialize)]
struct Info<'a> {
    /// `<robot name>`.
    name: &'a str,
    /// Degrees of freedom.
    dof: usize,
    /// The DoF names: the order of every vector and matrix index of `eval`.
    joint_names: Vec<&'a str>,
    /// The root link (the world / base frame).
    root_link: &'a str,
    /// Moving joints in model order (depth-first, children in document order).
    joints: Vec<Joint<'a>>,
    /// Every link (frame), depth-first.
    links: Vec<&'a str>,
    /// The fixed joints (merged into their parent bodies), depth-first.
    fixed_joints: &'a [String],
    /// How the root link moves, and the layout of q and v it gives.
    base: Base<'a>,
}

#[derive(Serialize)]
struct Base<'a> {
    /// `fixed`, `floating` or `planar`.
    kind: &'static str,
    /// The URDF's floating or planar root joint; `null` for a fixed base and
    /// for one given with `--base`.
    joint: Option<&'a str>,
    /// Entries of q: the base's, then the DoFs.
    nq: usize,
    /// Entries of v, v̇, τ.
    nv: usize,
    /// Names of the entries of q (`root_joint.x`, …, then the DoF names).
    configuration_names: Vec<String>,
    /// Names of the entries of v.
    velocity_names: Vec<String>,
}

#[derive(Serialize)]
struct Joint<'a> {
    name: &'a str,
    #[serde(rename = "type")]
    kind: &'static str,
    /// Index of the DoF driving it (for a mimic: of the joint it follows).
    dof: usize,
    /// The parent moving joint; `null` when the joint hangs off the fixed base.
    parent: Option<&'a str>,
    child_link: &'a str,
    /// Unit axis in the joint frame.
    axis: [f64; 3],
    /// `null` when the URDF has none (always for continuous joints).
    limits: Option<Limits>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mimic: Option<Mimic<'a>>,
}

#[derive(Serialize)]
struct Limits {
    lower: f64,
    upper: f64,
    effort: f64,
    velocity: f64,
}

#[derive(Serialize)]
struct Mimic<'a> {
    /// The joint named in `<mimic joint="...">`.
    joint: &'a str,
    /// The joint's value is `multiplier * q[dof] + offset` (composed along
    /// mimic chains, so relative to the DoF, not necessarily to `joint`).
    multiplier: f64,
    offset: f64,
}

/// Runs the command: prints the JSON on stdout.
pub fn run(urdf: &Path, base: Option<kinodyn_model::BaseKind>) -> Result<()> {
    let model = crate::robot::with_base(crate::robot::load(urdf)?.model, base)?;
    let joints = model
        .joints
        .iter()
        .map(|j| Joint {
            name: &j.name,
            kind: j.kind.as_str(),
            dof: j.dof,
            parent: j.parent.map(|p| model.joints[p].name.as_str()),
            child_link: &j.child_link,
            axis: j.axis,
            limits: j.limits.map(|l| Limits {
                lower: l.lower,
                upper: l.upper,
                effort: l.effort,
                velocity: l.velocity,
            }),
            mimic: j.mimic.as_deref().map(|target| Mimic {
                joint: target,
                multiplier: j.multiplier,
                offset: j.offset,
            }),
        })
        .collect();
    let info = Info {
        name: &model.name,
        dof: model.dof(),
        joint_names: model.dof_names(),
        root_link: &model.root_link,
        joints,
        links: model.frames.iter().map(|f| f.name.as_str()).collect(),
        fixed_joints: &model.fixed_joints,
        base: Base {
            kind: model.base.kind.name(),
            joint: model.base.joint.as_deref(),
            nq: model.nq(),
            nv: model.nv(),
            configuration_names: model.configuration_names(),
            velocity_names: model.velocity_names(),
        },
    };
    crate::print_json(&info)
}
