gallop_macros::assembler! { kernel k = [foo1; w1]; }
fn main() {}
