//! Canonicalising constructors: every node enters the graph simplified.
//!
//! The rules, applied as nodes are built (no rewriting pass afterwards). Each
//! has a unit test of its own in this module's `tests`, named after it.
//!
//! | rule | constructor | example |
//! |---|---|---|
//! | `fold-const` | every constructor | `2 * 3 → 6`, `cos(0) → 1`, `1 / 4 → 0.25`, `max(1, 2) → 2` |
//! | `snap-unit` | [`Graph::unit_constant`], `sin`, `cos` of a constant | `cos(π/2) → 0` (absolute: within 4 ulps of 0 or ±1) |
//! | `add-zero` | [`Graph::linear`] | `x + 0 → x`, `1·x + 0 → x` |
//! | `flatten-sum` | [`Graph::linear`] | `(a + b) + c → a + b + c`, `x − (x − y) → y`, `2·(3·x) → 6·x` (a sum is opened at coefficient ±1, or when it is one scaled term) |
//! | `order` | [`Graph::linear`], [`Graph::mul`], `max`, `min` | `b + a → a + b`, `b * a → a * b`, `max(b, a) → max(a, b)` (operands sorted by id) |
//! | `like-terms` | [`Graph::linear`] | `x + 2x → 3x`, `x − x → 0` |
//! | `snap-cancel` | [`Graph::linear`], [`Graph::mul`] | `0.1x + 0.2x − 0.3x → 0`, `49·(x / 49) → x` (a coefficient within 4 ulps, relative to its contributions, of 0 or ±1 becomes it) |
//! | `sign` | [`Graph::linear`] | `b − a → −(a − b)`: a sum whose first term is negative is stored negated, so `a − b` and `b − a` share one node |
//! | `pythagoras` | [`Graph::linear`] | `a·X·sin²x + a·X·cos²x → a·X` |
//! | `mul-zero` | [`Graph::mul`] | `0 * x → 0` (also for an `x` that is infinite or NaN at run time) |
//! | `mul-one` | [`Graph::mul`] | `1 * x → x` |
//! | `const-factor` | [`Graph::mul`], [`Graph::powi`], [`Graph::recip`] | `2 * (3 * x) → 6·x`, `(−x)·y → −(x·y)`, `(2x)² → 4·x²`, `1/(2x) → 0.5·(1/x)` |
//! | `powers` | [`Graph::mul`], [`Graph::powi`] | `x * x → x²`, `(x·y)·x → x²·y`, `(x²)³ → x⁶`, `x⁰ → 1` |
//! | `recip-power` | [`Graph::recip`], [`Graph::mul`] | `1/x` is `x⁻¹` in a product: `(1/x)·(1/x) → x⁻²`, `1/x² → x⁻²`, `1/(1/x) → x`, `1/(a·b⁻¹) → b·a⁻¹`; `1/(a·b)` is one reciprocal of the product `a·b` |
//! | `cancel-nonzero` | [`Graph::mul`], [`Graph::div`] | `x / x → 1`, `x · x⁻¹ → 1`, `x · x⁻² → x⁻¹`, `(a·b) / (a·b) → 1`, `a²·b / (a·b) → a` |
//! | `min-max-same` | `max`, `min` | `max(x, x) → x` |
//!
//! `cancel-nonzero` assumes the cancelled factor is nonzero, as symbolic
//! algebra does. The result differs from the formula as written only where
//! that factor is zero: there the generated code gives the limit value (`x / x`
//! gives 1, `x · x⁻²` gives `±inf`) where the naive evaluation gives NaN.
//! `mul-zero` likewise gives `0` for `0 · x` at an infinite or NaN `x`.
//!
//! Not rewritten, on purpose:
//!
//! - products of sums are not expanded, `(a + b)·(c + d)` stays one product:
//!   expansion trades a multiplication for many, and a hash-consed DAG already
//!   shares the factors;
//! - a constant factor is not distributed over a sum, `2·(x + y)` stays one
//!   scaled sum (one multiplication, not two);
//! - a reciprocal of a product cancels only whole: `a / (a·b)` stays
//!   `a · (a·b)⁻¹`, not `b⁻¹` (which would cost a second division);
//! - nothing is factored out of a sum: `x·y + x·z` stays two products.

use crate::expr::{Graph, Id, Node, Num, Var};

/// Relative tolerance under which a coefficient is taken as cancelled to zero
/// or snapped to ±1: a few ulps.
const SNAP: f64 = 4.0 * f64::EPSILON;

impl Graph {
    /// The constant `x`.
    pub fn constant(&mut self, x: f64) -> Id {
        self.intern(Node::Const(Num::new(x)))
    }

    /// The constant `x`, snapped to `0` or `±1` when within a few ulps of them.
    ///
    /// For dimensionless numbers of order one (rotation-matrix entries, unit
    /// axes), where `cos(π/2) = 6e-17` is noise and not a value.
    pub fn unit_constant(&mut self, x: f64) -> Id {
        self.constant(snap_unit(x))
    }

    /// The input variable `v`.
    pub fn var(&mut self, v: Var) -> Id {
        self.intern(Node::Var(v))
    }

