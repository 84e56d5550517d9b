//! One generated function lowered to a straight-line program, built once
//! from the graph, the schedule (`emission_order`) and the reuse plan
//! ([`crate::reuse::plan`]).
//!
//! A [`Program`] lists the live inputs, the statements in evaluation order
//! (each `let` binds temporary `tK`; each `sin_cos` call binds the sines and
//! cosines of up to four hoisted angles), the outputs, and, for long bodies,
//! the blocks the statements are grouped into. Operands refer to an input
//! variable, a constant, an earlier temporary or the sine or cosine of an
//! angle, possibly negated: negations are written where they are used, never
//! bound. [`crate::emit`] prints a program; [`crate::stats`] counts it with
//! [`Stmt::cost`].
//!
//! Multiply–adds are contracted ([`Program::tree`]): a product added into a
//! sum is written `mul_add(a, b, acc)` at the place where the sum adds it —
//! a term `c·x` with a coefficient, and a product or scaled temporary that
//! only this sum reads, which is then not bound by a `let` of its own
//! ([`Program::inline`]). `kinodyn::math::mul_add` is one fused instruction
//! where the build enables FMA and `a * b + acc` otherwise, so without FMA
//! every operation and its order (and so every bit) is what the sum written
//! out would give.

use std::collections::{BTreeSet, HashMap};
use std::ops::Range;

use crate::cost::{self, OpCount};
use crate::expr::{Graph, Id, Node, Var};
use crate::reuse;

/// What an operand reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// An input variable.
    Var(Var),
    /// A constant.
    Const(f64),
    /// Temporary `tK`.
    Temp(usize),
    /// The sine of angle `k` ([`Program::angles`]).
    Sin(usize),
    /// The cosine of angle `k`.
    Cos(usize),
}

/// A value, possibly negated (a negated constant is folded into the constant).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Operand {
    /// What is read.
    pub value: Value,
    /// `-value`.
    pub negated: bool,
}

impl Operand {
    fn of(value: Value) -> Operand {
        Operand {
            value,
            negated: false,
        }
    }

    fn neg(self) -> Operand {
        match self.value {
            Value::Const(x) => Operand::of(Value::Const(-x)),
            value => Operand {
                value,
                negated: !self.negated,
            },
        }
    }
}

/// The right-hand side of one `let`.
#[derive(Clone, Debug, PartialEq)]
pub enum Op {
    /// `c · x` (`-x` when `c` is −1): a sum of one scaled term.
    Scale(Operand, f64),
    /// `Σ cᵢ·xᵢ + constant`, in order; written `m · (±x ± y …)` when the
    /// coefficients share a magnitude ([`cost::common_coefficient`]). A sum
    /// planned on an earlier one has that one first, at its scale
    /// ([`reuse::SumPlan::scale`]).
    Sum {
        /// `(operand, coefficient)`.
        terms: Vec<(Operand, f64)>,
        /// The constant term.
        constant: f64,
    },
    /// `x · y · …` (a power repeats its factor; a planned product starts
    /// with the earlier one).
    Prod(Vec<Operand>),
    /// `1 / x`.
    Recip(Operand),
    /// `x.sqrt()`.
    Sqrt(Operand),
    /// `max(a, b)`.
    Max(Operand, Operand),
    /// `min(a, b)`.
    Min(Operand, Operand),
}

/// A hoisted (or nested) trig argument: its sine and cosine are bound by one
/// `sin_cos` statement; a half no node uses is not bound.
#[derive(Clone, Debug, PartialEq)]
pub struct Angle {
    /// The angle.
    pub arg: Operand,
    /// The sine is used.
    pub sin: bool,
    /// The cosine is used.
    pub cos: bool,
}

/// One statement.
#[derive(Clone, Debug, PartialEq)]
pub enum Stmt {
    /// `let tK = op;`.
    Let {
        /// `K`.
        temp: usize,
        /// The value.
        op: Op,
    },
    /// One `sin_cos` call over these angles (one to four).
    SinCos(Range<usize>),
}

impl Stmt {
    /// The operations the statement costs as emitted: the one cost model.
    pub fn cost(&self) -> OpCount {
        match self {
            Stmt::SinCos(angles) => cost::sin_cos(angles.len()),
            Stmt::Let { op, .. } => match op {
                Op::Scale(_, c) => cost::sum(&[*c], 0.0),
                Op::Sum { terms, constant } => {
                    let coefficients: Vec<f64> = terms.iter().map(|t| t.1).collect();
                    cost::sum(&coefficients, *constant)
                }
                Op::Prod(factors) => cost::product(factors.len()),
                Op::Recip(_) => cost::RECIPROCAL,
                Op::Sqrt(_) => cost::SQRT,
                Op::Max(..) | Op::Min(..) => cost::MAX_MIN,
            },
        }
    }
}

