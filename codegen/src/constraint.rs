//! Declared constraint functions `x_c = f_c(q)`: a small language written in
//! Rust expression syntax, parsed with syn, checked against the model, and
//! built on the graph, where `J_c = ∂f_c/∂q` and `J̇_c q̇` are derived
//! symbolically.
//!
//! | form | meaning |
//! |---|---|
//! | `1.5`, `-2` | numbers |
//! | `q[3]`, `joint("panda_joint4")` | a joint value (by DoF index or joint name) |
//! | `pos("panda_link4").z` | a coordinate (`.x`, `.y`, `.z`) of a link origin, root frame |
//! | `rot("panda_hand")[2][2]` | an entry of a link's rotation (root ← link) |
//! | `distance("panda_link4", [0.5, 0.0, 0.3])` | distance of a link origin to a point |
//! | `joint_limits()` | Liégeois' distance from the joint-range middles: `(1/2n) Σ ((qᵢ − q̄ᵢ)/(q_Mᵢ − q_mᵢ))²` over joints with limits |
//! | `manipulability()` | `√det(J_p J_pᵀ)` of the end effector's position Jacobian |
//! | `+ - * /`, unary `-`, `( )` | arithmetic |
//! | `x.powi(2)`, `powi(x, 2)`, `x.sqrt()`, `sqrt(x)`, `x.sin()`, `x.cos()` | functions |
//!
//! ```
//! # let urdf = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/panda.urdf")).unwrap();
//! # let model = kinodyn_model::Model::from_urdf_str(&urdf, "panda.urdf").unwrap();
//! use kinodyn_codegen::constraint::Constraint;
//! let c = Constraint::parse_str("elbow_height", r#"pos("panda_link4").z"#, &model).unwrap();
//! assert_eq!(c.name, "elbow_height");
//! let err = Constraint::parse_str("bad", r#"pos("panda_link44").z"#, &model).unwrap_err();
//! assert!(err.message.contains("did you mean"));
//! ```

use proc_macro2::Span;
use syn::spanned::Spanned;
use syn::{BinOp, Expr, Lit, Member, UnOp};

use kinodyn_model::{ErrorKind, Model};

/// One declared constraint function.
#[derive(Clone, Debug)]
pub struct Constraint {
    /// Its name (an identifier).
    pub name: String,
    /// The expression, resolved against the model.
    pub expr: CExpr,
    /// The expression as written, for docs.
    pub text: String,
    /// Where it was written.
    pub span: Span,
}

impl PartialEq for Constraint {
    /// Equal when name, resolved expression and text are (spans are ignored).
    fn eq(&self, other: &Constraint) -> bool {
        self.name == other.name && self.expr == other.expr && self.text == other.text
    }
}

/// A resolved constraint expression.
#[derive(Clone, Debug, PartialEq)]
pub enum CExpr {
    /// A number.
    Num(f64),
    /// `q[dof]`.
    Joint(usize),
    /// Coordinate `axis` of the origin of frame `frame`, root frame.
    Position(usize, usize),
    /// Entry `(row, col)` of the rotation of frame `frame`.
    Rotation(usize, usize, usize),
    /// Distance of the origin of `frame` to a point.
    Distance(usize, [f64; 3]),
    /// Liégeois' joint-limit criterion.
    JointLimits,
    /// `√det(J_p J_pᵀ)` of the end effector.
    Manipulability,
    /// `−x`.
    Neg(Box<CExpr>),
    /// A binary operation: `'+'`, `'-'`, `'*'`, `'/'`.
    Binary(char, Box<CExpr>, Box<CExpr>),
    /// `xⁿ`.
    Powi(Box<CExpr>, i32),
    /// `√x`.
    Sqrt(Box<CExpr>),
    /// `sin x`.
    Sin(Box<CExpr>),
    /// `cos x`.
    Cos(Box<CExpr>),
}

impl CExpr {
    /// The expression in the constraint language, the same whichever route
    /// and spelling it came from (the docs of generated code show it): links
    /// and joints by name (`q[3]` as `joint("…")`), names as Rust string
    /// literals (quotes, backslashes and control characters escaped, so the
    /// text stays one line), numbers in shortest round-trip form,
    /// parentheses only where precedence needs them.
    pub fn to_source(&self, model: &Model) -> String {
        self.shown(model).0
    }

