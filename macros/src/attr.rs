//! Parse: the attribute's tokens → a typed [`Attr`] that keeps every span.
//!
//! ```text
//! attr     := path ( ',' option )* ','?
//! path     := string literal
//! option   := 'ee'         '=' string
//!           | 'gravity'    '=' '[' number ( ',' number )* ','? ']'
//!           | 'functions'  '=' '[' ident  ( ',' ident  )* ','? ']'
//!           | 'scalar'     '=' ident                          (f64 | f32 | generic)
//!           | 'batch'      '=' integer
//!           | 'base'       '=' ident                          (fixed | floating | planar)
//!           | 'emission'   '=' ident                          (auto | unrolled | looped)
//!           | 'joint_order' '=' ( ident | '[' string ( ',' string )* ','? ']' )
//!                                                            (pinocchio | document)
//!           | 'task'       '=' ident                          (pose | position)
//!           | 'constraint' '(' ident '=' expr ','? ')'        (repeatable)
//!           | 'control'    '=' ( '[' ident ( ',' ident )* ','? ']' | 'all' )
//! number   := '-'? ( integer literal | float literal )
//! expr     := a Rust expression (syn), the constraint language of
//!             kinodyn_codegen::constraint
//! ```
//!
//! Every option starts with its keyword and then has its own syntax.
//!
//! Only the syntax is checked here. What the values mean (three gravity
//! components, known function and law names, the task's name, duplicates, a
//! missing `ee`) is checked by `valid` (which uses this module's types; this
//! module does not use it), and what a constraint expression names (links,
//! joints) by `kinodyn_codegen::options` once the URDF is loaded; so a gravity of
//! two numbers and an unknown law come out of this stage as parsed values.
//! A syntax error inside one option is reported and parsing resumes at the
//! next top-level comma, so every bad option of the attribute is reported in
//! one compile.

use proc_macro2::{Span, TokenStream, TokenTree};
use quote::{ToTokens, quote};
use syn::ext::IdentExt;
use syn::parse::{ParseStream, Parser};
use syn::{Expr, Ident, LitFloat, LitInt, LitStr, Token, bracketed, parenthesized, token};

use crate::ctxt::Ctxt;
use crate::symbol::{
    self, ALL, BASE, BATCH, CONSTRAINT, CONTROL, EE, EMISSION, FUNCTIONS, GRAVITY, JOINT_ORDER,
    OPTIONS, SCALAR, Symbol, TASK,
};

/// The attribute as written.
#[derive(Default)]
pub struct Attr {
    /// The URDF path literal; `None` when absent or not a string (reported).
    pub urdf: Option<LitStr>,
    /// The options, in the order written (duplicates included).
    pub options: Vec<Opt>,
}

/// One option as written.
pub struct Opt {
    /// The keyword as written (its span is the option's).
    pub key: Ident,
    /// Which option it is.
    pub symbol: Symbol,
    /// Its value; `None` when the value did not parse (reported).
    pub value: Option<Value>,
}

/// The value of an option.
pub enum Value {
    /// `ee = "link"`.
    Ee(LitStr),
    /// `gravity = [x, y, z]`, any count (checked later).
    Gravity(List<Number>),
    /// `functions = [fk, dynamics, …]`, names unchecked.
    Functions(List<Ident>),
    /// `scalar = f32`, the name unchecked.
    Scalar(Ident),
    /// `batch = 4`, the count unchecked.
    Batch(LitInt),
    /// `base = floating`, the name unchecked.
    Base(Ident),
    /// `emission = looped`, the name unchecked.
    Emission(Ident),
    /// `joint_order = pinocchio` or `joint_order = ["a", "b"]`, unchecked.
    JointOrder(JointOrder),
    /// `task = pose`, the name unchecked.
    Task(Ident),
    /// `constraint(name = expr)`, the expression unresolved.
    Constraint(Declared),
    /// `control = [clik, …]` or `control = all`, names unchecked.
    Control(Laws),
}

/// One `constraint(name = expr)` as written.
pub struct Declared {
    /// The whole option, keyword and parentheses, for spans.
    pub tokens: TokenStream,
    /// The constraint's name.
    pub name: Ident,
    /// Its expression, in the constraint language.
    pub expr: Expr,
}

