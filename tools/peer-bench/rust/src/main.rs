//! `kinodyn-peer-bench export DIR`: writes, per robot, the input set
//! (`inputs_<robot>.json` in `kinodyn eval --input` format and
//! `inputs_<robot>.txt` for the C++ harnesses) and kinodyn's generated results
//! on it (`kinodyn_<robot>.json`, `kinodyn eval` output format plus `nle`),
//! after checking generated vs reference and `k` vs generated.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use kinodyn::{Robot, Tolerance};
use kinodyn_peer_bench::anymal_kinova::AnymalKinova;
use kinodyn_peer_bench::panda::Panda;
use kinodyn_peer_bench::solo12::Solo12;
use kinodyn_peer_bench::ur5::Ur5;
use kinodyn_peer_bench::{
    BASE_ROBOTS, BaseSamples, KArm, ROBOTS, base_generated_results, base_input_json,
    base_input_text, base_model, base_reference_results, base_results_json, base_worst, check_k,
    generated_json, input_json, input_text, inputs, urdf_path,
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

/// A floating-base robot: its inputs (`inputs_<robot>.{json,txt}`) and the
/// generated results (`kinodyn_<robot>.json`), after checking the generated
/// functions against `kinodyn::Reference` on every input.
macro_rules! export_base {
    ($dir:expr, $robot:ty, $label:literal) => {{
        (|| -> Result<(), String> {
            let dir: &Path = $dir;
            let (_, urdf, ee) = BASE_ROBOTS
                .iter()
                .find(|r| r.0 == $label)
                .expect("known robot");
            let model = base_model(<$robot>::URDF, urdf);
            let v_names = model.velocity_names();
            if v_names != <$robot>::VELOCITY_NAMES {
                return Err(format!(
                    "{}: the model's velocity names {v_names:?} are not the generated code's {:?}",
                    $label,
                    <$robot>::VELOCITY_NAMES
                ));
            }
            let samples = BaseSamples::<{ <$robot>::NQ }, { <$robot>::NV }>::random(
                &<$robot>::LOWER_LIMITS,
                &<$robot>::UPPER_LIMITS,
            );
            let mut r = kinodyn::Reference::new(&model);
            let generated = base_generated_results!($robot, &samples);
            let reference = base_reference_results(&mut r, &samples);
            let worst = base_worst(&generated, &reference);
            let line: Vec<String> = worst.iter().map(|(n, w)| format!("{n} {w:.1e}")).collect();
            println!(
                "{}: generated vs reference on the {} inputs (floating base, nq {}, nv {}): {}",
                $label,
                samples.len(),
                <$robot>::NQ,
                <$robot>::NV,
                line.join(", ")
            );
            if worst.iter().any(|(_, w)| w.is_nan() || *w > TOLERANCE) {
                return Err(format!(
                    "{}: generated disagrees with the reference",
                    $label
                ));
            }
            let write = |name: String, text: String| -> Result<(), String> {
                let path = dir.join(name);
                std::fs::write(&path, text)
                    .map_err(|e| format!("cannot write {}: {e}", path.display()))
            };
            let v_names: Vec<&str> = <$robot>::VELOCITY_NAMES.to_vec();
            write(
                format!("inputs_{}.json", $label),
                base_input_json(&<$robot>::CONFIGURATION_NAMES, &v_names, &samples).to_string(),
            )?;
            write(
                format!("inputs_{}.txt", $label),
                base_input_text(&v_names, &samples, ee),
            )?;
            write(
                format!("kinodyn_{}.json", $label),
                base_results_json(&v_names, &generated).to_string(),
            )?;
            Ok(())
        })()
    }};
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
    let result = export::<Panda, 7>(&dir, "panda")
        .and_then(|()| export::<Ur5, 6>(&dir, "ur5"))
        .and_then(|()| export_base!(&dir, Solo12, "solo12"))
        .and_then(|()| export_base!(&dir, AnymalKinova, "anymal_kinova"));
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
