//! The `gallop` command line (SPEC §10).

fn main() {
    println!("gallop");
}