    /// `a + b`.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        self.linear(0.0, &[(a, 1.0), (b, 1.0)])
    }

    /// `a − b`.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        self.linear(0.0, &[(a, 1.0), (b, -1.0)])
    }

    /// `−a`.
    pub fn neg(&mut self, a: Id) -> Id {
        self.linear(0.0, &[(a, -1.0)])
    }

    /// `c · a`.
    pub fn scale(&mut self, c: f64, a: Id) -> Id {
        self.linear(0.0, &[(a, c)])
    }

    /// `Σ items`.
    pub fn sum(&mut self, items: &[Id]) -> Id {
        let terms: Vec<(Id, f64)> = items.iter().map(|&i| (i, 1.0)).collect();
        self.linear(0.0, &terms)
    }

    /// `Σ aᵢ·bᵢ`: a dot product.
    pub fn dot(&mut self, a: &[Id], b: &[Id]) -> Id {
        let products: Vec<Id> = a.iter().zip(b).map(|(&x, &y)| self.mul(x, y)).collect();
        self.sum(&products)
    }

    /// `constant + Σ coefficient·term`, flattened and canonical.
    ///
    /// A sum whose first term would have a negative coefficient is stored
    /// negated, behind a negation node: `b − a` and `a − b` share one sum.
    pub fn linear(&mut self, constant: f64, terms: &[(Id, f64)]) -> Id {
        let mut flat: Vec<(Id, f64)> = Vec::with_capacity(terms.len() + 4);
        let mut c0 = Acc::new(constant);
        for &(id, c) in terms {
            self.flatten(id, c, &mut c0, &mut flat);
        }
        flat.sort_by_key(|&(id, _)| id);
        let mut merged: Vec<(Id, f64)> = Vec::with_capacity(flat.len());
        let mut i = 0;
        while i < flat.len() {
            let id = flat[i].0;
            let mut acc = Acc::new(0.0);
            while i < flat.len() && flat[i].0 == id {
                acc.add(flat[i].1);
                i += 1;
            }
            let c = acc.value();
            if c != 0.0 {
                merged.push((id, c));
            }
        }
        let mut constant = c0.value();
        self.pythagoras(&mut constant, &mut merged);
        match merged.as_slice() {
            [] => self.constant(constant),
            [(id, c)] if *c == 1.0 && constant == 0.0 => *id,
            [(_, c)] if constant == 0.0 && *c != -1.0 && c.abs() != 1.0 => {
                self.intern_sum(0.0, merged)
            }
            _ if merged[0].1 < 0.0 && !(merged.len() == 1 && constant == 0.0) => {
                let negated = merged.into_iter().map(|(t, c)| (t, -c)).collect();
                let positive = self.intern_sum(-constant, negated);
                self.intern_sum(0.0, vec![(positive, -1.0)])
            }
            _ => self.intern_sum(constant, merged),
        }
    }

    fn intern_sum(&mut self, constant: f64, terms: Vec<(Id, f64)>) -> Id {
        if let ([(id, 1.0)], 0.0) = (terms.as_slice(), constant) {
            return *id;
        }
        self.intern(Node::Sum {
            constant: Num::new(constant),
            terms: terms.into_iter().map(|(t, c)| (t, Num::new(c))).collect(),
        })
    }

    /// Pushes `c·id` onto a flat term list, opening sums that cost nothing to
    /// open: at coefficient ±1, or a single scaled term. `c·(a + b)` with
    /// another `c` stays one product.
    fn flatten(&self, id: Id, c: f64, c0: &mut Acc, flat: &mut Vec<(Id, f64)>) {
        if c == 0.0 {
            return;
        }
        match self.node(id) {
            Node::Const(k) => c0.add(c * k.get()),
            Node::Sum { constant, terms }
                if c.abs() == 1.0 || (terms.len() == 1 && constant.get() == 0.0) =>
            {
                c0.add(c * constant.get());
                for &(t, k) in terms.iter() {
                    self.flatten(t, c * k.get(), c0, flat);
                }
            }
            _ => flat.push((id, c)),
        }
    }

    /// `a · b`.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        let (ca, fa) = self.monomial(a);
        let (cb, fb) = self.monomial(b);
        let c = snap_unit_relative(ca * cb);
        if c == 0.0 {
            return self.constant(0.0);
        }
        let mut factors = merge_factors(&fa, &fb, 1);
        self.cancel_products(&mut factors);
        self.build_monomial(c, factors)
    }

    /// `Π items`.
    pub fn product(&mut self, items: &[Id]) -> Id {
        let one = self.constant(1.0);
        items.iter().fold(one, |acc, &x| self.mul(acc, x))
    }

    /// `a / b` (no check for zero: a zero `b` gives an infinity or NaN at run
    /// time, except where `cancel-nonzero` removed it: `x / x` is 1).
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        let inv = self.recip(b);
        self.mul(a, inv)
    }

    /// `aᵉ` for an integer `e`.
    pub fn powi(&mut self, a: Id, e: i32) -> Id {
        if e < 0 {
            let p = self.powi(a, -e);
            return self.recip(p);
        }
        if e == 0 {
            return self.constant(1.0);
        }
        let (c, f) = self.monomial(a);
        let factors: Vec<(Id, i32)> = f.iter().map(|&(x, k)| (x, k * e)).collect();
        self.build_monomial(c.powi(e), factors)
    }

    /// `1 / a`. A reciprocal is its own node, one division, shared by every
    /// product that uses it: `x / d` and `y / d` cost one division and two
    /// multiplications.
    ///
    /// In a monomial the reciprocal `1/x` is the power `x⁻¹` (rule
    /// `recip-power`), so it cancels against `x` (`cancel-nonzero`). The
    /// reciprocal of a power product `1/(a·b)` is one reciprocal of the
    /// product node (one division, not two); of a single power `1/x²` it is
    /// `(1/x)²`; of a reciprocal, `1/(1/x) = x`.
    pub fn recip(&mut self, a: Id) -> Id {
        if let Some(x) = self.as_const(a) {
            return self.constant(1.0 / x);
        }
        let (c, f) = self.monomial(a);
        let (numerator, denominator): (Vec<_>, Vec<_>) = f.into_iter().partition(|&(_, e)| e > 0);
        let mut inverted: Vec<(Id, i32)> = denominator.into_iter().map(|(x, e)| (x, -e)).collect();
        match numerator.as_slice() {
            [] => {}
            [(x, e)] => inverted.push((*x, -e)),
            _ => {
                let core = self.intern(Node::Prod(numerator.into_boxed_slice()));
                inverted.push((core, -1));
            }
        }
        inverted.sort_by_key(|&(x, _)| x);
        self.build_monomial(1.0 / c, inverted)
    }

    /// `sin(a)`.
    pub fn sin(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(x) => self.constant(snap_unit(x.sin())),
            None => self.intern(Node::Sin(a)),
        }
    }

    /// `cos(a)`.
    pub fn cos(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(x) => self.constant(snap_unit(x.cos())),
            None => self.intern(Node::Cos(a)),
        }
    }

    /// `sqrt(a)`.
    pub fn sqrt(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(x) => self.constant(x.sqrt()),
            None => self.intern(Node::Sqrt(a)),
        }
    }

    /// `max(a, b)`; NaN-ignoring like `f64::max`.
    pub fn max(&mut self, a: Id, b: Id) -> Id {
        match (self.as_const(a), self.as_const(b)) {
            (Some(x), Some(y)) => self.constant(x.max(y)),
            _ if a == b => a,
            _ => {
                let (a, b) = (a.min(b), a.max(b));
                self.intern(Node::Max(a, b))
            }
        }
    }

    /// `min(a, b)`; NaN-ignoring like `f64::min`.
    pub fn min(&mut self, a: Id, b: Id) -> Id {
        match (self.as_const(a), self.as_const(b)) {
            (Some(x), Some(y)) => self.constant(x.min(y)),
            _ if a == b => a,
            _ => {
                let (a, b) = (a.min(b), a.max(b));
                self.intern(Node::Min(a, b))
            }
        }
    }

    /// Splits `id` into `coefficient · Π factorᵉ`, factors sorted by id,
    /// exponents signed: a reciprocal node `1/x` is the factor `x⁻¹`
    /// (`recip-power`).
    fn monomial(&self, id: Id) -> (f64, Vec<(Id, i32)>) {
        match self.node(id) {
            Node::Const(c) => (c.get(), Vec::new()),
            Node::Sum { constant, terms } if constant.get() == 0.0 && terms.len() == 1 => {
                let (t, c) = terms[0];
                let (_, f) = self.monomial(t);
                (c.get(), f)
            }
            Node::Prod(f) => (1.0, self.signed_factors(f)),
            _ => (1.0, vec![(id, 1)]),
        }
    }

    /// A stored product's factors with each reciprocal `(1/x)ᵉ` read as `x⁻ᵉ`.
    fn signed_factors(&self, f: &[(Id, i32)]) -> Vec<(Id, i32)> {
        let mut out: Vec<(Id, i32)> = f
            .iter()
            .map(|&(x, e)| match self.node(x) {
                Node::Prod(r) if e > 0 && r[0].1 < 0 => (r[0].0, -e),
                _ => (x, e),
            })
            .collect();
        out.sort_by_key(|&(x, _)| x);
        out
    }

    /// `c · Π factorᵉ` from signed exponents: `x⁻ᵉ` is stored as `(1/x)ᵉ`.
    fn build_monomial(&mut self, c: f64, factors: Vec<(Id, i32)>) -> Id {
        match self.monomial_core(factors) {
            None => self.constant(c),
            Some(core) => self.scale(c, core),
        }
    }

    /// The product node of signed factors (`None` for the empty product).
    fn monomial_core(&mut self, factors: Vec<(Id, i32)>) -> Option<Id> {
        let mut stored: Vec<(Id, i32)> = factors
            .into_iter()
            .map(|(x, e)| {
                if e < 0 {
                    (self.intern(Node::Prod(Box::new([(x, -1)]))), -e)
                } else {
                    (x, e)
                }
            })
            .collect();
        stored.sort_by_key(|&(x, _)| x);
        match stored.as_slice() {
            [] => None,
            [(x, 1)] => Some(*x),
            _ => Some(self.intern(Node::Prod(stored.into_boxed_slice()))),
        }
    }

    /// `cancel-nonzero` for reciprocals of products: a factor `(a·b)⁻ᵏ` next to
    /// `a` and `b` (each at least to its power in `a·b`) cancels one power of
    /// `a·b` at a time: `a²·b·(a·b)⁻¹ → a`.
    fn cancel_products(&self, factors: &mut Vec<(Id, i32)>) {
        let mut k = 0;
        while k < factors.len() {
            let (d, e) = factors[k];
            let inner = match self.node(d) {
                Node::Prod(inner) if e < 0 && inner[0].1 > 0 => inner.clone(),
                _ => {
                    k += 1;
                    continue;
                }
            };
            let covered = |fs: &[(Id, i32)]| {
                inner.iter().all(|&(x, n)| {
                    fs.binary_search_by_key(&x, |&(y, _)| y)
                        .is_ok_and(|j| fs[j].1 >= n)
                })
            };
            if !covered(factors) {
                k += 1;
                continue;
            }
            for &(x, n) in inner.iter() {
                if let Ok(j) = factors.binary_search_by_key(&x, |&(y, _)| y) {
                    factors[j].1 -= n;
                }
            }
            if let Ok(j) = factors.binary_search_by_key(&d, |&(y, _)| y) {
                factors[j].1 += 1;
            }
            factors.retain(|&(_, n)| n != 0);
            k = 0;
        }
    }

    /// Replaces `a·X·sin²(x) + a·X·cos²(x)` by `a·X` inside a merged term list.
    fn pythagoras(&mut self, constant: &mut f64, terms: &mut Vec<(Id, f64)>) {
        'search: loop {
            for i in 0..terms.len() {
                let (ti, ci) = terms[i];
                let Some(split) = self.strip_square(ti, true) else {
                    continue;
                };
                let Some(j) = terms.iter().position(|&(tj, cj)| {
                    cj == ci && self.strip_square(tj, false) == Some(split.clone())
                }) else {
                    continue;
                };
                terms.remove(i.max(j));
                terms.remove(i.min(j));
                let (rest, _) = split;
                let Some(core) = self.monomial_core(rest) else {
                    *constant += ci;
                    continue 'search;
                };
                match terms.binary_search_by_key(&core, |&(t, _)| t) {
                    Ok(k) => {
                        terms[k].1 += ci;
                        if terms[k].1.abs() <= SNAP * ci.abs() {
                            terms.remove(k);
                        }
                    }
                    Err(k) => terms.insert(k, (core, ci)),
                }
                continue 'search;
            }
            return;
        }
    }

    /// For a term `X·sin²(x)` (or `X·cos²(x)` when `sine` is false) returns `(X's factors, x)`.
    fn strip_square(&self, id: Id, sine: bool) -> Option<(Vec<(Id, i32)>, Id)> {
        let (_, factors) = self.monomial(id);
        for (k, &(f, e)) in factors.iter().enumerate() {
            let arg = match (self.node(f), sine) {
                (Node::Sin(x), true) | (Node::Cos(x), false) => *x,
                _ => continue,
            };
            if e < 2 {
                continue;
            }
            let mut rest = factors.clone();
            if e == 2 {
                rest.remove(k);
            } else {
                rest[k].1 -= 2;
            }
            return Some((rest, arg));
        }
        None
    }
}

