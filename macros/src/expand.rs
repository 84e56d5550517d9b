//! Expand: parse → validate → load the URDF → check the options against it
//! (`kinodyn_codegen::options`, shared with the Builder) → generate, or the
//! errors and the item unchanged.

use kinodyn_codegen::error::{Defect, Where};
use kinodyn_codegen::options::{self, Declared, Options, Written};
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::{ErrorKind, JointOrder, Model};
use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;
use syn::LitStr;
use syn::ext::IdentExt;

use crate::ctxt::Ctxt;
use crate::valid::Options as Checked;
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
    let checked = valid::options(attr, &cx);
    let name = valid::item(&item, &cx);
    let Some(urdf) = checked.urdf.as_ref().and_then(|lit| urdf::load(lit, &cx)) else {
        return fallback(cx, item);
    };
    // A bad order is reported: the other options are still checked, in the
    // document order.
    let model = match &checked.joint_order {
        Some(order) => ordered(&urdf, order, &cx).unwrap_or_else(|| urdf.model.clone()),
        None => urdf.model.clone(),
    };
    // A bad item is reported already: its options are still checked, under
    // a stand-in name.
    let type_name = name.as_ref().map_or("Robot".to_string(), |n| n.to_string());
    let ee = checked.ee.as_ref().map_or(String::new(), |lit| lit.value());
    let mut spec = RobotSpec::new(&type_name, &ee);
    spec.gravity = checked.gravity;
    spec.functions = checked.functions.clone();
    spec.scalar = checked.scalar;
    spec.emission = checked.emission;
    spec.batch = checked.batch.map(|(lanes, _)| lanes);
    spec.base = checked.base.as_ref().map(|(kind, _)| *kind);
    let mut options = Options::new(spec);
    if let Some(control) = &checked.control {
        // `task` alone asks for the task-space part: pose unless given.
        options.task = Some(
            control
                .task
                .map_or(kinodyn_codegen::task::TaskKind::Pose, |(kind, _)| kind),
        );
        options.constraints = control
            .constraints
            .iter()
            .map(|d| Declared {
                name: d.name.unraw().to_string(),
                expr: Written::Tokens(d.expr.clone()),
            })
            .collect();
        options.laws = control.laws.clone();
    }
    let spec = match options::resolve_spanned(&model, &urdf.written, &options) {
        Ok(spec) => Some(spec),
        Err(spanned) => {
            for (defect, span) in spanned.error.defects.iter().zip(spanned.spans) {
                // A missing `ee` is reported already, on the attribute.
                if defect.at == Where::EndEffector && checked.ee.is_none() {
                    continue;
                }
                report(&cx, defect, span, &checked, name.as_ref());
            }
            None
        }
    };
    let (Some(_), Some(spec), true) = (name, spec, cx.is_ok()) else {
        return fallback(cx, item);
    };
    match generate(
        &model,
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
            let span = checked
                .urdf
                .as_ref()
                .map_or(Span::call_site(), |l| l.span());
            cx.error(span, e);
            fallback(cx, item)
        }
    }
}

/// The model in the order asked for, or `None` with every defect of the
/// order reported: a listed name that is not a DoF, or a repeated one, on
/// its literal; DoFs left out on the list.
fn ordered(urdf: &urdf::Urdf, order: &valid::JointOrder, cx: &Ctxt) -> Option<Model> {
    let names = match &order.order {
        JointOrder::Names(names) => names,
        rule => {
            return Model::from_urdf_str_ordered(&urdf.text, &urdf.absolute, rule)
                .map_err(|mut e| {
                    e.file = urdf.written.clone();
                    cx.error(order.span, e);
                })
                .ok();
        }
    };
    let defects = urdf.model.joint_order_defects(names);
    if defects.is_empty() {
        return urdf.model.with_joint_order(names).ok();
    }
    for mut e in defects {
        e.file = urdf.written.clone();
        let span = match e.kind {
            ErrorKind::BadJointOrder { entry: Some(k), .. } => order.entries.get(k).copied(),
            _ => None,
        };
        cx.error(span.unwrap_or(order.span), e);
    }
    None
}

/// Reports `defect` on the token it is about (`span`: where in a constraint
/// expression, when known): the option that holds it, else the URDF path.
fn report(cx: &Ctxt, defect: &Defect, span: Option<Span>, checked: &Checked, name: Option<&Ident>) {
    let message = &defect.message;
    if let Some(span) = span {
        return cx.error(span, message);
    }
    let control = checked.control.as_ref();
    let declared = |i: usize| control.and_then(|c| c.constraints.get(i));
    let span = match defect.at {
        Where::Constraint(i) | Where::ConstraintExpr(i) if declared(i).is_some() => {
            let d = declared(i).expect("checked");
            return match defect.at {
                Where::Constraint(_) => cx.error_spanned_by(&d.tokens, message),
                _ => cx.error_spanned_by(&d.expr, message),
            };
        }
        Where::Base if checked.base.is_some() => {
            let (_, tokens) = checked.base.as_ref().expect("checked");
            return cx.error_spanned_by(tokens, message);
        }
        Where::ConstraintName(i) => declared(i).map(|d| d.name.span()),
        Where::Name => name.map(Ident::span),
        Where::EndEffector => checked.ee.as_ref().map(LitStr::span),
        Where::Task => control.map(|c| c.task.map_or(c.first, |(_, span)| span)),
        Where::Control => control.map(|c| c.first),
        Where::Batch => checked.batch.map(|(_, span)| span),
        Where::Functions => checked.functions_span,
        _ => None,
    };
    let urdf = checked.urdf.as_ref().map(LitStr::span);
    cx.error(span.or(urdf).unwrap_or_else(Span::call_site), message);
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
