//! Symbolic differentiation on the graph (forward mode).
//!
//! [`Graph::directional`] builds the derivative of a node along a tangent
//! given per input variable: with tangent `q̇` on `q` it is the time
//! derivative `d/dt f(q) = ∇f · q̇`; with a unit tangent on `q_i` it is the
//! partial derivative `∂f/∂q_i`. The derivative nodes go through the same
//! canonicalising constructors, so they are simplified and shared like
//! everything else.

use crate::expr::{Graph, Id, Node, Var};

impl Graph {
    /// `Σ_v ∂root/∂v · tangent(v)` over the input variables `v` with a tangent.
    ///
    /// `max` and `min` are differentiated as the branch they take at `a ≠ b`
    /// would be: not supported, they yield zero (the constraint language
    /// never produces them).
    pub fn directional(&mut self, root: Id, tangent: &dyn Fn(Var) -> Option<Id>) -> Id {
        self.directional_all(&[root], tangent)[0]
    }

    /// [`Graph::directional`] of every root, in one pass over the graph.
    pub fn directional_all(
        &mut self,
        roots: &[Id],
        tangent: &dyn Fn(Var) -> Option<Id>,
    ) -> Vec<Id> {
        let Some(last) = roots.iter().map(|r| r.index()).max() else {
            return Vec::new();
        };
        let live = self.reachable(roots);
        let zero = self.constant(0.0);
        let mut d: Vec<Id> = vec![zero; last + 1];
        for i in 0..=last {
            if !live[i] {
                continue;
            }
            let node = self.node(Id(i as u32)).clone();
            d[i] = match node {
                Node::Const(_) | Node::Max(..) | Node::Min(..) => zero,
                Node::Var(v) => tangent(v).unwrap_or(zero),
                Node::Sum { terms, .. } => {
                    let parts: Vec<(Id, f64)> = terms
                        .iter()
                        .map(|&(t, c)| (d[t.index()], c.get()))
                        .collect();
                    self.linear(0.0, &parts)
                }
                Node::Prod(factors) if factors[0].1 < 0 => {
                    // d(1/x) = −dx · (1/x)²
                    let r = Id(i as u32);
                    let r2 = self.mul(r, r);
                    let dx = d[factors[0].0.index()];
                    let t = self.mul(dx, r2);
                    self.neg(t)
                }
                Node::Prod(factors) => {
                    let mut parts = Vec::new();
                    for k in 0..factors.len() {
                        let (x, e) = factors[k];
                        let dx = d[x.index()];
                        if self.is_const(dx, 0.0) {
                            continue;
                        }
                        let mut t = self.powi(x, e - 1);
                        for (j, &(y, f)) in factors.iter().enumerate() {
                            if j != k {
                                let p = self.powi(y, f);
                                t = self.mul(t, p);
                            }
                        }
                        let t = self.mul(t, dx);
                        parts.push((t, f64::from(e)));
                    }
                    self.linear(0.0, &parts)
                }
                Node::Sin(x) => {
                    let c = self.cos(x);
                    self.mul(c, d[x.index()])
                }
                Node::Cos(x) => {
                    let s = self.sin(x);
                    let t = self.mul(s, d[x.index()]);
                    self.neg(t)
                }
                Node::Sqrt(x) => {
                    // d√x = dx / (2√x)
                    let r = self.recip(Id(i as u32));
                    let t = self.mul(r, d[x.index()]);
                    self.scale(0.5, t)
                }
            };
        }
        roots.iter().map(|r| d[r.index()]).collect()
    }

