//! One module per `viaduct` subcommand; each owns its clap `Args` and a `run` function.

/// Result of a subcommand: any error is printed by `main` and exits with status 1.
pub type CmdResult = Result<(), Box<dyn std::error::Error + Send + Sync>>;

/// Write a command's text report to standard output. A reader that closed the pipe early
/// (`viaduct geometry | head`) has what it wanted: that ends the output quietly. (The process keeps
/// ignoring SIGPIPE, as Rust sets it up, because the master drives isolated FMU hosts over pipes and
/// must report a dead host, not die of it.)
pub fn emit(text: &str) -> CmdResult {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => Ok(r?),
    }
}

pub mod compare;
pub mod contact;
pub mod export_ssp;
pub mod geometry;
pub mod host;
pub mod modes;
pub mod pack;
pub mod paper;
pub mod run;
pub mod stability;
pub mod sweep;
