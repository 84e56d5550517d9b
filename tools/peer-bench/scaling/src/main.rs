//! The Rust side of the scaling table (issue #13).
//!
//!   kinodyn-scaling export DIR
//!       per robot: `DIR/<robot>.urdf` (the text the code was generated
//!       from), `DIR/inputs_<robot>.txt` (the inputs, for
//!       ../pinocchio/scaling.cpp), `DIR/kinodyn_<robot>.json` (kinodyn
//!       generated on them, compare.py's format), after checking generated
//!       against `kinodyn::Reference` on every input (`kinodyn::check`,
//!       1e-9); and `DIR/robots.json` (DoF, depth of the end effector, the
//!       form and cost of each generated function, source size).
//!       The looped variant (`<Name>Looped`: τ, H, forward dynamics,
//!       `Emission::Looped`) is checked against the reference too, and
//!       `DIR/kinodyn_looped_<robot>.json` holds its results (with the main
//!       build's pose and J, which have no looped form).
//!   kinodyn-scaling time DIR MEASURE_MS ROBOT[,ROBOT...]
//!       `DIR/rust_<robot>_timings.json`: kinodyn generated, the looped
//!       variant (where the main build unrolled the function) and the
//!       reference on the same inputs, function by function, timed as
//!       ../pinocchio/scaling.cpp times Pinocchio.
//!
//! Inputs: `kinodyn::Samples::random(64, 20240607)`: q uniform within the
//! joint limits, q̇, q̈ uniform in [−2, 2], τ uniform in [−10, 10]. Every
//! timing loop cycles through the 64 samples.
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use kinodyn::{Reference, Robot, Samples, Tolerance};
#[allow(unused_imports)]
use kinodyn_scaling::*;
use kinodyn_scaling::{GENERATED, for_each_robot};

/// Number of configurations cycled by every timing loop.
const SAMPLES: usize = 64;
/// Seed of the input set (the peer bench's).
const SEED: u64 = 20_240_607;
/// Agreement required of generated vs reference, per scalar |a − b| / max(1, |b|).
const TOLERANCE: f64 = 1e-9;

fn json_array(v: &[f64]) -> serde_json::Value {
    serde_json::Value::Array(v.iter().map(|x| serde_json::json!(x)).collect())
}

