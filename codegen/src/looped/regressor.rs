//! Looped dynamics regressors (fixed base): `regressor`, `τ = Y(q, q̇, q̈) π`
//! in the layout of `crate::regressor` (Pinocchio's); `base_regressor`, its
//! `BASE_COLUMNS`; and `adaptive_regressor`, the Slotine–Li regressor
//! `Y(q, q̇, q̇_r, q̈_r)` on those columns (the two-field pass at
//! `u = q̇/2`, `w = q̇_r`). Each body's ten unit parameters' forces
//! (`dynamics::body_force` of `MassProperties::unit`, the body regressor of
//! `dynamics::body_regressors`) are turned to the URDF frame
//! (`regressor::unit_in_canonical`) and moved to the world, then paired with
//! the world axis of every joint on the body's path to the root.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::crba::transform_step;
use super::newton_euler::{Terms, forward_targets, forward_trace};
use super::{Trace, by_joint, force_roots, local_transform, state_places, wrap};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics::{self, MassProperties, PARAMETERS_PER_BODY, Parent};
use crate::emit;
use crate::expr::Id;
use crate::functions::Kind;
use kinodyn_model::{JointKind, Model};

/// Which regressor, and for the base-parameter ones their columns
/// (`BASE_COLUMNS`).
#[derive(Clone, Copy)]
pub(super) enum Variant<'a> {
    /// `regressor`.
    Full,
    /// `base_regressor`.
    Base(&'a [usize]),
    /// `adaptive_regressor`.
    Adaptive(&'a [usize]),
}

impl Variant<'_> {
    fn two_fields(self) -> bool {
        matches!(self, Variant::Adaptive(_))
    }
}

