//! `kinodyn eval URDF --ee LINK --input FILE [--engine reference|generated]
//! [--joint-order ORDER] [--base fixed|floating|planar]`.
//!
//! Both engines compute, per sample and in model order, the pose, Jacobian,
//! J̇q̇, H, C, g, τ, ∂τ/∂q, ∂τ/∂q̇, ∂g/∂q, the regressor, the centre of mass,
//! the centroidal map and (when τ is given) forward dynamics and its
//! derivatives ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ; on a floating or planar base (the
//! URDF's root joint or `--base`) `q` has nq entries and the velocity-sized
//! vectors nv, the base's first; the derivatives are nv x nv, by q in the
//! base's tangent space (Pinocchio's), and the regressor (fixed-base only)
//! is left out. The generated engine leaves out, on a moving base, the
//! functions the generator does not build there
//! ([`scratch::served_on_moving_base`]: today the derivatives too). The
//! result is reordered into the input's joint order and printed as JSON,
//! one sample per line. Floats are printed shortest-round-trip (they parse back to the
//! same bits); a non-finite value (forward dynamics of a singular H) is `null`.

use std::path::Path;

use clap::ValueEnum;
use kinodyn::Reference;
use kinodyn::nalgebra::{Dim, Matrix, RawStorage};
use serde::Serialize;

use crate::error::{CliError, Result};
use crate::input::{self, EvalInput, Sample};
use crate::output;
use crate::robot;
use crate::scratch;

/// Which implementation computes the quantities.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Engine {
    /// The generic numeric reference (runtime crate).
    Reference,
    /// The generated code, compiled in a cached scratch crate.
    Generated,
}

/// One sample's outputs, flattened row-major.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Outputs {
    /// End-effector position.
    pub ee_pos: Vec<f64>,
    /// Rotation root ← ee, row-major.
    pub ee_rot: Vec<f64>,
    /// 6 x nv Jacobian.
    pub jacobian: Vec<f64>,
    /// Classical acceleration at q̈ = 0.
    pub jdot_qd: Vec<f64>,
    /// Mass matrix.
    #[serde(rename = "H")]
    pub h: Vec<f64>,
    /// Coriolis matrix.
    #[serde(rename = "C")]
    pub c: Vec<f64>,
    /// Gravity torques.
    pub g: Vec<f64>,
    /// Inverse dynamics.
    pub tau: Vec<f64>,
    /// Forward dynamics of the input τ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fd_qdd: Option<Vec<f64>>,
    /// `∂τ/∂q` at `(q, q̇, q̈)`, nv x nv (a moving base's tangent space;
    /// the generated engine: where the generator builds it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dtau_dq: Option<Vec<f64>>,
    /// `∂τ/∂q̇` at `(q, q̇, q̈)`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dtau_dqd: Option<Vec<f64>>,
    /// `∂g/∂q`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dg_dq: Option<Vec<f64>>,
    /// `∂q̈/∂q` of forward dynamics at the input τ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dqdd_dq: Option<Vec<f64>>,
    /// `∂q̈/∂q̇` at the input τ.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dqdd_dqd: Option<Vec<f64>>,
    /// `∂q̈/∂τ = H⁻¹` (given with τ, like the other forward-dynamics fields).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dqdd_dtau: Option<Vec<f64>>,
    /// The dynamics regressor `Y(q, q̇, q̈)` with `τ = Y π`, n × 10·B
    /// (ten parameters per moving body: the DoFs' bodies in joint order,
    /// then mimic joints' bodies; fixed base only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub regressor: Option<Vec<f64>>,
    /// The centre of mass, world frame (a fixed base body left out, a moving
    /// one counted).
    pub com: Vec<f64>,
    /// The centroidal momentum map A_g, 6 x nv: `A_g v` = [linear momentum;
    /// angular momentum about the centre of mass], world axes.
    pub centroidal_map: Vec<f64>,
}

