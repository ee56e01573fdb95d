//! The command line: parses arguments, calls the library, prints. Each subcommand's work
//! lives in the library; this file only dispatches and turns errors into exit codes.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

use kirchhoff_audit::elliptic;

#[derive(Parser)]
#[command(
    name = "kirchhoff-audit",
    version,
    about = "Audit of a derivation in Kirchhoff rod theory"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Audit the seed paper (embedded) or another ledger: writes REPORT.md, prints a summary.
    Report {
        /// Print the report as JSON on standard output instead of the summary.
        #[arg(long)]
        json: bool,
        /// Audit the ledger in this directory (its `ledger.txt`) instead of the seed paper's.
        #[arg(long, value_name = "DIR")]
        ledger: Option<std::path::PathBuf>,
        /// Where to write the Markdown report (default: the ledger's directory, or
        /// derivations/dandoloff-grahovski/ for the embedded seed ledger when it exists).
        #[arg(long, value_name = "FILE")]
        out: Option<std::path::PathBuf>,
    },
    /// Batch evaluation of elliptic functions: CSV on stdin, CSV on stdout.
    Eval {
        #[command(subcommand)]
        what: EvalWhat,
    },
    /// Measures error and speed of the elliptic routines; writes ELLIPTIC.md and ELLIPTIC.svg.
    EllipticReport {
        /// Print the figures as JSON on stdout instead of writing the files.
        #[arg(long)]
        json: bool,
        /// Directory for ELLIPTIC.md and ELLIPTIC.svg.
        #[arg(long, default_value = ".")]
        out: std::path::PathBuf,
    },
}

#[derive(Subcommand)]
enum EvalWhat {
    /// Reads `u,m` or `u,m1` rows, writes `sn,cn,dn,am` (17 significant digits).
    Jacobi,
    /// Reads `m` or `m1` rows, writes `K,E` (17 significant digits).
    Complete,
}

fn report(
    json: bool,
    ledger: Option<std::path::PathBuf>,
    out: Option<std::path::PathBuf>,
) -> Result<(), String> {
    use kirchhoff_audit::report;
    let (text, default_out) = match &ledger {
        Some(dir) => {
            let path = dir.join("ledger.txt");
            let text = std::fs::read_to_string(&path)
                .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            (text, dir.join("REPORT.md"))
        }
        None => {
            let seed_dir = std::path::Path::new(report::SEED_REPORT_PATH)
                .parent()
                .map(|p| p.to_path_buf())
                .unwrap_or_default();
            let out = if seed_dir.is_dir() {
                std::path::PathBuf::from(report::SEED_REPORT_PATH)
            } else {
                std::path::PathBuf::from("REPORT.md")
            };
            (report::SEED_LEDGER.to_string(), out)
        }
    };
    let parsed = kirchhoff_audit::audit::parse_ledger(&text).map_err(|e| e.to_string())?;
    let audit = kirchhoff_audit::audit::run(&parsed).map_err(|e| e.to_string())?;
    let out_path = out.unwrap_or(default_out);
    let md = report::markdown::render(&audit, &report::numerical_section(ledger.is_none()));
    std::fs::write(&out_path, md)
        .map_err(|e| format!("cannot write {}: {e}", out_path.display()))?;
    if json {
        let v = report::json::to_json(&audit, None);
        println!(
            "{}",
            serde_json::to_string_pretty(&v).map_err(|e| e.to_string())?
        );
    } else {
        print!("{}", report::summary(&audit));
        println!("Report written to {}", out_path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Report { json, ledger, out } => report(json, ledger, out),
        Command::Eval { what } => {
            let stdin = std::io::stdin().lock();
            let stdout = std::io::stdout().lock();
            match what {
                EvalWhat::Jacobi => elliptic::cli::eval_jacobi(stdin, stdout).map(|_| ()),
                EvalWhat::Complete => elliptic::cli::eval_complete(stdin, stdout).map(|_| ()),
            }
            .map_err(|e| e.to_string())
        }
        Command::EllipticReport { json, out } => {
            elliptic::report::run(json, &out, std::io::stdout().lock())
                .map(|_| ())
                .map_err(|e| e.to_string())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("kirchhoff-audit: {e} (no output written)");
            ExitCode::FAILURE
        }
    }
}
