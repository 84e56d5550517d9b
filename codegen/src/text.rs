//! The one way text from outside enters generated code.
//!
//! A URDF is untrusted input, and so are the options naming things in it.
//! Names, paths, the URDF text and the end-effector link reach generated
//! Rust only through this module:
//!
//! * as a string literal ([`string_literal`]): every character that is not
//!   printable, and the quote and backslash, are escaped (`\n`, `\u{202e}`),
//!   so the literal's value is exactly the input and its source is one line
//!   of plain characters;
//! * in a comment or a doc line ([`comment`]): newlines, other control
//!   characters and bidirectional overrides are written as escapes (see
//!   [`kinodyn_model::text`]), so the text cannot end the comment, start
//!   code, or make a reader see other code than the compiler does;
//! * as an identifier ([`ident`]): checked, never formatted in raw.
//!
//! ```
//! use kinodyn_codegen::text::{comment, ident, string_literal};
//! assert_eq!(comment("arm\n pub fn evil() {}"), "arm\\n pub fn evil() {}");
//! assert_eq!(string_literal("a\"b\u{202e}").to_string(), "\"a\\\"b\\u{202e}\"");
//! assert!(ident("Ur5", "type name").is_ok());
//! assert!(ident("Ur5; fn x()", "type name").is_err());
//! ```

use proc_macro2::{Ident, Literal, Span};

use kinodyn_model::text::escape_hazards;

/// Text for a `//` comment or a doc line: one line, no hazard left.
pub fn comment(text: &str) -> String {
    escape_hazards(text).into_owned()
}

/// A Rust string literal whose value is `text`.
pub fn string_literal(text: &str) -> Literal {
    // proc-macro2 (and the compiler, inside a macro) escape with
    // `char::escape_debug`, which escapes every control, format and
    // separator character, the bidirectional overrides included; the test
    // below pins that.
    Literal::string(text)
}

/// A checked identifier: ASCII letters, digits and `_`, not starting with a
/// digit, not `_`, not a keyword (`what` names it in the error, e.g.
/// "type name").
pub fn ident(text: &str, what: &str) -> Result<Ident, String> {
    let mut chars = text.chars();
    let starts_well = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    if !starts_well || !chars.all(|c| c.is_ascii_alphanumeric() || c == '_') || text == "_" {
        return Err(format!(
            "`{}` is not a valid {what}: use ASCII letters, digits and `_`, not starting with a digit",
            comment(text)
        ));
    }
    if is_keyword(text) {
        return Err(format!("`{text}` is a Rust keyword, not a valid {what}"));
    }
    Ok(Ident::new(text, Span::call_site()))
}

/// Whether `s` is a Rust keyword (strict, reserved or weak), so it cannot
/// name the generated type.
pub fn is_keyword(s: &str) -> bool {
    const KEYWORDS: &[&str] = &[
        "Self", "abstract", "as", "async", "await", "become", "box", "break", "const", "continue",
        "crate", "do", "dyn", "else", "enum", "extern", "false", "final", "fn", "for", "gen", "if",
        "impl", "in", "let", "loop", "macro", "match", "mod", "move", "mut", "override", "priv",
        "pub", "ref", "return", "self", "static", "struct", "super", "trait", "true", "try",
        "type", "typeof", "union", "unsafe", "unsized", "use", "virtual", "where", "while",
        "yield",
    ];
    KEYWORDS.contains(&s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinodyn_model::text::is_hazard;

    /// Every character up to U+3000 and a few beyond, each between quotes,
    /// backslashes and a would-be comment end.
    fn hostile() -> String {
        let mut s: String = (0u32..0x3000).filter_map(char::from_u32).collect();
        s.push_str("\"\\*/ //\u{feff}\u{10ffff}\u{e0001}");
        s
    }

    #[test]
    fn literals_round_trip_and_show_no_hazard() {
        let text = hostile();
        let lit = string_literal(&text);
        let source = lit.to_string();
        assert!(!source.chars().any(is_hazard), "raw hazard in {source:?}");
        let parsed: syn::LitStr = syn::parse_str(&source).unwrap();
        assert_eq!(parsed.value(), text);
    }

    #[test]
    fn comments_are_one_line_without_hazard() {
        let shown = comment(&hostile());
        assert!(!shown.chars().any(is_hazard));
        assert!(!shown.contains('\n'));
        assert_eq!(
            comment("panda_link8 (base) \"x\""),
            "panda_link8 (base) \"x\""
        );
    }

    #[test]
    fn identifiers_are_checked() {
        assert_eq!(
            ident("Ur5Robot", "type name").unwrap().to_string(),
            "Ur5Robot"
        );
        assert!(ident("_x1", "type name").is_ok());
        for bad in [
            "",
            "_",
            "1a",
            "a-b",
            "a b",
            "r#fn",
            "fn",
            "Self",
            "Gelenk\u{e4}",
            "a\nb",
        ] {
            assert!(ident(bad, "type name").is_err(), "{bad:?}");
        }
        let e = ident("a\nfn x(){}", "type name").unwrap_err();
        assert!(!e.contains('\n'), "{e}");
    }
}
