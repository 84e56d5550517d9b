//! Graph → Rust tokens: one `let` per live node, in graph order, after the
//! hoisted `sin`/`cos` calls; sums and products follow the [`crate::reuse`]
//! plan; long bodies are grouped into blocks (see `shallow_scopes`).
//!
//! Each generated function takes plain arrays (`&[f64; N]`) or the control
//! structs, binds its inputs by destructuring, evaluates `sin`/`cos` once per
//! angle (`s_q0`, `c_q0`), names temporaries `t0…tN` in evaluation order, and
//! returns by value. No allocation, no panic: the body is straight-line
//! arithmetic (the only branch is inside `kinodyn::math::sin_cos`, which
//! falls back to libm beyond 8.2e5 rad).

use std::collections::HashMap;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};

use crate::expr::{Graph, Id, Node, Var};
use crate::functions::{Arg, Function, Ret, Shape};
use crate::stats::OpCount;

/// How a live node is referred to in the emitted body.
#[derive(Clone)]
enum Ref {
    Name(Ident),
    /// `-name`: negations are written where they are used, never bound.
    Neg(Ident),
    Literal(f64),
}

/// The order in which a function's live nodes are evaluated (`None` marks
/// where the hoisted `sin_cos` calls go) and the trig arguments, in order.
///
/// sin/cos are hoisted: the arguments' dependencies first, then every
/// (sin, cos) pair, four angles per call (`sin_cos_4` evaluates them in one
/// set of AVX2 lanes where the build enables AVX2, else as two SSE2 pairs;
/// a rest of three takes `sin_cos_4` with an unused lane, a rest of two or
/// one `sin_cos_2` or `sin_cos`), then the rest in graph order. If an argument itself
/// needs a sin or cos (nested trig), everything stays in graph order.
pub(crate) fn emission_order(graph: &Graph, live: &[bool]) -> (Vec<Option<usize>>, Vec<Id>) {
    let mut trig_args: Vec<Id> = Vec::new();
    for (i, node) in graph.nodes().iter().enumerate() {
        if let (true, Node::Sin(x) | Node::Cos(x)) = (live[i], node)
            && !trig_args.contains(x)
        {
            trig_args.push(*x);
        }
    }
    let deps = graph.reachable(&trig_args);
    let is_trig = |i: usize| matches!(graph.nodes()[i], Node::Sin(_) | Node::Cos(_));
    let hoist = !(0..deps.len()).any(|i| deps[i] && is_trig(i));
    let mut order: Vec<Option<usize>> = Vec::new();
    if hoist {
        order.extend((0..live.len()).filter(|&i| live[i] && deps[i]).map(Some));
        order.push(None);
        order.extend(
            (0..live.len())
                .filter(|&i| live[i] && !deps[i] && !is_trig(i))
                .map(Some),
        );
    } else {
        order.extend((0..live.len()).filter(|&i| live[i]).map(Some));
        trig_args.clear();
    }
    (order, trig_args)
}

