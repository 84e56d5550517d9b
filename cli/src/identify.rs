//! `kinodyn identify URDF --ee LINK --input FILE [--output FILE.urdf]
//! [--joint-order ORDER]`: least-squares identification of the base
//! inertial parameters from measured torques.
//!
//! The input is `eval`'s ([`crate::input`]) with `tau` required: the
//! measured joint torques of every sample. Each sample gives `n` rows of
//! `W π_b = τ`, `W` the base regressor of `kinodyn_codegen`
//! ([`Kind::BaseRegressor`], evaluated with the graph interpreter) and
//! `π_b` the base parameters ([`kinodyn_codegen::base`]). The rows are
//! folded, a block at a time, into the triangular factor of the QR
//! decomposition of `[W τ]` ([`Accumulator`]), so memory is `O(P_b²)` for
//! any number of samples and the normal equations (which square the
//! condition number) are never formed. From `[R z; 0 ρ]`:
//! `π̂ = R⁻¹ z`, `‖τ − W π̂‖ = |ρ|`, `σ̂² = ρ² / (rows − P_b)` and
//! `σ_k² = σ̂² (R⁻¹R⁻ᵀ)_kk = σ̂² ((WᵀW)⁻¹)_kk`: ordinary least squares, every
//! joint's noise taken as equal and independent.
//!
//! `--output` writes the URDF with a body's `<inertial>` replaced only where
//! the base parameters determine all ten of its parameters (see
//! [`identifiable`] and [`crate::inertial`]).

use std::path::Path;

use kinodyn::nalgebra::{DMatrix, DVector};
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_codegen::regressor::{self, BODY_PARAMETERS, Identification};
use kinodyn_model::Model;
use serde::Serialize;

use crate::error::{CliError, Result};
use crate::{fail, fsio, inertial, input, robot};

/// The most DoFs `identify` accepts: the base-parameter analysis builds the
/// full regressor (`n × 10n` per state) on 32 states and compares its `10n`
/// columns by Gram–Schmidt, `O(n⁴)` work (64 DoFs: a few seconds).
pub const MAX_DOF: usize = 64;

/// A base regressor whose columns, scaled to unit norm, have a singular
/// value below this fraction of the largest is rank deficient: the samples
/// do not excite some combination of the base parameters.
pub const RANK_TOLERANCE: f64 = 1e-10;

/// A full parameter `π_k` is determined by the base parameters when the unit
/// vector `e_k` is within this distance of the row space of the base map.
pub const DETERMINED_TOLERANCE: f64 = 1e-9;

/// Options of the command.
pub struct Options<'a> {
    /// The URDF.
    pub urdf: &'a Path,
    /// The end-effector link (the generator needs one; it does not change the result).
    pub ee: &'a str,
    /// The samples with measured torques (`-` for stdin).
    pub input: &'a Path,
    /// Where to write the URDF with the identified inertials, if anywhere.
    pub output: Option<&'a Path>,
    /// `--joint-order`, when given.
    pub joint_order: Option<&'a robot::JointOrderArg>,
    /// `--base`, when given (only a fixed base is identified).
    pub base: Option<kinodyn_model::BaseKind>,
}

/// One base parameter in the report.
#[derive(Serialize)]
struct BaseReport {
    /// The name of the parameter whose regressor column is kept.
    name: String,
    /// The combination of full parameters, as text.
    definition: String,
    /// The combination, term by term.
    terms: Vec<Term>,
    /// Its value in the URDF.
    urdf: f64,
    /// The least-squares estimate.
    estimate: f64,
    /// Standard deviation of the estimate.
    std: f64,
    /// `std / |estimate|` (`null` for an estimate of exactly 0).
    relative_std: Option<f64>,
}

/// One term `coefficient · name` of a base parameter.
#[derive(Serialize)]
struct Term {
    name: String,
    coefficient: f64,
}

/// One moving body: which of its ten parameters the data determine alone.
#[derive(Serialize)]
struct BodyReport {
    /// The child link of its joint (where its `<inertial>` lives).
    link: String,
    /// Its joint.
    joint: String,
    /// Links fixed to it, lumped into it.
    fixed_links: Vec<String>,
    /// Parameters determined individually by the base parameters.
    identified: Vec<&'static str>,
    /// Parameters identifiable only in combination with others (or not at all).
    not_identified: Vec<&'static str>,
}