    /// The roots with every variable `v` that `map` names replaced by
    /// `map(v)`, rebuilt through the canonicalising constructors (so the
    /// result is simplified and shared like everything else).
    pub fn substitute(&mut self, roots: &[Id], map: &dyn Fn(Var) -> Option<Id>) -> Vec<Id> {
        let Some(last) = roots.iter().map(|r| r.index()).max() else {
            return Vec::new();
        };
        let live = self.reachable(roots);
        let mut new: Vec<Id> = (0..=last).map(|i| Id(i as u32)).collect();
        for i in 0..=last {
            if !live[i] {
                continue;
            }
            let node = self.node(Id(i as u32)).clone();
            let at = |x: Id| new[x.index()];
            new[i] = match node {
                Node::Const(_) => Id(i as u32),
                Node::Var(v) => map(v).unwrap_or(Id(i as u32)),
                Node::Sum { constant, terms } => {
                    let parts: Vec<(Id, f64)> =
                        terms.iter().map(|&(t, c)| (at(t), c.get())).collect();
                    self.linear(constant.get(), &parts)
                }
                Node::Prod(factors) => {
                    let parts: Vec<(Id, i32)> = factors.iter().map(|&(x, e)| (at(x), e)).collect();
                    let mut p = self.constant(1.0);
                    for (x, e) in parts {
                        let f = self.powi(x, e);
                        p = self.mul(p, f);
                    }
                    p
                }
                Node::Sin(x) => self.sin(at(x)),
                Node::Cos(x) => self.cos(at(x)),
                Node::Sqrt(x) => self.sqrt(at(x)),
                Node::Max(a, b) => self.max(at(a), at(b)),
                Node::Min(a, b) => self.min(at(a), at(b)),
            };
        }
        roots.iter().map(|r| new[r.index()]).collect()
    }

    /// `∂root/∂v`.
    pub fn partial(&mut self, root: Id, v: Var) -> Id {
        let one = self.constant(1.0);
        self.directional(root, &|w| (w == v).then_some(one))
    }
}

#[cfg(test)]
mod tests {
    use crate::expr::{Graph, Var};

    fn numeric(g: &Graph, id: crate::Id, q: f64, qd: f64) -> f64 {
        g.eval(&[id], &|v| match v {
            Var::Q(_) => q,
            Var::Qd(_) => qd,
            _ => 0.0,
        })[0]
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let mut g = Graph::new();
        let q = g.var(Var::Q(0));
        let s = g.sin(q);
        let c = g.cos(q);
        let sq = g.mul(s, s);
        let three = g.constant(3.0);
        let denom = g.add(c, three);
        let ratio = g.div(sq, denom);
        let under = g.add(ratio, three);
        let f = g.sqrt(under);
        let df = g.partial(f, Var::Q(0));
        let qd_var = g.var(Var::Qd(0));
        let dt = g.directional(f, &|v| (v == Var::Q(0)).then_some(qd_var));
        for x in [-2.0, -0.3, 0.4, 1.7] {
            let h = 1e-6;
            let fd = (numeric(&g, f, x + h, 0.0) - numeric(&g, f, x - h, 0.0)) / (2.0 * h);
            assert!((numeric(&g, df, x, 0.0) - fd).abs() < 1e-8);
            assert!((numeric(&g, dt, x, 0.7) - 0.7 * fd).abs() < 1e-8);
        }
        // Every root at once is each root alone.
        let all = g.directional_all(&[f, sq, df], &|v| (v == Var::Q(0)).then_some(qd_var));
        assert_eq!(all[0], dt);
        assert_eq!(
            all[1],
            g.directional(sq, &|v| (v == Var::Q(0)).then_some(qd_var))
        );
    }

    /// Substituting a variable is evaluating at its replacement.
    #[test]
    fn substitution_evaluates_at_the_replacement() {
        let mut g = Graph::new();
        let q = g.var(Var::Q(0));
        let a = g.var(Var::Qdd(0));
        let s = g.sin(q);
        let p = g.mul(s, a);
        let r = g.recip(a);
        let sq = g.sqrt(p);
        let f = g.linear(0.5, &[(sq, 2.0), (r, -1.0), (a, 3.0)]);
        // a := q² + 1
        let q2 = g.mul(q, q);
        let repl = g.linear(1.0, &[(q2, 1.0)]);
        let out = g.substitute(&[f, q], &|v| (v == Var::Qdd(0)).then_some(repl));
        assert_eq!(out[1], q, "untouched roots stay");
        for x in [0.3, 1.1, 2.0] {
            let direct = g.eval(&[f], &|v| match v {
                Var::Q(_) => x,
                _ => x * x + 1.0,
            })[0];
            let substituted = g.eval(&[out[0]], &|v| match v {
                Var::Q(_) => x,
                _ => f64::NAN,
            })[0];
            assert!(
                (direct - substituted).abs() < 1e-12,
                "{direct} vs {substituted}"
            );
        }
    }
}