    /// The text and its precedence: 1 sums, 2 products, 3 negations, 4
    /// postfix (methods, fields, indices), 5 atoms.
    fn shown(&self, model: &Model) -> (String, u8) {
        let frame = |f: usize| format!("{:?}", model.frames[f].name);
        // At least `min` binds tighter than what it is an operand of.
        let operand = |e: &CExpr, min: u8| {
            let (text, prec) = e.shown(model);
            if prec >= min {
                text
            } else {
                format!("({text})")
            }
        };
        let method = |e: &CExpr, call: &str| (format!("{}.{call}", operand(e, 4)), 4);
        match self {
            CExpr::Num(x) if x.is_sign_negative() => (format!("{x:?}"), 3),
            CExpr::Num(x) => (format!("{x:?}"), 5),
            CExpr::Joint(i) => (
                format!(
                    "joint({:?})",
                    model.dof_names().get(*i).copied().unwrap_or("?")
                ),
                5,
            ),
            CExpr::Position(f, axis) => {
                (format!("pos({}).{}", frame(*f), ["x", "y", "z"][*axis]), 4)
            }
            CExpr::Rotation(f, r, c) => (format!("rot({})[{r}][{c}]", frame(*f)), 4),
            CExpr::Distance(f, [x, y, z]) => {
                (format!("distance({}, [{x:?}, {y:?}, {z:?}])", frame(*f)), 5)
            }
            CExpr::JointLimits => ("joint_limits()".into(), 5),
            CExpr::Manipulability => ("manipulability()".into(), 5),
            CExpr::Neg(e) => {
                let inner = operand(e, 3);
                if inner.starts_with('-') {
                    (format!("-({inner})"), 3)
                } else {
                    (format!("-{inner}"), 3)
                }
            }
            CExpr::Binary(op, a, b) => {
                let prec = if matches!(op, '+' | '-') { 1 } else { 2 };
                // Left-associative: the right operand of `a - (b - c)` keeps
                // its parentheses (and so does that of `+`, as written).
                (
                    format!("{} {op} {}", operand(a, prec), operand(b, prec + 1)),
                    prec,
                )
            }
            CExpr::Powi(e, k) => method(e, &format!("powi({k})")),
            CExpr::Sqrt(e) => method(e, "sqrt()"),
            CExpr::Sin(e) => method(e, "sin()"),
            CExpr::Cos(e) => method(e, "cos()"),
        }
    }
}

/// A constraint that does not parse or names something the model lacks.
#[derive(Clone, Debug)]
pub struct ConstraintError {
    /// The offending part of the expression.
    pub span: Span,
    /// What is wrong, in a sentence a user can act on.
    pub message: String,
}

impl std::fmt::Display for ConstraintError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for ConstraintError {}

fn error<T>(span: Span, message: impl Into<String>) -> Result<T, ConstraintError> {
    Err(ConstraintError {
        span,
        message: message.into(),
    })
}

const FORMS: &str = "expected a number, q[i], joint(\"name\"), pos(\"link\").x/.y/.z, rot(\"link\")[i][j], distance(\"link\", [x, y, z]), joint_limits(), manipulability(), + - * /, powi, sqrt, sin or cos";

impl Constraint {
    /// Parses and resolves `expr` against `model`.
    pub fn parse(name: &str, expr: &Expr, model: &Model) -> Result<Constraint, ConstraintError> {
        Ok(Constraint {
            name: name.to_string(),
            expr: resolve(expr, model)?,
            text: quote::ToTokens::to_token_stream(expr).to_string(),
            span: expr.span(),
        })
    }

    /// Parses `text` (Rust expression syntax) and resolves it against `model`.
    pub fn parse_str(name: &str, text: &str, model: &Model) -> Result<Constraint, ConstraintError> {
        let expr: Expr = syn::parse_str(text).map_err(|e| ConstraintError {
            span: Span::call_site(),
            message: format!("constraint `{name}`: {e}"),
        })?;
        let mut c = Constraint::parse(name, &expr, model).map_err(|e| ConstraintError {
            message: format!("constraint `{name}`: {}", e.message),
            ..e
        })?;
        c.text = text.to_string();
        Ok(c)
    }
}

