//! Operation counts of generated functions: the noise-free cost figure.
//!
//! A function is counted as emitted: its `Program` statement by statement,
//! each with `crate::lower::Stmt::cost` (the rules are in `crate::cost`).
//! [`Schedule`] adds what the counts do not say: how many multiply–adds are
//! written as one `mul_add`, and the critical path.

use crate::expr::{Graph, Id};
use crate::lower::Program;

pub use crate::cost::{LATENCY, Latency, OpCount};

impl OpCount {
    /// The counts of evaluating every node reachable from `roots`.
    pub fn of(graph: &Graph, roots: &[Id]) -> OpCount {
        OpCount::of_program(&Program::new(graph, roots))
    }

    /// The counts of a lowered program.
    pub fn of_program(program: &Program) -> OpCount {
        let mut count = OpCount::default();
        for s in &program.stmts {
            count += s.cost();
        }
        count
    }
}

/// The shape of a function's arithmetic beyond its counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Schedule {
    /// Multiply–adds written as one `mul_add` (one instruction with FMA;
    /// each is also one `add` and one `mul` of the [`OpCount`]).
    pub mul_add: usize,
    /// The critical path without FMA: the longest chain of dependent
    /// operations from the inputs to an output, each weighted by its latency
    /// in cycles ([`LATENCY`]: add and mul 4, div 14, sqrt 18, a `sin_cos`
    /// call 80).
    pub path: u32,
    /// The critical path with FMA (a `mul_add` one operation of latency 4).
    pub path_fma: u32,
}

impl Schedule {
    /// The schedule of evaluating every node reachable from `roots`.
    pub fn of(graph: &Graph, roots: &[Id]) -> Schedule {
        Schedule::of_program(&Program::new(graph, roots))
    }

    /// The schedule of a lowered program.
    pub fn of_program(program: &Program) -> Schedule {
        Schedule {
            mul_add: program.mul_adds(),
            path: program.critical_path(false),
            path_fma: program.critical_path(true),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::Var;

    /// `a·b + c·d + e`, its terms in graph order (`e` first), each product
    /// read once: `mul_add(c, d, mul_add(a, b, e))`, both products inlined.
    #[test]
    fn critical_path_of_a_short_sum() {
        let mut g = Graph::new();
        let v: Vec<_> = (0..5).map(|k| g.var(Var::Q(k))).collect();
        let ab = g.mul(v[0], v[1]);
        let cd = g.mul(v[2], v[3]);
        let sum = g.linear(0.0, &[(ab, 1.0), (cd, 1.0), (v[4], 1.0)]);
        let s = Schedule::of(&g, &[sum]);
        assert_eq!(s.mul_add, 2);
        // Without FMA: a·b 4, + e 8; c·d (4) + that: 12.
        assert_eq!(s.path, 12);
        // With FMA: two fused operations in a chain.
        assert_eq!(s.path_fma, 8);
        let count = OpCount::of(&g, &[sum]);
        assert_eq!((count.add, count.mul), (2, 2));
    }

    /// A `sin_cos` call, a division and a square root weigh what
    /// [`LATENCY`] says.
    #[test]
    fn critical_path_through_trig_division_and_root() {
        let mut g = Graph::new();
        let q = g.var(Var::Q(0));
        let s = g.sin(q);
        let two = g.constant(2.0);
        let x = g.add(s, two);
        let r = g.sqrt(x);
        let inv = g.recip(r);
        let l = LATENCY;
        assert_eq!(
            Schedule::of(&g, &[inv]).path,
            l.sin_cos + l.add + l.sqrt + l.div
        );
    }
}
