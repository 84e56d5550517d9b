//! Canonicalising constructors: every node enters the graph simplified.
//!
//! The rules, applied as nodes are built (no rewriting pass afterwards):
//!
//! | rule | example |
//! |---|---|
//! | constant folding | `2 * 3 → 6`, `cos(0) → 1` |
//! | identities | `x + 0 → x`, `1 * x → x`, `0 * x → 0`, `x / x → 1` |
//! | flattening, canonical order | `(a + b) + c → a + b + c`, `b * a → a * b` |
//! | like terms and powers | `x + 2x → 3x`, `x * x → x²`, `x * x⁻¹ → 1` |
//! | constant factors collected | `2 * (3 * x) → 6x`, `2 * (x + y) → 2x + 2y` |
//! | cancellation snapping | `0.1x + 0.2x − 0.3x → 0` (a coefficient within a few ulps of the terms it came from is zero) |
//! | `sin² + cos² = 1` | `a·s² + a·c² → a` for `s = sin x`, `c = cos x` |
//!
//! Products of sums are not expanded: expansion trades a multiplication for
//! many, and a hash-consed DAG already shares the factors.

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
        let factors = merge_factors(&fa, &fb, 1);
        self.build_monomial(c, factors)
    }

    /// `Π items`.
    pub fn product(&mut self, items: &[Id]) -> Id {
        let one = self.constant(1.0);
        items.iter().fold(one, |acc, &x| self.mul(acc, x))
    }

    /// `a / b` (no check for zero: a zero `b` gives an infinity or NaN at run time).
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
    pub fn recip(&mut self, a: Id) -> Id {
        if let Some(x) = self.as_const(a) {
            return self.constant(1.0 / x);
        }
        let (c, f) = self.monomial(a);
        if let [(x, -1)] = f.as_slice() {
            return self.scale(1.0 / c, *x);
        }
        let core = self.build_monomial(1.0, f);
        let r = self.intern(Node::Prod(Box::new([(core, -1)])));
        self.scale(1.0 / c, r)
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

    /// Splits `id` into `coefficient · Π factorᵉ`.
    fn monomial(&self, id: Id) -> (f64, Vec<(Id, i32)>) {
        match self.node(id) {
            Node::Const(c) => (c.get(), Vec::new()),
            Node::Sum { constant, terms } if constant.get() == 0.0 && terms.len() == 1 => {
                let (t, c) = terms[0];
                let (_, f) = self.monomial(t);
                (c.get(), f)
            }
            Node::Prod(f) if f[0].1 > 0 => (1.0, f.to_vec()),
            _ => (1.0, vec![(id, 1)]),
        }
    }

    fn build_monomial(&mut self, c: f64, factors: Vec<(Id, i32)>) -> Id {
        let core = match factors.as_slice() {
            [] => return self.constant(c),
            [(x, 1)] => *x,
            _ => self.intern(Node::Prod(factors.into_boxed_slice())),
        };
        self.scale(c, core)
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
                let core = match rest.as_slice() {
                    [] => {
                        *constant += ci;
                        continue 'search;
                    }
                    [(x, 1)] => *x,
                    _ => self.intern(Node::Prod(rest.into_boxed_slice())),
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
