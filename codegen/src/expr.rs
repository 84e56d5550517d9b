//! The expression graph: a hash-consed DAG of scalar nodes.
//!
//! Nodes live in one flat vector, children before parents, so the node list
//! is already a valid evaluation order and every node can be emitted as one
//! `let`. Equal nodes are stored once (hash-consing): building the same
//! subexpression twice returns the same [`Id`].
//!
//! Nodes are kept in a canonical form by the constructors in
//! `crate::simplify`: sums are flat linear combinations `c0 + Σ cᵢ·xᵢ`
//! sorted by operand, products are flat power products `Π xᵢ^eᵢ` sorted by
//! operand, constants are folded. This module holds only the data and the
//! interning; the rules live in `simplify`.

use std::collections::HashMap;
use std::fmt;

/// A node handle: an index into [`Graph::nodes`].
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(pub(crate) u32);

impl Id {
    /// The node's position in the graph (also its topological rank).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A constant, hashed and compared by its bits (`-0.0` stored as `0.0`, every
/// NaN as one canonical NaN).
#[derive(Copy, Clone, PartialEq, Eq, Hash)]
pub struct Num(u64);

impl Num {
    /// Wraps a value; `-0.0` becomes `0.0`. Non-finite constants arise from
    /// folding degenerate models (a zero pivot of a massless chain); they are
    /// kept, so the generated code yields the same infinities and NaNs the
    /// arithmetic would.
    pub fn new(x: f64) -> Num {
        Num(if x == 0.0 {
            0
        } else if x.is_nan() {
            f64::NAN.to_bits()
        } else {
            x.to_bits()
        })
    }

    /// The value.
    pub fn get(self) -> f64 {
        f64::from_bits(self.0)
    }
}

impl fmt::Debug for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", self.get())
    }
}

/// An input of a generated function.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Var {
    /// Joint position `q[i]`.
    Q(u16),
    /// Joint velocity `qd[i]`.
    Qd(u16),
    /// Joint acceleration `qdd[i]`.
    Qdd(u16),
    /// A named extra input (control-law inputs, gains), by slot.
    Input(u16),
}

/// One scalar operation.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant.
    Const(Num),
    /// A function input.
    Var(Var),
    /// `constant + Σ coefficient·term`: terms sorted by id, distinct, no zero
    /// coefficient, no term a constant, a term that is itself a sum only with
    /// a coefficient other than ±1 (`c·(a + b)` is kept as one product).
    Sum {
        /// The constant term.
        constant: Num,
        /// `(term, coefficient)` pairs.
        terms: Box<[(Id, Num)]>,
    },
    /// `Π factor^exponent`: factors sorted by id, distinct, positive exponents,
    /// no factor a constant, a product or a scaled term; or a reciprocal
    /// `[(x, -1)]`, which other products use as an atom.
    Prod(Box<[(Id, i32)]>),
    /// `sin(x)`.
    Sin(Id),
    /// `cos(x)`.
    Cos(Id),
    /// `sqrt(x)`.
    Sqrt(Id),
    /// `max(a, b)` (a `maxsd`, no branch).
    Max(Id, Id),
    /// `min(a, b)`.
    Min(Id, Id),
}

impl Node {
    /// The node's operands, in order.
    pub fn children(&self) -> Vec<Id> {
        match self {
            Node::Const(_) | Node::Var(_) => Vec::new(),
            Node::Sum { terms, .. } => terms.iter().map(|&(t, _)| t).collect(),
            Node::Prod(factors) => factors.iter().map(|&(f, _)| f).collect(),
            Node::Sin(x) | Node::Cos(x) | Node::Sqrt(x) => vec![*x],
            Node::Max(a, b) | Node::Min(a, b) => vec![*a, *b],
        }
    }
}

/// The hash-consed DAG.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    interned: HashMap<Node, Id>,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Graph {
        Graph::default()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when no node was built yet.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind an id.
    pub fn node(&self, id: Id) -> &Node {
        &self.nodes[id.index()]
    }

    /// All nodes, children before parents.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// Stores `node` (already canonical) once; returns its id.
    pub(crate) fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.interned.get(&node) {
            return id;
        }
        let id = Id(u32::try_from(self.nodes.len()).expect("expression graph exceeds 2^32 nodes"));
        self.nodes.push(node.clone());
        self.interned.insert(node, id);
        id
    }

    /// The constant value of `id`, if it is a constant.
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(c) => Some(c.get()),
            _ => None,
        }
    }

    /// True when `id` is the constant `x`.
    pub fn is_const(&self, id: Id, x: f64) -> bool {
        self.as_const(id) == Some(x)
    }

    /// Marks every node reachable from `roots`.
    pub fn reachable(&self, roots: &[Id]) -> Vec<bool> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            stack.extend(self.node(id).children());
        }
        seen
    }

    /// Evaluates every node up to the highest root; `input` gives each variable's value.
    ///
    /// The interpreter used by tests to check the symbolic algorithms without
    /// compiling emitted code.
    pub fn eval(&self, roots: &[Id], input: &dyn Fn(Var) -> f64) -> Vec<f64> {
        let live = self.reachable(roots);
        let mut value = vec![0.0; self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            if !live[i] {
                continue;
            }
            value[i] = match node {
                Node::Const(c) => c.get(),
                Node::Var(v) => input(*v),
                Node::Sum { constant, terms } => {
                    terms.iter().fold(constant.get(), |acc, &(t, c)| {
                        acc + c.get() * value[t.index()]
                    })
                }
                Node::Prod(factors) => factors
                    .iter()
                    .map(|&(f, e)| value[f.index()].powi(e))
                    .product(),
                Node::Sin(x) => value[x.index()].sin(),
                Node::Cos(x) => value[x.index()].cos(),
                Node::Sqrt(x) => value[x.index()].sqrt(),
                Node::Max(a, b) => value[a.index()].max(value[b.index()]),
                Node::Min(a, b) => value[a.index()].min(value[b.index()]),
            };
        }
        roots.iter().map(|r| value[r.index()]).collect()
    }
}