impl Outputs {
    /// The same outputs with velocity axes reordered: `order[k]` is the
    /// index in the model's `v` of output entry `k` (the base's first, as
    /// they are); `joints` the DoFs' part alone (the regressor's).
    fn reordered(&self, order: &[usize], joints: &[usize]) -> Outputs {
        let n = order.len();
        let vector = |v: &[f64]| order.iter().map(|&m| v[m]).collect::<Vec<f64>>();
        let square = |m: &[f64]| {
            order
                .iter()
                .flat_map(|&r| order.iter().map(move |&c| m[r * n + c]))
                .collect::<Vec<f64>>()
        };
        let columns = |m: &[f64]| {
            (0..6)
                .flat_map(|r| order.iter().map(move |&c| m[r * n + c]))
                .collect::<Vec<f64>>()
        };
        Outputs {
            ee_pos: self.ee_pos.clone(),
            ee_rot: self.ee_rot.clone(),
            jacobian: columns(&self.jacobian),
            jdot_qd: self.jdot_qd.clone(),
            h: square(&self.h),
            c: square(&self.c),
            g: vector(&self.g),
            tau: vector(&self.tau),
            fd_qdd: self.fd_qdd.as_deref().map(vector),
            dtau_dq: self.dtau_dq.as_deref().map(square),
            dtau_dqd: self.dtau_dqd.as_deref().map(square),
            dg_dq: self.dg_dq.as_deref().map(square),
            dqdd_dq: self.dqdd_dq.as_deref().map(square),
            dqdd_dqd: self.dqdd_dqd.as_deref().map(square),
            dqdd_dtau: self.dqdd_dtau.as_deref().map(square),
            regressor: self
                .regressor
                .as_deref()
                .map(|y| reordered_regressor(y, joints)),
            com: self.com.clone(),
            centroidal_map: columns(&self.centroidal_map),
        }
    }
}

/// The regressor with rows and the DoFs' column blocks in `order` (the
/// mimic bodies' blocks after them, as they are).
fn reordered_regressor(regressor: &[f64], order: &[usize]) -> Vec<f64> {
    let n = order.len();
    let cols = regressor.len() / n.max(1);
    let blocks: Vec<usize> = order.iter().copied().chain(n..cols / 10).collect();
    order
        .iter()
        .flat_map(|&r| {
            blocks
                .iter()
                .flat_map(move |&b| (0..10).map(move |k| regressor[r * cols + b * 10 + k]))
        })
        .collect()
}

/// Options of the command.
pub struct Options<'a> {
    /// The URDF.
    pub urdf: &'a Path,
    /// The end-effector link.
    pub ee: &'a str,
    /// The input file (`-` for stdin).
    pub input: &'a Path,
    /// Which engine.
    pub engine: Engine,
    /// `--joint-order`, when given.
    pub joint_order: Option<&'a robot::JointOrderArg>,
    /// `--base`, when given.
    pub base: Option<kinodyn_model::BaseKind>,
    /// Show cargo's output on failures, and the scratch crate used.
    pub verbose: bool,
}