/// What `--output` wrote.
#[derive(Serialize)]
struct OutputReport {
    /// The file written.
    file: String,
    /// Links whose `<inertial>` is the estimate.
    written: Vec<String>,
    /// Links whose lumped inertial went into their body's link (their own removed).
    cleared: Vec<String>,
    /// Bodies whose URDF inertial was kept, with the reason.
    kept: Vec<Kept>,
}

/// A body whose URDF inertial was kept.
#[derive(Serialize)]
struct Kept {
    link: String,
    reason: String,
}

/// The report printed on stdout.
#[derive(Serialize)]
struct Report {
    robot: String,
    urdf: String,
    input: String,
    /// The DoFs in model order (the order of the regressor rows).
    joint_names: Vec<String>,
    gravity: [f64; 3],
    samples: usize,
    /// `samples × n`.
    rows: usize,
    /// Base parameters estimated, `P_b`.
    parameters: usize,
    /// Full inertial parameters, `10 B`.
    full_parameters: usize,
    /// `‖τ − W π̂‖ / √rows`.
    residual_rms: f64,
    /// `σ̂ = ‖τ − W π̂‖ / √(rows − P_b)`, the estimated torque noise.
    noise_std: f64,
    /// `σ_max / σ_min` of `W`.
    condition_number: f64,
    /// The same with every column of `W` scaled to unit norm.
    condition_number_scaled: f64,
    base_parameters: Vec<BaseReport>,
    bodies: Vec<BodyReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    output: Option<OutputReport>,
}

