//! The command line: parses arguments, calls the library, prints. Each subcommand's work
//! lives in the library; this file only dispatches and turns errors into exit codes.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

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
enum Command {}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {}
}
