//! Reading untrusted input files (bounded, once) and writing output files
//! (atomically, never over an input).

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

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

/// Whether `a` and `b` are the same file (device and inode, links followed).
#[cfg(unix)]
fn same_file(a: &fs::Metadata, b: &fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    a.dev() == b.dev() && a.ino() == b.ino()
}

#[cfg(not(unix))]
fn same_file(_: &fs::Metadata, _: &fs::Metadata) -> bool {
    false
}

/// Refuses an output path that is one of the `inputs` (the same file after
/// following links: the path itself, a symlink to it, a hard link).
pub fn refuse_input_as_output(output: &Path, inputs: &[&Path]) -> Result<()> {
    let Ok(out_meta) = fs::metadata(output) else {
        return Ok(());
    };
    for input in inputs {
        if let Ok(in_meta) = fs::metadata(input)
            && same_file(&out_meta, &in_meta)
        {
            fail!(
                "{}: the output is the input file {} (the same file); refusing to overwrite it",
                output.display(),
                input.display()
            );
        }
    }
    Ok(())
}

/// Writes `bytes` to `path` atomically: into a new temporary file in the same
/// directory, then renamed over `path`. On failure `path` keeps its old
/// content and the temporary file is removed. A symlink at `path` is
/// followed: its target is replaced, the link stays.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let shown = path.display().to_string();
    let fail_with = |e: std::io::Error| {
        CliError::new(format!("{shown}: cannot write the file: {}", describe(&e)))
    };
    let target: PathBuf = match fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => fs::canonicalize(path).map_err(|e| {
            CliError::new(format!(
                "{shown}: cannot write through the symlink: {}",
                describe(&e)
            ))
        })?,
        _ => path.to_path_buf(),
    };
    if target.is_dir() {
        fail!("{shown}: cannot write the file: it is a directory");
    }
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".to_string());
    let old_permissions = fs::metadata(&target).ok().map(|m| m.permissions());
    let mut attempt = 0u32;
    let (tmp, mut file) = loop {
        let tmp = dir.join(format!(
            ".{name}.kinodyn-tmp-{}-{attempt}",
            std::process::id()
        ));
        match fs::File::options().write(true).create_new(true).open(&tmp) {
            Ok(f) => break (tmp, f),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && attempt < 100 => {
                attempt += 1;
            }
            Err(e) => return Err(fail_with(e)),
        }
    };
    let written = file
        .write_all(bytes)
        .and_then(|()| file.sync_all())
        .and_then(|()| match old_permissions {
            Some(p) => file.set_permissions(p),
            None => Ok(()),
        });
    drop(file);
    let result = written.and_then(|()| fs::rename(&tmp, &target));
    if let Err(e) = result {
        let _ = fs::remove_file(&tmp);
        return Err(fail_with(e));
    }
    Ok(())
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
