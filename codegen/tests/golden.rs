//! Golden snapshots of emitted code: reviewable diffs when the simplifier or
//! the emitter changes. `KINODYN_BLESS=1 cargo test -p kinodyn-codegen --test golden`
//! rewrites them; review the diff before committing.

use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::Model;

fn snapshot(urdf: &str, ee: &str, name: &str, file: &str) {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden");
    let path = format!("{}/../robots/{urdf}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    // A fixed display path, so the snapshot does not depend on the checkout.
    let model = Model::from_urdf_str(&text, &format!("robots/{urdf}")).unwrap();
    let code = generate(
        &model,
        &RobotSpec::new(name, ee),
        &UrdfEmbed::Tracked {
            path: format!("../robots/{urdf}"),
            text: text.clone(),
        },
    )
    .unwrap();
    let emitted = code.to_file();
    let again = generate(
        &model,
        &RobotSpec::new(name, ee),
        &UrdfEmbed::Tracked {
            path: format!("../robots/{urdf}"),
            text: text.clone(),
        },
    )
    .unwrap()
    .to_file();
    assert_eq!(emitted, again, "two generations differ");
    let golden = format!("{dir}/{file}");
    if std::env::var_os("KINODYN_BLESS").is_some() {
        std::fs::write(&golden, &emitted).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&golden).unwrap_or_default();
    if want != emitted {
        let first = want
            .lines()
            .zip(emitted.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(0);
        panic!(
            "{file} changed (first difference at line {}): rerun with KINODYN_BLESS=1 and review the diff\n  was: {:?}\n  now: {:?}",
            first + 1,
            want.lines().nth(first),
            emitted.lines().nth(first)
        );
    }
}

#[test]
fn double_pendulum_snapshot() {
    snapshot(
        "double_pendulum_continuous.urdf",
        "link2",
        "Pendulum",
        "double_pendulum.rs.txt",
    );
}

/// Degenerate models fold to non-finite constants (a massless chain has a
/// zero pivot in forward dynamics): generation must still succeed.
#[test]
fn degenerate_models_generate() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/corpus/good");
    for (file, ee) in [("quirks.urdf", "sensor"), ("mimic-gripper.urdf", "camera")] {
        let model = Model::from_urdf_file(format!("{dir}/{file}")).unwrap();
        let code = generate(
            &model,
            &RobotSpec::new("R", ee),
            &UrdfEmbed::Inline(String::new()),
        )
        .unwrap();
        assert!(code.to_file().contains("pub fn forward_dynamics"));
    }
}