/// A statement's right-hand side as it is evaluated, operation by operation
/// (Rust evaluates `a + b - c` as `(a + b) - c`): what [`crate::emit`] prints
/// and what [`Program::critical_path`] measures. Negations stay on the
/// operands (exact, and folded into the operations by the compiler).
#[derive(Clone, Debug, PartialEq)]
pub enum Tree {
    /// An operand.
    Leaf(Operand),
    /// `a * b`.
    Mul(Box<Tree>, Box<Tree>),
    /// `a + b`, or `a - b` when the flag is set.
    Add(Box<Tree>, Box<Tree>, bool),
    /// `a · b + c` through `mul_add`: one fused operation where the target
    /// has FMA, `a * b + c` otherwise.
    MulAdd(Box<Tree>, Box<Tree>, Box<Tree>),
    /// `1 / x`.
    Recip(Operand),
    /// `√x`.
    Sqrt(Operand),
    /// `max(a, b)`.
    Max(Operand, Operand),
    /// `min(a, b)`.
    Min(Operand, Operand),
}

impl Tree {
    fn leaf(x: Operand) -> Tree {
        Tree::Leaf(x)
    }

    /// `-self`, as the sign of its first factor (exact: `(-a)·b = -(a·b)`).
    fn neg(self) -> Tree {
        match self {
            Tree::Leaf(x) => Tree::Leaf(x.neg()),
            Tree::Mul(a, b) => Tree::Mul(Box::new(a.neg()), b),
            other => unreachable!("only factors are negated, not {other:?}"),
        }
    }

    /// The operands read, left to right.
    pub fn leaves(&self, out: &mut Vec<Operand>) {
        match self {
            Tree::Leaf(x) | Tree::Recip(x) | Tree::Sqrt(x) => out.push(*x),
            Tree::Max(a, b) | Tree::Min(a, b) => out.extend([*a, *b]),
            Tree::Mul(a, b) | Tree::Add(a, b, _) => {
                a.leaves(out);
                b.leaves(out);
            }
            Tree::MulAdd(a, b, c) => {
                a.leaves(out);
                b.leaves(out);
                c.leaves(out);
            }
        }
    }

    /// The number of `mul_add`s.
    pub fn mul_adds(&self) -> usize {
        match self {
            Tree::Leaf(_) | Tree::Recip(_) | Tree::Sqrt(_) | Tree::Max(..) | Tree::Min(..) => 0,
            Tree::Mul(a, b) | Tree::Add(a, b, _) => a.mul_adds() + b.mul_adds(),
            Tree::MulAdd(a, b, c) => 1 + a.mul_adds() + b.mul_adds() + c.mul_adds(),
        }
    }

    /// When the value is ready, latency-weighted ([`cost::LATENCY`]), given
    /// when each operand is; `fused`: a `mul_add` is one operation.
    fn ready(&self, fused: bool, at: &impl Fn(Operand) -> u32) -> u32 {
        let l = &cost::LATENCY;
        match self {
            Tree::Leaf(x) => at(*x),
            Tree::Mul(a, b) => a.ready(fused, at).max(b.ready(fused, at)) + l.mul,
            Tree::Add(a, b, _) => a.ready(fused, at).max(b.ready(fused, at)) + l.add,
            Tree::MulAdd(a, b, c) => {
                let product = a.ready(fused, at).max(b.ready(fused, at));
                let c = c.ready(fused, at);
                if fused {
                    product.max(c) + l.fma
                } else {
                    (product + l.mul).max(c) + l.add
                }
            }
            Tree::Recip(x) => at(*x) + l.div,
            Tree::Sqrt(x) => at(*x) + l.sqrt,
            Tree::Max(a, b) | Tree::Min(a, b) => at(*a).max(at(*b)) + l.max_min,
        }
    }
}

/// One term of a sum on its way into a [`Tree`]: an operand added or
/// subtracted as it is, or a product `a · b` (its sign in `a`) added by a
/// `mul_add`.
enum Part {
    Plain(Operand, bool),
    Product(Tree, Operand),
}

impl Part {
    /// The term's value on its own (the first of a sum).
    fn value(self) -> Tree {
        match self {
            Part::Plain(x, false) => Tree::Leaf(x),
            Part::Plain(x, true) => Tree::Leaf(x.neg()),
            Part::Product(a, b) => Tree::Mul(Box::new(a), Box::new(Tree::Leaf(b))),
        }
    }
}

/// The most terms [`fold`] chains left to right: a longer sum is folded in
/// runs of this many, and the runs' sums added pairwise. That keeps a long
/// sum's dependency chain (and the depth of its expression, which the
/// formatter and rustc recurse over: a 198-joint tree's kinetic energy sums
/// 760 terms) near `RUN + log₂(terms / RUN)`; sums up to `RUN` terms are
/// chained as before.
const RUN: usize = 32;