/// Runs the command.
///
/// The output is written as it is computed, a chunk of samples at a time
/// (the generated program runs once per chunk of at most
/// [`CHUNK_VALUES`] output values), so memory stays bounded by a chunk.
pub fn run(opts: &Options) -> Result<()> {
    let loaded = robot::load_ordered(opts.urdf, opts.joint_order)?;
    let mut model = robot::with_base(loaded.model, opts.base)?;
    let limits = crate::limits();
    if model.dof() > limits.max_dof {
        crate::fail!(
            "{}: the robot has {} DoFs, more than the limit of {} for eval (its matrices are n x n; --max-dof raises the limit)",
            opts.urdf.display(),
            model.dof(),
            limits.max_dof
        );
    }
    let frame = robot::end_effector(&model, opts.ee)?;
    let (text, source) = input::read(opts.input)?;
    let input = input::parse(&text, &source, &model)?;
    drop(text);
    let moving = model.base.kind.is_moving();
    let per_sample = scratch::values_per_sample(model.nv(), model.joints.len(), moving);
    let total = (input.samples.len() as u64).saturating_mul(per_sample);
    if total > limits.max_output_values {
        crate::fail!(
            "{source}: {} samples of a {}-DoF robot{} are {total} output values, more than the limit of {} (--max-output-values raises it)",
            input.samples.len(),
            model.dof(),
            if moving {
                format!(" on {}", robot::base_phrase(model.base.kind))
            } else {
                String::new()
            },
            limits.max_output_values
        );
    }
    if let Some(g) = input.gravity {
        model.gravity = g;
    }
    let chunk = usize::try_from((CHUNK_VALUES / per_sample.max(1)).max(1)).unwrap_or(1);
    let mut printer = Printer::new(&input)?;
    match opts.engine {
        Engine::Reference => {
            let mut r = Reference::new(&model);
            for s in &input.samples {
                printer.sample(&reference_one(&mut r, frame, s))?;
            }
        }
        Engine::Generated => {
            let mut program = scratch::Program::build(&model, &loaded.text, opts.ee, opts.verbose)?;
            for samples in input.samples.chunks(chunk) {
                for o in generated(&mut program, samples)? {
                    printer.sample(&o)?;
                }
            }
        }
    }
    printer.finish()
}

/// Output values per run of the generated program (and per write).
const CHUNK_VALUES: u64 = 1_000_000;

/// Row-major entries of a (column-major) nalgebra matrix.
fn row_major<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> Vec<f64> {
    (0..m.nrows())
        .flat_map(|r| (0..m.ncols()).map(move |c| m[(r, c)]))
        .collect()
}

/// The reference engine on one sample (the regressor only on a fixed base,
/// the reference's is fixed-base only).
pub fn reference_one(r: &mut Reference, frame: usize, s: &Sample) -> Outputs {
    let fixed = !r.base_kind().is_moving();
    let pose = r.frame_transform(&s.q, frame);
    let (dq, dqd) = r.inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd);
    let (dtau_dq, dtau_dqd) = (Some(row_major(&dq)), Some(row_major(&dqd)));
    let fd_derivatives = s
        .tau
        .as_ref()
        .map(|tau| r.forward_dynamics_derivatives(&s.q, &s.qd, tau));
    Outputs {
        ee_pos: pose.translation.iter().copied().collect(),
        ee_rot: row_major(&pose.rotation),
        jacobian: row_major(r.compute_jacobian(&s.q, frame)),
        jdot_qd: r
            .compute_jdot_qd(&s.q, &s.qd, frame)
            .iter()
            .copied()
            .collect(),
        h: row_major(r.compute_mass_matrix(&s.q)),
        c: row_major(r.compute_coriolis(&s.q, &s.qd)),
        g: r.compute_gravity(&s.q).iter().copied().collect(),
        tau: r
            .compute_inverse_dynamics(&s.q, &s.qd, &s.qdd)
            .iter()
            .copied()
            .collect(),
        fd_qdd: s.tau.as_ref().map(|tau| {
            r.compute_forward_dynamics(&s.q, &s.qd, tau)
                .iter()
                .copied()
                .collect()
        }),
        dtau_dq,
        dtau_dqd,
        dg_dq: Some(row_major(&r.gravity_derivatives(&s.q))),
        dqdd_dq: fd_derivatives.as_ref().map(|d| row_major(&d.0)),
        dqdd_dqd: fd_derivatives.as_ref().map(|d| row_major(&d.1)),
        dqdd_dtau: fd_derivatives.as_ref().map(|d| row_major(&d.2)),
        regressor: fixed.then(|| row_major(&r.regressor(&s.q, &s.qd, &s.qdd))),
        com: r.center_of_mass(&s.q).iter().copied().collect(),
        centroidal_map: row_major(r.compute_centroidal_map(&s.q)),
    }
}

