//! Helpers shared by the end-to-end tests: running the `kinodyn` binary
//! from the workspace root and checking its one-line errors.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use serde_json::Value;

pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

/// `kinodyn args`, to be run in the workspace root.
pub fn command(args: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_kinodyn"));
    command.args(args).current_dir(workspace());
    command
}

/// Runs `command` with `stdin` (stdout and stderr captured unless set already).
pub fn run_with(mut command: Command, stdin: &str) -> Output {
    let mut child = command
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the kinodyn binary runs");
    // The program may exit (bad input) before reading stdin: ignore a broken pipe.
    let _ = std::io::Write::write_all(&mut child.stdin.take().unwrap(), stdin.as_bytes());
    child.wait_with_output().unwrap()
}

/// Runs `kinodyn args` in the workspace root with `stdin`.
pub fn kinodyn_with(args: &[&str], stdin: &str) -> Output {
    run_with(command(args), stdin)
}

/// Asserts exit status 2 and one line `error: ...` on stderr containing `part`.
pub fn assert_one_error(out: &Output, part: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.starts_with("error: ") && err.ends_with('\n') && err.lines().count() == 1,
        "not one error line: {err:?}"
    );
    assert!(err.contains(part), "{err:?} lacks {part:?}");
}

pub fn kinodyn(args: &[&str]) -> Output {
    kinodyn_with(args, "")
}

pub fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).unwrap()
}

pub fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).unwrap()
}

/// Asserts success and parses stdout as JSON.
pub fn json_of(args: &[&str], stdin: &str) -> Value {
    let out = kinodyn_with(args, stdin);
    assert!(
        out.status.success(),
        "kinodyn {args:?} failed: {}",
        stderr(&out)
    );
    serde_json::from_str(&stdout(&out)).unwrap_or_else(|e| panic!("kinodyn {args:?}: {e}"))
}

/// Asserts exit status 2 and exactly `error: <message>` on stderr.
pub fn assert_error(args: &[&str], stdin: &str, message: &str) {
    let out = kinodyn_with(args, stdin);
    assert_eq!(
        out.status.code(),
        Some(2),
        "kinodyn {args:?}: {}",
        stderr(&out)
    );
    assert_eq!(
        stderr(&out),
        format!("error: {message}\n"),
        "kinodyn {args:?}"
    );
    assert!(out.stdout.is_empty(), "kinodyn {args:?} printed to stdout");
}

/// Asserts exit status 2 and one line `error: ...` containing `part`.
pub fn assert_error_contains(args: &[&str], stdin: &str, part: &str) {
    let out = kinodyn_with(args, stdin);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "kinodyn {args:?}: {err}");
    assert!(
        err.starts_with("error: ") && err.ends_with('\n') && err.lines().count() == 1,
        "kinodyn {args:?}: not one error line: {err:?}"
    );
    assert!(
        err.contains(part),
        "kinodyn {args:?}: {err:?} lacks {part:?}"
    );
}