/// `p₀ ± p₁ ± …` left to right, each product added by a `mul_add` into what
/// is summed before it (the first two: into the other one); in runs of
/// [`RUN`] terms added pairwise when it is longer.
fn fold(parts: Vec<Part>) -> Tree {
    if parts.len() <= RUN {
        return fold_run(parts);
    }
    let mut runs: Vec<Tree> = Vec::new();
    let mut parts = parts.into_iter().peekable();
    while parts.peek().is_some() {
        runs.push(fold_run(parts.by_ref().take(RUN).collect()));
    }
    while runs.len() > 1 {
        let mut next = Vec::with_capacity(runs.len().div_ceil(2));
        let mut it = runs.into_iter();
        while let Some(a) = it.next() {
            next.push(match it.next() {
                Some(b) => Tree::Add(Box::new(a), Box::new(b), false),
                None => a,
            });
        }
        runs = next;
    }
    runs.pop().expect("a sum has a term")
}

/// [`fold`] of one run, left to right.
fn fold_run(parts: Vec<Part>) -> Tree {
    let mut parts = parts.into_iter();
    let first = parts.next().expect("a sum has a term");
    let Some(second) = parts.next() else {
        return first.value();
    };
    let mut acc = match (first, second) {
        (first, Part::Product(a, b)) => Tree::MulAdd(
            Box::new(a),
            Box::new(Tree::Leaf(b)),
            Box::new(first.value()),
        ),
        (Part::Product(a, b), second) => Tree::MulAdd(
            Box::new(a),
            Box::new(Tree::Leaf(b)),
            Box::new(second.value()),
        ),
        (first, Part::Plain(x, sub)) => {
            Tree::Add(Box::new(first.value()), Box::new(Tree::Leaf(x)), sub)
        }
    };
    for p in parts {
        acc = match p {
            Part::Product(a, b) => {
                Tree::MulAdd(Box::new(a), Box::new(Tree::Leaf(b)), Box::new(acc))
            }
            Part::Plain(x, sub) => Tree::Add(Box::new(acc), Box::new(Tree::Leaf(x)), sub),
        };
    }
    acc
}

/// `f₀ · f₁ · …` left to right.
fn product_tree(factors: &[Operand]) -> Tree {
    let mut t = Tree::leaf(factors[0]);
    for &f in &factors[1..] {
        t = Tree::Mul(Box::new(t), Box::new(Tree::Leaf(f)));
    }
    t
}

/// A group of statements emitted as one block, binding the values later
/// statements or the outputs read.
#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    /// The statements, by index.
    pub stmts: Range<usize>,
    /// The values defined inside and read after the block, in definition order.
    pub live_out: Vec<Value>,
}

/// One function, lowered.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// The input variables the body reads.
    pub inputs: BTreeSet<Var>,
    /// The trig arguments, in the order they are bound.
    pub angles: Vec<Angle>,
    /// The statements, in evaluation order.
    pub stmts: Vec<Stmt>,
    /// The value of each root, in order.
    pub outputs: Vec<Operand>,
    /// The blocks of a long body (empty when the body is short: see [`LONG_BODY`]).
    pub blocks: Vec<Block>,
    /// Per temporary: written inside the one sum that reads it, as the
    /// product of a `mul_add`, instead of bound by its own `let` (a product
    /// or a scaled value that only that sum reads, added at ±1 or inside the
    /// parentheses of a common coefficient). Its statement stays in
    /// [`Program::stmts`] (and in the counts) but is not emitted.
    pub inline: Vec<bool>,
    /// The statement binding each temporary.
    pub(crate) defs: Vec<usize>,
}

/// Above this many statements in one body, they are grouped into blocks.
pub const LONG_BODY: usize = 1500;
/// Statements per block of a long body.
pub const BLOCK: usize = 400;

/// The order in which a function's live nodes are evaluated (`None` marks
/// where the hoisted `sin_cos` calls go) and the trig arguments, in order.
///
/// sin/cos are hoisted: the arguments' dependencies first, then every
/// (sin, cos) pair, four angles per call (`sin_cos_4` evaluates them in one
/// set of AVX2 lanes where the build enables AVX2, else as two SSE2 pairs;
/// a rest of three takes `sin_cos_4` with an unused lane, a rest of two or
/// one `sin_cos_2` or `sin_cos`), then the rest in graph order. If an argument itself
/// needs a sin or cos (nested trig), everything stays in graph order.
fn emission_order(graph: &Graph, live: &[bool]) -> (Vec<Option<usize>>, Vec<Id>) {
    let mut trig_args: Vec<Id> = Vec::new();
    for (i, node) in graph.nodes().iter().enumerate() {
        if let (true, Node::Sin(x) | Node::Cos(x)) = (live[i], node)
            && !trig_args.contains(x)
        {
            trig_args.push(*x);
        }
    }
    let deps = graph.reachable(&trig_args);
    let is_trig = |i: usize| matches!(graph.nodes()[i], Node::Sin(_) | Node::Cos(_));
    let hoist = !(0..deps.len()).any(|i| deps[i] && is_trig(i));
    let mut order: Vec<Option<usize>> = Vec::new();
    if hoist {
        order.extend((0..live.len()).filter(|&i| live[i] && deps[i]).map(Some));
        order.push(None);
        order.extend(
            (0..live.len())
                .filter(|&i| live[i] && !deps[i] && !is_trig(i))
                .map(Some),
        );
    } else {
        order.extend((0..live.len()).filter(|&i| live[i]).map(Some));
        trig_args.clear();
    }
    (order, trig_args)
}