fn write(path: PathBuf, text: String) -> Result<(), String> {
    std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Joints from the end effector's body to the root (the support of J).
fn ee_depth(model: &kinodyn::Model) -> usize {
    let frame = model
        .frame(kinodyn::synthetic::EE_LINK)
        .expect("the synthetic robots have `ee`");
    let mut depth = 0;
    let mut at = frame.body;
    while let Some(b) = at {
        depth += 1;
        at = model.joints[b].parent;
    }
    depth
}

/// Median and minimum ns per call of `f(k)`, `k` cycling through the
/// samples: batches of about 2 ms, 300 ms of warm-up, then batches for
/// `measure` (at least 20); the median of the batches' per-call means
/// (pinocchio/bench.cpp's scheme).
fn time(measure: Duration, mut f: impl FnMut(usize)) -> serde_json::Value {
    let mut k = 0usize;
    let mut run = |calls: usize| {
        for _ in 0..calls {
            k = (k + 1) % SAMPLES;
            f(k);
        }
    };
    let mut batch = 16usize;
    loop {
        let t0 = Instant::now();
        run(batch);
        if t0.elapsed() > Duration::from_millis(2) {
            break;
        }
        batch *= 2;
    }
    let warm = Instant::now() + Duration::from_millis(300);
    while Instant::now() < warm {
        run(batch);
    }
    let mut per_call = Vec::new();
    let end = Instant::now() + measure;
    while Instant::now() < end || per_call.len() < 20 {
        let t0 = Instant::now();
        run(batch);
        per_call.push(t0.elapsed().as_secs_f64() * 1e9 / batch as f64);
    }
    per_call.sort_by(f64::total_cmp);
    serde_json::json!({
        "median_ns": per_call[per_call.len() / 2],
        "min_ns": per_call[0],
        "batches": per_call.len(),
        "calls_per_batch": batch,
    })
}

/// The generated results on the samples, compare.py's format
/// (`ee_pos`, `ee_rot` row-major, `jacobian` 6 × n row-major, `tau`,
/// `H` n × n row-major, `fd_qdd`).
macro_rules! generated_json {
    ($ty:ty, $s:expr) => {{
        let s = $s;
        let list: Vec<serde_json::Value> = (0..s.len())
            .map(|i| {
                let (p, r, j) = <$ty>::fk_jacobian(&s.q[i]);
                serde_json::json!({
                    "ee_pos": json_array(&p),
                    "ee_rot": json_array(&r.concat()),
                    "jacobian": json_array(&j.concat()),
                    "tau": json_array(&<$ty>::inverse_dynamics(&s.q[i], &s.qd[i], &s.qdd[i])),
                    "H": json_array(&<$ty>::mass_matrix(&s.q[i]).concat()),
                    "fd_qdd": json_array(&<$ty>::forward_dynamics(&s.q[i], &s.qd[i], &s.tau[i])),
                })
            })
            .collect();
        serde_json::json!({ "joint_names": <$ty>::JOINT_NAMES.to_vec(), "samples": list })
    }};
}

/// The inputs as text for the C++ harness: `n_samples n_joints ee`, the
/// joint names, then per sample q, q̇, q̈, τ (one line each; `{:e}` is the
/// shortest text that round-trips).
fn input_text<const N: usize>(names: &[&str], s: &Samples<N>, ee: &str) -> String {
    let mut out = format!("{} {N} {ee}\n{}\n", s.len(), names.join(" "));
    for i in 0..s.len() {
        for v in [&s.q[i], &s.qd[i], &s.qdd[i], &s.tau[i]] {
            let line: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
            out.push_str(&line.join(" "));
            out.push('\n');
        }
    }
    out
}

fn export(dir: &Path) -> Result<(), String> {
    let mut robots = Vec::new();
    macro_rules! one {
        ($name:ident, $ty:ty, $lty:ty, $n:literal) => {{
            let name = stringify!($name);
            let samples = Samples::random::<$ty>(SAMPLES, SEED);
            let report = kinodyn::check::<$ty, $n>(&samples, Tolerance(TOLERANCE));
            let worst: Vec<String> = report
                .quantities
                .iter()
                .map(|q| format!("{} {:.1e}", q.name, q.worst))
                .collect();
            println!(
                "{name}: generated vs reference on {} inputs: {}",
                samples.len(),
                worst.join(", ")
            );
            let required = [
                "fk_jacobian.position",
                "fk_jacobian.rotation",
                "fk_jacobian.jacobian",
                "inverse_dynamics",
                "mass_matrix",
                "forward_dynamics",
            ];
            let missing = |r: &kinodyn::Report, names: &[&str]| -> Vec<String> {
                names
                    .iter()
                    .filter(|n| !r.quantities.iter().any(|q| q.name == **n))
                    .map(|n| n.to_string())
                    .collect()
            };
            if !report.passed() || !missing(&report, &required).is_empty() {
                return Err(format!(
                    "{name}: generated disagrees with the reference (or did not check {:?})\n{report}",
                    missing(&report, &required)
                ));
            }
            let looped_report = kinodyn::check::<$lty, $n>(&samples, Tolerance(TOLERANCE));
            let worst: Vec<String> = looped_report
                .quantities
                .iter()
                .map(|q| format!("{} {:.1e}", q.name, q.worst))
                .collect();
            println!("{name}: looped variant vs reference: {}", worst.join(", "));
            if !looped_report.passed() || !missing(&looped_report, &required[3..]).is_empty() {
                return Err(format!(
                    "{name}: the looped variant disagrees with the reference\n{looped_report}"
                ));
            }
            write(dir.join(format!("{name}.urdf")), <$ty>::URDF.to_string())?;
            write(
                dir.join(format!("inputs_{name}.txt")),
                input_text(&<$ty>::JOINT_NAMES, &samples, kinodyn::synthetic::EE_LINK),
            )?;
            let generated = generated_json!($ty, &samples);
            write(
                dir.join(format!("kinodyn_{name}.json")),
                generated.to_string(),
            )?;
            // The looped variant's τ, H and forward dynamics, with the main
            // build's pose and J (no looped form) so that compare.py sees
            // every quantity Pinocchio writes.
            let mut looped = generated.clone();
            for (i, sample) in looped["samples"]
                .as_array_mut()
                .expect("samples")
                .iter_mut()
                .enumerate()
            {
                let (q, qd, qdd, tau) = (&samples.q[i], &samples.qd[i], &samples.qdd[i], &samples.tau[i]);
                sample["tau"] = json_array(&<$lty>::inverse_dynamics(q, qd, qdd));
                sample["H"] = json_array(&<$lty>::mass_matrix(q).concat());
                sample["fd_qdd"] = json_array(&<$lty>::forward_dynamics(q, qd, tau));
            }
            write(
                dir.join(format!("kinodyn_looped_{name}.json")),
                looped.to_string(),
            )?;
            let model = <$ty as Robot<$n>>::model();
            let info = GENERATED
                .iter()
                .find(|r| r.name == name)
                .expect("build.rs lists every robot");
            let functions: serde_json::Map<String, serde_json::Value> = info
                .functions
                .iter()
                .map(|(f, form, cost)| {
                    (
                        f.to_string(),
                        serde_json::json!({ "form": form, "cost": cost }),
                    )
                })
                .collect();
            robots.push(serde_json::json!({
                "name": name,
                "dof": $n,
                "branching": info.branching,
                "seed": info.seed,
                "ee_depth": ee_depth(&model),
                "emission": info.emission,
                "source_bytes": info.source_bytes,
                "looped_source_bytes": info.looped_source_bytes,
                "generate_s": info.generate_s,
                "functions": functions,
                "check_vs_reference": report
                    .quantities
                    .iter()
                    .map(|q| (q.name.clone(), serde_json::json!(q.worst)))
                    .collect::<serde_json::Map<_, _>>(),
                "looped_check_vs_reference": looped_report
                    .quantities
                    .iter()
                    .map(|q| (q.name.clone(), serde_json::json!(q.worst)))
                    .collect::<serde_json::Map<_, _>>(),
            }));
        }};
    }
    for_each_robot!(one);
    write(
        dir.join("robots.json"),
        serde_json::to_string_pretty(&robots).expect("JSON"),
    )
}

fn time_robots(dir: &Path, measure: Duration, wanted: &[String]) -> Result<(), String> {
    let mut done = 0;
    macro_rules! one {
        ($name:ident, $ty:ty, $lty:ty, $n:literal) => {{
            let name = stringify!($name);
            if wanted.iter().any(|w| w == name) {
                done += 1;
                let s = Samples::random::<$ty>(SAMPLES, SEED);
                let (q, qd, qdd, tau) = (&s.q, &s.qd, &s.qdd, &s.tau);
                let model = <$ty as Robot<$n>>::model();
                let frame = model
                    .frame_index(kinodyn::synthetic::EE_LINK)
                    .map_err(|e| e.to_string())?;
                let info = GENERATED
                    .iter()
                    .find(|r| r.name == name)
                    .expect("build.rs lists every robot");
                // The looped variant is timed where the main build unrolled
                // the function (elsewhere it is the same code).
                let unrolled = |f: &str| {
                    info.functions
                        .iter()
                        .any(|(g, form, _)| *g == f && *form == "unrolled")
                };
                let mut r = Reference::new(&model);
                let mut out = serde_json::Map::new();
                let mut record = |f: &str, entry: serde_json::Map<String, serde_json::Value>| {
                    let show = |k: &str| {
                        entry
                            .get(k)
                            .and_then(|v| v["median_ns"].as_f64())
                            .map_or("-".to_string(), |x| format!("{x:.1}"))
                    };
                    eprintln!(
                        "  {name} {f:<17} generated {:>10} ns  looped {:>10} ns  reference {:>10} ns",
                        show("generated"),
                        show("looped"),
                        show("reference")
                    );
                    out.insert(f.to_string(), serde_json::Value::Object(entry));
                };
                // Each closure does one call's work and black_boxes its
                // result: the generated functions return every output by
                // value; the reference writes into its workspace (allocation
                // free `compute_*`) and one entry is black_boxed, as in
                // rust/benches/peers.rs. Order per function: generated,
                // looped (if timed), reference.
                let mut e = serde_json::Map::new();
                e.insert(
                    "generated".into(),
                    time(measure, |i| {
                        black_box(<$ty>::fk_jacobian(black_box(&q[i])));
                    }),
                );
                e.insert(
                    "reference".into(),
                    time(measure, |i| {
                        // The Jacobian pass computes every body pose; the frame
                        // pose is one composition on top (as peers.rs times it).
                        let j00 = r.compute_jacobian(black_box(&q[i]), frame)[(0, 0)];
                        let att = &r.spatial().frames[frame];
                        let x = match att.body {
                            Some(b) => r.data().world_from_body[b].compose(&att.placement),
                            None => att.placement,
                        };
                        black_box((j00, x));
                    }),
                );
                record("fk_jacobian", e);

                let mut e = serde_json::Map::new();
                e.insert(
                    "generated".into(),
                    time(measure, |i| {
                        black_box(<$ty>::inverse_dynamics(
                            black_box(&q[i]),
                            black_box(&qd[i]),
                            black_box(&qdd[i]),
                        ));
                    }),
                );
                if unrolled("inverse_dynamics") {
                    e.insert(
                        "looped".into(),
                        time(measure, |i| {
                            black_box(<$lty>::inverse_dynamics(
                                black_box(&q[i]),
                                black_box(&qd[i]),
                                black_box(&qdd[i]),
                            ));
                        }),
                    );
                }
                e.insert(
                    "reference".into(),
                    time(measure, |i| {
                        black_box(
                            r.compute_inverse_dynamics(
                                black_box(&q[i]),
                                black_box(&qd[i]),
                                black_box(&qdd[i]),
                            )[0],
                        );
                    }),
                );
                record("inverse_dynamics", e);

                let mut e = serde_json::Map::new();
                e.insert(
                    "generated".into(),
                    time(measure, |i| {
                        black_box(<$ty>::mass_matrix(black_box(&q[i])));
                    }),
                );
                if unrolled("mass_matrix") {
                    e.insert(
                        "looped".into(),
                        time(measure, |i| {
                            black_box(<$lty>::mass_matrix(black_box(&q[i])));
                        }),
                    );
                }
                e.insert(
                    "reference".into(),
                    time(measure, |i| {
                        black_box(r.compute_mass_matrix(black_box(&q[i]))[(0, 0)]);
                    }),
                );
                record("mass_matrix", e);

                let mut e = serde_json::Map::new();
                e.insert(
                    "generated".into(),
                    time(measure, |i| {
                        black_box(<$ty>::forward_dynamics(
                            black_box(&q[i]),
                            black_box(&qd[i]),
                            black_box(&tau[i]),
                        ));
                    }),
                );
                if unrolled("forward_dynamics") {
                    e.insert(
                        "looped".into(),
                        time(measure, |i| {
                            black_box(<$lty>::forward_dynamics(
                                black_box(&q[i]),
                                black_box(&qd[i]),
                                black_box(&tau[i]),
                            ));
                        }),
                    );
                }
                e.insert(
                    "reference".into(),
                    time(measure, |i| {
                        black_box(
                            r.compute_forward_dynamics(
                                black_box(&q[i]),
                                black_box(&qd[i]),
                                black_box(&tau[i]),
                            )[0],
                        );
                    }),
                );
                record("forward_dynamics", e);
                write(
                    dir.join(format!("rust_{name}_timings.json")),
                    serde_json::Value::Object(out).to_string(),
                )?;
            }
        }};
    }
    for_each_robot!(one);
    if done != wanted.len() {
        return Err(format!(
            "some of {wanted:?} are not generated in this build (SCALING_ROBOTS at build time)"
        ));
    }
    Ok(())
}

fn run(args: &[String]) -> Result<(), String> {
    match args {
        [_, cmd, dir] if cmd == "export" => {
            let dir = PathBuf::from(dir);
            std::fs::create_dir_all(&dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
            export(&dir)
        }
        [_, cmd, dir, ms, robots] if cmd == "time" => {
            let ms: u64 = ms.parse().map_err(|_| format!("MEASURE_MS: {ms}"))?;
            let wanted: Vec<String> = robots.split(',').map(str::to_string).collect();
            time_robots(Path::new(dir), Duration::from_millis(ms), &wanted)
        }
        _ => Err(
            "usage: kinodyn-scaling export DIR | kinodyn-scaling time DIR MEASURE_MS ROBOT[,ROBOT...]"
                .into(),
        ),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    // The 200-DoF functions return up to 320 KB by value and the looped
    // ones keep their state arrays on the stack: a roomy thread.
    let worker = std::thread::Builder::new()
        .stack_size(512 << 20)
        .spawn(move || run(&args))
        .expect("spawn the worker thread");
    match worker.join() {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
        Err(_) => ExitCode::FAILURE,
    }
}
