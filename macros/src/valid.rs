//! Validate: what the parsed values mean, and whether the item can carry a
//! robot. Every defect goes to the [`Ctxt`]; nothing stops at the first.

use kinodyn_codegen::functions::Kind;
use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;
use syn::{Fields, Item, LitStr};

use crate::attr::{Attr, List, Number, Value};
use crate::ctxt::Ctxt;
use crate::symbol::{self, DYNAMICS, EE, KINEMATICS, Symbol};

/// The options, checked; defaults filled in.
pub struct Options {
    /// The URDF path literal (`None`: already reported).
    pub urdf: Option<LitStr>,
    /// The end-effector link literal (`None`: already reported).
    pub ee: Option<LitStr>,
    /// Gravity, when given.
    pub gravity: Option<[f64; 3]>,
    /// The functions to emit, in [`Kind`] order, without repeats.
    pub functions: Vec<Kind>,
}

/// `functions = [kinematics]`: the functions of `kinodyn::Kinematics`.
pub const KINEMATICS_GROUP: [Kind; 4] = [Kind::Fk, Kind::Jacobian, Kind::FkJacobian, Kind::JdotQd];

/// `functions = [dynamics]`: the functions of `kinodyn::Dynamics`.
pub const DYNAMICS_GROUP: [Kind; 6] = [
    Kind::MassMatrix,
    Kind::Coriolis,
    Kind::Gravity,
    Kind::InverseDynamics,
    Kind::NonlinearEffects,
    Kind::ForwardDynamics,
];

/// Checks the parsed options.
pub fn options(attr: Attr, cx: &Ctxt) -> Options {
    let mut options = Options {
        urdf: attr.urdf,
        ee: None,
        gravity: None,
        functions: Kind::ALL.to_vec(),
    };
    if let Some(urdf) = &options.urdf
        && urdf.value().is_empty()
    {
        cx.error(urdf.span(), "the URDF path is empty");
        options.urdf = None;
    }
    let mut seen: Vec<Symbol> = Vec::new();
    for opt in attr.options {
        if seen.contains(&opt.symbol) {
            cx.error(
                opt.key.span(),
                format!(
                    "duplicate option `{}`: it is already given earlier in this attribute",
                    opt.symbol
                ),
            );
            continue;
        }
        seen.push(opt.symbol);
        match opt.value {
            None => {}
            Some(Value::Ee(link)) => {
                if link.value().is_empty() {
                    cx.error(link.span(), "the end-effector link's name is empty");
                } else {
                    options.ee = Some(link);
                }
            }
            Some(Value::Gravity(list)) => options.gravity = gravity(&list, cx),
            Some(Value::Functions(list)) => {
                if let Some(kinds) = functions(&list, cx) {
                    options.functions = kinds;
                }
            }
        }
    }
    if !seen.contains(&EE) {
        cx.error(
            Span::call_site(),
            "missing `ee = \"<link>\"`: name the end-effector link, the frame `fk`, \
             `jacobian` and `jdot_qd` refer to (e.g. `ee = \"tool0\"`)",
        );
    }
    options
}

fn gravity(list: &List<Number>, cx: &Ctxt) -> Option<[f64; 3]> {
    let mut ok = true;
    for n in &list.items {
        if !n.value.is_finite() {
            cx.error_spanned_by(&n.tokens, "not a finite number");
            ok = false;
        }
    }
    match <[&Number; 3]>::try_from(list.items.iter().collect::<Vec<_>>()) {
        Ok([x, y, z]) if ok => Some([x.value, y.value, z.value]),
        Ok(_) => None,
        Err(_) => {
            cx.error(
                list.span,
                format!(
                    "`gravity` takes 3 numbers, [x, y, z] in m/s² in the root frame \
                     (e.g. `gravity = [0, 0, -9.81]`); found {}",
                    list.items.len()
                ),
            );
            None
        }
    }
}

