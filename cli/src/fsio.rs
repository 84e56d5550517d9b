//! Reading untrusted input files (bounded, once) and writing output files
//! (atomically, never over an input).

use std::fs;
use std::io::Read;
use std::path::Path;

use crate::error::{CliError, Result};
use crate::fail;

/// An I/O error as shown in messages: the OS text without the
/// ` (os error N)` suffix, e.g. `No space left on device`.
pub fn describe(e: &std::io::Error) -> String {
    let text = e.to_string();
    match text.rfind(" (os error ") {
        Some(at) if text.ends_with(')') => text[..at].to_string(),
        _ => text,
    }
}

/// Reads at most `limit` bytes from `reader`; `Ok(None)` when there are more.
///
/// Only `limit + 1` bytes are ever read, so an endless source (`/dev/zero`,
/// a FIFO) is refused after `limit + 1` bytes.
pub fn read_limited(reader: impl Read, limit: u64) -> std::io::Result<Option<Vec<u8>>> {
    let mut bytes = Vec::new();
    reader
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Ok(None);
    }
    Ok(Some(bytes))
}

/// The message of an input over the size limit.
pub fn too_large(shown: &str, limit: u64) -> CliError {
    CliError::new(format!(
        "{shown}: the input is larger than {limit} bytes, the limit (--max-input-bytes raises it)"
    ))
}

/// Reads the file at `path` once, at most `limit` bytes, as UTF-8 text
/// (callers phrase the failures their way).
pub fn read_text(path: &Path, limit: u64) -> std::result::Result<String, ReadError> {
    let file = fs::File::open(path).map_err(ReadError::Io)?;
    // A regular file's size is known: refuse it without reading.
    if let Ok(meta) = file.metadata()
        && meta.is_file()
        && meta.len() > limit
    {
        return Err(ReadError::TooLarge);
    }
    let bytes = read_limited(file, limit)
        .map_err(ReadError::Io)?
        .ok_or(ReadError::TooLarge)?;
    String::from_utf8(bytes).map_err(|_| {
        ReadError::Io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        ))
    })
}

/// Why [`read_text`] failed.
#[derive(Debug)]
pub enum ReadError {
    /// More bytes than the limit.
    TooLarge,
    /// Opening or reading failed, or the bytes are not UTF-8.
    Io(std::io::Error),
}

/// Refuses an output path that is one of the `inputs` (the same file after
/// following links: the path itself, a symlink to it, a hard link).
pub fn refuse_input_as_output(output: &Path, inputs: &[&Path]) -> Result<()> {
    for input in inputs {
        if kinodyn_codegen::output::same_file(output, input) {
            fail!(
                "{}: the output is the input file {} (the same file); refusing to overwrite it",
                output.display(),
                input.display()
            );
        }
    }
    Ok(())
}

/// Writes `bytes` to `path` atomically ([`kinodyn_codegen::output::write_atomic`]:
/// a temporary file in the same directory renamed over `path`; on failure
/// `path` keeps its old content). A symlink at `path` is followed.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    kinodyn_codegen::output::write_atomic(path, bytes).map_err(|e| {
        CliError::new(format!(
            "{}: cannot write the file: {}",
            path.display(),
            describe(&e)
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn describes_without_the_os_error_number() {
        let e = std::io::Error::from_raw_os_error(28);
        assert_eq!(describe(&e), "No space left on device");
    }

    #[test]
    fn reads_at_most_the_limit() {
        assert_eq!(read_limited(&b"abc"[..], 3).unwrap(), Some(b"abc".to_vec()));
        assert_eq!(read_limited(&b"abcd"[..], 3).unwrap(), None);
        let endless = std::io::repeat(0);
        assert_eq!(read_limited(endless, 1000).unwrap(), None);
    }
}