impl Program {
    /// Lowers the evaluation of `roots`: schedules the live nodes, plans the
    /// reuse of earlier sums and products, and assigns temporaries.
    pub fn new(graph: &Graph, roots: &[Id]) -> Program {
        let live = graph.reachable(roots);
        let (order, trig_args) = emission_order(graph, &live);
        let plan = reuse::plan(graph, &order.iter().flatten().copied().collect::<Vec<_>>());
        // The live sin/cos nodes, by (argument, is sine).
        let trig_nodes: HashMap<(Id, bool), Id> = graph
            .nodes()
            .iter()
            .enumerate()
            .filter(|(i, _)| live[*i])
            .filter_map(|(i, n)| match n {
                Node::Sin(x) => Some(((*x, true), Id(i as u32))),
                Node::Cos(x) => Some(((*x, false), Id(i as u32))),
                _ => None,
            })
            .collect();
        let mut lowering = Lowering {
            refs: vec![None; graph.len()],
            program: Program {
                inputs: BTreeSet::new(),
                angles: Vec::new(),
                stmts: Vec::new(),
                outputs: Vec::new(),
                blocks: Vec::new(),
                inline: Vec::new(),
                defs: Vec::new(),
            },
            trig_nodes,
            temps: 0,
        };
        // The shared temporaries (`reuse::Shared`) evaluated before each node.
        let mut shared_before: HashMap<Id, Vec<usize>> = HashMap::new();
        for (k, s) in plan.shared.iter().enumerate() {
            shared_before.entry(s.before).or_default().push(k);
        }
        let mut shared_temps: Vec<Option<usize>> = vec![None; plan.shared.len()];
        let factor = |l: &Lowering, shared_temps: &[Option<usize>], f: reuse::Factor| match f {
            reuse::Factor::Node(x) => l.operand(x),
            reuse::Factor::Shared(k) => Operand::of(Value::Temp(
                shared_temps[k].expect("a shared temporary is evaluated before it is read"),
            )),
        };
        let mut sums_before: HashMap<Id, Vec<usize>> = HashMap::new();
        for (k, s) in plan.shared_sums.iter().enumerate() {
            sums_before.entry(s.before).or_default().push(k);
        }
        let mut sum_temps: Vec<Option<usize>> = vec![None; plan.shared_sums.len()];
        let term = |l: &Lowering, sum_temps: &[Option<usize>], t: reuse::Term| match t {
            reuse::Term::Node(x) => l.operand(x),
            reuse::Term::Shared(k) => Operand::of(Value::Temp(
                sum_temps[k].expect("a shared sum is evaluated before it is read"),
            )),
        };
        let mut trig_done = std::collections::HashSet::new();
        for slot in order {
            let Some(i) = slot else {
                for group in trig_args.chunks(4) {
                    lowering.sin_cos(group);
                }
                continue;
            };
            let node = &graph.nodes()[i];
            let id = Id(i as u32);
            for &k in shared_before.get(&id).map_or(&[][..], |v| v.as_slice()) {
                let [a, b] = plan.shared[k].factors;
                let op = Op::Prod(vec![
                    factor(&lowering, &shared_temps, a),
                    factor(&lowering, &shared_temps, b),
                ]);
                let temp = lowering.temps;
                lowering.temps += 1;
                lowering.program.stmts.push(Stmt::Let { temp, op });
                shared_temps[k] = Some(temp);
            }
            for &k in sums_before.get(&id).map_or(&[][..], |v| v.as_slice()) {
                let shared = &plan.shared_sums[k];
                let op = Op::Sum {
                    terms: vec![
                        (term(&lowering, &sum_temps, shared.terms[0]), 1.0),
                        (term(&lowering, &sum_temps, shared.terms[1]), shared.sign),
                    ],
                    constant: 0.0,
                };
                let temp = lowering.temps;
                lowering.temps += 1;
                lowering.program.stmts.push(Stmt::Let { temp, op });
                sum_temps[k] = Some(temp);
            }
            let r = |l: &Lowering, x: Id| l.operand(x);
            match node {
                Node::Const(c) => lowering.refs[i] = Some(Operand::of(Value::Const(c.get()))),
                Node::Var(v) => {
                    lowering.program.inputs.insert(*v);
                    lowering.refs[i] = Some(Operand::of(Value::Var(*v)));
                }
                Node::Sin(x) | Node::Cos(x) => {
                    if trig_done.insert(*x) {
                        lowering.sin_cos(&[*x]);
                    }
                }
                Node::Sum { constant, terms }
                    if constant.get() == 0.0 && terms.len() == 1 && terms[0].1.get() == -1.0 =>
                {
                    lowering.refs[i] = Some(r(&lowering, terms[0].0).neg());
                }
                _ => {
                    let op = match (plan.sums.get(&id), plan.prods.get(&id), node) {
                        _ if plan.summed.contains_key(&id) => Op::Sum {
                            terms: plan.summed[&id]
                                .terms
                                .iter()
                                .map(|&(t, c)| (term(&lowering, &sum_temps, t), c))
                                .collect(),
                            constant: plan.summed[&id].constant,
                        },
                        _ if plan.factored.contains_key(&id) => Op::Prod(
                            plan.factored[&id]
                                .iter()
                                .map(|&f| factor(&lowering, &shared_temps, f))
                                .collect(),
                        ),
                        (Some(p), _, _) => Op::Sum {
                            terms: std::iter::once((r(&lowering, p.base), p.scale))
                                .chain(p.rest.iter().map(|&(t, c)| (r(&lowering, t), c)))
                                .collect(),
                            constant: p.constant,
                        },
                        (_, Some(p), _) => Op::Prod(
                            std::iter::once(r(&lowering, p.base))
                                .chain(p.rest.iter().flat_map(|&(f, e)| {
                                    std::iter::repeat_n(r(&lowering, f), e as usize)
                                }))
                                .collect(),
                        ),
                        (_, _, Node::Sum { constant, terms })
                            if terms.len() == 1 && constant.get() == 0.0 =>
                        {
                            Op::Scale(r(&lowering, terms[0].0), terms[0].1.get())
                        }
                        (_, _, Node::Sum { constant, terms }) => Op::Sum {
                            terms: terms
                                .iter()
                                .map(|&(t, c)| (r(&lowering, t), c.get()))
                                .collect(),
                            constant: constant.get(),
                        },
                        (_, _, Node::Prod(factors)) if factors[0].1 < 0 => {
                            Op::Recip(r(&lowering, factors[0].0))
                        }
                        (_, _, Node::Prod(factors)) => Op::Prod(
                            factors
                                .iter()
                                .flat_map(|&(f, e)| {
                                    std::iter::repeat_n(r(&lowering, f), e.max(0) as usize)
                                })
                                .collect(),
                        ),
                        (_, _, Node::Sqrt(x)) => Op::Sqrt(r(&lowering, *x)),
                        (_, _, Node::Max(a, b)) => Op::Max(r(&lowering, *a), r(&lowering, *b)),
                        (_, _, Node::Min(a, b)) => Op::Min(r(&lowering, *a), r(&lowering, *b)),
                        (_, _, Node::Const(_) | Node::Var(_) | Node::Sin(_) | Node::Cos(_)) => {
                            unreachable!("handled above")
                        }
                    };
                    let temp = lowering.temps;
                    lowering.temps += 1;
                    lowering.program.stmts.push(Stmt::Let { temp, op });
                    lowering.refs[i] = Some(Operand::of(Value::Temp(temp)));
                }
            }
        }
        let mut program = lowering.program;
        program.outputs = roots
            .iter()
            .map(|r| lowering.refs[r.index()].expect("a root is evaluated"))
            .collect();
        program.contract();
        program.blocks = program.split();
        program
    }

