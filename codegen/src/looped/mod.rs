//! Looped emission: a function as loops over the robot's bodies instead of
//! straight-line code, for robots too large to unroll (issue #13; the plan
//! in docs/DESIGN.md).
//!
//! The per-body step of an algorithm is the one `dynamics` runs for
//! every body when it unrolls (`dynamics::joint_step`, `spin_matrix`,
//! `body_force`, `force_to_parent`), here called once on a graph of its own
//! with every input a variable (`Var::Input` slots: the parent's state, the
//! body's placement, the joint's sine and cosine, its rates, its mass
//! properties), simplified and lowered like any function, and printed as the
//! body of a loop over a `const` table of the bodies
//! (`LOOPED_BODIES: [kinodyn::looped::Body; B]`, an associated constant of
//! the robot). One trace per joint kind (revolute, prismatic) and per
//! variant of the pass (τ, `C q̇ + g`, `g`); the loop chooses by the table's
//! `prismatic` flag.
//!
//! Served: `inverse_dynamics`, `nonlinear_effects`, `gravity`
//! (`newton_euler`); `mass_matrix` (the composite-rigid-body algorithm:
//! composites summed leaves to root, then each body's unit momentum paired
//! with its ancestors' axes in the world frame; `crba`);
//! `forward_dynamics`: the articulated-body algorithm (`aba`, `O(n)`)
//! where every DoF drives one body, else (mimic joints) `H q̈ = τ − C q̇ − g`
//! with `H` factorised from the last row up as `Lᵀ D L`, skipping the
//! entries that are exactly zero (no fill-in on a tree, so `O(n d²)` for
//! depth `d`); `coriolis` (`coriolis`); `centroidal_map` (the composites
//! and unit momenta of `crba`, about the centre of mass: `centroidal`);
//! the regressors (each body's unit-parameter forces in the world paired
//! with the axes on its path; the base and Slotine–Li ones on the base
//! columns: `regressor`); and the derivatives
//! (`derivatives`: tangents of the traced steps). On a fixed base, in
//! `f64`. The state arrays (`B + 1` entries, the last one
//! the base at rest or accelerating at `−g`) live on the stack; no
//! allocation, and the table's indices are within its arrays by
//! construction, so no index check can fail.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics;
use crate::emit;
use crate::expr::{Graph, Id, Var};
use crate::functions::Kind;
use crate::lower::Program;
use crate::vec3::{M3, V3};
use kinodyn_model::JointKind;

mod aba;
mod centroidal;
mod coriolis;
mod crba;
mod derivatives;
mod newton_euler;
mod regressor;

use regressor::Variant;

/// The functions with a looped form.
pub const SERVED: [Kind; 14] = [
    Kind::MassMatrix,
    Kind::Coriolis,
    Kind::Gravity,
    Kind::InverseDynamics,
    Kind::NonlinearEffects,
    Kind::ForwardDynamics,
    Kind::GravityDerivatives,
    Kind::InverseDynamicsDerivatives,
    Kind::InverseMassMatrix,
    Kind::ForwardDynamicsDerivatives,
    Kind::CentroidalMap,
    Kind::Regressor,
    Kind::BaseRegressor,
    Kind::AdaptiveRegressor,
];

/// The private helpers that the looped functions of `kinds` call (emitted
/// once in the robot's `impl`, next to [`table`]).
pub fn shared(backend: &dyn Backend, canon: &Canonical, kinds: &[Kind]) -> TokenStream {
    if kinds.iter().any(|&k| coriolis::calls_shared(k)) {
        coriolis::shared(backend, canon)
    } else {
        TokenStream::new()
    }
}

/// Whether `kind` has a looped form.
pub fn serves(kind: Kind) -> bool {
    SERVED.contains(&kind)
}

/// A traced step's inputs: each a `Var::Input` slot bound, in the loop, to
/// a Rust expression.
pub(super) struct Trace {
    pub(super) graph: Graph,
    slots: Vec<TokenStream>,
    /// The tangent of each slot's input, where it has one (for
    /// [`Trace::emit_tangent`]).
    tangents: Vec<Option<Id>>,
    /// The joint angle's inputs as [`local_transform`] read them: `[s, c]`
    /// (revolute) or `[theta]` (prismatic).
    angle: Vec<Id>,
}

impl Trace {
    pub(super) fn new() -> Trace {
        Trace {
            graph: Graph::new(),
            slots: Vec::new(),
            tangents: Vec::new(),
            angle: Vec::new(),
        }
    }

