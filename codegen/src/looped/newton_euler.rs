//! Looped Newton–Euler: `inverse_dynamics`, `nonlinear_effects`, `gravity`
//! (the forward step `dynamics::joint_step`, the backward force carry).

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::{Trace, local_transform, matrix_places, places, wrap};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics::{self, MassProperties, Parent};
use crate::emit;
use crate::expr::Id;
use crate::functions::Kind;
use kinodyn_model::JointKind;

/// Which Newton–Euler terms a pass has (τ, `C q̇ + g`, `g`).
#[derive(Clone, Copy)]
pub(super) struct Terms {
    velocity: bool,
    accelerate: bool,
}

impl Terms {
    pub(super) fn of(kind: Kind) -> Terms {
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

/// Statements of a looped Newton–Euler pass with `terms`, ending with the
/// result in `tau_nle`.
pub(super) fn newton_euler_body(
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
pub(super) fn function(
    backend: &dyn Backend,
    canon: &Canonical,
    kind: Kind,
    doc: &str,
) -> TokenStream {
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