    /// Marks the temporaries written inside the sum that reads them
    /// ([`Program::inline`]).
    fn contract(&mut self) {
        self.defs = Vec::with_capacity(self.stmts.len());
        for (k, s) in self.stmts.iter().enumerate() {
            if let Stmt::Let { temp, .. } = s {
                debug_assert_eq!(*temp, self.defs.len(), "temporaries in statement order");
                self.defs.push(k);
            }
        }
        self.inline = vec![false; self.defs.len()];
        // Reads of each temporary (an output counts as two: always bound).
        let mut reads = vec![0u32; self.defs.len()];
        let mut leaves = Vec::new();
        for k in 0..self.stmts.len() {
            leaves.clear();
            self.reads(k, &mut leaves);
            for o in &leaves {
                if let Value::Temp(t) = o.value {
                    reads[t] += 1;
                }
            }
        }
        for o in &self.outputs {
            if let Value::Temp(t) = o.value {
                reads[t] += 2;
            }
        }
        let mut inline = vec![false; self.defs.len()];
        for s in &self.stmts {
            let Stmt::Let {
                op: Op::Sum { terms, .. },
                ..
            } = s
            else {
                continue;
            };
            let coefficients: Vec<f64> = terms.iter().map(|t| t.1).collect();
            let common = cost::common_coefficient(&coefficients).is_some();
            for (x, c) in terms {
                let Value::Temp(t) = x.value else { continue };
                let product = match &self.stmts[self.defs[t]] {
                    Stmt::Let {
                        op: Op::Prod(f), ..
                    } => f.len() >= 2,
                    Stmt::Let {
                        op: Op::Scale(_, c),
                        ..
                    } => *c != -1.0,
                    _ => false,
                };
                if product && reads[t] == 1 && (common || c.abs() == 1.0) {
                    inline[t] = true;
                }
            }
        }
        self.inline = inline;
    }

