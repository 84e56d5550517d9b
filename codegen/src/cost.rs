//! The cost model: what one emitted operation counts, written once.
//!
//! Counted as emitted: a sum of `k` terms costs `k − 1` additions (the
//! constant term one more), each coefficient other than `±1` one
//! multiplication (a coefficient shared by every term is factored out and
//! counted once, see [`common_coefficient`]), a product of `k` factors
//! `k − 1` multiplications (`xⁿ` is `n` factors), a reciprocal one division,
//! `max`/`min` one addition, and `sin`/`cos` of the same angle one `sin_cos`.
//!
//! [`crate::reuse`] weighs its rewrites with these rules, [`crate::lower`]
//! decides the emitted form of a sum with [`common_coefficient`], and
//! [`crate::stats`] sums them over a lowered program.
//!
//! [`LATENCY`] weighs each operation for the critical path
//! (`crate::lower::Program::critical_path`).

use std::fmt;
use std::ops::AddAssign;

/// Operation counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCount {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Divisions.
    pub div: usize,
    /// Square roots.
    pub sqrt: usize,
    /// `sin_cos` evaluations (a lone `sin` or `cos` counts as one too).
    pub sin_cos: usize,
}

impl OpCount {
    /// Total floating-point operations (a `sin_cos` counted as one).
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.sqrt + self.sin_cos
    }
}

impl AddAssign for OpCount {
    fn add_assign(&mut self, o: OpCount) {
        self.add += o.add;
        self.mul += o.mul;
        self.div += o.div;
        self.sqrt += o.sqrt;
        self.sin_cos += o.sin_cos;
    }
}

impl fmt::Display for OpCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} add, {} mul, {} div, {} sqrt, {} sin_cos",
            self.add, self.mul, self.div, self.sqrt, self.sin_cos
        )
    }
}

/// The magnitude factored out of a sum written `m · (±x ± y …)`: when it has
/// more than one term and every coefficient has the same magnitude `m ≠ 1`.
pub fn common_coefficient(coefficients: &[f64]) -> Option<f64> {
    let first = coefficients.first()?.abs();
    (coefficients.len() > 1 && first != 1.0 && coefficients.iter().all(|c| c.abs() == first))
        .then_some(first)
}

/// `constant + Σ cᵢ·xᵢ` over `coefficients` (at least one term).
pub fn sum(coefficients: &[f64], constant: f64) -> OpCount {
    let mul = match common_coefficient(coefficients) {
        Some(_) => 1,
        None => coefficients.iter().filter(|c| c.abs() != 1.0).count(),
    };
    OpCount {
        add: coefficients.len() - 1 + usize::from(constant != 0.0),
        mul,
        ..OpCount::default()
    }
}

/// A product of `factors` factors (a power `xⁿ` is `n` factors; at least one).
pub fn product(factors: usize) -> OpCount {
    OpCount {
        mul: factors - 1,
        ..OpCount::default()
    }
}

/// `1 / x`.
pub const RECIPROCAL: OpCount = OpCount {
    add: 0,
    mul: 0,
    div: 1,
    sqrt: 0,
    sin_cos: 0,
};

/// `x.sqrt()`.
pub const SQRT: OpCount = OpCount {
    add: 0,
    mul: 0,
    div: 0,
    sqrt: 1,
    sin_cos: 0,
};

/// `max(a, b)` or `min(a, b)`.
pub const MAX_MIN: OpCount = OpCount {
    add: 1,
    mul: 0,
    div: 0,
    sqrt: 0,
    sin_cos: 0,
};

/// One call evaluating the sine and cosine of `angles` angles.
pub fn sin_cos(angles: usize) -> OpCount {
    OpCount {
        sin_cos: angles,
        ..OpCount::default()
    }
}

/// Latency, in cycles, of each operation on the critical path: a model, not
/// one CPU's figures (x86 cores since Haswell: 3–5 for add, multiply and
/// FMA, 13–15 for a division, 15–20 for a square root).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Latency {
    /// An addition or subtraction.
    pub add: u32,
    /// A multiplication.
    pub mul: u32,
    /// A fused multiply–add.
    pub fma: u32,
    /// A division (`1 / x`).
    pub div: u32,
    /// A square root.
    pub sqrt: u32,
    /// `max` or `min`.
    pub max_min: u32,
    /// One `sin_cos` call (one to four angles in parallel lanes): the chain
    /// of `kinodyn::math::sin_cos` — 18 dependent adds and multiplies
    /// through the reduction and the longer (cosine) polynomial, 72 — plus
    /// 8 for the lanes' packing, the quadrant select and sign flips.
    pub sin_cos: u32,
}

/// The latencies of the critical path.
pub const LATENCY: Latency = Latency {
    add: 4,
    mul: 4,
    fma: 4,
    div: 14,
    sqrt: 18,
    max_min: 4,
    sin_cos: 80,
};
