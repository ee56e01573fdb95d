//! Writes the SVG figures of the numerical cross-check into a directory
//! (default `target/crosscheck`): `cargo run --release --example crosscheck_figures [DIR]`.

use kirchhoff_audit::report::plots::numerical_figures;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/crosscheck".to_owned());
    std::fs::create_dir_all(&dir)?;
    for (name, svg) in numerical_figures()? {
        let path = format!("{dir}/{name}");
        std::fs::write(&path, svg)?;
        println!("wrote {path}");
    }
    Ok(())
}
