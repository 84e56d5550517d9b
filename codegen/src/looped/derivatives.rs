//! Looped derivatives: `gravity_derivatives` (∂g/∂q),
//! `inverse_dynamics_derivatives` (∂τ/∂q, ∂τ/∂q̇), `inverse_mass_matrix`
//! (H⁻¹) and `forward_dynamics_derivatives` (∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ).
//!
//! `∂τ/∂q` is the tangents of the Newton–Euler pass: its traced forward
//! and backward steps ([`super::newton_euler`]) differentiated on their
//! graphs along the tangents of their inputs (`Graph::directional_all`),
//! and run once per DoF after one plain pass. A direction moves only the
//! subtree of the bodies its DoF drives: the forward loop skips the other
//! bodies, and the backward loop carries the tangent force only up from
//! the bodies it reached (`O(n·d)` steps per direction on a tree of depth
//! `d`). `∂τ/∂q̇` is `2C` (the looped [`super::coriolis`], `O(n d)`; the
//! identity is `registry::inverse_dynamics_partials`'), not `n` more
//! tangent passes along `q̇`. H⁻¹
//! solves `H x = e_j` with the factors of [`super::crba::factor`], and the
//! forward dynamics' derivatives are Pinocchio's:
//! `∂q̈/∂x = −H⁻¹ ∂τ/∂x` at `q̈ = FD(q, q̇, τ)`, `∂q̈/∂τ = H⁻¹`.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::aba;
use super::crba::{crba_body, factor, solve, solve_rows};
use super::newton_euler::{
    Terms, backward_trace, forward_targets, forward_trace, newton_euler_body,
};
use super::{places, wrap};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::functions::Kind;
use kinodyn_model::JointKind;

/// The tangent of the forward step of one joint kind along a `q`
/// direction, traced: reads the parent's state tangents (`dw`, `dal`, `da`,
/// `du` at `p`) and `dtheta` with the plain step's inputs (the joint rate
/// does not move); writes the tangents of its outputs (`dw`, …, `drot`,
/// `dtr` at `i`).
fn forward_tangent(backend: &dyn Backend, kind: JointKind, terms: Terms) -> (TokenStream, bool) {
    let (mut t, roots, inputs) = forward_trace(kind, terms);
    t.tangent_array(&inputs.w, &quote! { dw[p] });
    t.tangent_array(&inputs.al, &quote! { dal[p] });
    t.tangent_array(&inputs.a, &quote! { da[p] });
    t.tangent_matrix(&inputs.u, &quote! { du[p] });
    t.tangent_joint(quote! { dtheta });
    t.emit_tangent(backend, &roots, &forward_targets("d"))
}

