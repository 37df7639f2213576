//! Mistakes in `assembler!{ … }` are `compile_error!`s at the offending token.

// Protects the spanned compile errors of eight distinct mistakes (tests/ui/*.rs, *.stderr).
#[test]
fn mistakes_are_compile_errors_at_the_right_span() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
