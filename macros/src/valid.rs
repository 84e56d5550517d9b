//! Validate: what the parsed values mean (names of functions, laws and the
//! task, gravity's count, duplicate and missing options), and whether the
//! item can carry a robot. What needs the URDF (the end-effector link, the
//! constraints, whether they fit the robot) is checked once, for the macro
//! and the Builder alike, by `kinodyn_codegen::options` (called in
//! `expand`). Every defect goes to the [`Ctxt`]; nothing stops at
//! the first.

use kinodyn_codegen::control::Law;
use kinodyn_codegen::functions::Kind;
use kinodyn_codegen::model::BaseKind;
use kinodyn_codegen::registry::Group;
use kinodyn_codegen::robot::{MAX_LANES, Scalar};
use kinodyn_codegen::task::TaskKind;
use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;
use syn::ext::IdentExt;
use syn::{Fields, Item, LitStr};

use crate::attr::{self, Attr, Declared, Laws, List, Number, Value};
use crate::ctxt::Ctxt;
use crate::symbol::{
    self, CONTROL_OPTIONS, DOCUMENT, EE, PINOCCHIO, Symbol, function_names, law_names,
};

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
    /// The span of the `functions = […]` list, when given.
    pub functions_span: Option<Span>,
    /// The number type (default `f64`).
    pub scalar: Scalar,
    /// Straight-line or looped code (default `auto`).
    pub emission: kinodyn_codegen::robot::Emission,
    /// The lane count and its literal, when given (the range is codegen's check).
    pub batch: Option<(usize, Span)>,
    /// The base and its option's tokens (`base = floating`, for spans),
    /// when given (whether the URDF allows it is codegen's check).
    pub base: Option<(BaseKind, TokenStream)>,
    /// The joint order, when given.
    pub joint_order: Option<JointOrder>,
    /// The task-space part, when any of `task`, `constraint`, `control` is given.
    pub control: Option<Control>,
}

/// `joint_order`, checked as far as possible without the model (whether the
/// names are the robot's DoFs is the model's check, reported in `expand`).
pub struct JointOrder {
    /// The order.
    pub order: kinodyn_model::JointOrder,
    /// The span of each listed name (empty for a rule).
    pub entries: Vec<Span>,
    /// The whole value.
    pub span: Span,
}

/// `task`, `constraint(…)` and `control`, checked as far as possible
/// without the model (the rest: `kinodyn_codegen::options`).
pub struct Control {
    /// The task and the span of its value; `None`: not given (pose) or bad
    /// (reported).
    pub task: Option<(TaskKind, Span)>,
    /// The constraints in declaration (priority) order.
    pub constraints: Vec<Declared>,
    /// The laws, in the order written.
    pub laws: Vec<Law>,
    /// The keyword of the first of these options, for errors about all of them.
    pub first: Span,
}

/// Every task kind, in the order messages list them.
const TASKS: [TaskKind; 2] = [TaskKind::Position, TaskKind::Pose];