fn string_arg(e: &Expr) -> Result<String, ConstraintError> {
    match e {
        Expr::Lit(l) => match &l.lit {
            Lit::Str(s) => Ok(s.value()),
            _ => error(e.span(), "expected a string literal naming a link or joint"),
        },
        _ => error(e.span(), "expected a string literal naming a link or joint"),
    }
}

fn number(e: &Expr) -> Option<f64> {
    match e {
        Expr::Lit(l) => match &l.lit {
            Lit::Float(f) => f.base10_parse().ok(),
            Lit::Int(i) => i.base10_parse::<i64>().ok().map(|x| x as f64),
            _ => None,
        },
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => number(&u.expr).map(|x| -x),
        Expr::Paren(p) => number(&p.expr),
        Expr::Group(g) => number(&g.expr),
        _ => None,
    }
}

fn integer(e: &Expr) -> Option<i64> {
    match e {
        Expr::Lit(l) => match &l.lit {
            Lit::Int(i) => i.base10_parse().ok(),
            _ => None,
        },
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => integer(&u.expr).map(|x| -x),
        _ => None,
    }
}

fn frame(e: &Expr, model: &Model) -> Result<usize, ConstraintError> {
    let name = string_arg(e)?;
    model.frame_index(&name).map_err(|err| ConstraintError {
        span: e.span(),
        message: match err.kind {
            ErrorKind::UnknownFrame { .. } => err.kind.to_string(),
            _ => err.to_string(),
        },
    })
}

fn call_name(func: &Expr) -> Option<String> {
    match func {
        Expr::Path(p) if p.path.segments.len() == 1 => Some(p.path.segments[0].ident.to_string()),
        _ => None,
    }
}

fn args_of(call: &syn::ExprCall) -> Vec<&Expr> {
    call.args.iter().collect()
}

