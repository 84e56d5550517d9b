//! Operation counts of generated functions: the noise-free cost figure.
//!
//! Counted as emitted: a sum of `k` terms costs `k − 1` additions (the
//! constant term one more), each coefficient other than `±1` one
//! multiplication (a coefficient shared by every term is factored out and
//! counted once), `xⁿ` costs `n − 1` multiplications, a reciprocal one
//! division, and `sin`/`cos` of the same argument count as one `sin_cos`.

use std::collections::BTreeSet;
use std::fmt;
use std::ops::AddAssign;

use crate::expr::{Graph, Id, Node};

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
    /// The counts of evaluating every node reachable from `roots`.
    pub fn of(graph: &Graph, roots: &[Id]) -> OpCount {
        let live = graph.reachable(roots);
        let (order, _) = crate::emit::emission_order(graph, &live);
        let order: Vec<usize> = order.into_iter().flatten().collect();
        let plan = crate::reuse::plan(graph, &order);
        let mut count = OpCount::default();
        let mut trig_args = BTreeSet::new();
        for &i in &order {
            let node = &graph.nodes()[i];
            let id = Id(i as u32);
            if let Some(p) = plan.sums.get(&id) {
                count.add += p.rest.len() + usize::from(p.constant != 0.0);
                count.mul += p.rest.iter().filter(|(_, c)| c.abs() != 1.0).count();
                continue;
            }
            if let Some(p) = plan.prods.get(&id) {
                count.mul += p.rest.iter().map(|f| f.1 as usize).sum::<usize>();
                continue;
            }
            match node {
                Node::Const(_) | Node::Var(_) => {}
                Node::Sum { constant, terms } => {
                    count.add += terms.len() - 1 + usize::from(constant.get() != 0.0);
                    count.mul += scaled_terms(terms);
                }
                Node::Prod(factors) if factors[0].1 < 0 => count.div += 1,
                Node::Prod(factors) => {
                    let degree: i32 = factors.iter().map(|f| f.1).sum();
                    count.mul += (degree - 1) as usize;
                }
                Node::Sin(_) | Node::Cos(_) => {}
                Node::Sqrt(_) => count.sqrt += 1,
                Node::Max(..) | Node::Min(..) => count.add += 1,
            }
        }
        for (i, node) in graph.nodes().iter().enumerate() {
            if let (true, Node::Sin(x) | Node::Cos(x)) = (live[i], node) {
                trig_args.insert(*x);
            }
        }
        count.sin_cos = trig_args.len();
        count
    }

    /// Total floating-point operations (a `sin_cos` counted as one).
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.sqrt + self.sin_cos
    }
}

/// Multiplications a sum's coefficients cost as emitted.
pub(crate) fn scaled_terms(terms: &[(Id, crate::expr::Num)]) -> usize {
    let first = terms[0].1.get().abs();
    if first != 1.0 && terms.iter().all(|t| t.1.get().abs() == first) {
        return 1;
    }
    terms.iter().filter(|t| t.1.get().abs() != 1.0).count()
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
