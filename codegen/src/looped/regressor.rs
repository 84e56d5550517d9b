//! Looped dynamics regressor: `regressor` (fixed base), `τ = Y(q, q̇, q̈) π`
//! in the layout of `crate::regressor`, Pinocchio's: each body's ten unit
//! parameters' forces (`dynamics::body_force` of `MassProperties::unit`,
//! the body regressor of `dynamics::body_regressors`), turned to the URDF
//! frame (`regressor::unit_in_canonical`) and moved to the world, then
//! paired with the world axis of every joint on the body's path to the root.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::crba::transform_step;
use super::newton_euler::{Terms, forward_targets, forward_trace};
use super::{Trace, by_joint, force_roots, wrap};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics::{self, MassProperties, PARAMETERS_PER_BODY};
use crate::emit;
use crate::expr::Id;
use crate::functions::Kind;
use kinodyn_model::{JointKind, Model};

/// The body regressor step, traced: from body `i`'s state (`w`, `al`, `a`
/// at `i`), its placement in the world (`wr`, `wp` at `i`) and its axis
/// frame (`frames[i]`, URDF ← canonical), the force (world frame, at the
/// world's origin) of each of its ten URDF unit parameters, to `yw[k]`.
fn body_step(backend: &dyn Backend) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let w = t.vector(&quote! { w[#i] });
    let al = t.vector(&quote! { al[#i] });
    let a = t.vector(&quote! { a[#i] });
    let world = (t.matrix(&quote! { wr[#i] }), t.vector(&quote! { wp[#i] }));
    let frame = t.matrix(&quote! { frames[#i] });
    let g = &mut t.graph;
    let (u, products) = dynamics::spin_matrix(g, al, w, w);
    let canonical: Vec<dynamics::Force> = (0..PARAMETERS_PER_BODY)
        .map(|c| {
            let unit = MassProperties::unit(g, c);
            dynamics::body_force(g, &unit, w, w, al, a, (&u, &products))
        })
        .collect();
    let mut roots: Vec<Id> = Vec::new();
    let mut targets: Vec<TokenStream> = Vec::new();
    for k in 0..PARAMETERS_PER_BODY {
        let t_k = crate::regressor::unit_in_canonical(g, &frame, k);
        let combine = |g: &mut crate::expr::Graph, pick: &dyn Fn(&dynamics::Force) -> Id| {
            let terms: Vec<(Id, Id)> = canonical.iter().zip(&t_k).map(|(f, &c)| (pick(f), c)).collect();
            let products: Vec<Id> = terms.iter().map(|&(x, c)| g.mul(x, c)).collect();
            g.sum(&products)
        };
        let f: [Id; 3] = std::array::from_fn(|r| combine(g, &|force| force.0[r]));
        let n: [Id; 3] = std::array::from_fn(|r| combine(g, &|force| force.1[r]));
        let moved = dynamics::force_to_parent(g, world, (f, n));
        roots.extend(force_roots(moved));
        let kl = Literal::usize_unsuffixed(k);
        targets.extend((0..6).map(|r| {
            let rl = Literal::usize_unsuffixed(r);
            quote! { yw[#kl][#rl] }
        }));
    }
    t.emit(backend, &roots, &targets)
}

/// The forward step of one joint kind: the transform step of the looped
/// composite-rigid-body algorithm (`rot`, `tr`, `wr`, `wp`, `sw` at `i`)
/// and the Newton–Euler state (`w`, `al`, `a`, `u` at `i`, τ's terms).
fn forward_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let (transform, f1) = transform_step(backend, kind);
    let (t, roots, _) = forward_trace(kind, Terms::of(Kind::InverseDynamics));
    // The state only (ω, α, a, U: 18 values), not the body's own force.
    let (state, f2) = t.emit(backend, &roots[..18], &forward_targets("")[..18]);
    (quote! { #transform #state }, f1 || f2)
}

/// A looped `regressor`.
pub(super) fn function(
    backend: &dyn Backend,
    canon: &Canonical,
    model: &Model,
    doc: &str,
) -> TokenStream {
    let (n, b) = (canon.dof, canon.bodies.len());
    let p = PARAMETERS_PER_BODY * b;
    let (nl, pl) = (Literal::usize_unsuffixed(n), Literal::usize_unsuffixed(p));
    let (revolute, f1) = forward_step(backend, JointKind::Revolute);
    let (prismatic, f2) = forward_step(backend, JointKind::Prismatic);
    let (body, f3) = body_step(backend);
    let forward = by_joint(&prismatic, &revolute);
    // Each body's block of columns, and its axis frame (URDF ← canonical).
    let mut block = vec![0; b];
    for (k, &body) in crate::regressor::blocks(model).iter().enumerate() {
        block[body] = k;
    }
    let block = block.into_iter().map(Literal::usize_unsuffixed);
    let frames = (0..b).map(|i| {
        let rows = canon
            .axis_frame_of(i)
            .map(|row| row.map(emit::literal))
            .map(|row| quote! { [#(#row),*] });
        quote! { [#(#rows),*] }
    });
    let gravity = canon.gravity.map(|x| emit::literal(-x));
    let body = quote! {
        // Each body's first column in `Y`, and its axis frame.
        const BLOCK: [usize; B] = [#(#block),*];
        let frames: [[[f64; 3]; 3]; B] = [#(#frames),*];
        // Per body (entry B the base, accelerating at −g): ω, α, the
        // origin's acceleration, U, in its frame; its transform; its
        // placement in the world and its joint axis there.
        let mut w = [[0.0f64; 3]; B + 1];
        let mut al = [[0.0f64; 3]; B + 1];
        let mut a = [[0.0f64; 3]; B + 1];
        let mut u = [[[0.0f64; 3]; 3]; B + 1];
        let mut rot = [[[0.0f64; 3]; 3]; B];
        let mut tr = [[0.0f64; 3]; B];
        let mut wr = [[[0.0f64; 3]; 3]; B + 1];
        let mut wp = [[0.0f64; 3]; B + 1];
        wr[B] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let mut sw = [[0.0f64; 6]; B];
        a[B] = [#(#gravity),*];
        let mut y = [[0.0f64; #pl]; #nl];
        for i in 0..B {
            let b = &bodies[i];
            let p = b.parent;
            let theta = b.multiplier * q[b.dof] + b.offset;
            let rate = b.multiplier * qd[b.dof];
            let acc = b.multiplier * qdd[b.dof];
            #forward
            let mut yw = [[0.0f64; 6]; 10];
            #body
            // τ of each joint on the path to the root: its axis (world)
            // against the body's unit-parameter forces.
            let column = 10 * BLOCK[i];
            let mut k = i;
            loop {
                let o = &bodies[k];
                let s = &sw[k];
                for c in 0..10 {
                    let f = &yw[c];
                    let along = s[0] * f[0] + s[1] * f[1] + s[2] * f[2] + s[3] * f[3] + s[4] * f[4] + s[5] * f[5];
                    y[o.dof][column + c] += o.multiplier * along;
                }
                if o.parent == B {
                    break;
                }
                k = o.parent;
            }
        }
        y
    };
    let name = format_ident!("{}", Kind::Regressor.name());
    let params = [
        quote! { q: &[f64; #nl] },
        quote! { qd: &[f64; #nl] },
        quote! { qdd: &[f64; #nl] },
    ];
    let ret = quote! { [[f64; #pl]; #nl] };
    wrap(backend, &name, b, doc, &params, &ret, &body, f1 || f2 || f3)
}
