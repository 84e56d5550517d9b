//! Looped composite-rigid-body algorithm: `mass_matrix`, and
//! `forward_dynamics` by `H` factorised as `Lᵀ D L` (mimic joints).

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::newton_euler::{Terms, newton_euler_body};
use super::{
    Trace, by_joint, flat_places, force_roots, local_transform, matrix_places, places,
    state_places, world_placement, wrap,
};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::dynamics;
use crate::expr::Id;
use crate::functions::Kind;
use crate::mass;
use kinodyn_model::JointKind;

/// The joint transform step, traced: `rot`, `tr` at `i` (parent ← body)
/// from the table entry `b` and the joint's `s`, `c` or `theta`; the
/// body's placement in the world `wr`, `wp` from its parent's; and its
/// joint axis in the world at the world's origin, `sw` (a twist `[v; ω]`).
pub(super) fn transform_step(backend: &dyn Backend, kind: JointKind) -> (TokenStream, bool) {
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
    let targets = state_places(
        &i,
        &[("rot", 9), ("tr", 3), ("wr", 9), ("wp", 3), ("sw", 6)],
    );
    t.emit(backend, &roots, &targets)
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

/// Statements of the composites pass: each body's transform (`rot`, `tr`),
/// placement in the world (`wr`, `wp`) and joint axis there (`sw`) from
/// `q`, then the composite mass, first moment and inertia of each subtree
/// (`cm`, `ch`, `ci`) in its root body's frame; entry `B` of the composites
/// collects everything that moves, in the base frame.
pub(super) fn composites_body(backend: &dyn Backend) -> (TokenStream, bool) {
    let (rev, f1) = transform_step(backend, JointKind::Revolute);
    let (pri, f2) = transform_step(backend, JointKind::Prismatic);
    let (composite, f3) = composite_step(backend);
    let transform = by_joint(&pri, &rev);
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
        // root body's frame (entry B collects everything that moves).
        let mut cm = [0.0f64; B + 1];
        let mut ch = [[0.0f64; 3]; B + 1];
        let mut ci = [[[0.0f64; 3]; 3]; B + 1];
        for i in 0..B {
            let b = &bodies[i];
            let p = b.parent;
            let theta = b.multiplier * q[b.dof] + b.offset;
            #transform
            cm[i] = b.mass;
            ch[i] = b.first_moment;
            ci[i] = b.inertia;
        }
        for i in (0..B).rev() {
            let p = bodies[i].parent;
            #composite
        }
    };
    (body, f1 || f2 || f3)
}

/// The per-body statements leaving in `fv` body `i`'s unit momentum in
/// the world ([`momentum_step`] of its joint kind).
pub(super) fn momentum_body(backend: &dyn Backend) -> (TokenStream, bool) {
    let (mom_rev, f1) = momentum_step(backend, JointKind::Revolute);
    let (mom_pri, f2) = momentum_step(backend, JointKind::Prismatic);
    let body = quote! {
        let mut fv = [0.0f64; 6];
        if b.prismatic {
            #mom_pri
        } else {
            #mom_rev
        }
    };
    (body, f1 || f2)
}