/// The generated engine: the compiled scratch program (on a moving base
/// without the functions the generator does not build there,
/// [`scratch::served_on_moving_base`]: the regressor, and today the
/// derivatives).
pub fn generated(program: &mut scratch::Program, samples: &[Sample]) -> Result<Vec<Outputs>> {
    let fixed = !program.moving();
    let served = |name: &str| fixed || scratch::served_on_moving_base(name);
    let results = program.evaluate(samples)?;
    let take = |r: &scratch::Results, name: &str, k: usize| -> Result<Vec<f64>> {
        r.get(name)
            .and_then(|outs| outs.get(k))
            .cloned()
            .ok_or_else(|| {
                CliError::new(format!(
                    "the generated program returned no output {k} of `{name}`"
                ))
            })
    };
    samples
        .iter()
        .zip(&results)
        .map(|(s, r)| {
            let if_served = |name: &str, k: usize| -> Result<Option<Vec<f64>>> {
                served(name).then(|| take(r, name, k)).transpose()
            };
            let fd_derivative = |k: usize| -> Result<Option<Vec<f64>>> {
                (served("forward_dynamics_derivatives") && s.tau.is_some())
                    .then(|| take(r, "forward_dynamics_derivatives", k))
                    .transpose()
            };
            Ok(Outputs {
                ee_pos: take(r, "fk", 0)?,
                ee_rot: take(r, "fk", 1)?,
                jacobian: take(r, "jacobian", 0)?,
                jdot_qd: take(r, "jdot_qd", 0)?,
                h: take(r, "mass_matrix", 0)?,
                c: take(r, "coriolis", 0)?,
                g: take(r, "gravity", 0)?,
                tau: take(r, "inverse_dynamics", 0)?,
                fd_qdd: s
                    .tau
                    .as_ref()
                    .map(|_| take(r, "forward_dynamics", 0))
                    .transpose()?,
                dtau_dq: if_served("inverse_dynamics_derivatives", 0)?,
                dtau_dqd: if_served("inverse_dynamics_derivatives", 1)?,
                dg_dq: if_served("gravity_derivatives", 0)?,
                dqdd_dq: fd_derivative(0)?,
                dqdd_dqd: fd_derivative(1)?,
                dqdd_dtau: fd_derivative(2)?,
                regressor: if_served("regressor", 0)?,
                com: take(r, "center_of_mass", 0)?,
                centroidal_map: take(r, "centroidal_map", 0)?,
            })
        })
        .collect()
}

/// Writes `{"joint_names": [...], "samples": [...]}`, one sample per line,
/// as the samples come.
struct Printer<'a> {
    input: &'a EvalInput,
    buffer: String,
    count: usize,
}

impl<'a> Printer<'a> {
    fn new(input: &'a EvalInput) -> Result<Printer<'a>> {
        let mut buffer = String::from("{\"joint_names\": ");
        buffer.push_str(&json(&input.joint_names)?);
        buffer.push_str(", \"samples\": [");
        Ok(Printer {
            input,
            buffer,
            count: 0,
        })
    }

    fn sample(&mut self, o: &Outputs) -> Result<()> {
        self.buffer
            .push_str(if self.count == 0 { "\n  " } else { ",\n  " });
        self.buffer.push_str(&json(
            &o.reordered(&self.input.velocity_order, &self.input.order),
        )?);
        self.count += 1;
        if self.buffer.len() >= 1 << 20 {
            output::write(self.buffer.as_bytes())?;
            self.buffer.clear();
        }
        Ok(())
    }

    fn finish(mut self) -> Result<()> {
        self.buffer
            .push_str(if self.count == 0 { "]}\n" } else { "\n]}\n" });
        output::write(self.buffer.as_bytes())
    }
}

fn json<T: Serialize>(value: &T) -> Result<String> {
    serde_json::to_string(value)
        .map_err(|e| CliError::new(format!("cannot serialise the output: {e}")))
}