    /// How statement `k` is evaluated (`None`: a `sin_cos` call).
    pub fn tree(&self, k: usize) -> Option<Tree> {
        let Stmt::Let { op, .. } = &self.stmts[k] else {
            return None;
        };
        Some(match op {
            Op::Scale(x, c) if *c == -1.0 => Tree::Leaf(x.neg()),
            Op::Scale(x, c) => Tree::Mul(
                Box::new(Tree::Leaf(Operand::of(Value::Const(*c)))),
                Box::new(Tree::Leaf(*x)),
            ),
            Op::Prod(factors) => product_tree(factors),
            Op::Recip(x) => Tree::Recip(*x),
            Op::Sqrt(x) => Tree::Sqrt(*x),
            Op::Max(a, b) => Tree::Max(*a, *b),
            Op::Min(a, b) => Tree::Min(*a, *b),
            Op::Sum { terms, constant } => {
                let coefficients: Vec<f64> = terms.iter().map(|t| t.1).collect();
                let common = cost::common_coefficient(&coefficients);
                let parts: Vec<Part> = terms
                    .iter()
                    .map(|&(x, c)| {
                        let sub = c < 0.0;
                        match self.inlined(x) {
                            Some((a, b)) => Part::Product(if sub { a.neg() } else { a }, b),
                            None if common.is_none() && c.abs() != 1.0 => {
                                Part::Product(Tree::Leaf(Operand::of(Value::Const(c))), x)
                            }
                            None => Part::Plain(x, sub),
                        }
                    })
                    .collect();
                let number = |x: f64| Operand::of(Value::Const(x));
                match common {
                    // `m · (±x ± y …) + constant`.
                    Some(m) => {
                        let m = Box::new(Tree::Leaf(number(m)));
                        let inner = Box::new(fold(parts));
                        if *constant == 0.0 {
                            Tree::Mul(m, inner)
                        } else {
                            Tree::MulAdd(m, inner, Box::new(Tree::Leaf(number(*constant))))
                        }
                    }
                    // `±c₀·x₀ ± … ± |constant|`.
                    None => {
                        let mut parts = parts;
                        if *constant != 0.0 {
                            parts.push(Part::Plain(number(constant.abs()), *constant < 0.0));
                        }
                        fold(parts)
                    }
                }
            }
        })
    }

    /// The product `a · b` (sign included) an inlined temporary read as `x`
    /// stands for.
    fn inlined(&self, x: Operand) -> Option<(Tree, Operand)> {
        let Value::Temp(t) = x.value else {
            return None;
        };
        if !self.inline[t] {
            return None;
        }
        let (a, b) = match &self.stmts[self.defs[t]] {
            Stmt::Let {
                op: Op::Prod(f), ..
            } => (product_tree(&f[..f.len() - 1]), f[f.len() - 1]),
            Stmt::Let {
                op: Op::Scale(y, c),
                ..
            } => (Tree::Leaf(Operand::of(Value::Const(*c))), *y),
            _ => unreachable!("only products and scaled values are inlined"),
        };
        Some((if x.negated { a.neg() } else { a }, b))
    }

    /// The operands statement `k` reads as emitted (an inlined statement
    /// reads nothing: its reader reads its factors).
    fn reads(&self, k: usize, out: &mut Vec<Operand>) {
        match &self.stmts[k] {
            Stmt::SinCos(range) => out.extend(self.angles[range.clone()].iter().map(|a| a.arg)),
            Stmt::Let { temp, .. } if self.inline.get(*temp) == Some(&true) => {}
            Stmt::Let { .. } => {
                if let Some(t) = self.tree(k) {
                    t.leaves(out);
                }
            }
        }
    }

    /// The number of `mul_add`s as emitted.
    pub fn mul_adds(&self) -> usize {
        (0..self.stmts.len())
            .filter(|&k| !self.is_inlined(k))
            .filter_map(|k| self.tree(k))
            .map(|t| t.mul_adds())
            .sum()
    }

    /// Statement `k` is an inlined temporary's (not emitted).
    pub fn is_inlined(&self, k: usize) -> bool {
        matches!(self.stmts[k], Stmt::Let { temp, .. } if self.inline[temp])
    }

    /// The critical path: the longest chain of dependent operations from
    /// the inputs to an output, each weighted by its latency
    /// ([`cost::LATENCY`]), as emitted; `fused`: each `mul_add` one
    /// operation (a build with FMA) rather than a multiplication and an
    /// addition.
    pub fn critical_path(&self, fused: bool) -> u32 {
        let mut temp_ready = vec![0u32; self.defs.len()];
        let mut angle_ready = vec![0u32; self.angles.len()];
        let at = |temp_ready: &[u32], angle_ready: &[u32], o: Operand| match o.value {
            Value::Var(_) | Value::Const(_) => 0,
            Value::Temp(t) => temp_ready[t],
            Value::Sin(a) | Value::Cos(a) => angle_ready[a],
        };
        for (k, s) in self.stmts.iter().enumerate() {
            match s {
                Stmt::SinCos(range) => {
                    let start = self.angles[range.clone()]
                        .iter()
                        .map(|a| at(&temp_ready, &angle_ready, a.arg))
                        .max()
                        .unwrap_or(0);
                    for a in range.clone() {
                        angle_ready[a] = start + cost::LATENCY.sin_cos;
                    }
                }
                Stmt::Let { temp, .. } if self.inline[*temp] => {}
                Stmt::Let { temp, .. } => {
                    let tree = self.tree(k).expect("a let has a tree");
                    temp_ready[*temp] = tree.ready(fused, &|o| at(&temp_ready, &angle_ready, o));
                }
            }
        }
        self.outputs
            .iter()
            .map(|&o| at(&temp_ready, &angle_ready, o))
            .max()
            .unwrap_or(0)
    }