fn resolve(e: &Expr, model: &Model) -> Result<CExpr, ConstraintError> {
    if let Some(x) = number(e) {
        return if x.is_finite() {
            Ok(CExpr::Num(x))
        } else {
            error(e.span(), "the number is not finite")
        };
    }
    let boxed = |e: &Expr| resolve(e, model).map(Box::new);
    match e {
        Expr::Paren(p) => resolve(&p.expr, model),
        Expr::Group(g) => resolve(&g.expr, model),
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => Ok(CExpr::Neg(boxed(&u.expr)?)),
        Expr::Binary(b) => {
            let op = match b.op {
                BinOp::Add(_) => '+',
                BinOp::Sub(_) => '-',
                BinOp::Mul(_) => '*',
                BinOp::Div(_) => '/',
                _ => return error(b.op.span(), "only + - * / are allowed in constraints"),
            };
            Ok(CExpr::Binary(op, boxed(&b.left)?, boxed(&b.right)?))
        }
        Expr::Field(f) => {
            let axis = match &f.member {
                Member::Named(id) => match id.to_string().as_str() {
                    "x" => 0,
                    "y" => 1,
                    "z" => 2,
                    _ => return error(f.member.span(), "expected `.x`, `.y` or `.z`"),
                },
                Member::Unnamed(_) => return error(f.member.span(), "expected `.x`, `.y` or `.z`"),
            };
            match &*f.base {
                Expr::Call(c)
                    if call_name(&c.func).as_deref() == Some("pos") && c.args.len() == 1 =>
                {
                    Ok(CExpr::Position(frame(&c.args[0], model)?, axis))
                }
                _ => error(
                    f.base.span(),
                    "a coordinate `.x`/`.y`/`.z` applies to pos(\"link\")",
                ),
            }
        }
        Expr::Index(outer) => {
            let Expr::Index(inner) = &*outer.expr else {
                return index_joint(outer, model);
            };
            let Expr::Call(c) = &*inner.expr else {
                return error(inner.expr.span(), "two indices apply to rot(\"link\")");
            };
            if call_name(&c.func).as_deref() != Some("rot") || c.args.len() != 1 {
                return error(c.span(), "two indices apply to rot(\"link\")");
            }
            let row = small_index(&inner.index, 3)?;
            let col = small_index(&outer.index, 3)?;
            Ok(CExpr::Rotation(frame(&c.args[0], model)?, row, col))
        }
        Expr::Call(c) => {
            let Some(name) = call_name(&c.func) else {
                return error(c.func.span(), FORMS);
            };
            let args = args_of(c);
            match (name.as_str(), args.as_slice()) {
                ("joint", [a]) => {
                    let joint = string_arg(a)?;
                    model
                        .dof_index(&joint)
                        .map(CExpr::Joint)
                        .map_err(|err| ConstraintError {
                            span: a.span(),
                            message: err.kind.to_string(),
                        })
                }
                ("distance", [link, point]) => {
                    let f = frame(link, model)?;
                    let Expr::Array(arr) = point else {
                        return error(point.span(), "expected a point `[x, y, z]`");
                    };
                    let coords: Option<Vec<f64>> = arr.elems.iter().map(number).collect();
                    match coords.as_deref() {
                        Some([x, y, z]) if [x, y, z].iter().all(|v| v.is_finite()) => {
                            Ok(CExpr::Distance(f, [*x, *y, *z]))
                        }
                        _ => error(
                            point.span(),
                            "expected a point of three numbers `[x, y, z]`",
                        ),
                    }
                }
                ("joint_limits", []) => Ok(CExpr::JointLimits),
                ("manipulability", []) => Ok(CExpr::Manipulability),
                ("powi", [x, n]) => powi(x, n, model),
                ("sqrt", [x]) => Ok(CExpr::Sqrt(boxed(x)?)),
                ("sin", [x]) => Ok(CExpr::Sin(boxed(x)?)),
                ("cos", [x]) => Ok(CExpr::Cos(boxed(x)?)),
                ("pos", _) => error(
                    c.span(),
                    "pos(\"link\") needs a coordinate: `.x`, `.y` or `.z`",
                ),
                ("rot", _) => error(c.span(), "rot(\"link\") needs two indices: `[row][col]`"),
                (
                    "joint" | "distance" | "joint_limits" | "manipulability" | "powi" | "sqrt"
                    | "sin" | "cos",
                    _,
                ) => error(c.span(), format!("wrong number of arguments to `{name}`")),
                _ => error(c.func.span(), format!("unknown function `{name}`; {FORMS}")),
            }
        }
        Expr::MethodCall(m) => {
            let args: Vec<&Expr> = m.args.iter().collect();
            match (m.method.to_string().as_str(), args.as_slice()) {
                ("powi", [n]) => powi(&m.receiver, n, model),
                ("sqrt", []) => Ok(CExpr::Sqrt(boxed(&m.receiver)?)),
                ("sin", []) => Ok(CExpr::Sin(boxed(&m.receiver)?)),
                ("cos", []) => Ok(CExpr::Cos(boxed(&m.receiver)?)),
                (other, _) => error(
                    m.method.span(),
                    format!("unknown method `{other}`; allowed: .powi(n), .sqrt(), .sin(), .cos()"),
                ),
            }
        }
        _ => error(e.span(), FORMS),
    }
}

fn index_joint(ix: &syn::ExprIndex, model: &Model) -> Result<CExpr, ConstraintError> {
    match &*ix.expr {
        Expr::Path(p) if p.path.is_ident("q") => {
            // q as the functions take it: the base's coordinates first.
            let i = small_index(&ix.index, model.nq())?;
            Ok(CExpr::Joint(i))
        }
        _ => error(
            ix.span(),
            "an index applies to q[i] (or two to rot(\"link\")[i][j])",
        ),
    }
}

fn small_index(e: &Expr, len: usize) -> Result<usize, ConstraintError> {
    match integer(e) {
        Some(i) if i >= 0 && (i as usize) < len => Ok(i as usize),
        Some(i) => error(e.span(), format!("index {i} is out of range 0..{len}")),
        None => error(e.span(), "expected an integer index"),
    }
}