fn functions(list: &List<Ident>, cx: &Ctxt) -> Option<Vec<Kind>> {
    if list.items.is_empty() {
        cx.error(
            list.span,
            "`functions` is empty: name at least one function, or leave the option out to emit all of them",
        );
        return None;
    }
    let mut kinds = Vec::new();
    let mut ok = true;
    for ident in &list.items {
        if ident == KINEMATICS {
            kinds.extend(KINEMATICS_GROUP);
        } else if ident == DYNAMICS {
            kinds.extend(DYNAMICS_GROUP);
        } else if let Some(kind) = Kind::from_name(&ident.to_string()) {
            kinds.push(kind);
        } else {
            cx.error(ident.span(), unknown_function(ident));
            ok = false;
        }
    }
    kinds.sort();
    kinds.dedup();
    ok.then_some(kinds)
}

/// Every function and group name, quoted.
pub fn function_names() -> String {
    symbol::quoted(Kind::ALL.iter().map(|k| k.name()))
}

fn unknown_function(ident: &Ident) -> String {
    let name = ident.to_string();
    let groups = [KINEMATICS.0, DYNAMICS.0];
    let names = Kind::ALL.iter().map(|k| k.name()).chain(groups);
    let close = kinodyn_model::model::closest(&name, names);
    let hint = if close.is_empty() {
        String::new()
    } else {
        format!(
            "did you mean {}? ",
            close
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(" or ")
        )
    };
    format!(
        "unknown function `{name}`; {hint}The functions are {}, and the groups `kinematics` \
         (fk, jacobian, fk_jacobian, jdot_qd) and `dynamics` (the other six)",
        function_names()
    )
}

/// `#[derive_robot]` needs a unit struct, for messages.
fn unit_struct(name: &str) -> String {
    format!(
        "`#[derive_robot]` goes on a unit struct, `struct {name};`: the robot holds no data, \
         its functions are associated functions (`{name}::fk(&q)`)"
    )
}

/// Checks that the item is a unit struct; returns its name.
pub fn item(item: &TokenStream, cx: &Ctxt) -> Option<Ident> {
    let parsed = match syn::parse2::<Item>(item.clone()) {
        Ok(parsed) => parsed,
        Err(_) => {
            cx.error(Span::call_site(), unit_struct("Robot"));
            return None;
        }
    };
    match &parsed {
        Item::Struct(s) => {
            let name = s.ident.to_string();
            let mut ok = true;
            if !s.generics.params.is_empty() || s.generics.where_clause.is_some() {
                cx.error_spanned_by(
                    &s.generics,
                    format!("remove the generic parameters: {}", unit_struct(&name)),
                );
                ok = false;
            }
            match &s.fields {
                Fields::Unit => {}
                Fields::Named(fields) => {
                    cx.error_spanned_by(
                        fields,
                        format!("remove the fields: {}", unit_struct(&name)),
                    );
                    ok = false;
                }
                Fields::Unnamed(fields) => {
                    cx.error_spanned_by(
                        fields,
                        format!("remove the fields: {}", unit_struct(&name)),
                    );
                    ok = false;
                }
            }
            ok.then(|| s.ident.clone())
        }
        Item::Enum(e) => {
            let (keyword, ident) = (&e.enum_token, &e.ident);
            cx.error_spanned_by(
                quote!(#keyword #ident),
                format!("not on an enum: {}", unit_struct(&ident.to_string())),
            );
            None
        }
        Item::Fn(f) => {
            let (keyword, ident) = (&f.sig.fn_token, &f.sig.ident);
            cx.error_spanned_by(
                quote!(#keyword #ident),
                format!("not on a function: {}", unit_struct("Robot")),
            );
            None
        }
        _ => {
            let first = item.clone().into_iter().next();
            cx.error_spanned_by(first, format!("not on this item: {}", unit_struct("Robot")));
            None
        }
    }
}
