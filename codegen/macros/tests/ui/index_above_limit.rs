gallop_macros::assembler! { kernel k = [sym1; w9]; }
fn main() {}