/// Statements of the looped composite-rigid-body algorithm: `h`, the
/// `n × n` mass matrix, from `q` (and the joint transforms `rot`, `tr`).
pub(super) fn crba_body(backend: &dyn Backend, canon: &Canonical) -> (TokenStream, bool) {
    let nl = Literal::usize_unsuffixed(canon.dof);
    let (composites, f1) = composites_body(backend);
    let (momentum, f2) = momentum_body(backend);
    let long_rows = |ends: &Vec<usize>| {
        let pairs: usize = ends.iter().enumerate().map(|(k, &e)| e - k).sum();
        pairs >= ROW_MEAN * ends.len()
    };
    if let Some(ends) = subtree_ends(canon).filter(long_rows) {
        return (by_subtree(&composites, &momentum, canon.dof, &ends), true);
    }
    let body = quote! {
        #composites
        let mut h = [[0.0f64; #nl]; #nl];
        for i in 0..B {
            let b = &bodies[i];
            #momentum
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
    (body, f1 || f2)
}

/// The mean subtree size (pairs of a body and a descendant or itself, per
/// body) from which H is paired by subtree rows ([`by_subtree`]): measured
/// by tools/peer-bench/scaling.sh, the rows took the 32- and 200-joint
/// chains' H (mean 16.5 and 100.5) from 2.9 and 83 µs to 1.8 and 35 µs,
/// but the 64- and 128-joint trees' (mean 6.0 and 7.6) from 3.7 and 9.8
/// µs to 4.2 and 12.2 µs: short rows cost more than walking the paths.
const ROW_MEAN: usize = 12;

/// Where each body's subtree ends when the bodies are the DoFs one for
/// one (no mimic joint: body `i` drives DoF `i` at multiplier 1) and every
/// subtree is a contiguous run of bodies (depth-first order): body `k`'s
/// subtree is `k..ends[k]`. `None` otherwise.
fn subtree_ends(canon: &Canonical) -> Option<Vec<usize>> {
    let bodies = &canon.bodies;
    let one_for_one = bodies.len() == canon.dof
        && bodies
            .iter()
            .enumerate()
            .all(|(i, b)| b.dof == i && b.multiplier == 1.0 && b.parent.is_none_or(|p| p < i));
    if !one_for_one {
        return None;
    }
    let mut size = vec![1usize; bodies.len()];
    for i in (0..bodies.len()).rev() {
        if let Some(p) = bodies[i].parent {
            size[p] += size[i];
        }
    }
    // Contiguous: each child starts right after its previous sibling's run.
    for (k, b) in bodies.iter().enumerate() {
        let mut next = k + 1;
        for &c in &b.children {
            if c != next {
                return None;
            }
            next += size[c];
        }
    }
    Some((0..bodies.len()).map(|k| k + size[k]).collect())
}

/// The pairs of [`crba_body`] by subtree, as Pinocchio's world-frame CRBA:
/// every body's unit momentum stored by component, then row `k` of the
/// upper triangle as `k`'s axis against the momenta of its subtree
/// `k..END[k]` (contiguous, so the inner loop vectorises), then mirrored
/// (mirroring each row into its column instead took the 128-joint chain's
/// H from 19 to 30 µs: a column of a 128-wide matrix strides 1 KB).
fn by_subtree(
    composites: &TokenStream,
    momentum: &TokenStream,
    n: usize,
    ends: &[usize],
) -> TokenStream {
    let nl = Literal::usize_unsuffixed(n);
    let ends = ends.iter().map(|&e| Literal::usize_unsuffixed(e));
    quote! {
        #composites
        // Each body's composite momentum for a unit rate of its joint,
        // world frame, by component.
        let mut fm = [[0.0f64; B]; 6];
        for i in 0..B {
            let b = &bodies[i];
            #momentum
            for c in 0..6 {
                fm[c][i] = fv[c];
            }
        }
        // Body k's subtree is k..END[k] (depth-first order).
        const END: [usize; B] = [#(#ends),*];
        let mut h = [[0.0f64; #nl]; #nl];
        for k in 0..B {
            let s = sw[k];
            let end = END[k];
            let (f0, f1, f2) = (&fm[0][k..end], &fm[1][k..end], &fm[2][k..end]);
            let (f3, f4, f5) = (&fm[3][k..end], &fm[4][k..end], &fm[5][k..end]);
            for (j, x) in h[k][k..end].iter_mut().enumerate() {
                *x = mul_add(s[5], f5[j], mul_add(s[4], f4[j], mul_add(s[3], f3[j], mul_add(s[2], f2[j], mul_add(s[1], f1[j], s[0] * f0[j])))));
            }
        }
        for i in 1..#nl {
            for j in 0..i {
                h[i][j] = h[j][i];
            }
        }
    }
}

/// A looped `mass_matrix` or `forward_dynamics`.
pub(super) fn function(
    backend: &dyn Backend,
    canon: &Canonical,
    kind: Kind,
    doc: &str,
) -> TokenStream {
    let b = canon.bodies.len();
    let n = canon.dof;
    let nl = Literal::usize_unsuffixed(n);
    let (crba, fused) = crba_body(backend, canon);
    let name = format_ident!("{}", kind.name());
    let (params, body, fused) = if kind == Kind::MassMatrix {
        (vec![quote! { q: &[f64; #nl] }], quote! { #crba h }, fused)
    } else {
        let (nle, fused_nle) = newton_euler_body(backend, canon, Terms::of(Kind::NonlinearEffects));
        let factor = factor(n);
        let solve = solve(n, &quote! { x });
        (
            vec![
                quote! { q: &[f64; #nl] },
                quote! { qd: &[f64; #nl] },
                quote! { tau: &[f64; #nl] },
            ],
            quote! {
                let nle = { #nle tau_nle };
                let mut h = { #crba h };
                #factor
                let mut x = [0.0f64; #nl];
                for i in 0..#nl {
                    x[i] = tau[i] - nle[i];
                }
                #solve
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

/// Statements factorising the mass matrix `h` in place as `H = Lᵀ D L`
/// from the last row up (Featherstone's LTDL): `D` on the diagonal, the
/// unit lower triangle `L` below it. A row entry that is exactly zero
/// (another branch) is skipped, and none fills in; the inner update runs
/// over the whole row so that it vectorises.
pub(super) fn factor(n: usize) -> TokenStream {
    let nl = Literal::usize_unsuffixed(n);
    quote! {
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
    }
}

/// Statements solving `H x = b` in place on the array `x` (holding `b`),
/// from the factors [`factor`] left in `h`: `x = L⁻ᵀ x`, then `D⁻¹`, then
/// `L⁻¹`, skipping the zero entries of `L`.
pub(super) fn solve(n: usize, x: &TokenStream) -> TokenStream {
    let nl = Literal::usize_unsuffixed(n);
    quote! {
        for i in (0..#nl).rev() {
            for j in 0..i {
                if h[i][j] != 0.0 {
                    #x[j] -= h[i][j] * #x[i];
                }
            }
        }
        for i in 0..#nl {
            #x[i] /= h[i][i];
        }
        for i in 0..#nl {
            for j in 0..i {
                if h[i][j] != 0.0 {
                    #x[i] -= h[i][j] * #x[j];
                }
            }
        }
    }
}

/// Statements solving `H X = B` in place on the `n × m` array `x` (holding
/// `B`, `[row][column]`), from the factors [`factor`] left in `h`: the
/// steps of [`solve`] on whole rows, in the same order for each column (so
/// the same bits), with the inner loops along the columns: independent
/// operations the compiler vectorises, where one column's substitutions are
/// a chain of dependent ones.
pub(super) fn solve_rows(n: usize, x: &TokenStream) -> TokenStream {
    let nl = Literal::usize_unsuffixed(n);
    quote! {
        for i in (0..#nl).rev() {
            let (above, below) = #x.split_at_mut(i);
            let xi = &below[0];
            for j in 0..i {
                let l = h[i][j];
                if l != 0.0 {
                    for (y, z) in above[j].iter_mut().zip(xi) {
                        *y -= l * z;
                    }
                }
            }
        }
        for i in 0..#nl {
            let d = h[i][i];
            for y in #x[i].iter_mut() {
                *y /= d;
            }
        }
        for i in 0..#nl {
            let (above, below) = #x.split_at_mut(i);
            let xi = &mut below[0];
            for j in 0..i {
                let l = h[i][j];
                if l != 0.0 {
                    for (y, z) in xi.iter_mut().zip(&above[j]) {
                        *y -= l * z;
                    }
                }
            }
        }
    }
}
