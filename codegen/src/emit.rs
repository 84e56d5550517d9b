//! Lowered program → Rust tokens: one `let` per statement of the
//! `crate::lower::Program` (live nodes in graph order after the hoisted
//! `sin`/`cos` calls, sums and products as the `crate::reuse` plan
//! rewrites them), long bodies grouped into the program's blocks.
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

use crate::backend::{self, Backend, OutputKind};
use crate::expr::Var;
use crate::function::CONDITIONING_FIELDS;
use crate::functions::{Arg, Function, Kind, Ret, Shape};
use crate::lower::{Operand, Program, Stmt, Tree, Value};
use crate::stats::OpCount;

/// Tokens of one generated function (an associated `pub fn`) from its
/// lowered program (`program` is `Program::new(graph, &f.roots())`), in
/// plain `f64`.
pub fn lowered(program: &Program, f: &Function, n: usize) -> TokenStream {
    lowered_with(&backend::F64, program, f, n, n)
}

/// [`lowered`] through `backend`; `q` has `nq` entries, every other
/// joint-space array `n` (they differ on a floating base).
pub fn lowered_with(
    backend: &dyn Backend,
    program: &Program,
    f: &Function,
    n: usize,
    nq: usize,
) -> TokenStream {
    let names = Names::new(backend, &f.args, n, program);
    let scalar = backend.scalar();
    let used_vars = &program.inputs;
    let fn_name = format_ident!("{}{}", f.name, backend.suffix());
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
                let (ty_name, size) = (
                    format_ident!("{}", ty.name),
                    Literal::usize_unsuffixed(ty.size),
                );
                params.push(quote! { #name: &::kinodyn::control::#ty_name<#size, #scalar> });
                for (slot, field) in fields {
                    let v = Var::Input(*slot);
                    if used_vars.contains(&v) {
                        let id = names.var(v);
                        let f = format_ident!("{}", field.name);
                        let index = field.index.iter().map(|&i| Literal::usize_unsuffixed(i));
                        let field = backend.input_scalar(quote! { #name.#f #([#index])* });
                        bindings.push(quote! { let #id = #field; });
                    }
                }
            }
            _ => {
                let len = if matches!(a, Arg::Q) { nq } else { n };
                let len_lit = Literal::usize_unsuffixed(len);
                params.push(quote! { #name: &[#scalar; #len_lit] });
                if used {
                    let elements = (0..len).map(|i| {
                        let v = array_var(a, i);
                        if used_vars.contains(&v) {
                            let id = names.var(v);
                            quote! { #id }
                        } else {
                            quote! { _ }
                        }
                    });
                    let array = backend.input_array(quote! { #name });
                    bindings.push(quote! { let [#(#elements),*] = #array; });
                }
            }
        }
    }
    let mut outputs = Vec::new();
    let mut types = Vec::new();
    let mut start = 0;
    for o in &f.outputs {
        let scalars: Vec<TokenStream> = program.outputs[start..start + o.roots.len()]
            .iter()
            .map(|r| backend.output(names.operand(r), output_kind(r)))
            .collect();
        start += o.roots.len();
        types.push(value_type(&scalar, &o.shape));
        match o.shape {
            Shape::Scalar => {
                outputs.push(scalars[0].clone());
            }
            Shape::Vector(_) => {
                outputs.push(quote! { [#(#scalars),*] });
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
                outputs.push(quote! { [#(#row_tokens),*] });
            }
        }
    }
    let (ret_type, ret) = match f.ret {
        Ret::Command => {
            let value = &outputs[0];
            let start = f.outputs[0].roots.len();
            let fields = CONDITIONING_FIELDS.iter().enumerate().map(|(i, field)| {
                let field = Ident::new(field, Span::call_site());
                let r = &program.outputs[start + i];
                let value = backend.output(names.operand(r), output_kind(r));
                quote! { #field: #value }
            });
            (
                quote! { ::kinodyn::control::Command<#n_lit, #scalar> },
                quote! {
                    ::kinodyn::control::Command {
                        value: #value,
                        conditioning: ::kinodyn::control::Conditioning { #(#fields),* },
                    }
                },
            )
        }
        Ret::Arrays if outputs.len() == 1 => (types.remove(0), outputs.remove(0)),
        Ret::Arrays => (quote! { (#(#types),*) }, quote! { (#(#outputs),*) }),
    };
    let body = names.body(program);
    let prelude = if program.mul_adds() > 0 {
        backend.mul_add_prelude()
    } else {
        TokenStream::new()
    };
    // Docs name the end-effector link: text from the URDF.
    let doc = format!(" {}{}", crate::text::comment(&f.doc), backend.layout_doc());
    let count = format!(" Cost: {}.", OpCount::of_program(program));
    // A tuple of matrices (the derivatives) is a "very complex type" to clippy.
    let tuple = (f.ret == Ret::Arrays && f.outputs.len() > 1)
        .then(|| quote! { #[allow(clippy::type_complexity)] });
    let generics = match backend.type_param() {
        Some(t) => quote! { <#t> },
        None => TokenStream::new(),
    };
    let conventions = " Joint vectors are indexed in `JOINT_NAMES` order; SI units (rad, m, s, kg, N, N m); matrices are row-major `[row][column]`.";
    let notes = f.notes.iter().map(|line| doc_line(line));
    quote! {
        #[doc = #doc]
        #(#[doc = #notes])*
        #[doc = ""]
        #[doc = #conventions]
        #[doc = #count]
        #[allow(clippy::approx_constant, clippy::excessive_precision, clippy::unreadable_literal, clippy::too_many_lines, clippy::let_and_return)]
        #tuple
        #[must_use]
        pub fn #fn_name #generics(#(#params),*) -> #ret_type {
            #prelude
            #(#bindings)*
            #(#body)*
            #ret
        }
    }
}

/// A lowered program as statements inside another body (a loop body of
/// [`crate::looped`]): the `let` bindings of the inputs it reads (input
/// variable `Var::Input(k)` bound to `inputs(k)`), its statements, and its
/// outputs as expressions, in order.
pub(crate) fn straight_line(
    backend: &dyn Backend,
    program: &Program,
    inputs: &dyn Fn(u16) -> TokenStream,
) -> (Vec<TokenStream>, Vec<TokenStream>) {
    let names = Names::new(backend, &[], 0, program);
    let mut stmts: Vec<TokenStream> = program
        .inputs
        .iter()
        .map(|&v| {
            let Var::Input(k) = v else {
                unreachable!("a traced step reads its inputs only")
            };
            let id = names.var(v);
            let value = inputs(k);
            quote! { let #id = #value; }
        })
        .collect();
    stmts.extend(names.body(program));
    let outputs = program.outputs.iter().map(|o| names.operand(o)).collect();
    (stmts, outputs)
}

/// What an output operand is, for [`Backend::output`].
fn output_kind(r: &Operand) -> OutputKind {
    match (r.value, r.negated) {
        (Value::Const(_), _) => OutputKind::Literal,
        (_, false) => OutputKind::Name,
        (_, true) => OutputKind::Negated,
    }
}

/// A doc line from generated text (a name may be in it): one line, no hazard.
fn doc_line(line: &str) -> String {
    if line.is_empty() {
        String::new()
    } else {
        format!(" {}", crate::text::comment(line))
    }
}

/// The Rust type of one output: the scalar, `[scalar; len]` or
/// `[[scalar; cols]; rows]`.
fn value_type(scalar: &TokenStream, shape: &Shape) -> TokenStream {
    match shape {
        Shape::Scalar => scalar.clone(),
        Shape::Vector(len) => {
            let len = Literal::usize_unsuffixed(*len);
            quote! { [#scalar; #len] }
        }
        Shape::Matrix(rows, cols) => {
            let (rows, cols) = (
                Literal::usize_unsuffixed(*rows),
                Literal::usize_unsuffixed(*cols),
            );
            quote! { [[#scalar; #cols]; #rows] }
        }
    }
}

/// The placeholder of a registered function the `functions` option left
/// out: its name, arguments and result types, the first argument bound by
/// `kinodyn::left_out::LeftOut`, which no type implements, so calling it is
/// a compile error whose message names the option (instead of rustc's "no
/// function or associated item named …"). Hidden from the docs; its body
/// is the trait's uncallable method.
pub fn left_out(backend: &dyn Backend, kind: Kind, sizes: &crate::registry::Sizes) -> TokenStream {
    let entry = kind.entry();
    let n = sizes.dof;
    if sizes.base_parameters.is_none() && entry.outputs.iter().any(|(_, d)| d.needs_base()) {
        // The base set is found only for robots that use it.
        return TokenStream::new();
    }
    let scalar = backend.scalar();
    let n_lit = Literal::usize_unsuffixed(n);
    let fn_name = format_ident!("{}", entry.name);
    let Some((first, rest)) = entry.params.split_first() else {
        return TokenStream::new();
    };
    let first = format_ident!("{}", first.name());
    let rest = rest.iter().map(|p| {
        let name = format_ident!("_{}", p.name());
        quote! { #name: &[#scalar; #n_lit] }
    });
    let mut types: Vec<TokenStream> = entry
        .outputs
        .iter()
        .map(|(_, dims)| value_type(&scalar, &dims.shape(sizes)))
        .collect();
    // A tuple of matrices is a "very complex type" to clippy.
    let (ret, tuple) = if types.len() == 1 {
        (types.remove(0), TokenStream::new())
    } else {
        (
            quote! { (#(#types),*) },
            quote! { #[allow(clippy::type_complexity)] },
        )
    };
    let type_param = backend.type_param();
    let type_param = type_param.iter();
    let doc = " Not generated (left out by the `functions` option): calling it is a compile error that names the option.";
    quote! {
        #[doc = #doc]
        #[doc(hidden)]
        #tuple
        pub fn #fn_name<#(#type_param,)* Q: ::kinodyn::left_out::LeftOut>(#first: Q, #(#rest),*) -> #ret {
            ::kinodyn::left_out::LeftOut::unreachable(#first)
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
                    for (slot, field) in fields {
                        inputs.insert(*slot, format!("{name}_{}", field.flat()));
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

/// A float literal that round-trips (`backend::f64_literal`), for the
/// `f64` constants of the robot's description (limits, gravity).
pub fn literal(x: f64) -> TokenStream {
    backend::f64_literal(x)
}

/// Names of a function's values: its inputs ([`InputNames`]), temporaries
/// `tK`, and the sines and cosines of its angles, `s_q0`, `c_t12`,
/// `s_neg_t3` (named after the angle's operand).
struct Names<'b> {
    backend: &'b dyn Backend,
    inputs: InputNames,
    /// Per angle, the name its sine and cosine are built from.
    angles: Vec<String>,
}

impl<'b> Names<'b> {
    fn new(backend: &'b dyn Backend, args: &[Arg], n: usize, program: &Program) -> Names<'b> {
        let mut names = Names {
            backend,
            inputs: InputNames::new(args, n),
            angles: Vec::with_capacity(program.angles.len()),
        };
        for a in &program.angles {
            let base = match a.arg.value {
                Value::Const(_) => unreachable!("trig of a constant is folded"),
                v => names.ident(v).to_string(),
            };
            names.angles.push(if a.arg.negated {
                format!("neg_{base}")
            } else {
                base
            });
        }
        names
    }

    fn var(&self, v: Var) -> Ident {
        self.inputs.ident(v)
    }

    /// The name of a value bound in the body or an input.
    fn ident(&self, v: Value) -> Ident {
        match v {
            Value::Var(v) => self.var(v),
            Value::Temp(k) => format_ident!("t{}", k),
            Value::Sin(a) => format_ident!("s_{}", self.angles[a]),
            Value::Cos(a) => format_ident!("c_{}", self.angles[a]),
            Value::Const(_) => unreachable!("constants are written as literals"),
        }
    }

    fn operand(&self, o: &Operand) -> TokenStream {
        match (o.value, o.negated) {
            (Value::Const(x), false) => self.backend.literal(x),
            (Value::Const(x), true) => self.backend.literal(-x),
            (v, false) => {
                let name = self.ident(v);
                quote! { #name }
            }
            (v, true) => {
                let name = self.ident(v);
                quote! { -#name }
            }
        }
    }

    /// The body: the statements, grouped into the program's blocks if any.
    ///
    /// Every `let` opens a scope nested in the previous one; rustc with
    /// debuginfo overflows its stack near 3,000 nested `let`s, so a long body
    /// is cut into blocks binding what later statements (or the result) read:
    /// `let (t7, t9) = { let t0 = …; …; (t7, t9) };`. The arithmetic is
    /// unchanged.
    fn body(&self, program: &Program) -> Vec<TokenStream> {
        let mut stmts: Vec<TokenStream> = Vec::with_capacity(program.stmts.len());
        let mut k = 0;
        while k < program.stmts.len() {
            // Two consecutive groups of angles in one call where the backend
            // takes more than four (and no block boundary separates them).
            if let (Stmt::SinCos(a), Some(Stmt::SinCos(b))) =
                (&program.stmts[k], program.stmts.get(k + 1))
            {
                let one_block = !program.blocks.iter().any(|bl| bl.stmts.start == k + 1);
                if one_block
                    && a.end == b.start
                    && b.end - a.start <= self.backend.angles_per_call()
                {
                    stmts.push(self.sin_cos(a.start..b.end, program));
                    stmts.push(TokenStream::new());
                    k += 2;
                    continue;
                }
            }
            stmts.push(self.stmt(k, program));
            k += 1;
        }
        if program.blocks.is_empty() {
            return stmts;
        }
        program
            .blocks
            .iter()
            .map(|b| {
                let chunk = &stmts[b.stmts.clone()];
                let live: Vec<Ident> = b.live_out.iter().map(|&v| self.ident(v)).collect();
                match live.as_slice() {
                    [] => quote! { { #(#chunk)* } },
                    [one] => quote! { let #one = { #(#chunk)* #one }; },
                    many => quote! { let (#(#many),*) = { #(#chunk)* (#(#many),*) }; },
                }
            })
            .collect()
    }

    fn stmt(&self, k: usize, program: &Program) -> TokenStream {
        match &program.stmts[k] {
            // Written where its one reader adds it.
            Stmt::Let { .. } if program.is_inlined(k) => TokenStream::new(),
            Stmt::Let { temp, .. } => {
                let name = format_ident!("t{}", temp);
                let value = self.tree(&program.tree(k).expect("a let has a tree"));
                quote! { let #name = #value; }
            }
            Stmt::SinCos(range) => self.sin_cos(range.clone(), program),
        }
    }

    /// The sines and cosines of the program's `angles`, in one call.
    fn sin_cos(&self, angles: std::ops::Range<usize>, program: &Program) -> TokenStream {
        let mut patterns = Vec::new();
        let mut values = Vec::new();
        for a in angles {
            let angle = &program.angles[a];
            // An unused half is dead code after inlining: bind it to `_`.
            for (used, v) in [(angle.sin, Value::Sin(a)), (angle.cos, Value::Cos(a))] {
                patterns.push(if used {
                    let name = self.ident(v);
                    quote! { #name }
                } else {
                    quote! { _ }
                });
            }
            values.push(self.operand(&angle.arg));
        }
        self.backend.sin_cos(&patterns, &values)
    }

    /// An evaluation tree as an expression: left-leaning sums and products
    /// without parentheses (Rust's order), a right operand that is itself a
    /// sum or a product in parentheses.
    fn tree(&self, t: &Tree) -> TokenStream {
        match t {
            Tree::Leaf(x) => self.operand(x),
            Tree::Mul(a, b) => {
                let a = match **a {
                    Tree::Add(..) => self.parenthesized(a),
                    _ => self.tree(a),
                };
                let b = match **b {
                    Tree::Add(..) | Tree::Mul(..) => self.parenthesized(b),
                    _ => self.tree(b),
                };
                quote! { #a * #b }
            }
            Tree::Add(a, b, sub) => {
                let a = self.tree(a);
                let b = match **b {
                    Tree::Add(..) => self.parenthesized(b),
                    _ => self.tree(b),
                };
                if *sub {
                    quote! { #a - #b }
                } else {
                    quote! { #a + #b }
                }
            }
            Tree::MulAdd(a, b, c) => self
                .backend
                .mul_add(self.tree(a), self.tree(b), self.tree(c)),
            Tree::Recip(x) => self.backend.recip(self.operand(x)),
            Tree::Sqrt(x) => self.backend.sqrt(self.operand(x)),
            Tree::Max(a, b) => self.backend.max(self.operand(a), self.operand(b)),
            Tree::Min(a, b) => self.backend.min(self.operand(a), self.operand(b)),
        }
    }

    fn parenthesized(&self, t: &Tree) -> TokenStream {
        let inner = self.tree(t);
        quote! { (#inner) }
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