    /// The operation counts of the whole program.
    pub fn cost(&self) -> OpCount {
        let mut count = OpCount::default();
        for s in &self.stmts {
            count += s.cost();
        }
        count
    }

    /// Groups a long body into blocks of [`BLOCK`] statements.
    ///
    /// Every `let` opens a scope nested in the previous one; with debuginfo
    /// (cargo's dev profile) rustc walks that nest recursively and overflows
    /// its stack near 3,000 `let`s in one function. A long body is therefore
    /// cut into blocks, each binding the values later statements (or the
    /// result) read. Liveness is by statement index.
    fn split(&self) -> Vec<Block> {
        if self.stmts.len() <= LONG_BODY {
            return Vec::new();
        }
        // The last statement reading each value (usize::MAX: an output).
        let mut temp_last = vec![None; self.stmts.len()];
        let mut sin_last = vec![None; self.angles.len()];
        let mut cos_last = vec![None; self.angles.len()];
        let mut note = |o: &Operand, k: usize| {
            let slot = match o.value {
                Value::Temp(t) => &mut temp_last[t],
                Value::Sin(a) => &mut sin_last[a],
                Value::Cos(a) => &mut cos_last[a],
                Value::Var(_) | Value::Const(_) => return,
            };
            *slot = Some(slot.map_or(k, |l: usize| l.max(k)));
        };
        let mut reads = Vec::new();
        for k in 0..self.stmts.len() {
            reads.clear();
            self.reads(k, &mut reads);
            for o in &reads {
                note(o, k);
            }
        }
        for o in &self.outputs {
            note(o, usize::MAX);
        }
        let read_after = |last: Option<usize>, end: usize| last.is_some_and(|l| l >= end);
        let mut blocks = Vec::new();
        for start in (0..self.stmts.len()).step_by(BLOCK) {
            let range = start..(start + BLOCK).min(self.stmts.len());
            let end = start + BLOCK;
            let mut live_out = Vec::new();
            for s in &self.stmts[range.clone()] {
                match s {
                    Stmt::Let { temp, .. } if self.inline[*temp] => {}
                    Stmt::Let { temp, .. } => {
                        if read_after(temp_last[*temp], end) {
                            live_out.push(Value::Temp(*temp));
                        }
                    }
                    Stmt::SinCos(angles) => {
                        for a in angles.clone() {
                            if self.angles[a].sin && read_after(sin_last[a], end) {
                                live_out.push(Value::Sin(a));
                            }
                            if self.angles[a].cos && read_after(cos_last[a], end) {
                                live_out.push(Value::Cos(a));
                            }
                        }
                    }
                }
            }
            blocks.push(Block {
                stmts: range,
                live_out,
            });
        }
        blocks
    }
}

/// State while lowering.
struct Lowering {
    refs: Vec<Option<Operand>>,
    program: Program,
    trig_nodes: HashMap<(Id, bool), Id>,
    temps: usize,
}

impl Lowering {
    fn operand(&self, id: Id) -> Operand {
        self.refs[id.index()].expect("operands are evaluated first")
    }