/// The body regressor step, traced: from body `i`'s state (`wu` when
/// `two`, `w`, `al`, `a` at `i`), its placement in the world (`wr`, `wp`
/// at `i`) and its axis frame (`FRAMES[i]`, URDF ← canonical), the force
/// (world frame, at the world's origin) of each of its ten URDF unit
/// parameters, to `yw[k]`.
fn body_step(backend: &dyn Backend, two: bool) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let i = quote! { i };
    let ww = t.vector(&quote! { w[#i] });
    let wu = if two {
        t.vector(&quote! { wu[#i] })
    } else {
        ww
    };
    let al = t.vector(&quote! { al[#i] });
    let a = t.vector(&quote! { a[#i] });
    let world = (t.matrix(&quote! { wr[#i] }), t.vector(&quote! { wp[#i] }));
    let frame = t.matrix(&quote! { FRAMES[#i] });
    let g = &mut t.graph;
    let (u, products) = dynamics::spin_matrix(g, al, wu, ww);
    let canonical: Vec<dynamics::Force> = (0..PARAMETERS_PER_BODY)
        .map(|c| {
            let unit = MassProperties::unit(g, c);
            dynamics::body_force(g, &unit, wu, ww, al, a, (&u, &products))
        })
        .collect();
    let mut roots: Vec<Id> = Vec::new();
    let mut targets: Vec<TokenStream> = Vec::new();
    for k in 0..PARAMETERS_PER_BODY {
        let t_k = crate::regressor::unit_in_canonical(g, &frame, k);
        let mut combine = |pick: &dyn Fn(&dynamics::Force) -> Id| {
            let products: Vec<Id> = canonical
                .iter()
                .zip(&t_k)
                .map(|(f, &c)| g.mul(pick(f), c))
                .collect();
            g.sum(&products)
        };
        let f: [Id; 3] = std::array::from_fn(|r| combine(&|force| force.0[r]));
        let n: [Id; 3] = std::array::from_fn(|r| combine(&|force| force.1[r]));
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

/// The two-field forward step of the Slotine–Li pass, traced per joint
/// kind: from the parent's `wu`, `w`, `al`, `a`, `u` at `p`, the body's
/// table entry and the joint's `s`, `c` or `theta`, `rate_u` (`q̇/2`),
/// `rate` (`q̇_r`) and `acc` (`q̈_r`), the body's state at `i`
/// (`dynamics::joint_step` with two fields, `dynamics::angular_step`,
/// `dynamics::spin_matrix`).
fn adaptive_state_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let p = quote! { p };
    let parent = Parent {
        wu: t.vector(&quote! { wu[#p] }),
        ww: t.vector(&quote! { w[#p] }),
        al: t.vector(&quote! { al[#p] }),
        a: t.vector(&quote! { a[#p] }),
        u: t.matrix(&quote! { u[#p] }),
    };
    let local = local_transform(&mut t, kind);
    let rate_u = t.input(quote! { rate_u });
    let rate_w = t.input(quote! { rate });
    let acc = t.input(quote! { acc });
    let g = &mut t.graph;
    let (ww, al, a) =
        dynamics::joint_step(g, true, &parent, local, kind, (rate_u, rate_w), Some(acc));
    let wu = dynamics::angular_step(g, &local.0, parent.wu, kind, rate_u);
    let (u, _) = dynamics::spin_matrix(g, al, wu, ww);
    let roots: Vec<Id> = wu
        .into_iter()
        .chain(ww)
        .chain(al)
        .chain(a)
        .chain(u.iter().flatten().copied())
        .collect();
    let i = quote! { i };
    let targets = state_places(&i, &[("wu", 3), ("w", 3), ("al", 3), ("a", 3), ("u", 9)]);
    t.emit(backend, &roots, &targets)
}

/// The forward step of one joint kind: the transform step of the looped
/// composite-rigid-body algorithm (`rot`, `tr`, `wr`, `wp`, `sw` at `i`)
/// and the body's motion (`w`, `al`, `a`, `u` at `i`: τ's Newton–Euler
/// terms, or with `two` the Slotine–Li pass and `wu`).
fn forward_step(backend: &dyn Backend, kind: JointKind, two: bool) -> (TokenStream, bool) {
    let (transform, f1) = transform_step(backend, kind);
    let (state, f2) = if two {
        adaptive_state_step(backend, kind)
    } else {
        let (t, roots, _) = forward_trace(kind, Terms::of(Kind::InverseDynamics));
        // The state only (ω, α, a, U: 18 values), not the body's own force.
        t.emit(backend, &roots[..18], &forward_targets("")[..18])
    };
    (quote! { #transform #state }, f1 || f2)
}

/// A looped regressor of `variant`: the base-parameter ones skip the
/// columns out of the base set.
pub(super) fn function(
    backend: &dyn Backend,
    canon: &Canonical,
    model: &Model,
    variant: Variant,
    doc: &str,
) -> TokenStream {
    let (n, b) = (canon.dof, canon.bodies.len());
    let p = PARAMETERS_PER_BODY * b;
    let two = variant.two_fields();
    let (kind, columns) = match variant {
        Variant::Full => (Kind::Regressor, None),
        Variant::Base(c) => (Kind::BaseRegressor, Some(c)),
        Variant::Adaptive(c) => (Kind::AdaptiveRegressor, Some(c)),
    };
    let width = columns.map_or(p, <[usize]>::len);
    let (nl, pl) = (
        Literal::usize_unsuffixed(n),
        Literal::usize_unsuffixed(width),
    );
    let all = Literal::usize_unsuffixed(p);
    // Where each column of the full regressor goes (`p`: nowhere).
    let (pick, place_table) = match columns {
        None => (quote! { let to = column + c; }, TokenStream::new()),
        Some(columns) => {
            let mut place = vec![p; p];
            for (k, &c) in columns.iter().enumerate() {
                place[c] = k;
            }
            let place = place.into_iter().map(Literal::usize_unsuffixed);
            (
                quote! {
                    let to = PLACE[column + c];
                    if to == #all {
                        continue;
                    }
                },
                quote! {
                    // Each full column's place among the base columns (P: none).
                    const PLACE: [usize; #all] = [#(#place),*];
                },
            )
        }
    };
    let (revolute, f1) = forward_step(backend, JointKind::Revolute, two);
    let (prismatic, f2) = forward_step(backend, JointKind::Prismatic, two);
    let (body, f3) = body_step(backend, two);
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
    let (rates, u_field) = if two {
        (
            quote! {
                let rate_u = 0.5 * (b.multiplier * qd[b.dof]);
                let rate = b.multiplier * qd_r[b.dof];
                let acc = b.multiplier * qdd_r[b.dof];
            },
            quote! {
                // The angular velocity of the field `u = q̇/2`.
                let mut wu = [[0.0f64; 3]; B + 1];
            },
        )
    } else {
        (
            quote! {
                let rate = b.multiplier * qd[b.dof];
                let acc = b.multiplier * qdd[b.dof];
            },
            TokenStream::new(),
        )
    };
    let body = quote! {
        // Each body's first column in `Y`, and its axis frame.
        const BLOCK: [usize; B] = [#(#block),*];
        #place_table
        const FRAMES: [[[f64; 3]; 3]; B] = [#(#frames),*];
        // Per body (entry B the base, accelerating at −g): ω, α, the
        // origin's acceleration, U, in its frame; its transform; its
        // placement in the world and its joint axis there.
        #u_field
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
            #rates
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
                    #pick
                    let f = &yw[c];
                    let along = s[0] * f[0] + s[1] * f[1] + s[2] * f[2] + s[3] * f[3] + s[4] * f[4] + s[5] * f[5];
                    y[o.dof][to] += o.multiplier * along;
                }
                if o.parent == B {
                    break;
                }
                k = o.parent;
            }
        }
        y
    };
    let name = format_ident!("{}", kind.name());
    let params: Vec<TokenStream> = if two {
        vec![
            quote! { q: &[f64; #nl] },
            quote! { qd: &[f64; #nl] },
            quote! { qd_r: &[f64; #nl] },
            quote! { qdd_r: &[f64; #nl] },
        ]
    } else {
        vec![
            quote! { q: &[f64; #nl] },
            quote! { qd: &[f64; #nl] },
            quote! { qdd: &[f64; #nl] },
        ]
    };
    let ret = quote! { [[f64; #pl]; #nl] };
    wrap(backend, &name, b, doc, &params, &ret, &body, f1 || f2 || f3)
}
