gallop_macros::assembler! { kernel k = [sym1; w1, anti2]; }
fn main() {}