/// Sorted merge of two factor lists, exponents of `b` multiplied by `sign`.
fn merge_factors(a: &[(Id, i32)], b: &[(Id, i32)], sign: i32) -> Vec<(Id, i32)> {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() || j < b.len() {
        let next = match (a.get(i), b.get(j)) {
            (Some(&(x, e)), Some(&(y, _))) if x < y => {
                i += 1;
                (x, e)
            }
            (Some(&(x, _)), Some(&(y, f))) if y < x => {
                j += 1;
                (y, f * sign)
            }
            (Some(&(x, e)), Some(&(_, f))) => {
                i += 1;
                j += 1;
                (x, e + f * sign)
            }
            (Some(&(x, e)), None) => {
                i += 1;
                (x, e)
            }
            (None, Some(&(y, f))) => {
                j += 1;
                (y, f * sign)
            }
            (None, None) => unreachable!(),
        };
        if next.1 != 0 {
            out.push(next);
        }
    }
    out
}

/// A sum of floating-point contributions that remembers the largest one, so
/// that a cancellation down to rounding noise is recognised as zero.
struct Acc {
    sum: f64,
    scale: f64,
}

impl Acc {
    fn new(x: f64) -> Acc {
        Acc {
            sum: x,
            scale: x.abs(),
        }
    }

