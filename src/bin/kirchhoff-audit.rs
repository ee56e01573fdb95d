//! The command line: parses arguments, calls the library, prints.
fn main() {
    println!("kirchhoff-audit: the report is not built yet");
}