/// Tokens of one generated function (an associated `pub fn`).
pub fn function(graph: &Graph, f: &Function, n: usize) -> TokenStream {
    let roots = f.roots();
    let live = graph.reachable(&roots);
    let names = InputNames::new(&f.args, n);
    let var_ident = |v: Var| names.ident(v);
    let mut refs: HashMap<Id, Ref> = HashMap::new();
    let mut body = Vec::new();
    let mut used_vars = std::collections::BTreeSet::new();
    let mut temp = 0usize;

    let (order, trig_args) = emission_order(graph, &live);
    let plan = crate::reuse::plan(graph, &order.iter().flatten().copied().collect::<Vec<_>>());
    // The live sin/cos nodes, by node.
    let trig_nodes: HashMap<Node, Id> = graph
        .nodes()
        .iter()
        .enumerate()
        .filter(|(i, n)| live[*i] && matches!(n, Node::Sin(_) | Node::Cos(_)))
        .map(|(i, n)| (n.clone(), Id(i as u32)))
        .collect();
    let mut trig_done = std::collections::HashSet::new();
    let emit_trig = |args: &[Id], refs: &mut HashMap<Id, Ref>, body: &mut Vec<TokenStream>| {
        let mut patterns = Vec::new();
        let mut values = Vec::new();
        for &x in args {
            let base = match graph.node(x) {
                Node::Var(v) => var_ident(*v).to_string(),
                _ => match &refs[&x] {
                    Ref::Name(name) => name.to_string(),
                    Ref::Neg(name) => format!("neg_{name}"),
                    Ref::Literal(_) => unreachable!("trig of a constant is folded"),
                },
            };
            let s = format_ident!("s_{}", base);
            let c = format_ident!("c_{}", base);
            // An unused half is dead code after inlining: bind it to `_`.
            for (node, name) in [(Node::Sin(x), s), (Node::Cos(x), c)] {
                match trig_nodes.get(&node).copied() {
                    Some(id) => {
                        refs.insert(id, Ref::Name(name.clone()));
                        patterns.push(quote! { #name });
                    }
                    None => patterns.push(quote! { _ }),
                }
            }
            values.push(reference(&refs[&x]));
        }
        body.push(match values.as_slice() {
            [a, b, c, d] => {
                quote! { let [#(#patterns),*] = ::kinodyn::math::sin_cos_4(#a, #b, #c, #d); }
            }
            // Three angles take a four-lane call with an unused lane.
            [a, b, c] => {
                quote! { let [#(#patterns),*, _, _] = ::kinodyn::math::sin_cos_4(#a, #b, #c, 0.0); }
            }
            [a, b] => quote! { let (#(#patterns),*) = ::kinodyn::math::sin_cos_2(#a, #b); },
            [a] => quote! { let (#(#patterns),*) = ::kinodyn::math::sin_cos(#a); },
            _ => unreachable!("one to four angles per call"),
        });
    };
    for slot in order {
        let Some(i) = slot else {
            for group in trig_args.chunks(4) {
                emit_trig(group, &mut refs, &mut body);
            }
            continue;
        };
        let node = &graph.nodes()[i];
        let id = Id(i as u32);
        match node {
            Node::Const(c) => {
                refs.insert(id, Ref::Literal(c.get()));
            }
            Node::Var(v) => {
                used_vars.insert(*v);
                refs.insert(id, Ref::Name(var_ident(*v)));
            }
            Node::Sin(x) | Node::Cos(x) => {
                if trig_done.insert(*x) {
                    emit_trig(&[*x], &mut refs, &mut body);
                }
            }
            Node::Sum { constant, terms }
                if constant.get() == 0.0 && terms.len() == 1 && terms[0].1.get() == -1.0 =>
            {
                let r = match &refs[&terms[0].0] {
                    Ref::Name(x) => Ref::Neg(x.clone()),
                    Ref::Neg(x) => Ref::Name(x.clone()),
                    Ref::Literal(x) => Ref::Literal(-x),
                };
                refs.insert(id, r);
            }
            _ => {
                let name = format_ident!("t{}", temp);
                temp += 1;
                let value = match (plan.sums.get(&id), plan.prods.get(&id)) {
                    (Some(p), _) => planned_sum(p, &refs),
                    (_, Some(p)) => planned_product(p, &refs),
                    _ => expression(node, &refs),
                };
                body.push(quote! { let #name = #value; });
                refs.insert(id, Ref::Name(name));
            }
        }
    }

    let fn_name = format_ident!("{}", f.name);
    let n_lit = Literal::usize_unsuffixed(n);
    let mut params = Vec::new();
    let mut bindings = Vec::new();
    for a in &f.args {
        let used = used_vars.iter().any(|&v| a.binds(v, n));
        let name = if used {
            format_ident!("{}", a.name())
        } else {
            format_ident!("_{}", a.name())
        };
        match a {
            Arg::Struct { ty, fields, .. } => {
                let ty: TokenStream = ty.parse().expect("a Rust type path");
                params.push(quote! { #name: &#ty });
                for (slot, access) in fields {
                    let v = Var::Input(*slot);
                    if used_vars.contains(&v) {
                        let id = var_ident(v);
                        let access: TokenStream = access.parse().expect("a field access");
                        bindings.push(quote! { let #id = #name.#access; });
                    }
                }
            }
            _ => {
                params.push(quote! { #name: &[f64; #n_lit] });
                if used {
                    let elements = (0..n).map(|i| {
                        let v = array_var(a, i);
                        if used_vars.contains(&v) {
                            let id = var_ident(v);
                            quote! { #id }
                        } else {
                            quote! { _ }
                        }
                    });
                    bindings.push(quote! { let [#(#elements),*] = *#name; });
                }
            }
        }
    }
    let mut outputs = Vec::new();
    let mut types = Vec::new();
    let mut start = 0;
    for o in &f.outputs {
        let scalars: Vec<TokenStream> = roots[start..start + o.roots.len()]
            .iter()
            .map(|r| reference(&refs[r]))
            .collect();
        start += o.roots.len();
        match o.shape {
            Shape::Scalar => {
                outputs.push(scalars[0].clone());
                types.push(quote! { f64 });
            }
            Shape::Vector(len) => {
                let len = Literal::usize_unsuffixed(len);
                outputs.push(quote! { [#(#scalars),*] });
                types.push(quote! { [f64; #len] });
            }
            Shape::Matrix(rows, cols) => {
                let row_tokens: Vec<TokenStream> = if cols == 0 {
                    (0..rows).map(|_| quote! { [] }).collect()
                } else {
                    scalars
                        .chunks(cols)
                        .map(|row| quote! { [#(#row),*] })
                        .collect()
                };
                let (rows, cols) = (
                    Literal::usize_unsuffixed(rows),
                    Literal::usize_unsuffixed(cols),
                );
                outputs.push(quote! { [#(#row_tokens),*] });
                types.push(quote! { [[f64; #cols]; #rows] });
            }
        }
    }
    let (ret_type, ret) = match f.ret {
        Ret::Command => {
            let value = &outputs[0];
            let report = &f.outputs[1].roots;
            let c: Vec<TokenStream> = report.iter().map(|r| reference(&refs[r])).collect();
            let (w, damping, pivot, constraint) = (&c[0], &c[1], &c[2], &c[3]);
            (
                quote! { ::kinodyn::control::Command<#n_lit> },
                quote! {
                    ::kinodyn::control::Command {
                        value: #value,
                        conditioning: ::kinodyn::control::Conditioning {
                            manipulability: #w,
                            damping: #damping,
                            pivot_ratio: #pivot,
                            constraint_conditioning: #constraint,
                        },
                    }
                },
            )
        }
        Ret::Arrays if outputs.len() == 1 => (types.remove(0), outputs.remove(0)),
        Ret::Arrays => (quote! { (#(#types),*) }, quote! { (#(#outputs),*) }),
    };
    let body = shallow_scopes(body, &ret);
    // Docs name the end-effector link: text from the URDF.
    let doc = format!(" {}", crate::text::comment(&f.doc));
    let count = format!(" Cost: {}.", OpCount::of(graph, &roots));
    let conventions = " Joint vectors are indexed in `JOINT_NAMES` order; SI units (rad, m, s, kg, N, N m); matrices are row-major `[row][column]`.";
    quote! {
        #[doc = #doc]
        #[doc = ""]
        #[doc = #conventions]
        #[doc = #count]
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, clippy::too_many_lines, clippy::let_and_return)]
        #[must_use]
        pub fn #fn_name(#(#params),*) -> #ret_type {
            #(#bindings)*
            #(#body)*
            #ret
        }
    }
}

/// The variable bound to element `i` of an array argument.
fn array_var(a: &Arg, i: usize) -> Var {
    let i = i as u16;
    match a {
        Arg::Q => Var::Q(i),
        Arg::Qd => Var::Qd(i),
        Arg::Qdd => Var::Qdd(i),
        Arg::Inputs { first, .. } => Var::Input(first + i),
        Arg::Struct { .. } => unreachable!("struct arguments bind fields"),
    }
}

/// Names of a function's input variables: `q0`, `qd3`, `tau1`,
/// `target_position_0` (a struct field, its access path flattened).
struct InputNames {
    inputs: HashMap<u16, String>,
}

impl InputNames {
    fn new(args: &[Arg], n: usize) -> InputNames {
        let mut inputs = HashMap::new();
        for a in args {
            match a {
                Arg::Inputs { name, first } => {
                    for i in 0..n as u16 {
                        inputs.insert(first + i, format!("{name}{i}"));
                    }
                }
                Arg::Struct { name, fields, .. } => {
                    for (slot, access) in fields {
                        let flat: String = access
                            .chars()
                            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
                            .collect();
                        let flat = flat
                            .split('_')
                            .filter(|p| !p.is_empty())
                            .collect::<Vec<_>>()
                            .join("_");
                        inputs.insert(*slot, format!("{name}_{flat}"));
                    }
                }
                _ => {}
            }
        }
        InputNames { inputs }
    }

    fn ident(&self, v: Var) -> Ident {
        match v {
            Var::Q(i) => format_ident!("q{}", i),
            Var::Qd(i) => format_ident!("qd{}", i),
            Var::Qdd(i) => format_ident!("qdd{}", i),
            Var::Input(i) => match self.inputs.get(&i) {
                Some(name) => format_ident!("{}", name),
                None => format_ident!("input{}", i),
            },
        }
    }
}

/// A float literal that round-trips (`{:?}` prints the shortest exact form).
pub fn literal(x: f64) -> TokenStream {
    if x.is_infinite() {
        return if x > 0.0 {
            quote! { f64::INFINITY }
        } else {
            quote! { f64::NEG_INFINITY }
        };
    }
    if x.is_nan() {
        return quote! { f64::NAN };
    }
    let text = format!("{:?}", x.abs());
    let lit: Literal = text
        .parse()
        .unwrap_or_else(|_| Literal::f64_unsuffixed(x.abs()));
    if x < 0.0 {
        quote! { -#lit }
    } else {
        quote! { #lit }
    }
}

fn reference(r: &Ref) -> TokenStream {
    match r {
        Ref::Name(n) => quote! { #n },
        Ref::Neg(n) => quote! { -#n },
        Ref::Literal(x) => literal(*x),
    }
}

fn name_of(refs: &HashMap<Id, Ref>, id: Id) -> TokenStream {
    reference(&refs[&id])
}

/// `±base + rest` of a sum planned on an earlier one.
fn planned_sum(p: &crate::reuse::SumPlan, refs: &HashMap<Id, Ref>) -> TokenStream {
    let base = name_of(refs, p.base);
    let mut out = if p.sign < 0.0 {
        quote! { -#base }
    } else {
        base
    };
    for &(t, c) in &p.rest {
        let x = name_of(refs, t);
        let term = if c.abs() == 1.0 {
            x
        } else {
            let lit = literal(c.abs());
            quote! { #lit * #x }
        };
        out.extend(if c < 0.0 {
            quote! { - #term }
        } else {
            quote! { + #term }
        });
    }
    if p.constant > 0.0 {
        let lit = literal(p.constant);
        out.extend(quote! { + #lit });
    } else if p.constant < 0.0 {
        let lit = literal(-p.constant);
        out.extend(quote! { - #lit });
    }
    out
}

/// `base · rest` of a product planned on an earlier one.
fn planned_product(p: &crate::reuse::ProdPlan, refs: &HashMap<Id, Ref>) -> TokenStream {
    let mut out = name_of(refs, p.base);
    for &(f, e) in &p.rest {
        for _ in 0..e {
            let x = name_of(refs, f);
            out.extend(quote! { * #x });
        }
    }
    out
}

/// The right-hand side of one `let`.
fn expression(node: &Node, refs: &HashMap<Id, Ref>) -> TokenStream {
    match node {
        Node::Sum { constant, terms } if terms.len() == 1 && constant.get() == 0.0 => {
            let (t, c) = terms[0];
            let x = name_of(refs, t);
            let c = c.get();
            if c == -1.0 {
                quote! { -#x }
            } else {
                let lit = literal(c);
                quote! { #lit * #x }
            }
        }
        Node::Sum { constant, terms } => {
            let first = terms[0].1.get().abs();
            let common =
                terms.len() > 1 && first != 1.0 && terms.iter().all(|t| t.1.get().abs() == first);
            let mut out = TokenStream::new();
            for (k, &(t, c)) in terms.iter().enumerate() {
                let c = c.get();
                let x = name_of(refs, t);
                let magnitude = c.abs();
                let term = if common || magnitude == 1.0 {
                    x
                } else {
                    let lit = literal(magnitude);
                    quote! { #lit * #x }
                };
                out.extend(match (k, c < 0.0) {
                    (0, false) => term,
                    (0, true) => quote! { -#term },
                    (_, false) => quote! { + #term },
                    (_, true) => quote! { - #term },
                });
            }
            if common {
                let lit = literal(first);
                out = quote! { #lit * (#out) };
            }
            let c0 = constant.get();
            if c0 > 0.0 {
                let lit = literal(c0);
                out.extend(quote! { + #lit });
            } else if c0 < 0.0 {
                let lit = literal(-c0);
                out.extend(quote! { - #lit });
            }
            out
        }
        Node::Prod(factors) if factors[0].1 < 0 => {
            let x = name_of(refs, factors[0].0);
            quote! { 1.0 / #x }
        }
        Node::Prod(factors) => {
            let mut items = Vec::new();
            for &(f, e) in factors.iter() {
                for _ in 0..e {
                    items.push(name_of(refs, f));
                }
            }
            let mut out = TokenStream::new();
            for (k, item) in items.into_iter().enumerate() {
                if k > 0 {
                    out.extend(quote! { * });
                }
                out.extend(item);
            }
            out
        }
        Node::Sqrt(x) => {
            let x = name_of(refs, *x);
            quote! { #x.sqrt() }
        }
        Node::Max(a, b) => {
            let (a, b) = (name_of(refs, *a), name_of(refs, *b));
            quote! { f64::max(#a, #b) }
        }
        Node::Min(a, b) => {
            let (a, b) = (name_of(refs, *a), name_of(refs, *b));
            quote! { f64::min(#a, #b) }
        }
        Node::Const(_) | Node::Var(_) | Node::Sin(_) | Node::Cos(_) => {
            unreachable!("handled by the caller")
        }
    }
}

/// Formats tokens of a whole file with prettyplease.
pub fn format_file(tokens: TokenStream) -> Result<String, syn::Error> {
    let file: syn::File = syn::parse2(tokens)?;
    Ok(prettyplease::unparse(&file))
}

/// An identifier from a name known to be valid.
pub fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

/// Above this many `let`s in one body, they are grouped into blocks.
const LONG_BODY: usize = 1500;
/// `let`s per block of a long body.
const BLOCK: usize = 400;

/// Keeps the nesting of `let` scopes shallow in long bodies.
///
/// Every `let` opens a scope nested in the previous one; with debuginfo
/// (cargo's dev profile) rustc walks that nest recursively and overflows its
/// stack near 3,000 `let`s in one function. A long body is therefore cut into
/// blocks of [`BLOCK`] statements, each binding the values later statements
/// (or the result) use: `let (t7, t9) = { let t0 = …; …; (t7, t9) };`. The
/// arithmetic is unchanged.
fn shallow_scopes(body: Vec<TokenStream>, tail: &TokenStream) -> Vec<TokenStream> {
    if body.len() <= LONG_BODY {
        return body;
    }
    let parsed: Vec<(Vec<Ident>, Vec<Ident>)> = body.iter().map(defs_and_uses).collect();
    let mut last_use: HashMap<String, usize> = HashMap::new();
    for (k, (_, uses)) in parsed.iter().enumerate() {
        for u in uses {
            last_use.insert(u.to_string(), k);
        }
    }
    let mut tail_uses = Vec::new();
    idents(tail.clone(), &mut tail_uses);
    for u in tail_uses {
        last_use.insert(u.to_string(), usize::MAX);
    }
    let mut out = Vec::new();
    for (c, chunk) in body.chunks(BLOCK).enumerate() {
        let end = (c + 1) * BLOCK;
        let live_out: Vec<&Ident> = parsed[c * BLOCK..(c * BLOCK + chunk.len())]
            .iter()
            .flat_map(|(defs, _)| defs.iter())
            .filter(|d| last_use.get(&d.to_string()).is_some_and(|&k| k >= end))
            .collect();
        out.push(match live_out.as_slice() {
            [] => quote! { { #(#chunk)* } },
            [one] => quote! { let #one = { #(#chunk)* #one }; },
            many => quote! { let (#(#many),*) = { #(#chunk)* (#(#many),*) }; },
        });
    }
    out
}

/// The names a `let pattern = value;` statement binds, and the names its value reads.
fn defs_and_uses(stmt: &TokenStream) -> (Vec<Ident>, Vec<Ident>) {
    let mut defs = Vec::new();
    let mut value = TokenStream::new();
    let mut in_value = false;
    for tt in stmt.clone() {
        match &tt {
            proc_macro2::TokenTree::Punct(p) if p.as_char() == '=' && !in_value => in_value = true,
            _ if in_value => value.extend(std::iter::once(tt)),
            proc_macro2::TokenTree::Ident(_) | proc_macro2::TokenTree::Group(_) => {
                let mut found = Vec::new();
                idents(std::iter::once(tt).collect(), &mut found);
                defs.extend(found.into_iter().filter(|i| i != "let" && i != "_"));
            }
            _ => {}
        }
    }
    let mut uses = Vec::new();
    idents(value, &mut uses);
    (defs, uses)
}

fn idents(tokens: TokenStream, out: &mut Vec<Ident>) {
    for tt in tokens {
        match tt {
            proc_macro2::TokenTree::Ident(i) => out.push(i),
            proc_macro2::TokenTree::Group(g) => idents(g.stream(), out),
            _ => {}
        }
    }
}
