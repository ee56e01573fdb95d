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

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Eval { what } => {
            let stdin = std::io::stdin().lock();
            let stdout = std::io::stdout().lock();
            match what {
                EvalWhat::Jacobi => elliptic::cli::eval_jacobi(stdin, stdout).map(|_| ()),
                EvalWhat::Complete => elliptic::cli::eval_complete(stdin, stdout).map(|_| ()),
            }
        }
        Command::EllipticReport { json, out } => {
            elliptic::report::run(json, &out, std::io::stdout().lock()).map(|_| ())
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
