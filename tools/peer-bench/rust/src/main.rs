//! `kinodyn-peer-bench export DIR`: writes, per robot, the input set
//! (`inputs_<robot>.json` in `kinodyn eval --input` format and
//! `inputs_<robot>.txt` for the C++ harnesses) and kinodyn's generated results
//! on it (`kinodyn_<robot>.json`, `kinodyn eval` output format plus `nle`),
//! after checking generated vs reference and `k` vs generated.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use kinodyn::{Robot, Tolerance};
use kinodyn_peer_bench::panda::Panda;
use kinodyn_peer_bench::ur5::Ur5;
use kinodyn_peer_bench::{
    KArm, ROBOTS, check_k, generated_json, input_json, input_text, inputs, urdf_path,
};

/// Agreement required of every peer, per scalar `|a − b| / max(1, |b|)`.
const TOLERANCE: f64 = 1e-9;

fn export<R: Robot<N>, const N: usize>(dir: &Path, robot: &str) -> Result<(), String> {
    let (_, urdf, ee) = ROBOTS.iter().find(|r| r.0 == robot).expect("known robot");
    let samples = inputs::<R, N>();
    let report = kinodyn::check::<R, N>(&samples, Tolerance(TOLERANCE));
    let worst = report
        .quantities
        .iter()
        .map(|q| q.worst)
        .fold(0.0, f64::max);
    println!(
        "{robot}: generated vs reference on the {} inputs: worst {worst:.1e}",
        samples.len()
    );
    let regressors: Vec<String> = report
        .quantities
        .iter()
        .filter(|q| q.name.contains("regressor"))
        .map(|q| format!("{} {:.1e}", q.name, q.worst))
        .collect();
    println!("{robot}: of which {}", regressors.join(", "));
    if !report.passed() {
        return Err(format!(
            "{robot}: generated disagrees with the reference\n{report}"
        ));
    }
    let arm = KArm::<N>::new(&urdf_path(urdf), ee, &R::JOINT_NAMES);
    let (text, worst) = check_k::<R, N>(&arm, &samples);
    println!("{robot}: {text}");
    if worst > TOLERANCE {
        return Err(format!("{robot}: k disagrees with kinodyn ({worst:.1e})"));
    }
    let write = |name: String, text: String| -> Result<(), String> {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    };
    write(
        format!("inputs_{robot}.json"),
        input_json::<R, N>(&samples).to_string(),
    )?;
    write(
        format!("inputs_{robot}.txt"),
        input_text::<R, N>(&samples, ee),
    )?;
    write(
        format!("kinodyn_{robot}.json"),
        generated_json::<R, N>(&samples).to_string(),
    )?;
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let dir = match args.as_slice() {
        [_, cmd, dir] if cmd == "export" => PathBuf::from(dir),
        _ => {
            eprintln!("usage: kinodyn-peer-bench export DIR");
            return ExitCode::from(2);
        }
    };
    if let Err(e) = std::fs::create_dir_all(&dir) {
        eprintln!("error: cannot create {}: {e}", dir.display());
        return ExitCode::from(2);
    }
    let result = export::<Panda, 7>(&dir, "panda").and_then(|()| export::<Ur5, 6>(&dir, "ur5"));
    match result {
        Ok(()) => {
            println!(
                "wrote inputs_*.json, inputs_*.txt, kinodyn_*.json to {}",
                dir.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
