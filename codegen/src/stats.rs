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
    use crate::cost;
    use crate::expr::Var;
    use crate::lower::{Op, Operand, Stmt, Tree, Value};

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

    /// The value of an operand, from the inputs, temporaries and angles
    /// evaluated so far.
    fn value(o: &Operand, var: &impl Fn(Var) -> f64, temps: &[f64], angles: &[(f64, f64)]) -> f64 {
        let v = match o.value {
            Value::Var(v) => var(v),
            Value::Const(c) => c,
            Value::Temp(t) => temps[t],
            Value::Sin(a) => angles[a].0,
            Value::Cos(a) => angles[a].1,
        };
        if o.negated { -v } else { v }
    }

    /// Evaluates a program's statements as written before contraction:
    /// each `let` on its own, a sum `±|c₀|·x₀ ± |c₁|·x₁ … ± |constant|` left
    /// to right (or `m · (±x₀ ± x₁ …) + constant`).
    fn run_ops(p: &Program, var: &impl Fn(Var) -> f64) -> Vec<f64> {
        let mut temps = vec![0.0; p.defs.len()];
        let mut angles = vec![(0.0, 0.0); p.angles.len()];
        let val = |temps: &[f64], angles: &[(f64, f64)], o: &Operand| value(o, var, temps, angles);
        for s in &p.stmts {
            match s {
                Stmt::SinCos(range) => {
                    for a in range.clone() {
                        angles[a] = val(&temps, &angles, &p.angles[a].arg).sin_cos();
                    }
                }
                Stmt::Let { temp, op } => {
                    let v = |o: &Operand| val(&temps, &angles, o);
                    temps[*temp] = match op {
                        Op::Scale(x, c) if *c == -1.0 => -v(x),
                        Op::Scale(x, c) => c * v(x),
                        Op::Prod(f) => f[1..].iter().fold(v(&f[0]), |acc, x| acc * v(x)),
                        Op::Recip(x) => 1.0 / v(x),
                        Op::Sqrt(x) => v(x).sqrt(),
                        Op::Max(a, b) => f64::max(v(a), v(b)),
                        Op::Min(a, b) => f64::min(v(a), v(b)),
                        Op::Sum { terms, constant } => {
                            let cs: Vec<f64> = terms.iter().map(|t| t.1).collect();
                            let common = cost::common_coefficient(&cs);
                            let term = |(x, c): &(Operand, f64)| match common {
                                Some(_) => v(x),
                                None if c.abs() == 1.0 => v(x),
                                None => c.abs() * v(x),
                            };
                            let mut acc = term(&terms[0]);
                            if terms[0].1 < 0.0 {
                                acc = -acc;
                            }
                            for t in &terms[1..] {
                                acc = if t.1 < 0.0 {
                                    acc - term(t)
                                } else {
                                    acc + term(t)
                                };
                            }
                            if let Some(m) = common {
                                acc *= m;
                            }
                            if *constant > 0.0 {
                                acc + constant
                            } else if *constant < 0.0 {
                                acc - (-constant)
                            } else {
                                acc
                            }
                        }
                    };
                }
            }
        }
        p.outputs.iter().map(|o| val(&temps, &angles, o)).collect()
    }

    /// Evaluates a program as emitted: the trees, inlined statements skipped,
    /// `mul_add` fused or as `a * b + c`.
    fn run_trees(p: &Program, var: &impl Fn(Var) -> f64, fused: bool) -> Vec<f64> {
        fn eval(t: &Tree, v: &impl Fn(&Operand) -> f64, fused: bool) -> f64 {
            match t {
                Tree::Leaf(x) => v(x),
                Tree::Mul(a, b) => eval(a, v, fused) * eval(b, v, fused),
                Tree::Add(a, b, false) => eval(a, v, fused) + eval(b, v, fused),
                Tree::Add(a, b, true) => eval(a, v, fused) - eval(b, v, fused),
                Tree::MulAdd(a, b, c) => {
                    let (a, b, c) = (eval(a, v, fused), eval(b, v, fused), eval(c, v, fused));
                    if fused { a.mul_add(b, c) } else { a * b + c }
                }
                Tree::Recip(x) => 1.0 / v(x),
                Tree::Sqrt(x) => v(x).sqrt(),
                Tree::Max(a, b) => f64::max(v(a), v(b)),
                Tree::Min(a, b) => f64::min(v(a), v(b)),
            }
        }
        let mut temps = vec![f64::NAN; p.defs.len()];
        let mut angles = vec![(0.0, 0.0); p.angles.len()];
        let val = |temps: &[f64], angles: &[(f64, f64)], o: &Operand| value(o, var, temps, angles);
        for k in 0..p.stmts.len() {
            match &p.stmts[k] {
                Stmt::SinCos(range) => {
                    for a in range.clone() {
                        angles[a] = val(&temps, &angles, &p.angles[a].arg).sin_cos();
                    }
                }
                Stmt::Let { .. } if p.is_inlined(k) => {}
                Stmt::Let { temp, .. } => {
                    let tree = p.tree(k).unwrap();
                    temps[*temp] = eval(&tree, &|o| val(&temps, &angles, o), fused);
                }
            }
        }
        p.outputs.iter().map(|o| val(&temps, &angles, o)).collect()
    }

    /// Contraction changes no bit without FMA: every function of the UR5
    /// (derivatives included) evaluated as emitted, each `mul_add` as
    /// `a * b + c`, gives the bits of its statements evaluated one by one;
    /// fused, the results stay within 1e-12 of them. Inlined temporaries
    /// are read once, by a sum, and never are an output; counts and
    /// `mul_add`s agree.
    #[test]
    fn contraction_keeps_the_bits_without_fma() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/ur5.urdf");
        let model = kinodyn_model::Model::from_urdf_file(path).unwrap();
        let functions =
            crate::functions::Functions::build(&model, "tool0", &crate::functions::Kind::ALL)
                .unwrap();
        let mut rng = 0x2545_f491_4f6c_dd1d_u64;
        let mut inlined = 0;
        for f in &functions.functions {
            let p = Program::new(&functions.graph, &f.roots());
            inlined += p.inline.iter().filter(|&&i| i).count();
            for o in &p.outputs {
                if let Value::Temp(t) = o.value {
                    assert!(!p.inline[t], "{}: an output is inlined", f.name);
                }
            }
            let count: usize = (0..p.stmts.len())
                .filter(|&k| !p.is_inlined(k))
                .filter_map(|k| p.tree(k))
                .map(|t| {
                    fn ops(t: &Tree) -> usize {
                        match t {
                            Tree::Leaf(_) => 0,
                            Tree::Mul(a, b) | Tree::Add(a, b, _) => 1 + ops(a) + ops(b),
                            Tree::MulAdd(a, b, c) => 2 + ops(a) + ops(b) + ops(c),
                            _ => 1,
                        }
                    }
                    ops(&t)
                })
                .sum();
            let c = p.cost();
            assert_eq!(count, c.add + c.mul + c.div + c.sqrt, "{}", f.name);
            assert!(p.mul_adds() <= c.add.min(c.mul), "{}", f.name);
            for _ in 0..20 {
                let mut values = std::collections::BTreeMap::new();
                for v in &p.inputs {
                    rng ^= rng << 13;
                    rng ^= rng >> 7;
                    rng ^= rng << 17;
                    values.insert(*v, (rng >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0);
                }
                let var = |v: Var| values[&v];
                let want = run_ops(&p, &var);
                let got = run_trees(&p, &var, false);
                let fused = run_trees(&p, &var, true);
                for ((w, g), fu) in want.iter().zip(&got).zip(&fused) {
                    assert_eq!(w.to_bits(), g.to_bits(), "{}", f.name);
                    assert!((w - fu).abs() <= 1e-12 * w.abs().max(1.0), "{}", f.name);
                }
            }
        }
        assert!(inlined > 100, "{inlined} temporaries inlined");
    }
}
