//! `plinth`: the command-line front end over `plinth-solver` and its case files.

fn main() {
    println!("plinth {}", env!("CARGO_PKG_VERSION"));
}