    /// One `sin_cos` statement over `args`.
    fn sin_cos(&mut self, args: &[Id]) {
        let first = self.program.angles.len();
        for &x in args {
            let a = self.program.angles.len();
            let arg = self.operand(x);
            let mut half = |is_sin: bool, value: Value| match self.trig_nodes.get(&(x, is_sin)) {
                Some(id) => {
                    self.refs[id.index()] = Some(Operand::of(value));
                    true
                }
                None => false,
            };
            let sin = half(true, Value::Sin(a));
            let cos = half(false, Value::Cos(a));
            self.program.angles.push(Angle { arg, sin, cos });
        }
        self.program
            .stmts
            .push(Stmt::SinCos(first..self.program.angles.len()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A long chain with values read far ahead: every value read after its
    /// block is bound by the block, and a block binds nothing else.
    #[test]
    fn blocks_bind_exactly_what_is_read_later() {
        let mut g = Graph::new();
        let q = g.var(Var::Q(0));
        let (s, c) = (g.sin(q), g.cos(q));
        let mut xs = vec![g.add(s, c)];
        for k in 1..2000 {
            let prev = xs[k - 1];
            let far = xs[k / 2];
            let m = g.mul(prev, far);
            xs.push(g.linear(0.5, &[(m, 1.0), (s, 2.0)]));
        }
        let roots = [xs[1999], xs[3], c];
        let p = Program::new(&g, &roots);
        assert!(p.stmts.len() > LONG_BODY);
        assert_eq!(p.blocks.len(), p.stmts.len().div_ceil(BLOCK));
        let defined_in = |v: Value| -> usize {
            p.stmts
                .iter()
                .position(|st| match (st, v) {
                    (Stmt::Let { temp, .. }, Value::Temp(t)) => *temp == t,
                    (Stmt::SinCos(r), Value::Sin(a) | Value::Cos(a)) => r.contains(&a),
                    _ => false,
                })
                .expect("a bound value")
        };
        let mut read_later = BTreeSet::new();
        for k in 0..p.stmts.len() {
            let mut reads = Vec::new();
            p.reads(k, &mut reads);
            for o in reads {
                if !matches!(o.value, Value::Var(_) | Value::Const(_))
                    && defined_in(o.value) / BLOCK != k / BLOCK
                {
                    read_later.insert(format!("{:?}", o.value));
                }
            }
        }
        for o in &p.outputs {
            read_later.insert(format!("{:?}", o.value));
        }
        let bound: BTreeSet<String> = p
            .blocks
            .iter()
            .flat_map(|b| b.live_out.iter().map(|v| format!("{v:?}")))
            .collect();
        assert_eq!(bound, read_later);
    }

    /// The counts follow the cost rules: a factored common coefficient counts
    /// one multiplication.
    #[test]
    fn statement_costs() {
        let mut g = Graph::new();
        let (a, b) = (g.var(Var::Q(0)), g.var(Var::Q(1)));
        let common = g.linear(0.0, &[(a, 3.0), (b, -3.0)]);
        let scaled = g.linear(1.0, &[(a, 3.0), (b, 2.0)]);
        let p = Program::new(&g, &[common, scaled]);
        let costs: Vec<OpCount> = p.stmts.iter().map(Stmt::cost).collect();
        assert_eq!(
            costs,
            [
                OpCount {
                    add: 1,
                    mul: 1,
                    ..OpCount::default()
                },
                OpCount {
                    add: 2,
                    mul: 2,
                    ..OpCount::default()
                }
            ]
        );
    }

    /// `qd0·qd0·s` and `qd0·qd0·c` share `qd0·qd0`, no node: three
    /// multiplications instead of four, the shared one first.
    #[test]
    fn a_pair_common_to_two_products_is_shared() {
        let mut g = Graph::new();
        let (qd, s, c) = (g.var(Var::Qd(0)), g.var(Var::Q(0)), g.var(Var::Q(1)));
        let x = g.product(&[qd, qd, s]);
        let y = g.product(&[qd, qd, c]);
        let p = Program::new(&g, &[x, y]);
        assert_eq!(p.cost().mul, 3);
        assert_eq!(p.stmts.len(), 3);
        let first = format!("{:?}", p.stmts[0]);
        assert!(
            first.contains("Qd(0)") && !first.contains("Q(0)"),
            "{first}"
        );
        let p = Program::new(&g, &[x]);
        assert_eq!(p.cost().mul, 2, "one product shares nothing");
        assert!(matches!(&p.stmts[..], [Stmt::Let { op: Op::Prod(f), .. }] if f.len() == 3));
    }

    /// Repeated rounds: `a·b·c·d` in three products shares `a·b`, then
    /// `(a·b)·c`, each saving.
    #[test]
    fn shared_pairs_nest() {
        let mut g = Graph::new();
        let v: Vec<_> = (0..6).map(|k| g.var(Var::Q(k))).collect();
        let roots: Vec<_> = (3..6)
            .map(|k| g.product(&[v[0], v[1], v[2], v[k]]))
            .collect();
        let p = Program::new(&g, &roots);
        // a·b, (a·b)·c, then one multiplication each.
        assert_eq!(p.cost().mul, 5);
    }

    /// `2a − 2b + c` and `3a − 3b + d` share `a − b`: one addition for it,
    /// one saved by each sum, and `2·(a − b)` no multiplication more.
    #[test]
    fn a_sub_sum_common_to_two_sums_is_shared() {
        let mut g = Graph::new();
        let v: Vec<_> = (0..4).map(|k| g.var(Var::Q(k))).collect();
        let x = g.linear(0.0, &[(v[0], 2.0), (v[1], -2.0), (v[2], 1.0)]);
        let y = g.linear(0.0, &[(v[0], 3.0), (v[1], -3.0), (v[3], 1.0)]);
        let p = Program::new(&g, &[x, y]);
        assert_eq!(p.cost().add, 3);
        assert_eq!(p.cost().mul, 2);
        assert!(
            matches!(&p.stmts[0], Stmt::Let { op: Op::Sum { terms, .. }, .. } if terms.len() == 2 && terms[1].1 == -1.0)
        );
    }
}
