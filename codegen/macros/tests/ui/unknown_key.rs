gallop_macros::assembler! { kernal k = [sym1; w1]; }
fn main() {}
