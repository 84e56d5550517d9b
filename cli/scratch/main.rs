//! A kinodyn scratch program, written and compiled by `kinodyn eval --engine
//! generated` and `kinodyn check`. `src/robot.rs` is the `kinodyn gen` output
//! of one robot (type `ScratchRobot`, every function).
//!
//! ```text
//! scratch eval     stdin:  {"functions": ["fk", ...],
//!                           "samples": [{"q": [..], "qd": [..], "qdd": [..], "tau": [..] or null}]}
//!                  stdout: {"samples": [{"fk": [[output 0], [output 1]], ...}]}
//!                  every number is the f64's bits (f64::to_bits), so values cross exactly
//! scratch check SAMPLES SEED TOLERANCE
//!                  prints kinodyn::check's report; exit 0 within tolerance, 1 not
//! ```
//!
//! Bad usage or input: a message on stderr, exit status 3. A panic: one line
//! `scratch program: panic: <message>` on stderr (exit status 101).

mod robot;

use std::io::{Read, Write};

use kinodyn::Robot;
use serde_json::{Map, Value};

type R = robot::ScratchRobot;
/// Velocity coordinates (the DoF on a fixed base).
const N: usize = robot::ScratchRobot::NV;
/// Configuration coordinates.
const NQ: usize = robot::ScratchRobot::NQ;

fn main() {
    // One line naming the panic, which the parent reports (not the default
    // hook's `note: run with RUST_BACKTRACE=1 ...`).
    std::panic::set_hook(Box::new(|info| {
        let payload = info.payload();
        let message = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown payload".to_string());
        let place = info
            .location()
            .map(|l| format!(" at {}:{}", l.file(), l.line()))
            .unwrap_or_default();
        let line: String = format!("{message}{place}")
            .chars()
            .map(|c| if c.is_control() { ' ' } else { c })
            .collect();
        eprintln!("scratch program: panic: {line}");
    }));
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let outcome = match args.as_slice() {
        ["eval"] => eval(),
        ["check", samples, seed, tolerance] => check(samples, seed, tolerance),
        _ => Err("usage: scratch eval | scratch check SAMPLES SEED TOLERANCE".to_string()),
    };
    match outcome {
        Ok(code) => std::process::exit(code),
        Err(message) => {
            eprintln!("scratch program: {message}");
            std::process::exit(3);
        }
    }
}

/// An optional `[f64; L]` given as bits.
fn vector<const L: usize>(v: Option<&Value>, what: &str) -> Result<Option<[f64; L]>, String> {
    match v {
        None | Some(Value::Null) => Ok(None),
        Some(Value::Array(items)) if items.len() == L => {
            let mut out = [0.0; L];
            for (o, x) in out.iter_mut().zip(items) {
                *o = f64::from_bits(x.as_u64().ok_or_else(|| format!("{what}: not f64 bits"))?);
            }
            Ok(Some(out))
        }
        Some(_) => Err(format!("{what}: expected {L} numbers")),
    }
}

fn required<const L: usize>(v: Option<&Value>, what: &str) -> Result<[f64; L], String> {
    vector(v, what)?.ok_or_else(|| format!("{what} is missing"))
}

fn eval() -> Result<i32, String> {
    let mut text = String::new();
    std::io::stdin()
        .read_to_string(&mut text)
        .map_err(|e| format!("cannot read stdin: {e}"))?;
    let input: Value = serde_json::from_str(&text).map_err(|e| format!("bad input: {e}"))?;
    let functions: Vec<&str> = input["functions"]
        .as_array()
        .ok_or("\"functions\" is missing")?
        .iter()
        .filter_map(Value::as_str)
        .collect();
    let samples = input["samples"].as_array().ok_or("\"samples\" is missing")?;
    let mut rows = Vec::with_capacity(samples.len());
    for s in samples {
        let q: [f64; NQ] = required(s.get("q"), "q")?;
        let qd: [f64; N] = required(s.get("qd"), "qd")?;
        let qdd: [f64; N] = required(s.get("qdd"), "qdd")?;
        let tau: Option<[f64; N]> = vector(s.get("tau"), "tau")?;
        let mut row = Map::new();
        for &f in &functions {
            let signature = <R as Robot<N, NQ>>::FUNCTIONS
                .iter()
                .find(|sig| sig.name == f)
                .ok_or_else(|| format!("unknown function {f}"))?;
            let mut args: Vec<&[f64]> = Vec::new();
            for &arg in signature.args {
                args.push(match arg {
                    "q" => &q[..],
                    "qd" => &qd[..],
                    "qdd" => &qdd[..],
                    "tau" => match &tau {
                        Some(tau) => &tau[..],
                        None => break,
                    },
                    other => return Err(format!("{f}: no sample array for argument {other}")),
                });
            }
            if args.len() != signature.args.len() {
                continue; // a function of τ, and the sample has none
            }
            if let Some(outputs) = <R as Robot<N, NQ>>::evaluate(f, &args) {
                let outputs = outputs
                    .iter()
                    .map(|o| Value::Array(o.iter().map(|x| Value::from(x.to_bits())).collect()))
                    .collect();
                row.insert(f.to_string(), Value::Array(outputs));
            }
        }
        rows.push(Value::Object(row));
    }
    let mut top = Map::new();
    top.insert("samples".to_string(), Value::Array(rows));
    let mut stdout = std::io::stdout().lock();
    serde_json::to_writer(&mut stdout, &Value::Object(top))
        .map_err(|e| format!("cannot write stdout: {e}"))?;
    stdout
        .flush()
        .map_err(|e| format!("cannot write stdout: {e}"))?;
    Ok(0)
}

fn check(samples: &str, seed: &str, tolerance: &str) -> Result<i32, String> {
    let samples: usize = samples.parse().map_err(|e| format!("SAMPLES: {e}"))?;
    let seed: u64 = seed.parse().map_err(|e| format!("SEED: {e}"))?;
    let tolerance: f64 = tolerance.parse().map_err(|e| format!("TOLERANCE: {e}"))?;
    let samples = kinodyn::Samples::<N, NQ>::random::<R>(samples, seed);
    let report = kinodyn::check_nq::<R, N, NQ>(&samples, kinodyn::Tolerance(tolerance));
    let mut stdout = std::io::stdout().lock();
    write!(stdout, "{report}")
        .and_then(|()| stdout.flush())
        .map_err(|e| format!("cannot write stdout: {e}"))?;
    Ok(if report.passed() { 0 } else { 1 })
}
