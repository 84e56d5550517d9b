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
//! Served so far: `inverse_dynamics`, `nonlinear_effects`, `gravity`,
//! `mass_matrix` (the composite-rigid-body algorithm: composites summed
//! leaves to root, then each body's unit momentum carried up its path) and
//! `forward_dynamics`: the articulated-body algorithm (`articulated`, `O(n)`)
//! where every DoF drives one body, else (mimic joints) `H q̈ = τ − C q̇ − g`
//! with `H` factorised from the last row up as `Lᵀ D L`, skipping the entries
//! that are exactly zero (no fill-in on a tree, so `O(n d²)` for depth `d`);
//! on a fixed base, in `f64`. The state arrays (`B + 1` entries, the last one
//! the base at rest or accelerating at `−g`) live on the stack; no
//! allocation, and the table's indices are within its arrays by
//! construction, so no index check can fail.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::articulated;
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics::{self, MassProperties, Parent};
use crate::emit;
use crate::expr::{Graph, Id, Var};
use crate::functions::Kind;
use crate::lower::Program;
use crate::mass;
use crate::vec3::{M3, V3};
use kinodyn_model::JointKind;

/// The functions with a looped form.
pub const SERVED: [Kind; 5] = [
    Kind::MassMatrix,
    Kind::Gravity,
    Kind::InverseDynamics,
    Kind::NonlinearEffects,
    Kind::ForwardDynamics,
];

/// Whether `kind` has a looped form.
pub fn serves(kind: Kind) -> bool {
    SERVED.contains(&kind)
}

/// A traced step's inputs: each a `Var::Input` slot bound, in the loop, to
/// a Rust expression.
struct Trace {
    graph: Graph,
    slots: Vec<TokenStream>,
}

impl Trace {
    fn new() -> Trace {
        Trace {
            graph: Graph::new(),
            slots: Vec::new(),
        }
    }

    /// A scalar input read as `expr`.
    fn input(&mut self, expr: TokenStream) -> Id {
        let slot = self.slots.len() as u16;
        self.slots.push(expr);
        self.graph.var(Var::Input(slot))
    }

