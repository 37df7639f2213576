gallop_macros::assembler! { kernel k = [sym1, w1]; }
fn main() {}
