//! Looped Coriolis matrix, by the composite algorithm of
//! `dynamics::coriolis_matrix` with Pinocchio's world-frame pairing.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::{
    Trace, by_joint, delegate, force_input, force_roots, local_transform, matrix_places,
    over_table, places, state_places, world_placement,
};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics;
use crate::expr::{Graph, Id};
use crate::functions::Kind;
use kinodyn_model::JointKind;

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
    let targets = state_places(
        &i,
        &[
            ("rot", 9),
            ("tr", 3),
            ("wr", 9),
            ("wp", 3),
            ("tw", 6),
            ("hm", 6),
        ],
    );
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
pub(super) fn function(canon: &Canonical, doc: &str) -> TokenStream {
    let nl = Literal::usize_unsuffixed(canon.dof);
    let params = [quote! { q: &[f64; #nl] }, quote! { qd: &[f64; #nl] }];
    let name = format_ident!("{}", Kind::Coriolis.name());
    delegate(
        &name,
        canon.bodies.len(),
        doc,
        &params,
        &quote! { [[f64; #nl]; #nl] },
        &quote! { Self::looped_coriolis(q, qd) },
    )
}

/// Whether a looped function of `kind` calls [`shared`]'s `looped_coriolis`.
pub(super) fn calls_shared(kind: Kind) -> bool {
    matches!(
        kind,
        Kind::Coriolis | Kind::InverseDynamicsDerivatives | Kind::ForwardDynamicsDerivatives
    )
}

/// The private `looped_coriolis(q, qd)` that the looped `coriolis` and the
/// τ derivatives (`∂τ/∂q̇ = 2C`) call: its steps emitted once.
pub(super) fn shared(backend: &dyn Backend, canon: &Canonical) -> TokenStream {
    let nl = Literal::usize_unsuffixed(canon.dof);
    let (body, fused) = coriolis_body(backend, canon);
    let body = over_table(backend, canon.bodies.len(), &body, fused);
    quote! {
        /// The Coriolis matrix, looped (shared by `coriolis` and the τ derivatives).
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, clippy::too_many_lines, clippy::needless_range_loop, clippy::many_single_char_names, clippy::float_cmp)]
        fn looped_coriolis(q: &[f64; #nl], qd: &[f64; #nl]) -> [[f64; #nl]; #nl] {
            #body
        }
    }
}

/// Statements of the looped Coriolis matrix from `q`, `qd` and `bodies`,
/// ending in the expression `cc` (`[row][column]`), and whether they fuse
/// multiply–adds.
fn coriolis_body(backend: &dyn Backend, canon: &Canonical) -> (TokenStream, bool) {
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
    let forward = by_joint(&fwd_p, &fwd_r);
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
            #forward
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
    (body, fused)
}