fn powi(x: &Expr, n: &Expr, model: &Model) -> Result<CExpr, ConstraintError> {
    match integer(n) {
        Some(k) if (-64..=64).contains(&k) => {
            Ok(CExpr::Powi(Box::new(resolve(x, model)?), k as i32))
        }
        _ => error(
            n.span(),
            "powi takes an integer exponent between -64 and 64",
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two revolute joints, `shoulder` and `elbow`, links `base`, `upper`, `tip`.
    fn arm() -> Model {
        let inertial = r#"<inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>"#;
        let urdf = format!(
            r#"<robot name="arm"><link name="base"/><link name="upper">{inertial}</link><link name="tip">{inertial}</link>
            <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
            <joint name="elbow" type="revolute"><parent link="upper"/><child link="tip"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint></robot>"#
        );
        Model::from_urdf_str(&urdf, "arm.urdf").unwrap()
    }

    #[test]
    fn the_source_form_is_canonical() {
        let model = arm();
        let cases = [
            (r#"pos("tip").z"#, r#"pos("tip").z"#),
            ("q[1]", r#"joint("elbow")"#),
            (r#"joint ( "shoulder" )"#, r#"joint("shoulder")"#),
            (r#"rot("upper")[2][0]"#, r#"rot("upper")[2][0]"#),
            (
                r#"distance("tip", [0.5, 0, -1e-3])"#,
                r#"distance("tip", [0.5, 0.0, -0.001])"#,
            ),
            (
                "joint_limits() + 2 * manipulability()",
                "joint_limits() + 2.0 * manipulability()",
            ),
            (
                "(q[0] + q[1]) * 3",
                r#"(joint("shoulder") + joint("elbow")) * 3.0"#,
            ),
            (
                "q[0] + (q[1] + 3)",
                r#"joint("shoulder") + (joint("elbow") + 3.0)"#,
            ),
            (
                "q[0] - q[1] - 3",
                r#"joint("shoulder") - joint("elbow") - 3.0"#,
            ),
            (
                "q[0] / (q[1] * 3)",
                r#"joint("shoulder") / (joint("elbow") * 3.0)"#,
            ),
            ("-(q[0] + 1)", r#"-(joint("shoulder") + 1.0)"#),
            ("-(-2)", "2.0"),
            ("-(-q[0])", r#"-(-joint("shoulder"))"#),
            ("q[0] * -2", r#"joint("shoulder") * -2.0"#),
            ("(-q[0]).powi(2)", r#"(-joint("shoulder")).powi(2)"#),
            ("-q[0].powi(2)", r#"-joint("shoulder").powi(2)"#),
            (
                "powi(q[0] + 1, -3)",
                r#"(joint("shoulder") + 1.0).powi(-3)"#,
            ),
            (
                r#"sqrt(pos("tip").x.powi(2)).sin().cos()"#,
                r#"pos("tip").x.powi(2).sqrt().sin().cos()"#,
            ),
        ];
        for (written, shown) in cases {
            let c = Constraint::parse_str("c", written, &model).unwrap();
            assert_eq!(c.expr.to_source(&model), shown, "{written}");
            // The shown form means what was written.
            let again = Constraint::parse_str("c", shown, &model).unwrap();
            assert_eq!(again.expr, c.expr, "{shown}");
        }
    }

    /// A hostile link name stays one line, inside its string literal.
    #[test]
    fn names_are_escaped_literals() {
        let mut model = arm();
        for f in &mut model.frames {
            if f.name == "tip" {
                f.name = "t\"ip\n```\n<script>\u{202e}".into();
            }
        }
        let e = CExpr::Position(
            model.frame_index("t\"ip\n```\n<script>\u{202e}").unwrap(),
            0,
        );
        let shown = e.to_source(&model);
        assert_eq!(shown, r#"pos("t\"ip\n```\n<script>\u{202e}").x"#);
        assert!(!shown.contains('\n') && !shown.contains('\u{202e}'));
        let parsed = Constraint::parse_str("c", &shown, &model).unwrap();
        assert_eq!(parsed.expr, e);
    }
}
