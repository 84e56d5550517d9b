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
pub const SERVED: [Kind; 6] = [
    Kind::MassMatrix,
    Kind::Coriolis,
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

/// The places `name[0..len]`.
fn flat_places(name: &str, len: usize) -> Vec<TokenStream> {
    let name = format_ident!("{}", name);
    (0..len)
        .map(|k| {
            let k = Literal::usize_unsuffixed(k);
            quote! { #name[#k] }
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
/// from the table entry `b` and the joint's `s`, `c` or `theta`; the
/// body's placement in the world `wr`, `wp` from its parent's; and its
/// joint axis in the world at the world's origin, `sw` (a twist `[v; ω]`).
fn transform_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let parent = (t.matrix(&quote! { wr[p] }), t.vector(&quote! { wp[p] }));
    let local = local_transform(&mut t, kind);
    let g = &mut t.graph;
    let world = world_placement(g, parent, local);
    let axis = dynamics::joint_axis(g, kind);
    let sw = dynamics::twist_to_parent(g, world, axis);
    let mut roots: Vec<Id> = local.0.iter().flatten().copied().chain(local.1).collect();
    roots.extend(world.0.iter().flatten());
    roots.extend(world.1);
    roots.extend(sw.0.into_iter().chain(sw.1));
    let i = quote! { i };
    let mut targets = matrix_places("rot", &i);
    targets.extend(places("tr", &i, 3));
    targets.extend(matrix_places("wr", &i));
    targets.extend(places("wp", &i, 3));
    targets.extend(places("sw", &i, 6));
    t.emit(backend, &roots, &targets)
}

/// A body's placement in the world from its parent's and its transform
/// (parent ← body).
fn world_placement(g: &mut Graph, (pr, pp): (M3, V3), (r, t): (M3, V3)) -> (M3, V3) {
    let lever = g.m_v(&pr, t);
    (g.m_m(&pr, &r), g.v_add(pp, lever))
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

/// The unit momentum of body `i`'s composite for a unit rate of its joint,
/// moved to the world frame at its origin (`fv`, `[f; n]`), traced per
/// joint kind.
fn momentum_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let m = t.input(quote! { cm[#i] });
    let h = t.vector(&quote! { ch[#i] });
    let inertia = t.matrix(&quote! { ci[#i] });
    let world = (t.matrix(&quote! { wr[#i] }), t.vector(&quote! { wp[#i] }));
    let g = &mut t.graph;
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    let ez = [zero, zero, one];
    let force = match kind {
        JointKind::Prismatic => ([zero, zero, m], g.cross(h, ez)),
        _ => (
            g.cross(ez, h),
            [inertia[0][2], inertia[1][2], inertia[2][2]],
        ),
    };
    let roots: Vec<Id> = force_roots(dynamics::force_to_parent(g, world, force)).collect();
    t.emit(backend, &roots, &flat_places("fv", 6))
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
    let body = quote! {
        let mut rot = [[[0.0f64; 3]; 3]; B];
        let mut tr = [[0.0f64; 3]; B];
        // Each body's placement in the world (entry B the base's) and its
        // joint axis there.
        let mut wr = [[[0.0f64; 3]; 3]; B + 1];
        let mut wp = [[0.0f64; 3]; B + 1];
        wr[B] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let mut sw = [[0.0f64; 6]; B];
        // Composite mass, first moment and inertia of each subtree, in its
        // root body's frame (entry B collects the base's, unused).
        let mut cm = [0.0f64; B + 1];
        let mut ch = [[0.0f64; 3]; B + 1];
        let mut ci = [[[0.0f64; 3]; 3]; B + 1];
        for i in 0..B {
            let b = &bodies[i];
            let p = b.parent;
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
            let mut fv = [0.0f64; 6];
            if b.prismatic {
                #mom_pri
            } else {
                #mom_rev
            }
            // Up the path: H[i's DoF][k's DoF] is the composite's momentum
            // (world frame) along k's axis.
            let mut k = i;
            loop {
                let o = &bodies[k];
                let s = &sw[k];
                let along = s[0] * fv[0] + s[1] * fv[1] + s[2] * fv[2] + s[3] * fv[3] + s[4] * fv[4] + s[5] * fv[5];
                let weighted = b.multiplier * o.multiplier * along;
                h[b.dof][o.dof] += weighted;
                if k != i {
                    h[o.dof][b.dof] += weighted;
                }
                if o.parent == B {
                    break;
                }
                k = o.parent;
            }
        }
    };
    (body, f1 || f2 || f3 || f4 || f5)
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
        Kind::Coriolis => coriolis(backend, canon, doc),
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

/// Mass properties `(m, h, I)` read as `{name}m[idx]`, `{name}h[idx]`,
/// `{name}i[idx]`, and their places.
fn props_input(t: &mut Trace, name: &str, idx: &TokenStream) -> dynamics::MassProps {
    let [m, h, i] = props_names(name);
    let mass = t.input(quote! { #m[#idx] });
    (
        mass,
        t.vector(&quote! { #h[#idx] }),
        t.matrix(&quote! { #i[#idx] }),
    )
}

fn props_names(name: &str) -> [proc_macro2::Ident; 3] {
    ["m", "h", "i"].map(|x| format_ident!("{}{}", name, x))
}

fn props_places(name: &str, idx: &TokenStream) -> Vec<TokenStream> {
    let [m, h, i] = props_names(name);
    let mut out = vec![quote! { #m[#idx] }];
    out.extend(places(&h.to_string(), idx, 3));
    out.extend(matrix_places(&i.to_string(), idx));
    out
}

/// A force `(f, n)` read as `name[0..6]`.
fn force_input(t: &mut Trace, name: &TokenStream) -> dynamics::Force {
    let x = t.array::<6>(name);
    ([x[0], x[1], x[2]], [x[3], x[4], x[5]])
}

fn force_roots((f, n): dynamics::Force) -> impl Iterator<Item = Id> {
    f.into_iter().chain(n)
}

/// The Coriolis matrix's first pass for one joint kind, traced: the body's
/// transform, its placement in the world (`wr`, `wp`) and its twist `tw`
/// (`[v; ω]`, own frame) from its parent's, and its own momentum `hm`
/// (`[f; n]`).
fn coriolis_forward_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let pt = t.array::<6>(&quote! { tw[p] });
    let world = (t.matrix(&quote! { wr[p] }), t.vector(&quote! { wp[p] }));
    let local = local_transform(&mut t, kind);
    let rate = t.input(quote! { rate });
    let mass = t.input(quote! { b.mass });
    let first_moment = t.vector(&quote! { b.first_moment });
    let inertia = t.matrix(&quote! { b.inertia });
    let g = &mut t.graph;
    let parent = ([pt[0], pt[1], pt[2]], [pt[3], pt[4], pt[5]]);
    let twist = dynamics::body_twist(g, local, parent, kind, rate);
    let momentum = dynamics::momentum(g, (mass, first_moment, inertia), twist);
    let (wr, wp) = world_placement(g, world, local);
    let mut roots: Vec<Id> = local.0.iter().flatten().copied().chain(local.1).collect();
    roots.extend(wr.iter().flatten());
    roots.extend(wp);
    roots.extend(twist.0.into_iter().chain(twist.1));
    roots.extend(force_roots(momentum));
    let mut targets = matrix_places("rot", &i);
    targets.extend(places("tr", &i, 3));
    targets.extend(matrix_places("wr", &i));
    targets.extend(places("wp", &i, 3));
    targets.extend(places("tw", &i, 6));
    targets.extend(places("hm", &i, 6));
    t.emit(backend, &roots, &targets)
}

/// The Coriolis matrix's composites for one joint kind, traced: body `i`'s
/// composite inertia (`c*`), its rate (`r*`) and momentum `hm`, moved into
/// its parent's frame and added to `p`'s.
fn coriolis_composite_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let (i, p) = (quote! { i }, quote! { p });
    let inertia = props_input(&mut t, "c", &i);
    let rates = props_input(&mut t, "r", &i);
    let momentum = force_input(&mut t, &quote! { hm[#i] });
    let local = (t.matrix(&quote! { rot[#i] }), t.vector(&quote! { tr[#i] }));
    let rate = t.input(quote! { rate });
    let pi = props_input(&mut t, "c", &p);
    let pr = props_input(&mut t, "r", &p);
    let ph = force_input(&mut t, &quote! { hm[#p] });
    let g = &mut t.graph;
    let (moved, moved_rate, moved_momentum) =
        dynamics::composite_to_parent(g, kind, (inertia, rates, momentum), local, rate);
    let add = |g: &mut Graph, a: dynamics::MassProps, b: dynamics::MassProps| {
        let mut out = vec![g.add(a.0, b.0)];
        out.extend(g.v_add(a.1, b.1));
        for r in 0..3 {
            for c in 0..3 {
                out.push(g.add(a.2[r][c], b.2[r][c]));
            }
        }
        out
    };
    let mut roots = add(g, pi, moved);
    roots.extend(add(g, pr, moved_rate));
    roots.extend(g.v_add(ph.0, moved_momentum.0));
    roots.extend(g.v_add(ph.1, moved_momentum.1));
    let mut targets = props_places("c", &p);
    targets.extend(props_places("r", &p));
    targets.extend(places("hm", &p, 6));
    t.emit(backend, &roots, &targets)
}

/// The Coriolis matrix's pairing quantities of body `i` for one joint kind,
/// traced (`dynamics::pair_forces`, the recovered rows), each moved to the
/// world frame at its origin: the axis `S` and its rate `Ṡ = ν × S` (`sw`,
/// `sdw`, twists `[v; ω]`), the forces `2F`, `2Q`, `P` (`fw`, `qw`, `pw`,
/// `[f; n]`), and the diagonal's `S·B` (`diag`, own frame).
fn coriolis_pair_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let inertia = props_input(&mut t, "c", &i);
    let rates = props_input(&mut t, "r", &i);
    let momentum = force_input(&mut t, &quote! { hm[#i] });
    let tw = t.array::<6>(&quote! { tw[#i] });
    let world = (t.matrix(&quote! { wr[#i] }), t.vector(&quote! { wp[#i] }));
    let g = &mut t.graph;
    let twist = ([tw[0], tw[1], tw[2]], [tw[3], tw[4], tw[5]]);
    let s = dynamics::joint_axis(g, kind);
    let sd = dynamics::motion_cross(g, twist, s);
    let [f2, p, q2, _, b] = dynamics::pair_forces(g, (inertia, rates, momentum), twist, s);
    let mut roots: Vec<Id> = Vec::new();
    for m in [s, sd] {
        let (v, w) = dynamics::twist_to_parent(g, world, m);
        roots.extend(v.into_iter().chain(w));
    }
    for f in [f2, q2, p] {
        let moved = dynamics::force_to_parent(g, world, f);
        roots.extend(force_roots(moved));
    }
    roots.push(dynamics::along_axis(kind, b));
    let mut targets = Vec::new();
    for name in ["sw", "sdw", "fw", "qw", "pw"] {
        targets.extend(places(name, &i, 6));
    }
    targets.push(quote! { diag[#i] });
    t.emit(backend, &roots, &targets)
}

/// A looped `coriolis`: the Christoffel-consistent Coriolis matrix by
/// composites (`dynamics::coriolis_matrix`'s algorithm with the recovered
/// rows), with Pinocchio's layout: the per-body quantities moved to the
/// world frame once (`O(n)` transforms), so that each of the `O(n d)`
/// pairs of a body and an ancestor costs three dot products.
fn coriolis(backend: &dyn Backend, canon: &Canonical, doc: &str) -> TokenStream {
    let nl = Literal::usize_unsuffixed(canon.dof);
    let kinds = [JointKind::Revolute, JointKind::Prismatic];
    let [fwd_r, fwd_p] = kinds.map(|k| coriolis_forward_step(backend, k));
    let [comp_r, comp_p] = kinds.map(|k| coriolis_composite_step(backend, k));
    let [pair_r, pair_p] = kinds.map(|k| coriolis_pair_step(backend, k));
    let fused = [&fwd_r, &fwd_p, &comp_r, &comp_p, &pair_r, &pair_p]
        .iter()
        .any(|(_, f)| *f);
    let [fwd_r, fwd_p, comp_r, comp_p, pair_r, pair_p] =
        [fwd_r, fwd_p, comp_r, comp_p, pair_r, pair_p].map(|(x, _)| x);
    let body = quote! {
        // Per body, in its frame: transform (parent ← body), twist [v; ω]
        // (entry B the base at rest), the composite inertia of its subtree
        // (c*: m, h, I), that inertia's rate (r*) and the subtree's
        // momentum [f; n]; and its placement in the world (wr, wp).
        let mut rot = [[[0.0f64; 3]; 3]; B];
        let mut tr = [[0.0f64; 3]; B];
        let mut wr = [[[0.0f64; 3]; 3]; B + 1];
        let mut wp = [[0.0f64; 3]; B + 1];
        wr[B] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let mut tw = [[0.0f64; 6]; B + 1];
        let mut hm = [[0.0f64; 6]; B];
        let mut cm = [0.0f64; B];
        let mut ch = [[0.0f64; 3]; B];
        let mut ci = [[[0.0f64; 3]; 3]; B];
        let mut rm = [0.0f64; B];
        let mut rh = [[0.0f64; 3]; B];
        let mut ri = [[[0.0f64; 3]; 3]; B];
        for i in 0..B {
            let b = &bodies[i];
            let p = b.parent;
            let theta = b.multiplier * q[b.dof] + b.offset;
            let rate = b.multiplier * qd[b.dof];
            if b.prismatic {
                #fwd_p
            } else {
                let (s, c) = ::kinodyn::math::sin_cos(theta);
                #fwd_r
            }
            cm[i] = b.mass;
            ch[i] = b.first_moment;
            ci[i] = b.inertia;
        }
        for i in (0..B).rev() {
            let b = &bodies[i];
            let p = b.parent;
            if p == B {
                continue;
            }
            let rate = b.multiplier * qd[b.dof];
            if b.prismatic {
                #comp_p
            } else {
                #comp_r
            }
        }
        // Per body, in the world frame: its axis S and Ṡ, and the forces
        // 2F, 2Q, P of its subtree.
        let mut sw = [[0.0f64; 6]; B];
        let mut sdw = [[0.0f64; 6]; B];
        let mut fw = [[0.0f64; 6]; B];
        let mut qw = [[0.0f64; 6]; B];
        let mut pw = [[0.0f64; 6]; B];
        let mut diag = [0.0f64; B];
        for i in 0..B {
            if bodies[i].prismatic {
                #pair_p
            } else {
                #pair_r
            }
        }
        let dot = |x: &[f64; 6], y: &[f64; 6]| {
            x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3] + x[4] * y[4] + x[5] * y[5]
        };
        let mut cc = [[0.0f64; #nl]; #nl];
        for i in 0..B {
            let b = &bodies[i];
            cc[b.dof][b.dof] += 0.5 * b.multiplier * b.multiplier * diag[i];
            // The entries between this body's DoF and each ancestor's:
            // C[a][d] = Sₐ·F_d, C[d][a] = Sₐ·Q_d + Ṡₐ·P_d.
            let mut k = b.parent;
            while k < B {
                let o = &bodies[k];
                let weight = 0.5 * b.multiplier * o.multiplier;
                cc[o.dof][b.dof] += weight * dot(&sw[k], &fw[i]);
                cc[b.dof][o.dof] += weight * (dot(&sw[k], &qw[i]) + 2.0 * dot(&sdw[k], &pw[i]));
                k = o.parent;
            }
        }
        cc
    };
    let params = [quote! { q: &[f64; #nl] }, quote! { qd: &[f64; #nl] }];
    let name = format_ident!("{}", Kind::Coriolis.name());
    wrap(
        backend,
        &name,
        canon.bodies.len(),
        doc,
        &params,
        &quote! { [[f64; #nl]; #nl] },
        &body,
        fused,
    )
}
