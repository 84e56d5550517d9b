//! The demo's wall-clock timer.

use std::time::Instant;

/// Median nanoseconds per call of `f(k)` (`k` counts the calls, for cycling
/// through inputs) over eleven batches of a thousand calls.
pub fn time_ns(mut f: impl FnMut(usize)) -> f64 {
    let batch = 1000;
    let mut runs: Vec<f64> = (0..11)
        .map(|_| {
            let t = Instant::now();
            for k in 0..batch {
                f(k);
            }
            t.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    runs[runs.len() / 2]
}