    /// Gives the input `x` (a slot) the tangent `dx`.
    pub(super) fn set_tangent(&mut self, x: Id, dx: Id) {
        if let crate::expr::Node::Var(Var::Input(slot)) = *self.graph.node(x) {
            let slot = usize::from(slot);
            if self.tangents.len() <= slot {
                self.tangents.resize(slot + 1, None);
            }
            self.tangents[slot] = Some(dx);
        }
    }

    /// Gives each input of `x` the tangent read from `name` at the same
    /// indices (`name[k]` for a slice of inputs read as `x_name[k]`).
    pub(super) fn tangent_array(&mut self, x: &[Id], name: &TokenStream) {
        for (k, &xk) in x.iter().enumerate() {
            let kl = Literal::usize_unsuffixed(k);
            let dx = self.input(quote! { #name[#kl] });
            self.set_tangent(xk, dx);
        }
    }

    /// [`Trace::tangent_array`] for a 3 × 3 matrix read as `name[r][c]`.
    pub(super) fn tangent_matrix(&mut self, x: &M3, name: &TokenStream) {
        for (r, row) in x.iter().enumerate() {
            let rl = Literal::usize_unsuffixed(r);
            self.tangent_array(row, &quote! { #name[#rl] });
        }
    }

    /// Gives the joint's angle as [`local_transform`] reads it (`s` and `c`,
    /// or `theta`) the tangent read as `dtheta`: `ds = c·dθ`, `dc = −s·dθ`.
    pub(super) fn tangent_joint(&mut self, dtheta: TokenStream) {
        let d = self.input(dtheta);
        match self.angle[..] {
            [s, c] => {
                let ds = self.graph.mul(c, d);
                let sd = self.graph.mul(s, d);
                let dc = self.graph.neg(sd);
                self.set_tangent(s, ds);
                self.set_tangent(c, dc);
            }
            [theta] => self.set_tangent(theta, d),
            _ => {}
        }
    }

    /// The derivatives of `roots` along the inputs' tangents (inputs
    /// without one held fixed), lowered and printed as [`Trace::emit`].
    pub(super) fn emit_tangent(
        &mut self,
        backend: &dyn Backend,
        roots: &[Id],
        targets: &[TokenStream],
    ) -> (TokenStream, bool) {
        let tangents = self.tangents.clone();
        let d = self.graph.directional_all(roots, &|v| match v {
            Var::Input(slot) => tangents.get(usize::from(slot)).copied().flatten(),
            _ => None,
        });
        self.emit(backend, &d, targets)
    }

    /// A scalar input read as `expr`.
    pub(super) fn input(&mut self, expr: TokenStream) -> Id {
        let slot = self.slots.len() as u16;
        self.slots.push(expr);
        self.graph.var(Var::Input(slot))
    }

    /// A vector input read as `name[0..3]`.
    pub(super) fn vector(&mut self, name: &TokenStream) -> V3 {
        [0, 1, 2].map(|k| {
            let k = Literal::usize_unsuffixed(k);
            self.input(quote! { #name[#k] })
        })
    }

    /// An array input read as `name[0..len]`.
    pub(super) fn array<const L: usize>(&mut self, name: &TokenStream) -> [Id; L] {
        std::array::from_fn(|k| {
            let k = Literal::usize_unsuffixed(k);
            self.input(quote! { #name[#k] })
        })
    }

    /// A matrix input read as `name[row][col]`.
    pub(super) fn matrix(&mut self, name: &TokenStream) -> M3 {
        [0, 1, 2].map(|r| {
            let r = Literal::usize_unsuffixed(r);
            self.vector(&quote! { #name[#r] })
        })
    }

    /// The step lowered and printed: the statements, and the outputs
    /// assigned to `targets` (one place per output, in order).
    pub(super) fn emit(
        &self,
        backend: &dyn Backend,
        roots: &[Id],
        targets: &[TokenStream],
    ) -> (TokenStream, bool) {
        let program = Program::new(&self.graph, roots);
        let (stmts, outputs) =
            emit::straight_line(backend, &program, &|k| self.slots[usize::from(k)].clone());
        let assign = targets
            .iter()
            .zip(outputs)
            .map(|(t, v)| quote! { #t = #v; });
        (quote! { #(#stmts)* #(#assign)* }, program.mul_adds() > 0)
    }
}

/// `[a, b, c]` of each place's three entries, for assignments.
pub(super) fn places(name: &str, index: &TokenStream, len: usize) -> Vec<TokenStream> {
    let name = format_ident!("{}", name);
    (0..len)
        .map(|k| {
            let k = Literal::usize_unsuffixed(k);
            quote! { #name[#index][#k] }
        })
        .collect()
}

/// The places `name[0..len]`.
pub(super) fn flat_places(name: &str, len: usize) -> Vec<TokenStream> {
    let name = format_ident!("{}", name);
    (0..len)
        .map(|k| {
            let k = Literal::usize_unsuffixed(k);
            quote! { #name[#k] }
        })
        .collect()
}

/// The places of a 3 × 3 state `name[index][r][c]`, row-major.
pub(super) fn matrix_places(name: &str, index: &TokenStream) -> Vec<TokenStream> {
    let name = format_ident!("{}", name);
    (0..9)
        .map(|k| {
            let (r, c) = (
                Literal::usize_unsuffixed(k / 3),
                Literal::usize_unsuffixed(k % 3),
            );
            quote! { #name[#index][#r][#c] }
        })
        .collect()
}

/// The robot's body table, `LOOPED_BODIES` (an associated constant).
pub fn table(canon: &Canonical) -> TokenStream {
    let b = canon.bodies.len();
    let count = Literal::usize_unsuffixed(b);
    let lit = |x: f64| emit::literal(x);
    let v = |x: [f64; 3]| {
        let x = x.map(lit);
        quote! { [#(#x),*] }
    };
    let m = |x: [[f64; 3]; 3]| {
        let rows = x.map(v);
        quote! { [#(#rows),*] }
    };
    let rows = canon.bodies.iter().map(|body| {
        let parent = Literal::usize_unsuffixed(body.parent.unwrap_or(b));
        let dof = Literal::usize_unsuffixed(body.dof);
        let (multiplier, offset) = (lit(body.multiplier), lit(body.offset));
        let prismatic = body.kind == JointKind::Prismatic;
        let (rotation, translation) = (m(body.rotation), v(body.translation));
        let (mass, first_moment, inertia) = (lit(body.mass), v(body.first_moment), m(body.inertia));
        quote! {
            ::kinodyn::looped::Body {
                parent: #parent,
                dof: #dof,
                multiplier: #multiplier,
                offset: #offset,
                prismatic: #prismatic,
                rotation: #rotation,
                translation: #translation,
                mass: #mass,
                first_moment: #first_moment,
                inertia: #inertia,
            }
        }
    });
    quote! {
        /// The bodies of the looped functions, in the generator's canonical
        /// frames (`kinodyn::looped`).
        #[doc(hidden)]
        pub const LOOPED_BODIES: [::kinodyn::looped::Body; #count] = [#(#rows),*];
    }
}

/// A body's placement in the world from its parent's and its transform
/// (parent ← body).
pub(super) fn world_placement(g: &mut Graph, (pr, pp): (M3, V3), (r, t): (M3, V3)) -> (M3, V3) {
    let lever = g.m_v(&pr, t);
    (g.m_m(&pr, &r), g.v_add(pp, lever))
}

/// The body's transform (parent ← body) on the trace, from `b.rotation`,
/// `b.translation` and the joint's `s`, `c` (revolute) or `theta`.
pub(super) fn local_transform(t: &mut Trace, kind: JointKind) -> (M3, V3) {
    let placement = t.matrix(&quote! { b.rotation });
    let origin = t.vector(&quote! { b.translation });
    match kind {
        JointKind::Prismatic => {
            let theta = t.input(quote! { theta });
            t.angle = vec![theta];
            let g = &mut t.graph;
            let axis = [placement[0][2], placement[1][2], placement[2][2]];
            let shift = g.v_mul(theta, axis);
            (placement, g.v_add(origin, shift))
        }
        _ => {
            let s = t.input(quote! { s });
            let c = t.input(quote! { c });
            t.angle = vec![s, c];
            let g = &mut t.graph;
            let one = g.constant(1.0);
            let zero = g.constant(0.0);
            let ns = g.neg(s);
            let rz = [[c, ns, zero], [s, c, zero], [zero, zero, one]];
            (g.m_m(&placement, &rz), origin)
        }
    }
}

/// A loop body's step chosen by the body's joint kind: the prismatic
/// step, or the revolute one after the sine and cosine of `theta`.
pub(super) fn by_joint(prismatic: &TokenStream, revolute: &TokenStream) -> TokenStream {
    quote! {
        if b.prismatic {
            #prismatic
        } else {
            let (s, c) = ::kinodyn::math::sin_cos(theta);
            #revolute
        }
    }
}

/// The places of the state arrays `name[index]` of each `(name, len)`, in
/// order: `len` 9 a 3 × 3 matrix (`name[index][r][c]`), else `len` entries.
pub(super) fn state_places(index: &TokenStream, fields: &[(&str, usize)]) -> Vec<TokenStream> {
    fields
        .iter()
        .flat_map(|&(name, len)| {
            if len == 9 {
                matrix_places(name, index)
            } else {
                places(name, index, len)
            }
        })
        .collect()
}

/// The signature, docs and prelude around a looped body.
#[allow(clippy::too_many_arguments)]
pub(super) fn wrap(
    backend: &dyn Backend,
    name: &proc_macro2::Ident,
    b: usize,
    doc: &str,
    params: &[TokenStream],
    ret: &TokenStream,
    body: &TokenStream,
    fused: bool,
) -> TokenStream {
    let body = over_table(backend, b, body, fused);
    delegate(name, b, doc, params, ret, &body)
}

/// `body` with what it reads: `bodies` (the `b` entries of
/// `LOOPED_BODIES`), their count `B`, and `mul_add` where it fuses.
pub(super) fn over_table(
    backend: &dyn Backend,
    b: usize,
    body: &TokenStream,
    fused: bool,
) -> TokenStream {
    let bl = Literal::usize_unsuffixed(b);
    let prelude = if fused {
        backend.mul_add_prelude()
    } else {
        TokenStream::new()
    };
    quote! {
        #prelude
        const B: usize = #bl;
        let bodies = &Self::LOOPED_BODIES;
        #body
    }
}

/// A looped function's signature and doc around `body`, which may call a
/// shared helper ([`shared`]) instead of reading the table itself.
pub(super) fn delegate(
    name: &proc_macro2::Ident,
    b: usize,
    doc: &str,
    params: &[TokenStream],
    ret: &TokenStream,
    body: &TokenStream,
) -> TokenStream {
    let doc = format!(
        " {} Looped over the {b} bodies of `LOOPED_BODIES` (the per-body steps traced once and simplified; `emission = looped`).",
        crate::text::comment(doc)
    );
    quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = " Joint vectors are indexed in `JOINT_NAMES` order; SI units (rad, m, s, kg, N, N m); matrices are row-major `[row][column]`."]
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, clippy::too_many_lines, clippy::needless_range_loop, clippy::many_single_char_names, clippy::float_cmp, clippy::type_complexity)]
        #[must_use]
        pub fn #name(#(#params),*) -> #ret {
            #body
        }
    }
}

/// A looped function of [`SERVED`], with the signature and doc of its
/// registry entry.
///
/// `base_columns` are the base regressor's columns (`BASE_COLUMNS`), for
/// `base_regressor`.
pub fn function(
    backend: &dyn Backend,
    canon: &Canonical,
    model: &kinodyn_model::Model,
    base_columns: &[usize],
    kind: Kind,
    doc: &str,
) -> TokenStream {
    match kind {
        Kind::Regressor => regressor::function(backend, canon, model, Variant::Full, doc),
        Kind::BaseRegressor => {
            regressor::function(backend, canon, model, Variant::Base(base_columns), doc)
        }
        Kind::AdaptiveRegressor => {
            regressor::function(backend, canon, model, Variant::Adaptive(base_columns), doc)
        }
        Kind::ForwardDynamics if aba::articulates(canon) => aba::function(backend, canon, doc),
        Kind::MassMatrix | Kind::ForwardDynamics => crba::function(backend, canon, kind, doc),
        Kind::Coriolis => coriolis::function(canon, doc),
        Kind::CentroidalMap => centroidal::function(backend, canon, doc),
        Kind::GravityDerivatives
        | Kind::InverseDynamicsDerivatives
        | Kind::InverseMassMatrix
        | Kind::ForwardDynamicsDerivatives => derivatives::function(backend, canon, kind, doc),
        _ => newton_euler::function(backend, canon, kind, doc),
    }
}

/// A force `(f, n)` read as `name[0..6]`.
pub(super) fn force_input(t: &mut Trace, name: &TokenStream) -> dynamics::Force {
    let x = t.array::<6>(name);
    ([x[0], x[1], x[2]], [x[3], x[4], x[5]])
}

pub(super) fn force_roots((f, n): dynamics::Force) -> impl Iterator<Item = Id> {
    f.into_iter().chain(n)
}