/// Runs the command.
pub fn run(opts: &Options) -> Result<()> {
    if let Some(out) = opts.output {
        if out == Path::new("-") {
            fail!(
                "--output -: the URDF cannot go to stdout, which carries the report; name a file"
            );
        }
        check_output(out, opts)?;
    }
    let loaded = robot::load_ordered(opts.urdf, opts.joint_order)?;
    let mut model = robot::with_base(loaded.model, opts.base)?;
    if model.base.kind.is_moving() {
        let kind = model.base.kind.name();
        let given = match &model.base.joint {
            Some(joint) => format!("but the URDF's root joint \"{joint}\" is {kind}"),
            None => format!("not --base {kind}"),
        };
        fail!(
            "{}: identify needs a fixed base, {given} (its regressor, τ = Y π, is fixed-base only)",
            opts.urdf.display()
        );
    }
    let limit = crate::limits().max_dof.min(MAX_DOF);
    if model.dof() > limit {
        fail!(
            "{}: the robot has {} DoFs, more than the limit of {limit} for identify (the base-parameter analysis grows as n⁴{})",
            opts.urdf.display(),
            model.dof(),
            if limit < MAX_DOF {
                "; --max-dof raises the limit"
            } else {
                ""
            }
        );
    }
    robot::end_effector(&model, opts.ee)?;
    let (text, source) = input::read(opts.input)?;
    let data = input::parse(&text, &source, &model)?;
    drop(text);
    let mut taus = Vec::with_capacity(data.samples.len());
    for (k, s) in data.samples.iter().enumerate() {
        match &s.tau {
            Some(tau) => taus.push(tau),
            None => fail!(
                "{source}: samples[{k}].tau is missing (identify needs the measured joint torques of every sample)"
            ),
        }
    }
    if let Some(g) = data.gravity {
        model.gravity = g;
    }
    let functions = Functions::build(&model, opts.ee, &[Kind::BaseRegressor])?;
    let Some(id) = functions.identification.clone() else {
        fail!("internal error: the base regressor came without its identification");
    };
    let Some(function) = functions.get(Kind::BaseRegressor.name()) else {
        fail!("internal error: no base regressor function");
    };
    let n = model.dof();
    let p = id.base.columns.len();
    let rows = data.samples.len() * n;
    if p == 0 {
        fail!(
            "{}: the robot has no identifiable inertial parameter (no moving body feels its mass)",
            opts.urdf.display()
        );
    }
    if rows <= p {
        fail!(
            "{source}: too few samples: {} sample{} × {n} DoF{} = {rows} rows, not more than the {p} base parameters; give at least {} samples",
            data.samples.len(),
            if data.samples.len() == 1 { "" } else { "s" },
            if n == 1 { "" } else { "s" },
            p / n + 1
        );
    }
    let mut acc = Accumulator::new(p);
    for (k, (s, tau)) in data.samples.iter().zip(&taus).enumerate() {
        let w = functions
            .eval(function, &[&s.q, &s.qd, &s.qdd])
            .swap_remove(0);
        if w.iter().any(|x| !x.is_finite()) {
            fail!("{source}: samples[{k}]: the regressor is not finite (q, qd or qdd too large)");
        }
        for (row, &t) in w.chunks(p).zip(tau.iter()) {
            acc.push(row, t);
        }
    }
    let base_names: Vec<&str> = id
        .base
        .columns
        .iter()
        .map(|&c| id.names[c].as_str())
        .collect();
    let fit = acc.solve(&source, &base_names)?;
    let urdf_base = id.base_values();
    let base_parameters = (0..p)
        .map(|i| BaseReport {
            name: base_names[i].to_string(),
            definition: definition(&id, i),
            terms: id.base.combinations[i]
                .iter()
                .map(|&(k, c)| Term {
                    name: id.names[k].clone(),
                    coefficient: c,
                })
                .collect(),
            urdf: urdf_base[i],
            estimate: fit.estimate[i],
            std: fit.std[i],
            relative_std: (fit.estimate[i] != 0.0).then(|| fit.std[i] / fit.estimate[i].abs()),
        })
        .collect();
    let determined = identifiable(&id);
    let blocks = regressor::blocks(&model);
    let bodies: Vec<BodyReport> = blocks
        .iter()
        .enumerate()
        .map(|(b, &j)| {
            let joint = &model.joints[j];
            let block = &determined[b * 10..b * 10 + 10];
            BodyReport {
                link: joint.child_link.clone(),
                joint: joint.name.clone(),
                fixed_links: fixed_links(&model, j),
                identified: (0..10)
                    .filter(|&k| block[k].is_some())
                    .map(|k| BODY_PARAMETERS[k])
                    .collect(),
                not_identified: (0..10)
                    .filter(|&k| block[k].is_none())
                    .map(|k| BODY_PARAMETERS[k])
                    .collect(),
            }
        })
        .collect();
    let output = match opts.output {
        None => None,
        Some(out) => Some(write_output(
            out,
            opts,
            &loaded.text,
            &model,
            &id,
            &determined,
            &fit.estimate,
        )?),
    };
    let report = Report {
        robot: model.name.clone(),
        urdf: opts.urdf.display().to_string(),
        input: source,
        joint_names: model.dofs.iter().map(|d| d.name.clone()).collect(),
        gravity: model.gravity,
        samples: data.samples.len(),
        rows,
        parameters: p,
        full_parameters: id.parameters.len(),
        residual_rms: fit.residual / (rows as f64).sqrt(),
        noise_std: fit.noise_std,
        condition_number: fit.condition,
        condition_number_scaled: fit.condition_scaled,
        base_parameters,
        bodies,
        output,
    };
    crate::print_json(&report)
}

/// Refuses an `--output` that is the URDF or the input file.
fn check_output(out: &Path, opts: &Options) -> Result<()> {
    let mut inputs = vec![opts.urdf];
    if opts.input != Path::new("-") {
        inputs.push(opts.input);
    }
    fsio::refuse_input_as_output(out, &inputs)
}

/// Base parameter `i` as text: `I_zz(l1) + 0.0999·m(l2) − 0.316·mc_z(l2)`.
fn definition(id: &Identification, i: usize) -> String {
    let own = id.base.columns[i];
    let mut terms = id.base.combinations[i].clone();
    // The kept column's own parameter first.
    terms.sort_by_key(|&(k, _)| k != own);
    let mut text = String::new();
    for (t, &(k, c)) in terms.iter().enumerate() {
        let name = &id.names[k];
        let (sign, magnitude) = if c < 0.0 { ("−", -c) } else { ("+", c) };
        let factor = if magnitude == 1.0 {
            String::new()
        } else {
            format!("{magnitude}·")
        };
        match (t, sign) {
            (0, "+") => text.push_str(&format!("{factor}{name}")),
            (0, _) => text.push_str(&format!("−{factor}{name}")),
            _ => text.push_str(&format!(" {sign} {factor}{name}")),
        }
    }
    text
}