/// Checks the parsed options.
pub fn options(attr: Attr, cx: &Ctxt) -> Options {
    let mut options = Options {
        urdf: attr.urdf,
        ee: None,
        gravity: None,
        functions: Kind::defaults(),
        functions_span: None,
        scalar: Scalar::F64,
        emission: kinodyn_codegen::robot::Emission::Auto,
        batch: None,
        base: None,
        joint_order: None,
        control: None,
    };
    if let Some(urdf) = &options.urdf
        && urdf.value().is_empty()
    {
        cx.error(urdf.span(), "the URDF path is empty");
        options.urdf = None;
    }
    let mut seen: Vec<Symbol> = Vec::new();
    for opt in attr.options {
        if seen.contains(&opt.symbol) && !opt.symbol.repeatable() {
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
        if CONTROL_OPTIONS.contains(&opt.symbol) && options.control.is_none() {
            options.control = Some(Control {
                task: None,
                constraints: Vec::new(),
                laws: Vec::new(),
                first: opt.key.span(),
            });
        }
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
                    options.functions_span = Some(list.span);
                }
            }
            Some(Value::Scalar(ident)) => {
                if let Some(s) = scalar(&ident, cx) {
                    options.scalar = s;
                }
            }
            Some(Value::Batch(lit)) => match lit.base10_parse::<usize>() {
                Ok(lanes) => options.batch = Some((lanes, lit.span())),
                Err(_) => cx.error(
                    lit.span(),
                    format!("`batch` takes a lane count, 1 to {MAX_LANES} (e.g. `batch = 4`)"),
                ),
            },
            Some(Value::Base(ident)) => {
                if let Some(kind) = base(&ident, cx) {
                    let key = &opt.key;
                    options.base = Some((kind, quote!(#key = #ident)));
                }
            }
            Some(Value::Emission(ident)) => {
                if let Some(e) = emission(&ident, cx) {
                    options.emission = e;
                }
            }
            Some(Value::JointOrder(value)) => options.joint_order = joint_order(&value, cx),
            Some(Value::Task(ident)) => {
                let control = options.control.as_mut().expect("created above");
                control.task = task(&ident, cx).map(|kind| (kind, ident.span()));
            }
            Some(Value::Constraint(declared)) => {
                let control = options.control.as_mut().expect("created above");
                control.constraints.push(declared);
            }
            Some(Value::Control(value)) => {
                if let Some(list) = laws(&value, cx) {
                    options.control.as_mut().expect("created above").laws = list;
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
        let name = ident.to_string();
        if let Some(group) = Group::from_name(&name) {
            kinds.extend(group.kinds());
        } else if let Some(kind) = Kind::from_name(&name) {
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

fn unknown_function(ident: &Ident) -> String {
    let name = ident.to_string();
    let groups = Group::ALL.map(Group::name);
    let names = Kind::ALL.iter().map(|k| k.name()).chain(groups);
    let close = kinodyn_model::model::closest(&name, names);
    let groups: Vec<String> = Group::ALL
        .iter()
        .map(|g| {
            let members: Vec<&str> = g.kinds().iter().map(|k| k.name()).collect();
            format!("`{}` ({})", g.name(), members.join(", "))
        })
        .collect();
    let functions = format!("{}, and the groups {}", function_names(), groups.join(", "));
    if close.is_empty() {
        return format!("unknown function `{name}`; the functions are {functions}");
    }
    format!(
        "unknown function `{name}`; did you mean {}? The functions are {functions}",
        either(&close)
    )
}

/// `` `a` or `b` ``.
fn either(names: &[String]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(" or ")
}

fn scalar(ident: &Ident, cx: &Ctxt) -> Option<Scalar> {
    let name = ident.unraw().to_string();
    if let Some(s) = Scalar::from_name(&name) {
        return Some(s);
    }
    let close = kinodyn_model::model::closest(&name, Scalar::ALL.iter().map(|s| s.name()));
    let scalars = "`f64` (the default) or `f32`";
    let message = match close.first() {
        Some(best) => {
            format!("unknown scalar type `{name}`; did you mean `{best}`? The scalar is {scalars}")
        }
        None => format!("unknown scalar type `{name}`; the scalar is {scalars}"),
    };
    cx.error(ident.span(), message);
    None
}

fn base(ident: &Ident, cx: &Ctxt) -> Option<BaseKind> {
    let name = ident.unraw().to_string();
    if let Some(kind) = BaseKind::from_name(&name) {
        return Some(kind);
    }
    let close = kinodyn_model::model::closest(&name, BaseKind::ALL.iter().map(|k| k.name()));
    let bases = "`fixed`, `floating` (q = [x, y, z, qx, qy, qz, qw, joints…]) or `planar` \
                 (q = [x, y, θ, joints…]); leave the option out for the URDF's own base";
    let message = match close.first() {
        Some(best) => {
            format!("unknown base `{name}`; did you mean `{best}`? The base is {bases}")
        }
        None => format!("unknown base `{name}`; the base is {bases}"),
    };
    cx.error(ident.span(), message);
    None
}

fn emission(ident: &Ident, cx: &Ctxt) -> Option<kinodyn_codegen::robot::Emission> {
    use kinodyn_codegen::robot::Emission;
    let name = ident.unraw().to_string();
    if let Some(e) = Emission::from_name(&name) {
        return Some(e);
    }
    let close = kinodyn_model::model::closest(&name, Emission::ALL.iter().map(|e| e.name()));
    let choices =
        "`auto` (unrolled, looped where unrolled would be refused), `unrolled` or `looped`";
    let message = match close.first() {
        Some(best) => {
            format!("unknown emission `{name}`; did you mean `{best}`? The emission is {choices}")
        }
        None => format!("unknown emission `{name}`; the emission is {choices}"),
    };
    cx.error(ident.span(), message);
    None
}

fn joint_order(value: &attr::JointOrder, cx: &Ctxt) -> Option<JointOrder> {
    use kinodyn_model::JointOrder as Order;
    match value {
        attr::JointOrder::Rule(ident) => {
            let name = ident.unraw().to_string();
            let rules = [(PINOCCHIO, Order::Pinocchio), (DOCUMENT, Order::Document)];
            if let Some((_, order)) = rules.iter().find(|(s, _)| name == s.0) {
                return Some(JointOrder {
                    order: order.clone(),
                    entries: Vec::new(),
                    span: ident.span(),
                });
            }
            let close = kinodyn_model::model::closest(&name, rules.iter().map(|(s, _)| s.0));
            let accepted = "`pinocchio` (depth-first, the children of a link by joint name), \
                            `document` (the URDF's order, the default) or a list of joint names \
                            `[\"joint1\", \"joint2\", …]`";
            let message = match close.first() {
                Some(best) => format!(
                    "unknown joint order `{name}`; did you mean `{best}`? The order is {accepted}"
                ),
                None => format!("unknown joint order `{name}`; the order is {accepted}"),
            };
            cx.error(ident.span(), message);
            None
        }
        attr::JointOrder::List(list) => {
            if list.items.is_empty() {
                cx.error(
                    list.span,
                    "`joint_order` is empty: name every DoF once, write `joint_order = pinocchio`, \
                     or leave the option out for the URDF's order",
                );
                return None;
            }
            Some(JointOrder {
                order: Order::Names(list.items.iter().map(LitStr::value).collect()),
                entries: list.items.iter().map(LitStr::span).collect(),
                span: list.span,
            })
        }
    }
}

fn task(ident: &Ident, cx: &Ctxt) -> Option<TaskKind> {
    let name = ident.unraw().to_string();
    if let Some(kind) = TASKS.into_iter().find(|k| k.name() == name) {
        return Some(kind);
    }
    let close = kinodyn_model::model::closest(&name, TASKS.iter().map(|k| k.name()));
    let tasks = "`position` (m = 3 rows: the end-effector position) or `pose` (m = 6 rows: \
                 position and orientation)";
    let message = match close.first() {
        Some(best) => format!("unknown task `{name}`; did you mean `{best}`? The task is {tasks}"),
        None => format!("unknown task `{name}`; the task is {tasks}"),
    };
    cx.error(ident.span(), message);
    None
}

fn laws(value: &Laws, cx: &Ctxt) -> Option<Vec<Law>> {
    let list = match value {
        Laws::All => return Some(Law::ALL.to_vec()),
        Laws::List(list) => list,
    };
    if list.items.is_empty() {
        cx.error(
            list.span,
            format!(
                "`control` is empty: name at least one law ({}), write `control = all`, or leave \
                 the option out",
                law_names()
            ),
        );
        return None;
    }
    let mut laws = Vec::new();
    let mut ok = true;
    for ident in &list.items {
        match Law::from_name(&ident.unraw().to_string()) {
            Some(law) if !laws.contains(&law) => laws.push(law),
            Some(_) => {}
            None => {
                cx.error(ident.span(), unknown_law(ident));
                ok = false;
            }
        }
    }
    ok.then_some(laws)
}

fn unknown_law(ident: &Ident) -> String {
    let name = ident.unraw().to_string();
    if ident == symbol::ALL {
        return "`all` is not a law: write `control = all`, without brackets, for every law".into();
    }
    let close = kinodyn_model::model::closest(&name, Law::ALL.iter().map(|l| l.name()));
    let laws = format!("{}, or `control = all`", law_names());
    if close.is_empty() {
        return format!("unknown control law `{name}`; the laws are {laws}");
    }
    format!(
        "unknown control law `{name}`; did you mean {}? The laws are {laws}",
        either(&close)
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
