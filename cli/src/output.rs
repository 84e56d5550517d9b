//! Command output on stdout, through fallible writes only.
//!
//! Rust's `print!` panics on a write error and `std::io::stdout()` silently
//! discards output when file descriptor 1 is closed (EBADF is ignored). So
//! [`init`] duplicates fd 1 before anything else is opened; every command
//! writes through that duplicate, and a closed stdout, a full disk or a
//! closed pipe is the one-line error `cannot write the output: <reason>`
//! (exit status 2).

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
        Ok(fd) => Ok(File::from(fd)),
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