/// The links fixed to body `joint` (lumped into it), in model frame order.
fn fixed_links(model: &Model, joint: usize) -> Vec<String> {
    model
        .frames
        .iter()
        .filter(|f| f.body == Some(joint) && f.name != model.joints[joint].child_link)
        .map(|f| f.name.clone())
        .collect()
}

/// For every full parameter `π_k`, the coefficients `a` with
/// `π_k = aᵀ π_b` when the base parameters determine it (`e_k` lies in the
/// row space of the base map `K`, `π_b = K π`, within
/// [`DETERMINED_TOLERANCE`]), `None` otherwise. `a = (Kᵀ)⁺ e_k`, from the
/// SVD of `K`.
pub fn identifiable(id: &Identification) -> Vec<Option<Vec<f64>>> {
    let (p_b, p) = (id.base.columns.len(), id.parameters.len());
    let mut k = DMatrix::<f64>::zeros(p_b, p);
    for (i, terms) in id.base.combinations.iter().enumerate() {
        for &(c, x) in terms {
            k[(i, c)] = x;
        }
    }
    if p_b == 0 {
        return vec![None; p];
    }
    let svd = k.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        return vec![None; p];
    };
    let largest = svd.singular_values.max();
    let kept: Vec<usize> = (0..svd.singular_values.len())
        .filter(|&j| svd.singular_values[j] > 1e-12 * largest)
        .collect();
    (0..p)
        .map(|c| {
            // Coordinates of e_c in the row-space basis, and what it misses.
            let coords: Vec<f64> = kept.iter().map(|&j| v_t[(j, c)]).collect();
            let miss = (0..p)
                .map(|r| {
                    let projected: f64 = kept
                        .iter()
                        .zip(&coords)
                        .map(|(&j, x)| v_t[(j, r)] * x)
                        .sum();
                    let unit = if r == c { 1.0 } else { 0.0 };
                    (unit - projected).powi(2)
                })
                .sum::<f64>()
                .sqrt();
            (miss <= DETERMINED_TOLERANCE).then(|| {
                (0..p_b)
                    .map(|i| {
                        kept.iter()
                            .zip(&coords)
                            .map(|(&j, x)| u[(i, j)] * x / svd.singular_values[j])
                            .sum()
                    })
                    .collect()
            })
        })
        .collect()
}

