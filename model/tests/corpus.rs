//! The shared corpus in `tests/corpus/` (see its README): every bad robot
//! fails with exactly the message in its `.err` file, every good one loads.
//!
//! `KINODYN_BLESS=1 cargo test -p kinodyn-model --test corpus` rewrites the
//! `.err` files from the current messages (review the diff).

use std::path::{Path, PathBuf};

use kinodyn_model::Model;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The files in `tests/corpus/<dir>` ending in `.<ext>`, sorted by name.
fn files(dir: &str, ext: &str) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(workspace().join("tests/corpus").join(dir))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter_map(|n| n.strip_suffix(&format!(".{ext}")).map(str::to_string))
        .collect();
    names.sort();
    names
}

// The only test in this binary that changes the working directory (to the
// workspace root, so that paths are passed, and shown, as the CLI shows them).
#[test]
fn bad_robots_fail_with_their_message() {
    std::env::set_current_dir(workspace()).unwrap();
    let bless = std::env::var_os("KINODYN_BLESS").is_some();
    let urdfs = files("bad", "urdf");
    let errs = files("bad", "err");
    assert!(urdfs.len() >= 25, "only {} bad robots", urdfs.len());
    let mut failures = Vec::new();
    for name in &urdfs {
        let path = format!("tests/corpus/bad/{name}.urdf");
        let err_path = format!("tests/corpus/bad/{name}.err");
        let message = match Model::from_urdf_file(&path) {
            Ok(_) => {
                failures.push(format!("{path}: loaded, but it should fail"));
                continue;
            }
            Err(e) => e.to_string(),
        };
        assert!(
            !message.contains('\n'),
            "{path}: message is not one line: {message:?}"
        );
        if bless {
            std::fs::write(&err_path, format!("{message}\n")).unwrap();
            continue;
        }
        match std::fs::read_to_string(&err_path) {
            Err(_) => failures.push(format!("{path}: no {err_path} (got: {message})")),
            Ok(expected) if expected.trim_end_matches('\n') != message => failures.push(format!(
                "{path}:\n  expected: {}\n       got: {message}",
                expected.trim_end_matches('\n')
            )),
            Ok(_) => {}
        }
    }
    for name in errs.iter().filter(|n| !urdfs.contains(n)) {
        failures.push(format!("tests/corpus/bad/{name}.err has no .urdf"));
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

#[test]
fn good_robots_load() {
    let urdfs = files("good", "urdf");
    assert!(urdfs.len() >= 4, "only {} good robots", urdfs.len());
    for name in &urdfs {
        let path = workspace().join(format!("tests/corpus/good/{name}.urdf"));
        if let Err(e) = Model::from_urdf_file(&path) {
            panic!("{name}.urdf should load: {e}");
        }
    }
}
