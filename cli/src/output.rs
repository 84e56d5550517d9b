//! Command output on stdout, through fallible writes only.
//!
//! Rust's `print!` panics on a write error, and a process started with
//! file descriptor 1 closed gets `/dev/null` (opened read-write by Rust's
//! runtime) as stdout, so its output would vanish with exit status 0. So
//! [`init`] duplicates fd 1 and recognises that case (Linux: a read-write
//! `/dev/null`, see [`closed_at_startup`]); every command writes through the
//! duplicate, and a closed stdout, a full disk or a closed pipe is the
//! one-line error `cannot write the output: <reason>` (exit status 2).

use std::fs::File;
use std::io::Write;
use std::sync::OnceLock;

use crate::error::{CliError, Result};
use crate::fsio::describe;

/// The duplicated stdout, or why there is none.
static STDOUT: OnceLock<std::result::Result<File, String>> = OnceLock::new();

/// Duplicates fd 1. When it is closed, fds 0–2 that are free are pointed at
/// `/dev/null` (read-only), so that no file opened later (a lock file, an
/// output file) becomes fd 1 and receives stray output.
pub fn init() {
    STDOUT.get_or_init(duplicate);
}

#[cfg(unix)]
fn duplicate() -> std::result::Result<File, String> {
    use std::os::fd::{AsFd, AsRawFd};
    match std::io::stdout().as_fd().try_clone_to_owned() {
        Ok(fd) => {
            let file = File::from(fd);
            if closed_at_startup(&file) {
                return Err("stdout is closed (Bad file descriptor)".to_string());
            }
            Ok(file)
        }
        Err(e) => {
            // Fill the lowest free descriptors (0, 1, 2) with /dev/null: a
            // descriptor that landed there is kept open for the process's life.
            for _ in 0..3 {
                match File::open("/dev/null") {
                    Ok(f) if f.as_raw_fd() <= 2 => std::mem::forget(f),
                    _ => break,
                }
            }
            Err(format!("stdout is closed ({})", describe(&e)))
        }
    }
}

/// Whether fd 1 was closed when the process started. Rust's runtime then
/// opens `/dev/null` read-write on it (so writes would vanish); a shell's
/// `>/dev/null` opens it write-only. Linux only (it reads
/// `/proc/self/fdinfo/1`); elsewhere `false`.
#[cfg(unix)]
fn closed_at_startup(file: &File) -> bool {
    use std::os::unix::fs::MetadataExt;
    if !cfg!(target_os = "linux") {
        return false;
    }
    let (Ok(ours), Ok(null)) = (file.metadata(), std::fs::metadata("/dev/null")) else {
        return false;
    };
    if ours.rdev() != null.rdev() || ours.dev() != null.dev() || ours.ino() != null.ino() {
        return false;
    }
    let Ok(info) = std::fs::read_to_string("/proc/self/fdinfo/1") else {
        return false;
    };
    info.lines()
        .find_map(|l| l.strip_prefix("flags:"))
        .and_then(|f| u32::from_str_radix(f.trim(), 8).ok())
        .is_some_and(|flags| flags & 3 == 2)
}

#[cfg(not(unix))]
fn duplicate() -> std::result::Result<File, String> {
    Err(String::new())
}

/// Writes `bytes` to stdout (all of them) or fails with one line.
pub fn write(bytes: &[u8]) -> Result<()> {
    #[cfg(not(unix))]
    {
        let mut out = std::io::stdout().lock();
        return out
            .write_all(bytes)
            .and_then(|()| out.flush())
            .map_err(|e| write_error(&e));
    }
    #[allow(unreachable_code)]
    match STDOUT.get_or_init(duplicate) {
        Ok(file) => {
            let mut file = file;
            file.write_all(bytes)
                .and_then(|()| file.flush())
                .map_err(|e| write_error(&e))
        }
        Err(reason) => Err(CliError::new(format!("cannot write the output: {reason}"))),
    }
}

/// `cannot write the output: <reason>`.
pub fn write_error(e: &std::io::Error) -> CliError {
    CliError::new(format!("cannot write the output: {}", describe(e)))
}

/// Collects a command's text output, written with [`Text::flush`].
#[derive(Default)]
pub struct Text(pub String);

impl Text {
    /// Appends a line.
    pub fn line(&mut self, line: impl AsRef<str>) {
        self.0.push_str(line.as_ref());
        self.0.push('\n');
    }

    /// Writes the collected text to stdout.
    pub fn flush(&mut self) -> Result<()> {
        let result = write(self.0.as_bytes());
        self.0.clear();
        result
    }
}
