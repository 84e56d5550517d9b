//! Operation counts of generated functions: the noise-free cost figure.
//!
//! A function is counted as emitted: its `Program` statement by statement,
//! each with `crate::lower::Stmt::cost` (the rules are in `crate::cost`).

use crate::expr::{Graph, Id};
use crate::lower::Program;

pub use crate::cost::OpCount;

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
