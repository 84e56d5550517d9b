//! Looped centroidal momentum matrix: `centroidal_map` (fixed base), from
//! the composites and unit momenta of the looped composite-rigid-body
//! algorithm (`crba`), as `root::centroidal_map` builds it unrolled.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use super::crba::{composites_body, momentum_body};
use super::{Trace, flat_places, force_input, wrap};
use crate::backend::Backend;
use crate::canonical::Canonical;
use crate::expr::Id;
use crate::functions::Kind;

/// The centre of mass of what moves, traced: the bodies' composite (entry
/// `B`: mass `cm[B]`, first moment `ch[B]`, base frame) and what grouping
/// moved from them to the base (`canonical::group_parameters`: the base's
/// grouped mass properties less its own, constants) to `com`.
fn centre_step(backend: &dyn Backend, canon: &Canonical) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let m = t.input(quote! { cm[B] });
    let h = t.vector(&quote! { ch[B] });
    let root = &canon.root;
    let g = &mut t.graph;
    let m = g.linear(root.mass - root.own_mass, &[(m, 1.0)]);
    let moved = std::array::from_fn(|k| root.first_moment[k] - root.own_first_moment[k]);
    let moved = g.v_const(moved);
    let h = g.v_add(h, moved);
    let inv = g.recip(m);
    let c: Vec<Id> = g.v_mul(inv, h).to_vec();
    t.emit(backend, &c, &flat_places("com", 3))
}

/// One body's column of `A_g`, traced: its unit momentum `fv` (world
/// frame, at the world's origin) about the centre of mass `com`, times the
/// joint's multiplier, to `column` (linear, then angular).
fn column_step(backend: &dyn Backend) -> (TokenStream, bool) {
    let mut t = Trace::new();
    let (f, n) = force_input(&mut t, &quote! { fv });
    let c = t.vector(&quote! { com });
    let multiplier = t.input(quote! { b.multiplier });
    let g = &mut t.graph;
    let cf = g.cross(c, f);
    let about = g.v_sub(n, cf);
    let roots: Vec<Id> = f
        .into_iter()
        .chain(about)
        .map(|x| g.mul(multiplier, x))
        .collect();
    t.emit(backend, &roots, &flat_places("column", 6))
}

/// A looped `centroidal_map`.
pub(super) fn function(backend: &dyn Backend, canon: &Canonical, doc: &str) -> TokenStream {
    let nl = Literal::usize_unsuffixed(canon.dof);
    let (composites, f1) = composites_body(backend);
    let (momentum, f2) = momentum_body(backend);
    let (centre, f3) = centre_step(backend, canon);
    let (column, f4) = column_step(backend);
    let body = quote! {
        #composites
        let mut com = [0.0f64; 3];
        #centre
        // Each body's momentum for a unit rate of its DoF, about the centre
        // of mass, added to that DoF's column.
        let mut ag = [[0.0f64; #nl]; 6];
        for i in 0..B {
            let b = &bodies[i];
            #momentum
            let mut column = [0.0f64; 6];
            #column
            for r in 0..6 {
                ag[r][b.dof] += column[r];
            }
        }
        ag
    };
    let name = format_ident!("{}", Kind::CentroidalMap.name());
    let params = [quote! { q: &[f64; #nl] }];
    let ret = quote! { [[f64; #nl]; 6] };
    wrap(
        backend,
        &name,
        canon.bodies.len(),
        doc,
        &params,
        &ret,
        &body,
        f1 || f2 || f3 || f4,
    )
}
