//! `sixdof`: the command-line program. It parses arguments, calls the library and
//! formats what comes back: tables for people, `--json` for programs, CSV for time
//! histories, `--plot` for pictures. Errors go to stderr with a non-zero exit code.

mod args;
mod commands;
mod html;
mod modes_report;
mod output;
mod plot;
mod report;
mod scenario;

use std::io::Write;

use clap::{Parser, Subcommand};

/// Six-degree-of-freedom flight dynamics: simulate, trim and analyse an aircraft.
///
/// Quantities take a unit suffix (3000m, 10000ft, 120m/s, 250kt, 5deg, 0.1rad, 3deg/s);
/// a bare number is SI, except angles and angular rates, which are degrees and deg/s.
#[derive(Parser, Debug)]
#[command(name = "sixdof", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// List the built-in aircraft, or show one's parameters.
    #[command(subcommand)]
    Aircraft(commands::aircraft::AircraftCommand),
    /// Simulate the nonlinear equations of motion and write a time history.
    Simulate(commands::simulate::SimulateArgs),
    /// Trim the aircraft for a steady flight condition.
    Trim(commands::trim::TrimArgs),
    /// Linearize at a trim point: derivative ledger, small-disturbance and full models.
    Linearize(commands::linearize::LinearizeArgs),
    /// The modes of every model: frequency, damping, time to half, shapes.
    Modes(commands::modes::ModesArgs),
    /// The full report at a trim point: trim, derivatives, models, modes,
    /// approximations and handling qualities.
    Analyze(commands::analyze::AnalyzeArgs),
    /// A linear response beside the nonlinear simulation of the same input.
    Response(commands::response::ResponseArgs),
    /// The transfer functions of a small-disturbance model.
    Tf(commands::tf::TfArgs),
    /// Trim and analyse every point of a grid over the flight envelope, in parallel.
    Sweep(commands::sweep::SweepArgs),
    /// A Monte Carlo study: mass, CG, inertias, coefficients and the start dispersed; each
    /// run trimmed, analysed and, with --simulate, flown.
    Montecarlo(commands::montecarlo::MontecarloArgs),
}

/// Writes to stdout; a closed pipe (`sixdof ... | head`) ends the output quietly.
pub fn emit(text: &str) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}

/// Writes a JSON document to stdout.
pub fn emit_json(value: &serde_json::Value) -> anyhow::Result<()> {
    emit(&(serde_json::to_string_pretty(value)? + "\n"))
}

fn main() -> std::process::ExitCode {
    let argv = match scenario::expand(std::env::args_os().collect()) {
        Ok(argv) => argv,
        Err(error) => {
            eprintln!("error: {}", error_text(&error));
            return std::process::ExitCode::FAILURE;
        }
    };
    let cli = Cli::parse_from(argv);
    let result = match cli.command {
        Command::Aircraft(c) => commands::aircraft::run(c),
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Trim(a) => commands::trim::run(a),
        Command::Linearize(a) => commands::linearize::run(a),
        Command::Modes(a) => commands::modes::run(a),
        Command::Analyze(a) => commands::analyze::run(a),
        Command::Response(a) => commands::response::run(a),
        Command::Tf(a) => commands::tf::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Montecarlo(a) => commands::montecarlo::run(a),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {}", error_text(&error));
            std::process::ExitCode::FAILURE
        }
    }
}

/// An error and its causes, outermost first, joined by `: `; a cause whose words an
/// outer message already carries (an OS error quoted by a library's message) is said
/// once.
fn error_text(error: &anyhow::Error) -> String {
    let mut parts: Vec<String> = Vec::new();
    for cause in error.chain() {
        let text = cause.to_string();
        if !parts.iter().any(|p| p.contains(&text)) {
            parts.push(text);
        }
    }
    parts.join(": ")
}
