//! Error collection: every defect of one attribute is reported in one
//! compile (as serde_derive's `internals/ctxt.rs`).

use std::cell::RefCell;
use std::fmt::Display;

use proc_macro2::Span;
use quote::ToTokens;

/// Collects the errors found while parsing, checking and expanding.
#[derive(Default)]
pub struct Ctxt {
    errors: RefCell<Vec<syn::Error>>,
}

impl Ctxt {
    /// An empty collection.
    pub fn new() -> Ctxt {
        Ctxt::default()
    }

    /// An error at `span`.
    pub fn error(&self, span: Span, message: impl Display) {
        self.errors
            .borrow_mut()
            .push(syn::Error::new(span, message));
    }

    /// An error spanning all of `tokens`.
    pub fn error_spanned_by(&self, tokens: impl ToTokens, message: impl Display) {
        self.errors
            .borrow_mut()
            .push(syn::Error::new_spanned(tokens, message));
    }

    /// An error syn produced.
    pub fn syn_error(&self, error: syn::Error) {
        self.errors.borrow_mut().push(error);
    }

    /// True when nothing was reported.
    pub fn is_ok(&self) -> bool {
        self.errors.borrow().is_empty()
    }

    /// All the errors as one (its `into_compile_error` emits one
    /// `compile_error!` per message), in source order when the compiler
    /// tells positions, or `Ok` when there were none.
    pub fn check(self) -> Result<(), syn::Error> {
        let mut errors = self.errors.into_inner();
        if proc_macro::is_available() {
            // Stable sort: errors at one position keep the order they were found in.
            errors.sort_by_key(|e| {
                let span = e.span().unwrap();
                (span.line(), span.column())
            });
        }
        let mut errors = errors.into_iter();
        let Some(mut combined) = errors.next() else {
            return Ok(());
        };
        for e in errors {
            combined.combine(e);
        }
        Err(combined)
    }
}
