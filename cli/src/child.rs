//! Running a child process with a time limit and bounded captured output.
//!
//! stdin is written and stdout/stderr are read in threads, so no pipe can
//! deadlock; the parent polls `try_wait` and kills the child (its whole
//! process group, for cargo and the compilers it starts) at the deadline.

use std::io::{Read, Write};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc;
use std::thread;
use std::time::{Duration, Instant};

/// Bounds of one run.
pub struct Bounds {
    /// Wall-clock limit.
    pub timeout: Duration,
    /// The child is killed when its stdout exceeds this many bytes.
    pub max_stdout: usize,
    /// Bytes kept of stderr: its first `keep_stderr / 4` and last `keep_stderr`.
    pub keep_stderr: usize,
    /// Put the child in a process group of its own and kill the group at the
    /// deadline (Unix).
    pub process_group: bool,
}

/// How a run ended.
pub struct Outcome {
    /// `None` when the child was killed (timeout or stdout over the bound).
    pub status: Option<ExitStatus>,
    /// Whether the deadline was hit.
    pub timed_out: bool,
    /// Whether stdout exceeded [`Bounds::max_stdout`].
    pub stdout_overflow: bool,
    /// Captured stdout (at most `max_stdout` bytes).
    pub stdout: Vec<u8>,
    /// Captured stderr (head and tail, see [`Bounds::keep_stderr`]).
    pub stderr: String,
}

/// Spawns `command` (its stdio is set here) and runs it to its end or its bounds.
/// `Err` is the spawn error.
pub fn run(command: &mut Command, stdin: Vec<u8>, bounds: &Bounds) -> std::io::Result<Outcome> {
    command
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    #[cfg(unix)]
    if bounds.process_group {
        std::os::unix::process::CommandExt::process_group(command, 0);
    }
    let mut child = command.spawn()?;
    let mut pipe_in = child.stdin.take();
    let writer = thread::spawn(move || {
        if let Some(pipe) = pipe_in.as_mut() {
            // The child may exit without reading: ignore a broken pipe.
            let _ = pipe.write_all(&stdin);
        }
        drop(pipe_in);
    });
    let (out_tx, out_rx) = mpsc::channel();
    let mut pipe_out = child.stdout.take();
    let max_stdout = bounds.max_stdout;
    thread::spawn(move || {
        let mut kept = Vec::new();
        let mut overflow = false;
        if let Some(pipe) = pipe_out.as_mut() {
            let mut buf = [0u8; 65536];
            loop {
                match pipe.read(&mut buf) {
                    Ok(0) | Err(_) => break,
                    Ok(n) => {
                        if kept.len() + n > max_stdout {
                            overflow = true;
                            break;
                        }
                        kept.extend_from_slice(&buf[..n]);
                    }
                }
            }
        }
        let _ = out_tx.send((kept, overflow));
    });
    let (err_tx, err_rx) = mpsc::channel();
    let mut pipe_err = child.stderr.take();
    let keep = bounds.keep_stderr;
    thread::spawn(move || {
        let mut head = Vec::new();
        let mut tail = std::collections::VecDeque::new();
        let mut skipped = 0usize;
        if let Some(pipe) = pipe_err.as_mut() {
            let mut buf = [0u8; 65536];
            loop {
                match pipe.read(&mut buf) {
                    Ok(0) | Err(_) => break,
                    Ok(n) => {
                        let mut chunk = &buf[..n];
                        let room = (keep / 4).saturating_sub(head.len());
                        let first = room.min(chunk.len());
                        head.extend_from_slice(&chunk[..first]);
                        chunk = &chunk[first..];
                        tail.extend(chunk.iter().copied());
                        if tail.len() > keep {
                            let excess = tail.len() - keep;
                            tail.drain(..excess);
                            skipped += excess;
                        }
                    }
                }
            }
        }
        let mut text = String::from_utf8_lossy(&head).into_owned();
        if skipped > 0 {
            text.push_str(&format!("\n[... {skipped} bytes of output skipped ...]\n"));
        }
        let tail: Vec<u8> = tail.into_iter().collect();
        text.push_str(&String::from_utf8_lossy(&tail));
        let _ = err_tx.send(text);
    });

    let deadline = Instant::now() + bounds.timeout;
    let mut timed_out = false;
    let mut stdout_result = None;
    let status = loop {
        match child.try_wait() {
            Ok(Some(status)) => break Some(status),
            Ok(None) => {}
            Err(_) => {
                kill(&mut child, bounds.process_group);
                break None;
            }
        }
        if stdout_result.is_none()
            && let Ok(r) = out_rx.try_recv()
        {
            let overflowed = r.1;
            stdout_result = Some(r);
            if overflowed {
                kill(&mut child, bounds.process_group);
                break None;
            }
        }
        if Instant::now() >= deadline {
            timed_out = true;
            kill(&mut child, bounds.process_group);
            break None;
        }
        thread::sleep(Duration::from_millis(10));
    };
    // The pipes close when the child (and, with a group, its children) is
    // gone; a grandchild that keeps them open is not waited for long.
    let grace = Duration::from_secs(5);
    let (stdout, stdout_overflow) = match stdout_result {
        Some(r) => r,
        None => out_rx.recv_timeout(grace).unwrap_or_default(),
    };
    let stderr = err_rx.recv_timeout(grace).unwrap_or_default();
    if status.is_some() {
        let _ = writer.join();
    }
    Ok(Outcome {
        status,
        timed_out,
        stdout_overflow,
        stdout,
        stderr,
    })
}

/// Kills the child (and its process group when it has one) and reaps it.
fn kill(child: &mut Child, group: bool) {
    #[cfg(unix)]
    if group {
        // std has no killpg; kill(1) takes a negative pid as a group.
        let _ = Command::new("kill")
            .arg("-KILL")
            .arg("--")
            .arg(format!("-{}", child.id()))
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status();
    }
    let _ = group;
    let _ = child.kill();
    let _ = child.wait();
}
