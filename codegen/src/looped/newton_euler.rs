//! Looped Newton–Euler: `inverse_dynamics`, `nonlinear_effects`, `gravity`
//! (the forward step `dynamics::joint_step`, the backward force carry).

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::{Trace, by_joint, local_transform, matrix_places, places, wrap};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics::{self, MassProperties, Parent};
use crate::emit;
use crate::expr::Id;
use crate::functions::Kind;
use crate::vec3::{M3, V3};
use kinodyn_model::JointKind;

/// Which Newton–Euler terms a pass has (τ, `C q̇ + g`, `g`).
#[derive(Clone, Copy)]
pub(super) struct Terms {
    pub(super) velocity: bool,
    pub(super) accelerate: bool,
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

/// The forward step of one joint kind on a trace of its own: reads the
/// parent's state (`w`, `al`, `a`, `u` at `p`), the body's table entry `b`,
/// the joint's `s`, `c` (revolute) or `theta` (prismatic), `rate`, `acc`;
/// its roots are the body's state at `i`, its force `f`, `n` and its
/// transform `rot`, `tr` ([`forward_targets`]). The parent's state inputs
/// are returned for a tangent.
pub(super) fn forward_trace(kind: JointKind, terms: Terms) -> (Trace, Vec<Id>, ParentInputs) {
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
    let inputs = ParentInputs {
        w,
        al: parent.al,
        a: parent.a,
        u: parent.u,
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
    (t, roots, inputs)
}

/// The inputs of [`forward_trace`] that carry a tangent along `q`: the
/// parent's state.
pub(super) struct ParentInputs {
    pub(super) w: V3,
    pub(super) al: V3,
    pub(super) a: V3,
    pub(super) u: M3,
}

/// The places of [`forward_trace`]'s roots at `i`, each array's name after
/// `prefix` (`""` for the state, `"d"` for its tangent).
pub(super) fn forward_targets(prefix: &str) -> Vec<TokenStream> {
    let i = quote! { i };
    let name = |x: &str| format!("{prefix}{x}");
    let mut targets = places(&name("w"), &i, 3);
    targets.extend(places(&name("al"), &i, 3));
    targets.extend(places(&name("a"), &i, 3));
    targets.extend(matrix_places(&name("u"), &i));
    targets.extend(places(&name("f"), &i, 3));
    targets.extend(places(&name("n"), &i, 3));
    targets.extend(matrix_places(&name("rot"), &i));
    targets.extend(places(&name("tr"), &i, 3));
    targets
}

/// The forward step of one joint kind, traced ([`forward_trace`]).
fn forward_step(backend: &dyn Backend, kind: JointKind, terms: Terms) -> (TokenStream, bool) {
    let (t, roots, _) = forward_trace(kind, terms);
    t.emit(backend, &roots, &forward_targets(""))
}

/// The backward step on a trace of its own: the force read from `f`, `n`
/// at `i` (about the body's origin) carried by `rot`, `tr` at `i` to its
/// parent's frame and origin and added to `f`, `n` at `p`; with the places
/// of its roots. The inputs are returned for a tangent: the body's force,
/// its transform, the parent's force.
pub(super) fn backward_trace(f: &str, n: &str) -> (Trace, Vec<Id>, Vec<TokenStream>, [Vec<Id>; 3]) {
    let mut t = Trace::new();
    let i = quote! { i };
    let (fi, ni) = (format_ident!("{}", f), format_ident!("{}", n));
    let fv = t.vector(&quote! { #fi[#i] });
    let nv = t.vector(&quote! { #ni[#i] });
    let r = t.matrix(&quote! { rot[#i] });
    let tr = t.vector(&quote! { tr[#i] });
    let fp0 = t.vector(&quote! { #fi[p] });
    let np0 = t.vector(&quote! { #ni[p] });
    let g = &mut t.graph;
    let (fp, np) = dynamics::force_to_parent(g, (r, tr), (fv, nv));
    let fsum = g.v_add(fp0, fp);
    let nsum = g.v_add(np0, np);
    let roots: Vec<Id> = fsum.into_iter().chain(nsum).collect();
    let p = quote! { p };
    let mut targets = places(f, &p, 3);
    targets.extend(places(n, &p, 3));
    let body: Vec<Id> = fv.into_iter().chain(nv).collect();
    let transform: Vec<Id> = r.iter().flatten().copied().chain(tr).collect();
    let parent: Vec<Id> = fp0.into_iter().chain(np0).collect();
    (t, roots, targets, [body, transform, parent])
}

/// The backward step, traced ([`backward_trace`] on `f`, `n`).
fn backward_step(backend: &dyn Backend) -> (TokenStream, bool) {
    let (t, roots, targets, _) = backward_trace("f", "n");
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
    let forward = by_joint(&prismatic, &revolute);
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
            #forward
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
