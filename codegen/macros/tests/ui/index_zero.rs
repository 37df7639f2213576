gallop_macros::assembler! { kernel k = [sym0; w1]; }
fn main() {}