    fn add(&mut self, x: f64) {
        self.sum += x;
        self.scale = self.scale.max(x.abs());
    }

    fn value(&self) -> f64 {
        if self.sum.abs() <= SNAP * self.scale {
            0.0
        } else {
            snap_unit_relative(self.sum)
        }
    }
}

/// `x` snapped to `0`, `1` or `−1` when within a few ulps of them (absolute).
pub fn snap_unit(x: f64) -> f64 {
    if x.abs() <= SNAP {
        0.0
    } else {
        snap_unit_relative(x)
    }
}

/// `x` snapped to `±1` when within a few ulps of it.
fn snap_unit_relative(x: f64) -> f64 {
    if (x - 1.0).abs() <= SNAP {
        1.0
    } else if (x + 1.0).abs() <= SNAP {
        -1.0
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    //! One before/after case per rule of the module doc's table (built with the
    //! constructors, compared as `Id`s with the result built directly), each
    //! also checked with the interpreter against the naive formula on random
    //! inputs; then what is deliberately not rewritten.

    use super::*;

    /// A rule applied: `before` built with the constructors is the node
    /// `after` (built directly, or with constructors already tested), and its
    /// value is the naive formula's.
    struct Case {
        rule: &'static str,
        before: fn(&mut Graph, &[Id]) -> Id,
        after: fn(&mut Graph, &[Id]) -> Id,
        naive: fn(&[f64]) -> f64,
    }

    fn prod(g: &mut Graph, factors: &[(Id, i32)]) -> Id {
        g.intern(Node::Prod(factors.to_vec().into_boxed_slice()))
    }

    fn sum(g: &mut Graph, constant: f64, terms: &[(Id, f64)]) -> Id {
        g.intern(Node::Sum {
            constant: Num::new(constant),
            terms: terms.iter().map(|&(t, c)| (t, Num::new(c))).collect(),
        })
    }

    fn k(g: &mut Graph, x: f64) -> Id {
        g.constant(x)
    }

    fn cases() -> Vec<Case> {
        vec![
            Case {
                rule: "fold-const",
                before: |g, _| {
                    let (a, b) = (k(g, 2.0), k(g, 3.0));
                    g.mul(a, b)
                },
                after: |g, _| k(g, 6.0),
                naive: |_| 6.0,
            },
            Case {
                rule: "fold-const",
                before: |g, _| {
                    let (a, b) = (k(g, 0.0), k(g, 4.0));
                    let c = g.cos(a);
                    let r = g.recip(b);
                    let s = g.add(c, r);
                    let m = g.max(s, b);
                    g.sqrt(m)
                },
                after: |g, _| k(g, 2.0),
                naive: |_| f64::max(0.0f64.cos() + 1.0 / 4.0, 4.0).sqrt(),
            },
            Case {
                rule: "snap-unit",
                before: |g, _| {
                    let h = k(g, std::f64::consts::FRAC_PI_2);
                    let c = g.cos(h);
                    let s = g.sin(h);
                    let u = g.unit_constant(1.0 - 2.0 * f64::EPSILON);
                    let cs = g.add(c, s);
                    g.add(cs, u)
                },
                after: |g, _| k(g, 2.0),
                naive: |_| {
                    std::f64::consts::FRAC_PI_2.cos() + std::f64::consts::FRAC_PI_2.sin() + 1.0
                },
            },
            Case {
                rule: "add-zero",
                before: |g, v| {
                    let z = k(g, 0.0);
                    let a = g.add(v[0], z);
                    g.linear(0.0, &[(a, 1.0)])
                },
                after: |_, v| v[0],
                naive: |x| x[0] + 0.0,
            },
            Case {
                rule: "flatten-sum",
                before: |g, v| {
                    let ab = g.add(v[0], v[1]);
                    g.add(ab, v[2])
                },
                after: |g, v| sum(g, 0.0, &[(v[0], 1.0), (v[1], 1.0), (v[2], 1.0)]),
                naive: |x| (x[0] + x[1]) + x[2],
            },
            Case {
                rule: "flatten-sum",
                before: |g, v| {
                    let d = g.sub(v[0], v[1]);
                    g.sub(v[0], d)
                },
                after: |_, v| v[1],
                naive: |x| x[0] - (x[0] - x[1]),
            },
            Case {
                rule: "flatten-sum",
                before: |g, v| {
                    let t = g.scale(3.0, v[0]);
                    g.scale(2.0, t)
                },
                after: |g, v| sum(g, 0.0, &[(v[0], 6.0)]),
                naive: |x| 2.0 * (3.0 * x[0]),
            },
            Case {
                rule: "order",
                before: |g, v| {
                    let s = g.add(v[1], v[0]);
                    let p = g.mul(v[1], v[0]);
                    g.max(p, s)
                },
                after: |g, v| {
                    let s = sum(g, 0.0, &[(v[0], 1.0), (v[1], 1.0)]);
                    let p = prod(g, &[(v[0], 1), (v[1], 1)]);
                    g.intern(Node::Max(s.min(p), s.max(p)))
                },
                naive: |x| f64::max(x[1] * x[0], x[1] + x[0]),
            },
            Case {
                rule: "like-terms",
                before: |g, v| {
                    let t = g.scale(2.0, v[0]);
                    let s = g.add(v[0], t);
                    let d = g.sub(v[1], v[1]);
                    g.add(s, d)
                },
                after: |g, v| sum(g, 0.0, &[(v[0], 3.0)]),
                naive: |x| {
                    let (y, z) = (x[1], x[1]);
                    x[0] + 2.0 * x[0] + (y - z)
                },
            },
            Case {
                rule: "snap-cancel",
                before: |g, v| {
                    let z = g.linear(0.0, &[(v[0], 0.1), (v[0], 0.2), (v[0], -0.3)]);
                    g.add(z, v[1])
                },
                after: |_, v| v[1],
                naive: |x| 0.1 * x[0] + 0.2 * x[0] - 0.3 * x[0] + x[1],
            },
            Case {
                rule: "snap-cancel",
                before: |g, v| {
                    let c = k(g, 49.0);
                    let d = g.div(v[0], c);
                    g.mul(c, d)
                },
                after: |_, v| v[0],
                naive: |x| 49.0 * (x[0] / 49.0),
            },
            Case {
                rule: "sign",
                before: |g, v| g.sub(v[1], v[0]),
                after: |g, v| {
                    let pos = sum(g, 0.0, &[(v[0], 1.0), (v[1], -1.0)]);
                    sum(g, 0.0, &[(pos, -1.0)])
                },
                naive: |x| x[1] - x[0],
            },
            Case {
                rule: "pythagoras",
                before: |g, v| {
                    let (s, c) = (g.sin(v[0]), g.cos(v[0]));
                    let (s2, c2) = (g.mul(s, s), g.mul(c, c));
                    let (ys2, yc2) = (g.mul(v[1], s2), g.mul(v[1], c2));
                    g.linear(0.0, &[(ys2, 2.5), (yc2, 2.5), (v[2], 1.0)])
                },
                after: |g, v| sum(g, 0.0, &[(v[1], 2.5), (v[2], 1.0)]),
                naive: |x| 2.5 * x[1] * x[0].sin().powi(2) + 2.5 * x[1] * x[0].cos().powi(2) + x[2],
            },
            Case {
                rule: "pythagoras",
                before: |g, v| {
                    let (s, c) = (g.sin(v[0]), g.cos(v[0]));
                    let (s2, c2) = (g.mul(s, s), g.mul(c, c));
                    g.add(s2, c2)
                },
                after: |g, _| k(g, 1.0),
                naive: |x| x[0].sin().powi(2) + x[0].cos().powi(2),
            },
            Case {
                rule: "mul-zero",
                before: |g, v| {
                    let z = k(g, 0.0);
                    let p = g.mul(v[0], v[1]);
                    g.mul(z, p)
                },
                after: |g, _| k(g, 0.0),
                naive: |x| 0.0 * (x[0] * x[1]),
            },
            Case {
                rule: "mul-one",
                before: |g, v| {
                    let one = k(g, 1.0);
                    let p = g.mul(one, v[0]);
                    g.product(&[p])
                },
                after: |_, v| v[0],
                naive: |x| 1.0 * x[0],
            },
            Case {
                rule: "const-factor",
                before: |g, v| {
                    let two = k(g, 2.0);
                    let t = g.scale(3.0, v[0]);
                    g.mul(two, t)
                },
                after: |g, v| sum(g, 0.0, &[(v[0], 6.0)]),
                naive: |x| 2.0 * (3.0 * x[0]),
            },
            Case {
                rule: "const-factor",
                before: |g, v| {
                    let n = g.neg(v[0]);
                    g.mul(n, v[1])
                },
                after: |g, v| {
                    let p = prod(g, &[(v[0], 1), (v[1], 1)]);
                    sum(g, 0.0, &[(p, -1.0)])
                },
                naive: |x| (-x[0]) * x[1],
            },
            Case {
                rule: "const-factor",
                before: |g, v| {
                    let t = g.scale(2.0, v[0]);
                    g.powi(t, 2)
                },
                after: |g, v| {
                    let p = prod(g, &[(v[0], 2)]);
                    sum(g, 0.0, &[(p, 4.0)])
                },
                naive: |x| (2.0 * x[0]).powi(2),
            },
            Case {
                rule: "const-factor",
                before: |g, v| {
                    let t = g.scale(2.0, v[0]);
                    g.recip(t)
                },
                after: |g, v| {
                    let r = prod(g, &[(v[0], -1)]);
                    sum(g, 0.0, &[(r, 0.5)])
                },
                naive: |x| 1.0 / (2.0 * x[0]),
            },
            Case {
                rule: "powers",
                before: |g, v| {
                    let xy = g.mul(v[0], v[1]);
                    g.mul(xy, v[0])
                },
                after: |g, v| prod(g, &[(v[0], 2), (v[1], 1)]),
                naive: |x| (x[0] * x[1]) * x[0],
            },
            Case {
                rule: "powers",
                before: |g, v| {
                    let p = g.powi(v[0], 2);
                    g.powi(p, 3)
                },
                after: |g, v| prod(g, &[(v[0], 6)]),
                naive: |x| x[0].powi(2).powi(3),
            },
            Case {
                rule: "powers",
                before: |g, v| {
                    let p = g.powi(v[0], 0);
                    let q = g.powi(v[1], 1);
                    g.mul(p, q)
                },
                after: |_, v| v[1],
                naive: |x| x[0].powi(0) * x[1],
            },
            Case {
                rule: "recip-power",
                before: |g, v| {
                    let r = g.recip(v[0]);
                    g.mul(r, r)
                },
                after: |g, v| {
                    let r = prod(g, &[(v[0], -1)]);
                    prod(g, &[(r, 2)])
                },
                naive: |x| (1.0 / x[0]) * (1.0 / x[0]),
            },
            Case {
                rule: "recip-power",
                before: |g, v| {
                    let p = g.mul(v[0], v[0]);
                    g.recip(p)
                },
                after: |g, v| g.powi(v[0], -2),
                naive: |x| 1.0 / (x[0] * x[0]),
            },
            Case {
                rule: "recip-power",
                before: |g, v| {
                    let r = g.recip(v[0]);
                    g.recip(r)
                },
                after: |_, v| v[0],
                naive: |x| 1.0 / (1.0 / x[0]),
            },
            Case {
                rule: "recip-power",
                before: |g, v| {
                    let q = g.div(v[0], v[1]);
                    g.recip(q)
                },
                after: |g, v| {
                    let r = prod(g, &[(v[0], -1)]);
                    prod(g, &[(v[1], 1), (r, 1)])
                },
                naive: |x| 1.0 / (x[0] / x[1]),
            },
            Case {
                rule: "recip-power",
                before: |g, v| {
                    let ab = g.mul(v[0], v[1]);
                    g.recip(ab)
                },
                after: |g, v| {
                    let ab = prod(g, &[(v[0], 1), (v[1], 1)]);
                    prod(g, &[(ab, -1)])
                },
                naive: |x| 1.0 / (x[0] * x[1]),
            },
            Case {
                rule: "cancel-nonzero",
                before: |g, v| g.div(v[0], v[0]),
                after: |g, _| k(g, 1.0),
                naive: |x| {
                    let (n, d) = (x[0], x[0]);
                    n / d
                },
            },
            Case {
                rule: "cancel-nonzero",
                before: |g, v| {
                    let r = g.recip(v[0]);
                    let a = g.mul(v[0], r);
                    g.mul(a, v[1])
                },
                after: |_, v| v[1],
                naive: |x| x[0] * (1.0 / x[0]) * x[1],
            },
            Case {
                rule: "cancel-nonzero",
                before: |g, v| {
                    let r = g.powi(v[0], -2);
                    g.mul(v[0], r)
                },
                after: |g, v| prod(g, &[(v[0], -1)]),
                naive: |x| x[0] * x[0].powi(-2),
            },
            Case {
                rule: "cancel-nonzero",
                before: |g, v| {
                    let t = g.scale(3.0, v[0]);
                    let p = g.mul(t, v[1]);
                    g.div(p, v[0])
                },
                after: |g, v| sum(g, 0.0, &[(v[1], 3.0)]),
                naive: |x| 3.0 * x[0] * x[1] / x[0],
            },
            Case {
                rule: "cancel-nonzero",
                before: |g, v| {
                    let ab = g.mul(v[0], v[1]);
                    let a2b = g.mul(ab, v[0]);
                    g.div(a2b, ab)
                },
                after: |_, v| v[0],
                naive: |x| (x[0] * x[0] * x[1]) / (x[0] * x[1]),
            },
            Case {
                // The double pendulum's forward dynamics once had
                // `t16 = 1.0 / t2; t17 = t2 * t3 * t3 * t16 * t16`.
                rule: "cancel-nonzero",
                before: |g, v| {
                    let one = k(g, 1.0);
                    let d = g.add(v[0], one);
                    let n = g.sub(v[1], one);
                    let r = g.recip(d);
                    g.product(&[d, n, n, r, r])
                },
                after: |g, v| {
                    let one = k(g, 1.0);
                    let d = g.add(v[0], one);
                    let n = g.sub(v[1], one);
                    let r = prod(g, &[(d, -1)]);
                    prod(g, &[(n, 2), (r, 1)])
                },
                naive: |x| {
                    let (d, n) = (x[0] + 1.0, x[1] - 1.0);
                    d * n * n * (1.0 / d) * (1.0 / d)
                },
            },
            Case {
                rule: "min-max-same",
                before: |g, v| {
                    let s = g.add(v[0], v[1]);
                    let m = g.max(s, s);
                    g.min(m, s)
                },
                after: |g, v| g.add(v[0], v[1]),
                naive: |x| f64::min(f64::max(x[0] + x[1], x[0] + x[1]), x[0] + x[1]),
            },
        ]
    }

    fn vars(g: &mut Graph) -> Vec<Id> {
        (0..4).map(|i| g.var(Var::Q(i))).collect()
    }

    /// Deterministic inputs in `[-3, 3]` (xorshift).
    fn random_inputs(seed: u64, n: usize) -> Vec<Vec<f64>> {
        let mut s = seed | 1;
        (0..n)
            .map(|_| {
                (0..4)
                    .map(|_| {
                        s ^= s << 13;
                        s ^= s >> 7;
                        s ^= s << 17;
                        (s >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
                    })
                    .collect()
            })
            .collect()
    }

    fn value(g: &Graph, id: Id, x: &[f64]) -> f64 {
        g.eval(&[id], &|v| match v {
            Var::Q(i) => x[usize::from(i)],
            _ => unreachable!(),
        })[0]
    }

    fn check(rule: &str) {
        let cases: Vec<Case> = cases().into_iter().filter(|c| c.rule == rule).collect();
        assert!(!cases.is_empty(), "no case for rule `{rule}`");
        for (n, case) in cases.iter().enumerate() {
            let mut g = Graph::new();
            let v = vars(&mut g);
            let before = (case.before)(&mut g, &v);
            let after = (case.after)(&mut g, &v);
            assert_eq!(
                before,
                after,
                "rule `{rule}` case {n}: built {:?}, expected {:?}",
                g.node(before),
                g.node(after)
            );
            for x in random_inputs(0x9e37_79b9 + n as u64, 64) {
                let (got, want) = (value(&g, before, &x), (case.naive)(&x));
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "rule `{rule}` case {n} at {x:?}: {got} vs naive {want}"
                );
            }
        }
    }

    /// The rule names of the module doc's table.
    fn table_rules() -> Vec<String> {
        include_str!("simplify.rs")
            .lines()
            .take_while(|l| l.starts_with("//!"))
            .filter_map(|l| l.strip_prefix("//! | `"))
            .filter_map(|l| l.split('`').next())
            .map(str::to_owned)
            .collect()
    }

    #[test]
    fn every_rule_of_the_table_has_a_case_and_no_case_is_unlisted() {
        let table = table_rules();
        assert!(table.len() >= 15, "{table:?}");
        for rule in &table {
            assert!(
                cases().iter().any(|c| c.rule == rule),
                "no case for `{rule}`"
            );
        }
        for case in cases() {
            assert!(
                table.iter().any(|r| r == case.rule),
                "`{}` not in the table",
                case.rule
            );
        }
    }

    #[test]
    fn fold_const() {
        check("fold-const");
    }

    #[test]
    fn snap_unit() {
        check("snap-unit");
        // A plain constant is kept as given.
        let mut g = Graph::new();
        let tiny = g.constant(6e-17);
        assert_eq!(g.as_const(tiny), Some(6e-17));
    }

    #[test]
    fn add_zero() {
        check("add-zero");
    }

    #[test]
    fn flatten_sum() {
        check("flatten-sum");
    }

    #[test]
    fn order() {
        check("order");
    }

    #[test]
    fn like_terms() {
        check("like-terms");
    }

    #[test]
    fn snap_cancel() {
        check("snap-cancel");
    }

    #[test]
    fn sign() {
        check("sign");
        let mut g = Graph::new();
        let v = vars(&mut g);
        let ab = g.sub(v[0], v[1]);
        let ba = g.sub(v[1], v[0]);
        assert_eq!(g.neg(ab), ba);
        assert_eq!(g.neg(ba), ab);
    }

    #[test]
    fn pythagoras() {
        check("pythagoras");
    }

    #[test]
    fn mul_zero() {
        check("mul-zero");
    }

    #[test]
    fn mul_one() {
        check("mul-one");
    }

    #[test]
    fn const_factor() {
        check("const-factor");
    }

    #[test]
    fn powers() {
        check("powers");
    }

    #[test]
    fn recip_power() {
        check("recip-power");
        // One reciprocal node per denominator, shared.
        let mut g = Graph::new();
        let v = vars(&mut g);
        let a = g.div(v[0], v[2]);
        let b = g.div(v[1], v[2]);
        let r = g.recip(v[2]);
        assert_eq!(a, prod(&mut g, &[(v[0], 1), (r, 1)]));
        assert_eq!(b, prod(&mut g, &[(v[1], 1), (r, 1)]));
    }

    #[test]
    fn cancel_nonzero() {
        check("cancel-nonzero");
    }

    /// The documented price of `cancel-nonzero`: at `x = 0` the generated
    /// code gives the limit 1 where `x / x` is NaN.
    #[test]
    fn cancel_nonzero_at_zero_gives_one() {
        let mut g = Graph::new();
        let v = vars(&mut g);
        let q = g.div(v[0], v[0]);
        let r = g.recip(v[0]);
        assert_eq!(value(&g, q, &[0.0; 4]), 1.0);
        assert!(value(&g, r, &[0.0; 4]).is_infinite());
    }

    #[test]
    fn min_max_same() {
        check("min-max-same");
    }

    #[test]
    fn products_of_sums_are_not_expanded() {
        let mut g = Graph::new();
        let v = vars(&mut g);
        let ab = g.add(v[0], v[1]);
        let cd = g.add(v[2], v[3]);
        let p = g.mul(ab, cd);
        assert_eq!(*g.node(p), Node::Prod(Box::new([(ab, 1), (cd, 1)])));
        let sq = g.mul(ab, ab);
        assert_eq!(*g.node(sq), Node::Prod(Box::new([(ab, 2)])));
    }

    #[test]
    fn constants_are_not_distributed_over_sums() {
        let mut g = Graph::new();
        let v = vars(&mut g);
        let ab = g.add(v[0], v[1]);
        let two = g.constant(2.0);
        let p = g.mul(two, ab);
        assert_eq!(p, sum(&mut g, 0.0, &[(ab, 2.0)]));
        let q = g.linear(0.0, &[(ab, 2.0), (v[2], 1.0)]);
        assert_eq!(q, sum(&mut g, 0.0, &[(v[2], 1.0), (ab, 2.0)]));
    }

    #[test]
    fn common_factors_are_not_pulled_out_of_sums() {
        let mut g = Graph::new();
        let v = vars(&mut g);
        let xy = g.mul(v[0], v[1]);
        let xz = g.mul(v[0], v[2]);
        let s = g.add(xy, xz);
        assert_eq!(s, sum(&mut g, 0.0, &[(xy, 1.0), (xz, 1.0)]));
    }

    #[test]
    fn partial_quotients_of_products_are_not_cancelled() {
        let mut g = Graph::new();
        let v = vars(&mut g);
        let ab = g.mul(v[0], v[1]);
        let q = g.div(v[0], ab);
        let r = prod(&mut g, &[(ab, -1)]);
        assert_eq!(q, prod(&mut g, &[(v[0], 1), (r, 1)]));
        assert_ne!(q, g.recip(v[1]));
    }

    #[test]
    fn pythagoras_needs_one_argument_and_one_coefficient() {
        let mut g = Graph::new();
        let v = vars(&mut g);
        let (s, c) = (g.sin(v[0]), g.cos(v[1]));
        let (s2, c2) = (g.mul(s, s), g.mul(c, c));
        let e = g.add(s2, c2);
        assert_eq!(e, sum(&mut g, 0.0, &[(s2, 1.0), (c2, 1.0)]));
        let c0 = g.cos(v[0]);
        let c02 = g.mul(c0, c0);
        let f = g.linear(0.0, &[(s2, 1.0), (c02, 2.0)]);
        assert_eq!(f, sum(&mut g, 0.0, &[(s2, 1.0), (c02, 2.0)]));
    }

    /// A formula kept as written, for naive evaluation.
    enum Naive {
        Var(usize),
        Add(usize, usize),
        Sub(usize, usize),
        Mul(usize, usize),
        Div(usize, usize),
        Scale(usize),
        Recip(usize),
        Sin(usize),
        Cos(usize),
    }

    /// Random expressions through the constructors evaluate like the same
    /// formulas computed naively (values of every intermediate compared).
    #[test]
    fn random_expressions_match_naive_evaluation() {
        for seed in 1..60u64 {
            let mut g = Graph::new();
            let v = vars(&mut g);
            let mut ids: Vec<Id> = v.clone();
            let mut naive: Vec<Naive> = (0..4).map(Naive::Var).collect();
            let mut s = seed.wrapping_mul(0x2545_f491_4f6c_dd1d) | 1;
            let mut next = |n: usize| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                (s % n as u64) as usize
            };
            for _ in 0..40 {
                let (i, j) = (next(ids.len()), next(ids.len()));
                let (a, b) = (ids[i], ids[j]);
                let (id, f) = match next(9) {
                    0 => (g.add(a, b), Naive::Add(i, j)),
                    1 => (g.sub(a, b), Naive::Sub(i, j)),
                    2 | 3 => (g.mul(a, b), Naive::Mul(i, j)),
                    4 => (g.div(a, b), Naive::Div(i, j)),
                    5 => (g.scale(1.5, a), Naive::Scale(i)),
                    6 => (g.recip(a), Naive::Recip(i)),
                    7 => (g.sin(a), Naive::Sin(i)),
                    _ => (g.cos(a), Naive::Cos(i)),
                };
                ids.push(id);
                naive.push(f);
            }
            for x in random_inputs(seed, 8) {
                let mut want: Vec<f64> = Vec::new();
                for f in &naive {
                    let w = match *f {
                        Naive::Var(i) => x[i],
                        Naive::Add(i, j) => want[i] + want[j],
                        Naive::Sub(i, j) => want[i] - want[j],
                        Naive::Mul(i, j) => want[i] * want[j],
                        Naive::Div(i, j) => want[i] / want[j],
                        Naive::Scale(i) => 1.5 * want[i],
                        Naive::Recip(i) => 1.0 / want[i],
                        Naive::Sin(i) => want[i].sin(),
                        Naive::Cos(i) => want[i].cos(),
                    };
                    want.push(w);
                }
                let got = g.eval(&ids, &|var| match var {
                    Var::Q(i) => x[usize::from(i)],
                    _ => unreachable!(),
                });
                for (n, (&a, &b)) in got.iter().zip(&want).enumerate() {
                    // Cancellations change rounding; compare where the naive
                    // value is well-conditioned enough to be meaningful.
                    if b.is_finite() && b.abs() < 1e6 {
                        assert!(
                            (a - b).abs() <= 1e-6 * b.abs().max(1.0),
                            "seed {seed}, node {n}: {a} vs naive {b}"
                        );
                    }
                }
            }
        }
    }
}