/// The value of `joint_order`.
pub enum JointOrder {
    /// A word: `pinocchio`, `document` (checked later).
    Rule(Ident),
    /// `["a", "b", …]`: the DoF names.
    List(List<LitStr>),
}

/// The value of `control`.
pub enum Laws {
    /// `control = all`.
    All,
    /// `control = [clik, …]`.
    List(List<Ident>),
}

/// A bracketed list.
pub struct List<T> {
    /// The whole `[…]`.
    pub span: Span,
    /// The entries.
    pub items: Vec<T>,
}

/// A number literal, possibly negated.
pub struct Number {
    /// Its value.
    pub value: f64,
    /// `-` and the literal, for spans.
    pub tokens: TokenStream,
}

/// Parses the attribute's arguments. Never fails: defects go to `cx`.
pub fn parse(tokens: TokenStream, cx: &Ctxt) -> Attr {
    let parser = |input: ParseStream| Ok(parse_attr(input, cx));
    parser.parse2(tokens).unwrap_or_else(|e| {
        cx.syn_error(e);
        Attr::default()
    })
}

const PATH_FIRST: &str = "the first argument is the URDF path, a string literal: \
     `#[derive_robot(\"robot.urdf\", ee = \"tool0\")]` \
     (relative to the directory of this source file)";

fn parse_attr(input: ParseStream, cx: &Ctxt) -> Attr {
    let mut attr = Attr::default();
    let mut need_comma = true;
    if input.peek(LitStr) {
        attr.urdf = input.parse().ok();
    } else if input.is_empty() {
        cx.error(
            Span::call_site(),
            format!("missing arguments: {PATH_FIRST}"),
        );
    } else {
        cx.error(input.span(), PATH_FIRST);
        if input.peek(Ident::peek_any) {
            // It looks like an option: parse it as one.
            need_comma = false;
        } else {
            skip_to_comma(input);
        }
    }
    while !input.is_empty() {
        if need_comma {
            if input.peek(Token![,]) {
                let _ = input.parse::<Token![,]>();
            } else {
                cx.error(input.span(), "expected `,` before the next option");
                skip_to_comma(input);
                continue;
            }
            if input.is_empty() {
                break;
            }
        }
        need_comma = true;
        if let Some(opt) = parse_option(input, cx) {
            attr.options.push(opt);
        }
    }
    attr
}

/// One option; on a defect, reports it and skips to the next top-level comma.
fn parse_option(input: ParseStream, cx: &Ctxt) -> Option<Opt> {
    let key = match option_key(input) {
        Ok(key) => key,
        Err(e) => {
            cx.syn_error(e);
            skip_to_comma(input);
            return None;
        }
    };
    let Some(symbol) = Symbol::option(&key) else {
        cx.error(key.span(), unknown_option(&key));
        skip_to_comma(input);
        return None;
    };
    let value = match symbol {
        EE => option_value(input, &key, symbol, parse_ee).map(Value::Ee),
        GRAVITY => option_value(input, &key, symbol, parse_gravity).map(Value::Gravity),
        FUNCTIONS => option_value(input, &key, symbol, parse_functions).map(Value::Functions),
        SCALAR => option_value(input, &key, symbol, parse_word).map(Value::Scalar),
        BATCH => option_value(input, &key, symbol, parse_lanes).map(Value::Batch),
        BASE => option_value(input, &key, symbol, parse_word).map(Value::Base),
        EMISSION => option_value(input, &key, symbol, parse_word).map(Value::Emission),
        JOINT_ORDER => option_value(input, &key, symbol, parse_joint_order).map(Value::JointOrder),
        TASK => option_value(input, &key, symbol, parse_word).map(Value::Task),
        CONSTRAINT => parse_constraint(input, &key).map(Value::Constraint),
        CONTROL => option_value(input, &key, symbol, parse_control).map(Value::Control),
        _ => unreachable!("every entry of OPTIONS has a branch"),
    };
    let value = value.map_err(|e| {
        cx.syn_error(e);
        skip_to_comma(input);
    });
    Some(Opt {
        key,
        symbol,
        value: value.ok(),
    })
}