    /// A vector input read as `name[0..3]`.
    fn vector(&mut self, name: &TokenStream) -> V3 {
        [0, 1, 2].map(|k| {
            let k = Literal::usize_unsuffixed(k);
            self.input(quote! { #name[#k] })
        })
    }

    /// An array input read as `name[0..len]`.
    fn array<const L: usize>(&mut self, name: &TokenStream) -> [Id; L] {
        std::array::from_fn(|k| {
            let k = Literal::usize_unsuffixed(k);
            self.input(quote! { #name[#k] })
        })
    }

    /// A matrix input read as `name[row][col]`.
    fn matrix(&mut self, name: &TokenStream) -> M3 {
        [0, 1, 2].map(|r| {
            let r = Literal::usize_unsuffixed(r);
            self.vector(&quote! { #name[#r] })
        })
    }

    /// The step lowered and printed: the statements, and the outputs
    /// assigned to `targets` (one place per output, in order).
    fn emit(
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

/// Which Newton–Euler terms a pass has (τ, `C q̇ + g`, `g`).
#[derive(Clone, Copy)]
struct Terms {
    velocity: bool,
    accelerate: bool,
}

impl Terms {
    fn of(kind: Kind) -> Terms {
        match kind {
            Kind::InverseDynamics => Terms {
                velocity: true,
                accelerate: true,
            },
            Kind::NonlinearEffects => Terms {
                velocity: true,
                accelerate: false,
            },
            _ => Terms {
                velocity: false,
                accelerate: false,
            },
        }
    }
}

/// `[a, b, c]` of each place's three entries, for assignments.
fn places(name: &str, index: &TokenStream, len: usize) -> Vec<TokenStream> {
    let name = format_ident!("{}", name);
    (0..len)
        .map(|k| {
            let k = Literal::usize_unsuffixed(k);
            quote! { #name[#index][#k] }
        })
        .collect()
}

/// The places of the carried force `fv[0..3]`, `nv[0..3]`.
fn force_places() -> Vec<TokenStream> {
    ["fv", "nv"]
        .iter()
        .flat_map(|name| {
            let name = format_ident!("{}", name);
            (0..3).map(move |k| {
                let k = Literal::usize_unsuffixed(k);
                quote! { #name[#k] }
            })
        })
        .collect()
}

/// The places of a 3 × 3 state `name[index][r][c]`, row-major.
fn matrix_places(name: &str, index: &TokenStream) -> Vec<TokenStream> {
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

/// The forward step of one joint kind, traced: reads the parent's state
/// (`w`, `al`, `a`, `u` at `p`), the body's table entry `b`, the joint's
/// `s`, `c` (revolute) or `theta` (prismatic), `rate`, `acc`; writes the
/// body's state at `i`, its force `f`, `n` and its transform `rot`, `tr`.
fn forward_step(backend: &dyn Backend, kind: JointKind, terms: Terms) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let p = quote! { p };
    // One velocity field: `ωᵘ = ωʷ`.
    let w = t.vector(&quote! { w[#p] });
    let parent = Parent {
        wu: w,
        ww: w,
        al: t.vector(&quote! { al[#p] }),
        a: t.vector(&quote! { a[#p] }),
        u: t.matrix(&quote! { u[#p] }),
    };
    let local = local_transform(&mut t, kind);
    let rate = if terms.velocity {
        t.input(quote! { rate })
    } else {
        t.graph.constant(0.0)
    };
    let acc = terms.accelerate.then(|| t.input(quote! { acc }));
    let mass = t.input(quote! { b.mass });
    let first_moment = t.vector(&quote! { b.first_moment });
    let inertia = t.matrix(&quote! { b.inertia });
    let g = &mut t.graph;
    let (ww, al, a) = dynamics::joint_step(g, false, &parent, local, kind, (rate, rate), acc);
    let (u, products) = dynamics::spin_matrix(g, al, ww, ww);
    let mp = MassProperties::from_nodes(mass, first_moment, inertia);
    let (f, n) = dynamics::body_force(g, &mp, ww, ww, al, a, (&u, &products));
    let mut roots: Vec<Id> = Vec::new();
    roots.extend(ww);
    roots.extend(al);
    roots.extend(a);
    roots.extend(u.iter().flatten());
    roots.extend(f);
    roots.extend(n);
    roots.extend(local.0.iter().flatten());
    roots.extend(local.1);
    let i = quote! { i };
    let mut targets = places("w", &i, 3);
    targets.extend(places("al", &i, 3));
    targets.extend(places("a", &i, 3));
    targets.extend(matrix_places("u", &i));
    targets.extend(places("f", &i, 3));
    targets.extend(places("n", &i, 3));
    targets.extend(matrix_places("rot", &i));
    targets.extend(places("tr", &i, 3));
    t.emit(backend, &roots, &targets)
}

/// The backward step, traced: the body's force (`f`, `n` at `i`, about its
/// origin) carried to its parent's frame and origin, added at `p`.
fn backward_step(backend: &dyn Backend) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let f = t.vector(&quote! { f[#i] });
    let n = t.vector(&quote! { n[#i] });
    let r = t.matrix(&quote! { rot[#i] });
    let tr = t.vector(&quote! { tr[#i] });
    let fp0 = t.vector(&quote! { f[p] });
    let np0 = t.vector(&quote! { n[p] });
    let g = &mut t.graph;
    let (fp, np) = dynamics::force_to_parent(g, (r, tr), (f, n));
    let fsum = g.v_add(fp0, fp);
    let nsum = g.v_add(np0, np);
    let roots: Vec<Id> = fsum.into_iter().chain(nsum).collect();
    let p = quote! { p };
    let mut targets = places("f", &p, 3);
    targets.extend(places("n", &p, 3));
    t.emit(backend, &roots, &targets)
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

/// The joint transform step, traced: `rot`, `tr` at `i` (parent ← body)
/// from the table entry `b` and the joint's `s`, `c` or `theta`.
fn transform_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let local = local_transform(&mut t, kind);
    let roots: Vec<Id> = local.0.iter().flatten().copied().chain(local.1).collect();
    let i = quote! { i };
    let mut targets = matrix_places("rot", &i);
    targets.extend(places("tr", &i, 3));
    t.emit(backend, &roots, &targets)
}

/// The body's transform (parent ← body) on the trace, from `b.rotation`,
/// `b.translation` and the joint's `s`, `c` (revolute) or `theta`.
fn local_transform(t: &mut Trace, kind: JointKind) -> (M3, V3) {
    let placement = t.matrix(&quote! { b.rotation });
    let origin = t.vector(&quote! { b.translation });
    match kind {
        JointKind::Prismatic => {
            let theta = t.input(quote! { theta });
            let g = &mut t.graph;
            let axis = [placement[0][2], placement[1][2], placement[2][2]];
            let shift = g.v_mul(theta, axis);
            (placement, g.v_add(origin, shift))
        }
        _ => {
            let s = t.input(quote! { s });
            let c = t.input(quote! { c });
            let g = &mut t.graph;
            let one = g.constant(1.0);
            let zero = g.constant(0.0);
            let ns = g.neg(s);
            let rz = [[c, ns, zero], [s, c, zero], [zero, zero, one]];
            (g.m_m(&placement, &rz), origin)
        }
    }
}

/// The composite step, traced: body `i`'s composite (`cm`, `ch`, `ci`)
/// moved into its parent's frame by `rot`, `tr` and added to `p`'s.
fn composite_step(backend: &dyn Backend) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let p = quote! { p };
    let m = t.input(quote! { cm[#i] });
    let h = t.vector(&quote! { ch[#i] });
    let inertia = t.matrix(&quote! { ci[#i] });
    let r = t.matrix(&quote! { rot[#i] });
    let tr = t.vector(&quote! { tr[#i] });
    let pm = t.input(quote! { cm[#p] });
    let ph = t.vector(&quote! { ch[#p] });
    let pi = t.matrix(&quote! { ci[#p] });
    let g = &mut t.graph;
    let moved = mass::shift_mass_properties(g, (m, h, inertia), (&r, tr));
    let mut roots = vec![g.add(pm, moved.0)];
    roots.extend(g.v_add(ph, moved.1));
    for r in 0..3 {
        for c in 0..3 {
            roots.push(g.add(pi[r][c], moved.2[r][c]));
        }
    }
    let mut targets = vec![quote! { cm[#p] }];
    targets.extend(places("ch", &p, 3));
    targets.extend(matrix_places("ci", &p));
    t.emit(backend, &roots, &targets)
}

/// The unit momentum of body `i`'s composite for a unit rate of its joint
/// (`fv`, `nv`, body frame), traced per joint kind.
fn momentum_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let m = t.input(quote! { cm[#i] });
    let h = t.vector(&quote! { ch[#i] });
    let inertia = t.matrix(&quote! { ci[#i] });
    let g = &mut t.graph;
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    let ez = [zero, zero, one];
    let (f, n) = match kind {
        JointKind::Prismatic => ([zero, zero, m], g.cross(h, ez)),
        _ => (
            g.cross(ez, h),
            [inertia[0][2], inertia[1][2], inertia[2][2]],
        ),
    };
    let roots: Vec<Id> = f.into_iter().chain(n).collect();
    t.emit(backend, &roots, &force_places())
}

/// A force (`fv`, `nv`) about body `k`'s origin carried to its parent's
/// frame and origin (`rot`, `tr` at `k`), traced.
fn carry_step(backend: &dyn Backend) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let k = quote! { k };
    let f = t.vector(&quote! { fv });
    let n = t.vector(&quote! { nv });
    let r = t.matrix(&quote! { rot[#k] });
    let tr = t.vector(&quote! { tr[#k] });
    let (fp, np) = dynamics::force_to_parent(&mut t.graph, (r, tr), (f, n));
    let roots: Vec<Id> = fp.into_iter().chain(np).collect();
    t.emit(backend, &roots, &force_places())
}

/// Statements of the looped composite-rigid-body algorithm: `h`, the
/// `n × n` mass matrix, from `q` (and the joint transforms `rot`, `tr`).
fn crba_body(backend: &dyn Backend, n: usize) -> (TokenStream, bool) {
    let nl = Literal::usize_unsuffixed(n);
    let (rev, f1) = transform_step(backend, JointKind::Revolute);
    let (pri, f2) = transform_step(backend, JointKind::Prismatic);
    let (composite, f3) = composite_step(backend);
    let (mom_rev, f4) = momentum_step(backend, JointKind::Revolute);
    let (mom_pri, f5) = momentum_step(backend, JointKind::Prismatic);
    let (carry, f6) = carry_step(backend);
    let body = quote! {
        let mut rot = [[[0.0f64; 3]; 3]; B];
        let mut tr = [[0.0f64; 3]; B];
        // Composite mass, first moment and inertia of each subtree, in its
        // root body's frame (entry B collects the base's, unused).
        let mut cm = [0.0f64; B + 1];
        let mut ch = [[0.0f64; 3]; B + 1];
        let mut ci = [[[0.0f64; 3]; 3]; B + 1];
        for i in 0..B {
            let b = &bodies[i];
            let theta = b.multiplier * q[b.dof] + b.offset;
            if b.prismatic {
                #pri
            } else {
                let (s, c) = ::kinodyn::math::sin_cos(theta);
                #rev
            }
            cm[i] = b.mass;
            ch[i] = b.first_moment;
            ci[i] = b.inertia;
        }
        for i in (0..B).rev() {
            let p = bodies[i].parent;
            #composite
        }
        let mut h = [[0.0f64; #nl]; #nl];
        for i in 0..B {
            let b = &bodies[i];
            let mut fv = [0.0f64; 3];
            let mut nv = [0.0f64; 3];
            if b.prismatic {
                #mom_pri
            } else {
                #mom_rev
            }
            // Up the path: H[i's DoF][k's DoF] is the momentum along k's axis.
            let mut k = i;
            loop {
                let o = &bodies[k];
                let along = if o.prismatic { fv[2] } else { nv[2] };
                let weighted = b.multiplier * o.multiplier * along;
                h[b.dof][o.dof] += weighted;
                if k != i {
                    h[o.dof][b.dof] += weighted;
                }
                if o.parent == B {
                    break;
                }
                #carry
                k = o.parent;
            }
        }
    };
    (body, f1 || f2 || f3 || f4 || f5 || f6)
}

/// A looped `mass_matrix` or `forward_dynamics`.
fn composite(backend: &dyn Backend, canon: &Canonical, kind: Kind, doc: &str) -> TokenStream {
    let b = canon.bodies.len();
    let n = canon.dof;
    let nl = Literal::usize_unsuffixed(n);
    let (crba, fused) = crba_body(backend, n);
    let name = format_ident!("{}", kind.name());
    let (params, body, fused) = if kind == Kind::MassMatrix {
        (vec![quote! { q: &[f64; #nl] }], quote! { #crba h }, fused)
    } else {
        let (nle, fused_nle) = newton_euler_body(backend, canon, Terms::of(Kind::NonlinearEffects));
        (
            vec![
                quote! { q: &[f64; #nl] },
                quote! { qd: &[f64; #nl] },
                quote! { tau: &[f64; #nl] },
            ],
            quote! {
                let nle = { #nle tau_nle };
                let mut h = { #crba h };
                // H = Lᵀ D L from the last row up (Featherstone's LTDL), in
                // place: a row entry that is exactly zero (another branch) is
                // skipped, and none fills in; the inner update runs over the
                // whole row so that it vectorises.
                for k in (0..#nl).rev() {
                    let d = h[k][k];
                    for i in (0..k).rev() {
                        if h[k][i] != 0.0 {
                            let a = h[k][i] / d;
                            let (above, below) = h.split_at_mut(k);
                            let row_k = &mut below[0];
                            for (x, y) in above[i][..=i].iter_mut().zip(&row_k[..=i]) {
                                *x -= a * y;
                            }
                            row_k[i] = a;
                        }
                    }
                }
                let mut x = [0.0f64; #nl];
                for i in 0..#nl {
                    x[i] = tau[i] - nle[i];
                }
                // x = L⁻ᵀ x, then D⁻¹, then L⁻¹.
                for i in (0..#nl).rev() {
                    for j in 0..i {
                        if h[i][j] != 0.0 {
                            x[j] -= h[i][j] * x[i];
                        }
                    }
                }
                for i in 0..#nl {
                    x[i] /= h[i][i];
                }
                for i in 0..#nl {
                    for j in 0..i {
                        if h[i][j] != 0.0 {
                            x[i] -= h[i][j] * x[j];
                        }
                    }
                }
                x
            },
            fused || fused_nle,
        )
    };
    let ret = if kind == Kind::MassMatrix {
        quote! { [[f64; #nl]; #nl] }
    } else {
        quote! { [f64; #nl] }
    };
    wrap(backend, &name, b, doc, &params, &ret, &body, fused)
}

/// The signature, docs and prelude around a looped body.
#[allow(clippy::too_many_arguments)]
fn wrap(
    backend: &dyn Backend,
    name: &proc_macro2::Ident,
    b: usize,
    doc: &str,
    params: &[TokenStream],
    ret: &TokenStream,
    body: &TokenStream,
    fused: bool,
) -> TokenStream {
    let bl = Literal::usize_unsuffixed(b);
    let prelude = if fused {
        backend.mul_add_prelude()
    } else {
        TokenStream::new()
    };
    let doc = format!(
        " {} Looped over the {b} bodies of `LOOPED_BODIES` (the per-body steps traced once and simplified; `emission = looped`).",
        crate::text::comment(doc)
    );
    quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = " Joint vectors are indexed in `JOINT_NAMES` order; SI units (rad, m, s, kg, N, N m); matrices are row-major `[row][column]`."]
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, clippy::too_many_lines, clippy::needless_range_loop, clippy::many_single_char_names, clippy::float_cmp)]
        #[must_use]
        pub fn #name(#(#params),*) -> #ret {
            #prelude
            const B: usize = #bl;
            let bodies = &Self::LOOPED_BODIES;
            #body
        }
    }
}

/// A looped function of [`SERVED`], with the signature and doc of its
/// registry entry.
pub fn function(backend: &dyn Backend, canon: &Canonical, kind: Kind, doc: &str) -> TokenStream {
    match kind {
        Kind::ForwardDynamics if articulates(canon) => articulated_body(backend, canon, doc),
        Kind::MassMatrix | Kind::ForwardDynamics => composite(backend, canon, kind, doc),
        _ => newton_euler(backend, canon, kind, doc),
    }
}

/// Statements of a looped Newton–Euler pass with `terms`, ending with the
/// result in `tau_nle`.
fn newton_euler_body(
    backend: &dyn Backend,
    canon: &Canonical,
    terms: Terms,
) -> (TokenStream, bool) {
    let nl = Literal::usize_unsuffixed(canon.dof);
    let (revolute, fused_r) = forward_step(backend, JointKind::Revolute, terms);
    let (prismatic, fused_p) = forward_step(backend, JointKind::Prismatic, terms);
    let (backward, fused_b) = backward_step(backend);
    let gravity = canon.gravity.map(|x| emit::literal(-x));
    let rate = if terms.velocity {
        quote! { let rate = b.multiplier * qd[b.dof]; }
    } else {
        TokenStream::new()
    };
    let acc = if terms.accelerate {
        quote! { let acc = b.multiplier * qdd[b.dof]; }
    } else {
        TokenStream::new()
    };
    let body = quote! {
        // Per body, its frame: ω, α, the origin's acceleration, the
        // acceleration field U, the force (f, n) about its origin, and its
        // transform (parent ← body); entry B is the base.
        let mut w = [[0.0f64; 3]; B + 1];
        let mut al = [[0.0f64; 3]; B + 1];
        let mut a = [[0.0f64; 3]; B + 1];
        let mut u = [[[0.0f64; 3]; 3]; B + 1];
        let mut f = [[0.0f64; 3]; B + 1];
        let mut n = [[0.0f64; 3]; B + 1];
        let mut rot = [[[0.0f64; 3]; 3]; B];
        let mut tr = [[0.0f64; 3]; B];
        a[B] = [#(#gravity),*];
        for i in 0..B {
            let b = &bodies[i];
            let p = b.parent;
            let theta = b.multiplier * q[b.dof] + b.offset;
            #rate
            #acc
            if b.prismatic {
                #prismatic
            } else {
                let (s, c) = ::kinodyn::math::sin_cos(theta);
                #revolute
            }
        }
        let mut tau_nle = [0.0f64; #nl];
        for i in (0..B).rev() {
            let b = &bodies[i];
            let p = b.parent;
            let along = if b.prismatic { f[i][2] } else { n[i][2] };
            tau_nle[b.dof] += b.multiplier * along;
            #backward
        }
    };
    (body, fused_r || fused_p || fused_b)
}

/// A looped Newton–Euler function: `inverse_dynamics`, `nonlinear_effects`
/// or `gravity`.
fn newton_euler(backend: &dyn Backend, canon: &Canonical, kind: Kind, doc: &str) -> TokenStream {
    let terms = Terms::of(kind);
    let nl = Literal::usize_unsuffixed(canon.dof);
    let (body, fused) = newton_euler_body(backend, canon, terms);
    let mut params = vec![quote! { q: &[f64; #nl] }];
    if terms.velocity {
        params.push(quote! { qd: &[f64; #nl] });
    }
    if terms.accelerate {
        params.push(quote! { qdd: &[f64; #nl] });
    }
    let name = format_ident!("{}", kind.name());
    let body = quote! { #body tau_nle };
    wrap(
        backend,
        &name,
        canon.bodies.len(),
        doc,
        &params,
        &quote! { [f64; #nl] },
        &body,
        fused,
    )
}

/// Whether the articulated-body algorithm applies: every DoF drives one
/// body, with multiplier 1 (no mimic joints). Otherwise forward dynamics
/// factorises `H`.
fn articulates(canon: &Canonical) -> bool {
    let mut driven = vec![0usize; canon.dof];
    for body in &canon.bodies {
        if body.multiplier != 1.0 {
            return false;
        }
        driven[body.dof] += 1;
    }
    driven.iter().all(|&k| k == 1)
}

/// The ABA's first pass for one joint kind, traced: from the parent's
/// velocity `v[p]`, the table entry `b`, the joint's `s`, `c` or `theta`
/// and `rate`, the body's transform `rot`, `tr`, velocity `v`,
/// velocity-product acceleration `cv`, inertia `ia` (upper triangle) and
/// bias force `pa` at `i`.
fn aba_forward_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let parent_v = t.array::<6>(&quote! { v[p] });
    let local = local_transform(&mut t, kind);
    let rate = t.input(quote! { rate });
    let mass = t.input(quote! { b.mass });
    let first_moment = t.vector(&quote! { b.first_moment });
    let inertia = t.matrix(&quote! { b.inertia });
    let g = &mut t.graph;
    let rigid = articulated::Inertia::rigid(g, mass, first_moment, inertia);
    let moving = articulated::forward(g, parent_v, &local, kind, rate, &rigid);
    let mut roots: Vec<Id> = local.0.iter().flatten().copied().chain(local.1).collect();
    roots.extend(moving.v);
    roots.extend(moving.c);
    roots.extend(rigid.upper());
    roots.extend(moving.bias);
    let i = quote! { i };
    let mut targets = matrix_places("rot", &i);
    targets.extend(places("tr", &i, 3));
    targets.extend(places("v", &i, 6));
    targets.extend(places("cv", &i, 6));
    targets.extend(places("ia", &i, 21));
    targets.extend(places("pa", &i, 6));
    t.emit(backend, &roots, &targets)
}

/// The ABA's second pass for one joint kind, traced: body `i` articulated
/// at its joint (`ia`, `pa`, `cv` at `i`, the joint's `torque`), its
/// `uu`, `d_inv`, `uj` at `i`, and its inertia and bias added to `p`'s.
fn aba_project_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let (i, p) = (quote! { i }, quote! { p });
    let ia = articulated::Inertia::from_upper(&t.array::<21>(&quote! { ia[#i] }));
    let pa = t.array::<6>(&quote! { pa[#i] });
    let c = t.array::<6>(&quote! { cv[#i] });
    let torque = t.input(quote! { torque });
    let transform = (t.matrix(&quote! { rot[#i] }), t.vector(&quote! { tr[#i] }));
    let parent_ia = t.array::<21>(&quote! { ia[#p] });
    let parent_pa = t.array::<6>(&quote! { pa[#p] });
    let g = &mut t.graph;
    let x = articulated::project(g, &ia, pa, c, kind, torque);
    let moved = articulated::inertia_to_parent(g, &transform, &x.inertia).upper();
    let force = articulated::force_to_parent(g, &transform, x.bias);
    let mut roots: Vec<Id> = x.projection.u.to_vec();
    roots.push(x.projection.d_inv);
    roots.push(x.projection.torque);
    roots.extend((0..21).map(|k| g.add(parent_ia[k], moved[k])));
    roots.extend((0..6).map(|k| g.add(parent_pa[k], force[k])));
    let mut targets = places("uu", &i, 6);
    targets.push(quote! { d_inv[#i] });
    targets.push(quote! { uj[#i] });
    targets.extend(places("ia", &p, 21));
    targets.extend(places("pa", &p, 6));
    t.emit(backend, &roots, &targets)
}

/// The ABA's third pass for one joint kind, traced: from the parent's
/// acceleration `acc[p]`, the joint's acceleration `qdd[b.dof]` and the
/// body's `acc[i]`.
fn aba_accelerate_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let parent_a = t.array::<6>(&quote! { acc[p] });
    let transform = (t.matrix(&quote! { rot[#i] }), t.vector(&quote! { tr[#i] }));
    let c = t.array::<6>(&quote! { cv[#i] });
    let projection = articulated::Projection {
        u: t.array::<6>(&quote! { uu[#i] }),
        d_inv: t.input(quote! { d_inv[#i] }),
        torque: t.input(quote! { uj[#i] }),
    };
    let g = &mut t.graph;
    let (qdd, a) = articulated::accelerate(g, parent_a, &transform, kind, c, &projection);
    let mut roots = vec![qdd];
    roots.extend(a);
    let mut targets = vec![quote! { qdd[b.dof] }];
    targets.extend(places("acc", &i, 6));
    t.emit(backend, &roots, &targets)
}

/// A looped `forward_dynamics` by the articulated-body algorithm
/// ([`articulated`]): three passes over the bodies, `O(n)`.
fn articulated_body(backend: &dyn Backend, canon: &Canonical, doc: &str) -> TokenStream {
    let n = canon.dof;
    let nl = Literal::usize_unsuffixed(n);
    let steps = [JointKind::Revolute, JointKind::Prismatic].map(|kind| {
        [
            aba_forward_step(backend, kind),
            aba_project_step(backend, kind),
            aba_accelerate_step(backend, kind),
        ]
    });
    let fused = steps.iter().flatten().any(|(_, f)| *f);
    let [
        [(fwd_r, _), (proj_r, _), (acc_r, _)],
        [(fwd_p, _), (proj_p, _), (acc_p, _)],
    ] = steps;
    let gravity = canon.gravity.map(|x| emit::literal(-x));
    let body = quote! {
        // Per body, in its frame: transform (parent ← body), velocity,
        // velocity-product acceleration, articulated inertia (upper
        // triangle, row by row) and bias force; entry B is the base.
        let mut rot = [[[0.0f64; 3]; 3]; B];
        let mut tr = [[0.0f64; 3]; B];
        let mut v = [[0.0f64; 6]; B + 1];
        let mut cv = [[0.0f64; 6]; B];
        let mut ia = [[0.0f64; 21]; B + 1];
        let mut pa = [[0.0f64; 6]; B + 1];
        for i in 0..B {
            let b = &bodies[i];
            let p = b.parent;
            let theta = q[b.dof] + b.offset;
            let rate = qd[b.dof];
            if b.prismatic {
                #fwd_p
            } else {
                let (s, c) = ::kinodyn::math::sin_cos(theta);
                #fwd_r
            }
        }
        // Leaves to root: each body articulated at its joint (U = IA S,
        // 1/D, u = τ − Sᵀ pA) and added to its parent.
        let mut uu = [[0.0f64; 6]; B];
        let mut d_inv = [0.0f64; B];
        let mut uj = [0.0f64; B];
        for i in (0..B).rev() {
            let b = &bodies[i];
            let p = b.parent;
            let torque = tau[b.dof];
            if b.prismatic {
                #proj_p
            } else {
                #proj_r
            }
        }
        // Root to leaves: the accelerations, from the base's −g.
        let mut acc = [[0.0f64; 6]; B + 1];
        acc[B] = [0.0, 0.0, 0.0, #(#gravity),*];
        let mut qdd = [0.0f64; #nl];
        for i in 0..B {
            let b = &bodies[i];
            let p = b.parent;
            if b.prismatic {
                #acc_p
            } else {
                #acc_r
            }
        }
        qdd
    };
    let params = [
        quote! { q: &[f64; #nl] },
        quote! { qd: &[f64; #nl] },
        quote! { tau: &[f64; #nl] },
    ];
    let name = format_ident!("{}", Kind::ForwardDynamics.name());
    wrap(
        backend,
        &name,
        canon.bodies.len(),
        doc,
        &params,
        &quote! { [f64; #nl] },
        &body,
        fused,
    )
}
