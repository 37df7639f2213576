gallop_macros::assembler! { kernel k = [sym1, anti1, sym1; w1]; }
fn main() {}
