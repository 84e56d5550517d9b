//! Looped forward dynamics by the articulated-body algorithm
//! (`crate::articulated`'s three per-body steps), where every DoF drives one
//! body.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::{Trace, by_joint, local_transform, places, state_places, wrap};
use crate::articulated;
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::emit;
use crate::expr::Id;
use crate::functions::Kind;
use kinodyn_model::JointKind;

/// Whether the articulated-body algorithm applies: every DoF drives one
/// body, with multiplier 1 (no mimic joints). Otherwise forward dynamics
/// factorises `H`.
pub(super) fn articulates(canon: &Canonical) -> bool {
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
    let targets = state_places(
        &i,
        &[
            ("rot", 9),
            ("tr", 3),
            ("v", 6),
            ("cv", 6),
            ("ia", 21),
            ("pa", 6),
        ],
    );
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
pub(super) fn function(backend: &dyn Backend, canon: &Canonical, doc: &str) -> TokenStream {
    let nl = Literal::usize_unsuffixed(canon.dof);
    let (body, fused) = body(backend, canon);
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

/// Statements of the three passes from `q`, `qd`, `tau`, ending with the
/// joint accelerations `qdd` as the value.
pub(super) fn body(backend: &dyn Backend, canon: &Canonical) -> (TokenStream, bool) {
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
    let forward = by_joint(&fwd_p, &fwd_r);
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
            #forward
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
    (body, fused)
}
