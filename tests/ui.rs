//! Compile-error and pass tests of `#[kinodyn::derive_robot]` (trybuild).
//!
//! `ui/<error>.rs` + `.stderr`: one diagnostic (or family) per file, the
//! bad-robot corpus through the macro in `ui/corpus/`, and `ui/pass/`:
//! programs that must compile and run. After a deliberate message change:
//! `TRYBUILD=overwrite cargo test -p kinodyn-tests --test ui`, then read
//! the `.stderr` diffs.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/*.rs");
    t.compile_fail("ui/corpus/*.rs");
    t.pass("ui/pass/*.rs");
}