/// Writes the URDF with the identified inertials (see [`crate::inertial`]).
fn write_output(
    out: &Path,
    opts: &Options,
    text: &str,
    model: &Model,
    id: &Identification,
    determined: &[Option<Vec<f64>>],
    estimate: &[f64],
) -> Result<OutputReport> {
    let blocks = regressor::blocks(model);
    let mut edits = Vec::new();
    let mut kept = Vec::new();
    let mut cleared = Vec::new();
    // The full parameters the written file must have: the URDF's, with the
    // identified bodies' replaced.
    let mut expected = id.parameters.clone();
    for (b, &j) in blocks.iter().enumerate() {
        let joint = &model.joints[j];
        let block = &determined[b * 10..b * 10 + 10];
        if block.iter().any(Option::is_none) {
            kept.push(Kept {
                link: joint.child_link.clone(),
                reason: "not all of its 10 parameters are determined by the base parameters"
                    .to_string(),
            });
            continue;
        }
        let pi: Vec<f64> = block
            .iter()
            .flatten()
            .map(|a| a.iter().zip(estimate).map(|(x, y)| x * y).sum())
            .collect();
        let pi: [f64; 10] = std::array::from_fn(|k| pi[k]);
        match inertial::from_parameters(&pi) {
            Ok(body) => {
                expected[b * 10..b * 10 + 10].copy_from_slice(&pi);
                let fixed = fixed_links(model, j);
                edits.push(inertial::Edit::Set {
                    link: joint.child_link.clone(),
                    inertial: body,
                });
                for link in &fixed {
                    edits.push(inertial::Edit::Clear { link: link.clone() });
                }
                cleared.extend(fixed);
            }
            Err(reason) => kept.push(Kept {
                link: joint.child_link.clone(),
                reason: format!("the estimate is not physically consistent: {reason}"),
            }),
        }
    }
    let written: Vec<String> = edits
        .iter()
        .filter_map(|e| match e {
            inertial::Edit::Set { link, .. } => Some(link.clone()),
            inertial::Edit::Clear { .. } => None,
        })
        .collect();
    let new_text = inertial::apply(text, &edits)
        .map_err(|e| CliError::new(format!("{}: {e}", opts.urdf.display())))?;
    // The file must read back to the parameters intended.
    let shown = out.display().to_string();
    let order = opts
        .joint_order
        .map_or(kinodyn_model::JointOrder::Document, |o| o.order.clone());
    let check = Model::from_urdf_str_ordered(&new_text, &shown, &order).map_err(|e| {
        CliError::new(format!(
            "internal error: the identified URDF does not read back: {e}"
        ))
    })?;
    let got = regressor::dynamic_parameters(&check);
    let scale = expected
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()))
        .max(1e-300);
    let worst = got
        .iter()
        .zip(&expected)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    if got.len() != expected.len() || worst > 1e-9 * scale {
        fail!(
            "internal error: the identified URDF reads back to other parameters (off by {worst:e})"
        );
    }
    // Checked again: the input may have been linked there meanwhile.
    check_output(out, opts)?;
    fsio::write_atomic(out, new_text.as_bytes())?;
    let total = blocks.len();
    let shown_links = |links: &[&str]| -> String {
        const MAX: usize = 8;
        let mut s: Vec<String> = links
            .iter()
            .take(MAX)
            .map(|l| robot::shown_name(l))
            .collect();
        if links.len() > MAX {
            s.push(format!("and {} more", links.len() - MAX));
        }
        s.join(", ")
    };
    let kept_links: Vec<&str> = kept.iter().map(|k| k.link.as_str()).collect();
    if kept.is_empty() {
        eprintln!(
            "note: {shown}: all {total} bodies written from the estimate{}",
            if cleared.is_empty() {
                String::new()
            } else {
                format!(
                    " (the inertials of the fixed links {} lumped into their bodies' links)",
                    shown_links(&cleared.iter().map(String::as_str).collect::<Vec<_>>())
                )
            }
        );
    } else {
        eprintln!(
            "note: {shown}: {} of {total} bodies written from the estimate; kept the URDF's inertials of {} (their parameters are identified only in combinations, or inconsistent; see \"bodies\" and \"output\" in the report)",
            written.len(),
            shown_links(&kept_links)
        );
    }
    Ok(OutputReport {
        file: shown,
        written,
        cleared,
        kept,
    })
}

/// The least-squares solution and its statistics.
struct Fit {
    estimate: Vec<f64>,
    std: Vec<f64>,
    /// `‖τ − W π̂‖`.
    residual: f64,
    noise_std: f64,
    condition: f64,
    condition_scaled: f64,
}

/// The triangular factor of the QR decomposition of the rows `[w τ]` seen
/// so far, updated a block of rows at a time.
struct Accumulator {
    /// Base parameters `P_b`.
    p: usize,
    /// `(P_b + 1) × (P_b + 1)`, upper triangular once a block is folded in.
    r: DMatrix<f64>,
    /// Rows not folded in yet, each `P_b + 1` numbers.
    pending: Vec<f64>,
    rows: usize,
}

impl Accumulator {
    fn new(p: usize) -> Accumulator {
        Accumulator {
            p,
            r: DMatrix::zeros(p + 1, p + 1),
            pending: Vec::new(),
            rows: 0,
        }
    }

    /// Rows folded in at a time.
    fn block(&self) -> usize {
        (4 * (self.p + 1)).max(256)
    }

