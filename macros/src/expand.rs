//! Expand: parse → validate → load the URDF → generate, or the errors and
//! the item unchanged.

use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use proc_macro2::{Span, TokenStream};
use quote::quote;

use crate::ctxt::Ctxt;
use crate::{attr, urdf, valid};

/// The expansion of `#[derive_robot(attr)] item`.
///
/// On success: the item unchanged, the inherent `impl` (constants and
/// plain-array functions) and the `kinodyn::Robot`, `Kinematics` and
/// `Dynamics` impls, exactly as `kinodyn_codegen::Builder` writes them.
/// On failure: one `compile_error!` per defect found, each on the span of
/// what caused it, and the item unchanged, so that code using the struct
/// does not add errors of its own about a missing type.
pub fn derive_robot(attr: TokenStream, item: TokenStream) -> TokenStream {
    let cx = Ctxt::new();
    let attr = attr::parse(attr, &cx);
    let options = valid::options(attr, &cx);
    let name = valid::item(&item, &cx);
    let urdf = options.urdf.as_ref().and_then(|lit| urdf::load(lit, &cx));
    if let (Some(urdf), Some(ee)) = (&urdf, &options.ee) {
        urdf::check_ee(urdf, ee, &cx);
    }
    let control = match (&urdf, &options.control) {
        (Some(urdf), Some(control)) => valid::control(control, &urdf.model, &cx),
        _ => None,
    };
    let (Some(name), Some(urdf), Some(ee), true) = (name, urdf, &options.ee, cx.is_ok()) else {
        return fallback(cx, item);
    };
    let mut spec = RobotSpec::new(&name.to_string(), &ee.value());
    spec.gravity = options.gravity;
    spec.functions = options.functions;
    spec.control = control;
    match generate(
        &urdf.model,
        &spec,
        &UrdfEmbed::Tracked {
            path: urdf.absolute,
            text: urdf.text,
        },
    ) {
        Ok(code) => {
            let (inherent, traits) = (code.inherent, code.traits);
            quote! {
                #item
                #inherent
                #traits
            }
        }
        Err(mut e) => {
            e.file = urdf.written;
            let span = match (&e.kind, &options.urdf) {
                (kinodyn_model::ErrorKind::UnknownFrame { .. }, _) => ee.span(),
                (_, Some(lit)) => lit.span(),
                (_, None) => Span::call_site(),
            };
            cx.error(span, e);
            fallback(cx, item)
        }
    }
}

/// The errors, and the item as written.
fn fallback(cx: Ctxt, item: TokenStream) -> TokenStream {
    let errors = match cx.check() {
        Err(e) => e.into_compile_error(),
        Ok(()) => syn::Error::new(
            Span::call_site(),
            "internal error in #[derive_robot]: nothing was generated, yet no error was reported",
        )
        .into_compile_error(),
    };
    quote! {
        #errors
        #item
    }
}