fn option_key(input: ParseStream) -> syn::Result<Ident> {
    if input.peek(Ident::peek_any) {
        return input.call(Ident::parse_any);
    }
    if input.peek(LitStr) {
        return Err(input.error(
            "the URDF path goes first, and only once: `#[derive_robot(\"robot.urdf\", ee = \"tool0\")]`",
        ));
    }
    Err(input.error(format!(
        "expected an option: {}",
        symbol::quoted(OPTIONS.iter().map(|s| s.0))
    )))
}

fn unknown_option(key: &Ident) -> String {
    let name = key.unraw().to_string();
    let accepted = symbol::quoted(OPTIONS.iter().map(|s| s.0));
    let close = kinodyn_model::model::closest(&name, OPTIONS.iter().map(|s| s.0));
    match close.first() {
        Some(best) => {
            format!("unknown option `{name}`; did you mean `{best}`? The options are {accepted}")
        }
        None => format!("unknown option `{name}`; the options are {accepted}"),
    }
}

/// An example of the option, for messages.
fn example(symbol: Symbol) -> &'static str {
    match symbol {
        EE => "`ee = \"tool0\"`",
        GRAVITY => "`gravity = [0, 0, -9.81]`",
        FUNCTIONS => "`functions = [fk, jacobian, dynamics]`",
        SCALAR => "`scalar = f32` or `scalar = f64`",
        BATCH => "`batch = 4`",
        BASE => "`base = floating`, `base = planar` or `base = fixed`",
        EMISSION => "`emission = looped`, `emission = unrolled` or `emission = auto`",
        JOINT_ORDER => "`joint_order = pinocchio` or `joint_order = [\"joint1\", \"joint2\"]`",
        TASK => "`task = pose` or `task = position`",
        CONSTRAINT => "`constraint(elbow_height = pos(\"link4\").z)`",
        CONTROL => "`control = [clik, task_priority]` or `control = all`",
        _ => "",
    }
}

/// `= value`, the value parsed by `value`.
fn option_value<T>(
    input: ParseStream,
    key: &Ident,
    symbol: Symbol,
    value: fn(ParseStream, Symbol) -> syn::Result<T>,
) -> syn::Result<T> {
    let missing = || {
        syn::Error::new(
            key.span(),
            format!("`{key}` needs a value: {}", example(symbol)),
        )
    };
    if input.is_empty() || input.peek(Token![,]) {
        return Err(missing());
    }
    if !input.peek(Token![=]) {
        return Err(input.error(format!("expected `=` after `{key}`: {}", example(symbol))));
    }
    let eq: Token![=] = input.parse()?;
    if input.is_empty() || input.peek(Token![,]) {
        return Err(syn::Error::new(
            eq.span,
            format!("`{key}` needs a value: {}", example(symbol)),
        ));
    }
    value(input, symbol)
}

fn parse_ee(input: ParseStream, symbol: Symbol) -> syn::Result<LitStr> {
    if input.peek(LitStr) {
        return input.parse();
    }
    if input.peek(Ident) {
        let ident: Ident = input.parse()?;
        return Err(syn::Error::new(
            ident.span(),
            format!("the end-effector link's name is a string literal: `ee = \"{ident}\"`"),
        ));
    }
    let value = take_to_comma(input);
    Err(syn::Error::new_spanned(
        value,
        format!(
            "expected a string literal, the end-effector link's name: {}",
            example(symbol)
        ),
    ))
}

