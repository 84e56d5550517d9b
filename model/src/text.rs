//! Characters that must not reach a terminal, a comment or a source file
//! raw: the one rule every crate uses to show text taken from a URDF.
//!
//! Names, paths and values from a URDF are data. Shown in an error message,
//! a generated comment or a doc line, a newline could end the comment and
//! start code, a carriage return or an ANSI escape could rewrite what a
//! terminal shows, and a bidirectional override could make a reader see
//! something other than what the compiler reads (rustc refuses those in
//! source files). [`escape_hazards`] writes each such character as its Rust
//! escape (`\n`, `\u{202e}`), so the text stays readable and one line.
//!
//! ```
//! use kinodyn_model::text::escape_hazards;
//! assert_eq!(escape_hazards("arm"), "arm");
//! assert_eq!(escape_hazards("a\nb\u{202e}c"), "a\\nb\\u{202e}c");
//! ```

use std::borrow::Cow;

/// Whether `c` is shown escaped: control characters (C0, DEL, C1, which
/// include `\n`, `\r`, `\t`, ESC and NEL), the line and paragraph
/// separators U+2028/U+2029, and the bidirectional marks, embeddings,
/// overrides and isolates (U+061C, U+200E, U+200F, U+202A–U+202E,
/// U+2066–U+2069).
pub fn is_hazard(c: char) -> bool {
    c.is_control()
        || matches!(
            c,
            '\u{061c}'
                | '\u{200e}'
                | '\u{200f}'
                | '\u{2028}'
                | '\u{2029}'
                | '\u{202a}'..='\u{202e}'
                | '\u{2066}'..='\u{2069}'
        )
}

/// `text` with every [hazard](is_hazard) written as its Rust escape
/// (`\n`, `\r`, `\t`, `\u{1b}`, `\u{202e}`); other characters unchanged.
pub fn escape_hazards(text: &str) -> Cow<'_, str> {
    if !text.chars().any(is_hazard) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if is_hazard(c) {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hazards_are_escaped_and_the_rest_kept() {
        assert_eq!(escape_hazards("panda_link8"), "panda_link8");
        assert_eq!(
            escape_hazards("Gelenk ä 关节 \"x\" \\"),
            "Gelenk ä 关节 \"x\" \\"
        );
        assert_eq!(escape_hazards("a\r\nb\t"), "a\\r\\nb\\t");
        assert_eq!(escape_hazards("\u{1b}[31m"), "\\u{1b}[31m");
        assert_eq!(
            escape_hazards("\u{85}\u{2028}\u{2029}"),
            "\\u{85}\\u{2028}\\u{2029}"
        );
        for c in ('\u{202a}'..='\u{202e}').chain('\u{2066}'..='\u{2069}') {
            let shown = escape_hazards(&c.to_string()).into_owned();
            assert_eq!(shown, format!("\\u{{{:x}}}", c as u32));
        }
    }

    #[test]
    fn escaped_text_has_no_hazard_left() {
        let all: String = (0u32..0x3000).filter_map(char::from_u32).collect();
        assert!(!escape_hazards(&all).chars().any(is_hazard));
    }
}