/// The tangent of the backward step, traced: the body's force tangent
/// (`df`, `dn` at `i`) and transform tangent (`drot`, `dtr` at `i`) carried
/// with the plain force and transform, added to `df`, `dn` at `p`.
fn backward_tangent(backend: &dyn Backend) -> (TokenStream, bool) {
    let (mut t, roots, _, [body, transform, parent]) = backward_trace("f", "n");
    t.tangent_array(&body[..3], &quote! { df[i] });
    t.tangent_array(&body[3..], &quote! { dn[i] });
    for r in 0..3 {
        let rl = Literal::usize_unsuffixed(r);
        t.tangent_array(&transform[3 * r..3 * r + 3], &quote! { drot[i][#rl] });
    }
    t.tangent_array(&transform[9..], &quote! { dtr[i] });
    t.tangent_array(&parent[..3], &quote! { df[p] });
    t.tangent_array(&parent[3..], &quote! { dn[p] });
    let p = quote! { p };
    let mut targets = places("df", &p, 3);
    targets.extend(places("dn", &p, 3));
    t.emit_tangent(backend, &roots, &targets)
}

/// Statements of the tangent passes along `q` after a plain Newton–Euler
/// pass with `terms` (whose arrays they read): `dq`, the `n × n`
/// derivatives of its result, `[row][column]` = ∂τ_row/∂q_column (∂τ/∂q̇
/// is [`twice_coriolis`]).
fn tangent_passes(backend: &dyn Backend, canon: &Canonical, terms: Terms) -> (TokenStream, bool) {
    let n = canon.dof;
    let nl = Literal::usize_unsuffixed(n);
    let (fwd_r, f1) = forward_tangent(backend, JointKind::Revolute, terms);
    let (fwd_p, f2) = forward_tangent(backend, JointKind::Prismatic, terms);
    let (back, f3) = backward_tangent(backend);
    let (carry, f4) = {
        let (t, roots, targets, _) = backward_trace("df", "dn");
        t.emit(backend, &roots, &targets)
    };
    let rate = if terms.velocity {
        quote! { let rate = b.multiplier * qd[b.dof]; }
    } else {
        TokenStream::new()
    };
    let body = quote! {
        let mut sn = [0.0f64; B];
        let mut cs = [1.0f64; B];
        for i in 0..B {
            let b = &bodies[i];
            if !b.prismatic {
                (sn[i], cs[i]) = ::kinodyn::math::sin_cos(b.multiplier * q[b.dof] + b.offset);
            }
        }
        // The tangents of the pass's arrays along one direction; entry B,
        // the base, stays zero.
        let mut dw = [[0.0f64; 3]; B + 1];
        let mut dal = [[0.0f64; 3]; B + 1];
        let mut da = [[0.0f64; 3]; B + 1];
        let mut du = [[[0.0f64; 3]; 3]; B + 1];
        let mut df = [[0.0f64; 3]; B + 1];
        let mut dn = [[0.0f64; 3]; B + 1];
        let mut drot = [[[0.0f64; 3]; 3]; B];
        let mut dtr = [[0.0f64; 3]; B];
        // Bodies the direction moves (its DoF's subtrees), and those its
        // force tangent reaches (those and their ancestors).
        let mut moving = [false; B + 1];
        let mut touched = [false; B + 1];
        let mut dq = [[0.0f64; #nl]; #nl];
        for k in 0..#nl {
            for i in 0..B {
                let b = &bodies[i];
                let p = b.parent;
                let seed = if b.dof == k { b.multiplier } else { 0.0 };
                moving[i] = moving[p] || seed != 0.0;
                touched[i] = moving[i];
                if !moving[i] {
                    continue;
                }
                if p < B && !moving[p] {
                    dw[p] = [0.0; 3];
                    dal[p] = [0.0; 3];
                    da[p] = [0.0; 3];
                    du[p] = [[0.0; 3]; 3];
                }
                let dtheta = seed;
                let theta = b.multiplier * q[b.dof] + b.offset;
                #rate
                if b.prismatic {
                    #fwd_p
                } else {
                    let (s, c) = (sn[i], cs[i]);
                    #fwd_r
                }
            }
            let mut col = [0.0f64; #nl];
            for i in (0..B).rev() {
                if !touched[i] {
                    continue;
                }
                let b = &bodies[i];
                let p = b.parent;
                let along = if b.prismatic { df[i][2] } else { dn[i][2] };
                col[b.dof] += b.multiplier * along;
                if p == B {
                    continue;
                }
                if !touched[p] {
                    df[p] = [0.0; 3];
                    dn[p] = [0.0; 3];
                    touched[p] = true;
                }
                if moving[i] {
                    #back
                } else {
                    #carry
                }
            }
            for r in 0..#nl {
                dq[r][k] = col[r];
            }
        }
    };
    (body, f1 || f2 || f3 || f4)
}

/// Statements of `dqd` = ∂τ/∂q̇ = 2C on a fixed base
/// (`registry::inverse_dynamics_partials`): the shared looped Coriolis
/// matrix, not `n` tangent passes along `q̇`.
fn twice_coriolis() -> TokenStream {
    quote! {
        let mut dqd = Self::looped_coriolis(q, qd);
        for row in dqd.iter_mut() {
            for x in row.iter_mut() {
                *x *= 2.0;
            }
        }
    }
}

/// Statements of `H⁻¹` into `hinv`: `H X = I` solved on the factors in
/// `h`, all columns at once.
fn inverse(n: usize) -> TokenStream {
    let nl = Literal::usize_unsuffixed(n);
    let solve = solve_rows(n, &quote! { hinv });
    quote! {
        let mut hinv = [[0.0f64; #nl]; #nl];
        for j in 0..#nl {
            hinv[j][j] = 1.0;
        }
        #solve
    }
}

/// A looped function of the derivatives group.
pub(super) fn function(
    backend: &dyn Backend,
    canon: &Canonical,
    kind: Kind,
    doc: &str,
) -> TokenStream {
    let n = canon.dof;
    let nl = Literal::usize_unsuffixed(n);
    let vector = quote! { &[f64; #nl] };
    let matrix = quote! { [[f64; #nl]; #nl] };
    let name = format_ident!("{}", kind.name());
    let (params, ret, body, fused) = match kind {
        Kind::GravityDerivatives | Kind::InverseDynamicsDerivatives => {
            let gravity = kind == Kind::GravityDerivatives;
            let terms = Terms::of(if gravity {
                Kind::Gravity
            } else {
                Kind::InverseDynamics
            });
            let (plain, f1) = newton_euler_body(backend, canon, terms);
            let (tangents, f2) = tangent_passes(backend, canon, terms);
            let twice = twice_coriolis();
            if gravity {
                (
                    vec![quote! { q: #vector }],
                    matrix.clone(),
                    quote! { #plain #tangents dq },
                    f1 || f2,
                )
            } else {
                (
                    vec![
                        quote! { q: #vector },
                        quote! { qd: #vector },
                        quote! { qdd: #vector },
                    ],
                    quote! { (#matrix, #matrix) },
                    quote! { #plain #tangents #twice (dq, dqd) },
                    f1 || f2,
                )
            }
        }
        Kind::InverseMassMatrix => {
            let (crba, fused) = crba_body(backend, canon);
            let factor = factor(n);
            let inverse = inverse(n);
            (
                vec![quote! { q: #vector }],
                matrix.clone(),
                quote! {
                    let mut h = { #crba h };
                    #factor
                    #inverse
                    hinv
                },
                fused,
            )
        }
        _ => {
            let (crba, f1) = crba_body(backend, canon);
            // q̈ as `forward_dynamics` computes it: by the ABA where it
            // applies, else from the factors.
            let (qdd, f2) = if aba::articulates(canon) {
                let (body, fused) = aba::body(backend, canon);
                (quote! { let fd = { #body }; }, fused)
            } else {
                let (nle, fused) =
                    newton_euler_body(backend, canon, Terms::of(Kind::NonlinearEffects));
                let solve = solve(n, &quote! { fd });
                let qdd = quote! {
                    let nle = { #nle tau_nle };
                    let mut fd = [0.0f64; #nl];
                    for i in 0..#nl {
                        fd[i] = tau[i] - nle[i];
                    }
                    #solve
                };
                (qdd, fused)
            };
            let terms = Terms::of(Kind::InverseDynamics);
            let (plain, f3) = newton_euler_body(backend, canon, terms);
            let (tangents, f4) = tangent_passes(backend, canon, terms);
            let twice = twice_coriolis();
            let factor = factor(n);
            let inverse = inverse(n);
            let solve_q = solve_rows(n, &quote! { ddq });
            let solve_qd = solve_rows(n, &quote! { ddqd });
            (
                vec![
                    quote! { q: #vector },
                    quote! { qd: #vector },
                    quote! { tau: #vector },
                ],
                quote! { (#matrix, #matrix, #matrix) },
                quote! {
                    let mut h = { #crba h };
                    #factor
                    #qdd
                    // ∂τ/∂q and ∂τ/∂q̇ at q̈, then −H⁻¹ times each.
                    let qdd = &fd;
                    let (dq, dqd) = { #plain #tangents #twice (dq, dqd) };
                    let mut ddq = dq;
                    let mut ddqd = dqd;
                    for x in [&mut ddq, &mut ddqd] {
                        for row in x.iter_mut() {
                            for y in row.iter_mut() {
                                *y = -*y;
                            }
                        }
                    }
                    #solve_q
                    #solve_qd
                    #inverse
                    (ddq, ddqd, hinv)
                },
                f1 || f2 || f3 || f4,
            )
        }
    };
    wrap(
        backend,
        &name,
        canon.bodies.len(),
        doc,
        &params,
        &ret,
        &body,
        fused,
    )
}