fn parse_gravity(input: ParseStream, symbol: Symbol) -> syn::Result<List<Number>> {
    parse_list(input, symbol, |content| {
        let minus: Option<Token![-]> = content.parse()?;
        let lookahead = content.lookahead1();
        let (value, literal) = if lookahead.peek(LitFloat) {
            let lit: LitFloat = content.parse()?;
            (lit.base10_parse::<f64>()?, lit.into_token_stream())
        } else if lookahead.peek(LitInt) {
            let lit: LitInt = content.parse()?;
            (lit.base10_parse::<f64>()?, lit.into_token_stream())
        } else {
            let e = lookahead.error();
            return Err(syn::Error::new(
                e.span(),
                format!(
                    "{e}: gravity components are numbers in m/s², e.g. `gravity = [0, 0, -9.81]`"
                ),
            ));
        };
        Ok(Number {
            value: if minus.is_some() { -value } else { value },
            tokens: quote!(#minus #literal),
        })
    })
}

fn parse_functions(input: ParseStream, symbol: Symbol) -> syn::Result<List<Ident>> {
    parse_list(input, symbol, |content| {
        if content.peek(Ident::peek_any) {
            content.call(Ident::parse_any)
        } else {
            Err(content.error(format!(
                "expected a function name ({}) or a group (`kinematics`, `dynamics`)",
                symbol::function_names()
            )))
        }
    })
}

/// An integer literal (`batch = 4`).
fn parse_lanes(input: ParseStream, symbol: Symbol) -> syn::Result<LitInt> {
    if input.peek(LitInt) {
        return input.parse();
    }
    let value = take_to_comma(input);
    Err(syn::Error::new_spanned(
        value,
        format!("expected the number of lanes: {}", example(symbol)),
    ))
}

/// A one-word value (`task = pose`, `scalar = f32`, `base = floating`).
fn parse_word(input: ParseStream, symbol: Symbol) -> syn::Result<Ident> {
    let what = match symbol {
        SCALAR => "scalar type",
        BASE => "base",
        EMISSION => "emission",
        _ => "task",
    };
    if input.peek(Ident::peek_any) {
        return input.call(Ident::parse_any);
    }
    if input.peek(LitStr) {
        let lit: LitStr = input.parse()?;
        return Err(syn::Error::new(
            lit.span(),
            format!(
                "the {what} is a word, not a string literal: `{symbol} = {}`",
                lit.value()
            ),
        ));
    }
    let value = take_to_comma(input);
    Err(syn::Error::new_spanned(
        value,
        format!("expected the {what}: {}", example(symbol)),
    ))
}

/// A word (`pinocchio`, `document`) or a list of string literals.
fn parse_joint_order(input: ParseStream, symbol: Symbol) -> syn::Result<JointOrder> {
    if input.peek(Ident::peek_any) {
        return input.call(Ident::parse_any).map(JointOrder::Rule);
    }
    if input.peek(LitStr) {
        let lit: LitStr = input.parse()?;
        return Err(syn::Error::new(
            lit.span(),
            format!(
                "the joint names are a list in brackets, `joint_order = [\"{}\", …]` (or a rule: \
                 `joint_order = pinocchio`)",
                lit.value()
            ),
        ));
    }
    parse_list(input, symbol, |content| {
        if content.peek(LitStr) {
            content.parse()
        } else {
            Err(content.error(
                "expected a joint name, a string literal: `joint_order = [\"joint1\", \"joint2\"]`",
            ))
        }
    })
    .map(JointOrder::List)
}

fn parse_control(input: ParseStream, symbol: Symbol) -> syn::Result<Laws> {
    if input.peek(Ident::peek_any) {
        let ident = input.call(Ident::parse_any)?;
        if ident == ALL {
            return Ok(Laws::All);
        }
        return Err(syn::Error::new(
            ident.span(),
            format!(
                "the laws are a list in brackets, `control = [{ident}]`, or `control = all` for every law"
            ),
        ));
    }
    parse_list(input, symbol, |content| {
        if content.peek(Ident::peek_any) {
            content.call(Ident::parse_any)
        } else {
            Err(content.error(format!(
                "expected the name of a control law: {}",
                symbol::law_names()
            )))
        }
    })
    .map(Laws::List)
}

/// `( name = expr )`, after the keyword.
fn parse_constraint(input: ParseStream, key: &Ident) -> syn::Result<Declared> {
    let example = example(CONSTRAINT);
    if !input.peek(token::Paren) {
        if input.is_empty() || input.peek(Token![,]) {
            return Err(syn::Error::new(
                key.span(),
                format!("`constraint` needs a name and an expression in parentheses: {example}"),
            ));
        }
        return Err(input.error(format!(
            "expected `(` after `constraint`: {example} (one constraint per option; repeat it for more)"
        )));
    }
    let group: TokenTree = input.fork().parse()?;
    let content;
    let paren = parenthesized!(content in input);
    let result = constraint_body(&content, paren.span.join(), example);
    // A buffer dropped with tokens left makes syn fail the whole parse.
    while !content.is_empty() {
        let _ = content.parse::<TokenTree>();
    }
    let (name, expr) = result?;
    Ok(Declared {
        tokens: quote!(#key #group),
        name,
        expr,
    })
}

fn constraint_body(
    content: ParseStream,
    parens: Span,
    example: &str,
) -> syn::Result<(Ident, Expr)> {
    if content.is_empty() {
        return Err(syn::Error::new(
            parens,
            format!("the constraint is empty: give its name and expression, {example}"),
        ));
    }
    let name: Ident = if content.peek(Ident) {
        content.parse()?
    } else if content.peek(Ident::peek_any) {
        let word = content.call(Ident::parse_any)?;
        return Err(syn::Error::new(
            word.span(),
            format!("`{word}` is a Rust keyword; a constraint's name is an identifier: {example}"),
        ));
    } else if content.peek(LitStr) {
        let lit: LitStr = content.parse()?;
        return Err(syn::Error::new(
            lit.span(),
            format!(
                "a constraint's name is an identifier, not a string literal: `constraint({} = …)`",
                lit.value()
            ),
        ));
    } else {
        return Err(content.error(format!(
            "expected the constraint's name, an identifier: {example}"
        )));
    };
    if !content.peek(Token![=]) {
        return Err(content.error(format!(
            "expected `=` after the constraint's name: `constraint({name} = <expression>)`"
        )));
    }
    let eq: Token![=] = content.parse()?;
    if content.is_empty() || content.peek(Token![,]) {
        return Err(syn::Error::new(
            eq.span,
            format!("constraint `{name}` needs an expression: {example}"),
        ));
    }
    let expr: Expr = content
        .parse()
        .map_err(|e| syn::Error::new(e.span(), format!("constraint `{name}`: {e}")))?;
    if content.peek(Token![,]) {
        let _ = content.parse::<Token![,]>();
        if !content.is_empty() {
            return Err(content.error(
                "one constraint per `constraint(…)`: repeat the option for the next one, \
                 `constraint(a = …), constraint(b = …)`",
            ));
        }
    } else if !content.is_empty() {
        return Err(content.error(format!(
            "expected the end of constraint `{name}`'s expression"
        )));
    }
    Ok((name, expr))
}

/// `[item, item, …]`; on a defect, the rest of the brackets is skipped.
fn parse_list<T>(
    input: ParseStream,
    symbol: Symbol,
    item: impl Fn(ParseStream) -> syn::Result<T>,
) -> syn::Result<List<T>> {
    if !input.peek(token::Bracket) {
        let value = take_to_comma(input);
        return Err(syn::Error::new_spanned(
            value,
            format!("expected a list in brackets: {}", example(symbol)),
        ));
    }
    let content;
    let bracket = bracketed!(content in input);
    let mut items = Vec::new();
    let result = (|| {
        while !content.is_empty() {
            items.push(item(&content)?);
            if content.is_empty() {
                break;
            }
            if !content.peek(Token![,]) {
                return Err(content.error("expected `,` between the entries"));
            }
            content.parse::<Token![,]>()?;
        }
        Ok(())
    })();
    // A buffer dropped with tokens left makes syn fail the whole parse.
    while !content.is_empty() {
        let _ = content.parse::<TokenTree>();
    }
    result.map(|()| List {
        span: bracket.span.join(),
        items,
    })
}

/// Skips tokens up to (not including) the next top-level comma.
fn skip_to_comma(input: ParseStream) {
    let _ = take_to_comma(input);
}

/// The tokens up to (not including) the next top-level comma.
fn take_to_comma(input: ParseStream) -> TokenStream {
    let mut tokens = TokenStream::new();
    while !input.is_empty() && !input.peek(Token![,]) {
        match input.parse::<TokenTree>() {
            Ok(tt) => tokens.extend([tt]),
            Err(_) => break,
        }
    }
    tokens
}