    fn push(&mut self, w: &[f64], tau: f64) {
        self.pending.extend_from_slice(w);
        self.pending.push(tau);
        self.rows += 1;
        if self.pending.len() >= self.block() * (self.p + 1) {
            self.fold();
        }
    }

    /// `R ← triangular factor of [R; pending]`.
    fn fold(&mut self) {
        let m = self.p + 1;
        let extra = self.pending.len() / m;
        if extra == 0 {
            return;
        }
        let stacked = DMatrix::from_fn(m + extra, m, |i, j| {
            if i < m {
                self.r[(i, j)]
            } else {
                self.pending[(i - m) * m + j]
            }
        });
        self.pending.clear();
        let r = stacked.qr().r();
        self.r = DMatrix::from_fn(m, m, |i, j| if i < r.nrows() { r[(i, j)] } else { 0.0 });
    }

    /// The least-squares fit, or why there is none (`source` names the
    /// input, `names` the base parameters).
    fn solve(mut self, source: &str, names: &[&str]) -> Result<Fit> {
        self.fold();
        let p = self.p;
        let r = self.r.view((0, 0), (p, p)).into_owned();
        let z = DVector::from_fn(p, |i, _| self.r[(i, p)]);
        let residual = self.r[(p, p)].abs();
        if r.iter().any(|x| !x.is_finite()) || !residual.is_finite() {
            fail!(
                "{source}: the least-squares problem is not finite (the torques or states are too large)"
            );
        }
        // Column norms of W are those of R (Q is orthogonal).
        let norms: Vec<f64> = (0..p).map(|j| r.column(j).norm()).collect();
        let scaled = DMatrix::from_fn(p, p, |i, j| {
            if norms[j] > 0.0 {
                r[(i, j)] / norms[j]
            } else {
                0.0
            }
        });
        let svd = scaled.clone().svd(false, true);
        let largest = svd.singular_values.max();
        let weak: Vec<usize> = (0..p)
            .filter(|&i| {
                // NaN counts as weak too.
                svd.singular_values[i].partial_cmp(&(RANK_TOLERANCE * largest))
                    != Some(std::cmp::Ordering::Greater)
            })
            .collect();
        if !weak.is_empty() {
            // The base parameter each unexcited direction weighs most.
            let mut named: Vec<&str> = Vec::new();
            if let Some(v_t) = &svd.v_t {
                for &i in &weak {
                    let row = v_t.row(i);
                    let k = (0..p)
                        .max_by(|&a, &b| row[a].abs().total_cmp(&row[b].abs()))
                        .unwrap_or(0);
                    if !named.contains(&names[k]) {
                        named.push(names[k]);
                    }
                }
            }
            let shown: Vec<&str> = named.iter().take(5).copied().collect();
            fail!(
                "{source}: the samples do not excite the dynamics enough: the {} × {p} base regressor has rank {}, so {} of the {p} base parameters are not excited (mostly {}{}); use more varied states (q, qd, qdd)",
                self.rows,
                p - weak.len(),
                weak.len(),
                shown.join(", "),
                if named.len() > shown.len() {
                    ", …"
                } else {
                    ""
                }
            );
        }
        let condition_scaled = largest / svd.singular_values.min();
        let plain = r.clone().svd(false, false).singular_values;
        let condition = plain.max() / plain.min();
        let Some(estimate) = r.solve_upper_triangular(&z) else {
            fail!(
                "{source}: the base regressor is singular (the samples do not excite the dynamics)"
            );
        };
        let Some(inverse) = r.solve_upper_triangular(&DMatrix::identity(p, p)) else {
            fail!(
                "{source}: the base regressor is singular (the samples do not excite the dynamics)"
            );
        };
        let noise_std = residual / ((self.rows - p) as f64).sqrt();
        let std = (0..p).map(|k| noise_std * inverse.row(k).norm()).collect();
        if estimate.iter().any(|x| !x.is_finite()) {
            fail!(
                "{source}: the least-squares solution is not finite (the base regressor is too ill-conditioned)"
            );
        }
        Ok(Fit {
            estimate: estimate.iter().copied().collect(),
            std,
            residual,
            noise_std,
            condition,
            condition_scaled,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_accumulated_qr_is_the_least_squares_solution() {
        // τ = 2 w₀ − 3 w₁ + small deterministic residual, over 1000 rows (4 blocks).
        let mut acc = Accumulator::new(2);
        let mut expected_residual = 0.0;
        for i in 0..1000 {
            let x = i as f64 / 100.0;
            let w = [x.sin(), (1.7 * x).cos()];
            let e = if i % 2 == 0 { 1e-3 } else { -1e-3 };
            expected_residual += e * e;
            acc.push(&w, 2.0 * w[0] - 3.0 * w[1] + e);
        }
        let fit = acc.solve("t", &["a", "b"]).unwrap();
        assert!((fit.estimate[0] - 2.0).abs() < 1e-4, "{:?}", fit.estimate);
        assert!((fit.estimate[1] + 3.0).abs() < 1e-4, "{:?}", fit.estimate);
        assert!((fit.residual - expected_residual.sqrt()).abs() < 1e-5);
    }

    #[test]
    fn a_dependent_column_is_refused() {
        let mut acc = Accumulator::new(2);
        for i in 0..10 {
            let x = i as f64;
            acc.push(&[x, 2.0 * x], x);
        }
        let e = acc.solve("in.json", &["a", "b"]).err().unwrap();
        assert!(e.message.contains("rank 1, so 1 of the 2"), "{}", e.message);
    }

    /// The write path on a body with fixed links (the Panda's link 7 lumps
    /// link 8, the hand, the TCP and the fingers), as if the data had
    /// determined it: the bundled robots have no body the base parameters
    /// determine whole, so this test stands in for the data.
    #[test]
    fn a_determined_body_is_written_lumped_into_its_link() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/panda.urdf");
        let text = std::fs::read_to_string(path).unwrap();
        let model = Model::from_urdf_str(&text, path).unwrap();
        let id = Identification::of(&model);
        let p = id.parameters.len();
        // "Base parameters" = the full ones, block 6 (link 7) determined, 10 % heavier.
        let mut estimate = id.parameters.clone();
        for x in &mut estimate[60..70] {
            *x *= 1.1;
        }
        let determined: Vec<Option<Vec<f64>>> = (0..p)
            .map(|k| {
                (60..70).contains(&k).then(|| {
                    let mut a = vec![0.0; p];
                    a[k] = 1.0;
                    a
                })
            })
            .collect();
        let out =
            std::env::temp_dir().join(format!("kinodyn-identify-{}.urdf", std::process::id()));
        let opts = Options {
            urdf: Path::new(path),
            ee: "panda_hand_tcp",
            input: Path::new("-"),
            output: Some(&out),
            joint_order: None,
            base: None,
        };
        let report = write_output(&out, &opts, &text, &model, &id, &determined, &estimate).unwrap();
        assert_eq!(report.written, ["panda_link7"]);
        assert_eq!(report.cleared, fixed_links(&model, model.dofs[6].joint));
        assert_eq!(report.kept.len(), 6);
        let written = std::fs::read_to_string(&out).unwrap();
        let _ = std::fs::remove_file(&out);
        let back = Model::from_urdf_str(&written, "out.urdf").unwrap();
        let got = regressor::dynamic_parameters(&back);
        for k in 0..p {
            let want = if (60..70).contains(&k) {
                estimate[k]
            } else {
                id.parameters[k]
            };
            assert!(
                (got[k] - want).abs() < 1e-12,
                "{}: {} vs {want}",
                id.names[k],
                got[k]
            );
        }
        // Only the inertials changed: the visuals are all there.
        assert_eq!(
            written.matches("<visual>").count(),
            text.matches("<visual>").count()
        );
    }

    #[test]
    fn definitions_read_as_sums() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.urdf");
        let model = Model::from_urdf_file(path).unwrap();
        let id = Identification::of(&model);
        let all: Vec<String> = (0..id.base.columns.len())
            .map(|i| definition(&id, i))
            .collect();
        assert!(
            all.iter().any(|d| d.contains(" + ") || d.contains(" − ")),
            "{all:?}"
        );
        for (i, d) in all.iter().enumerate() {
            assert!(d.starts_with(&id.names[id.base.columns[i]]), "{d}");
        }
    }
}
