//! Editing the URDF changes the generated robot at the next build, without
//! `cargo clean`: `#[derive_robot]` embeds the file with `include_str!`, so
//! rustc lists it among the crate's inputs and cargo rebuilds when it changes.
//!
//! The test writes a user crate outside the workspace (in
//! `target/tests/rebuild-probe/`, kept between runs so only the first build
//! compiles the dependencies), runs it, doubles the link's mass in the URDF
//! and runs it again.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A 1-DoF pendulum: `H = ixx + m · 0.5²`.
fn pendulum(mass: f64) -> String {
    format!(
        r#"<robot name="probe">
  <link name="base"/>
  <link name="arm">
    <inertial>
      <mass value="{mass}"/>
      <origin xyz="0 0 -0.5"/>
      <inertia ixx="0.1" iyy="0.1" izz="0.01" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/>
  </joint>
</robot>
"#
    )
}

const MAIN: &str = r#"// The path is relative to this file.
#[kinodyn::derive_robot("../urdf/probe.urdf", ee = "arm", functions = [mass_matrix])]
struct Probe;

fn main() {
    println!("{}", Probe::mass_matrix(&[0.3])[0][0]);
}
"#;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ is inside the workspace")
        .to_path_buf()
}

/// Builds and runs the probe; returns what it printed.
fn run(dir: &Path) -> f64 {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .args(["run", "--quiet", "--offline"])
        .current_dir(dir)
        .env("CARGO_TARGET_DIR", dir.join("target"))
        .env_remove("RUSTFLAGS")
        .output()
        .expect("cargo runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the probe failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout.trim().parse().expect("the probe prints a number")
}

#[test]
fn editing_the_urdf_changes_the_next_build() {
    let dir = workspace().join("target/tests/rebuild-probe");
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::create_dir_all(dir.join("urdf")).unwrap();
    let runtime = workspace().join("runtime");
    std::fs::write(
        dir.join("Cargo.toml"),
        format!(
            "[package]\nname = \"rebuild-probe\"\nversion = \"0.0.0\"\nedition = \"2024\"\npublish = false\n\n\
             [dependencies]\nkinodyn = {{ path = {:?} }}\n\n[workspace]\n",
            runtime.display().to_string()
        ),
    )
    .unwrap();
    std::fs::write(dir.join("src/main.rs"), MAIN).unwrap();
    // The workspace's versions, and no registry access needed.
    std::fs::copy(workspace().join("Cargo.lock"), dir.join("Cargo.lock")).unwrap();
    let urdf = dir.join("urdf/probe.urdf");

    std::fs::write(&urdf, pendulum(1.0)).unwrap();
    let before = run(&dir);
    assert!((before - 0.35).abs() < 1e-12, "{before}");

    // Coarse file-system clocks: make the edit visibly newer than the build.
    std::thread::sleep(std::time::Duration::from_millis(1100));
    std::fs::write(&urdf, pendulum(2.0)).unwrap();
    let after = run(&dir);
    assert!(
        (after - 0.6).abs() < 1e-12,
        "{after}: not rebuilt after the edit"
    );
}
