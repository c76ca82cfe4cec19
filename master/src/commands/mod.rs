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

/// Give each of `jobs` simulations that run at once (threads of this process, or its child
/// processes) its share of the cores for the vehicle FMU's car threads, unless the user set
/// `VIADUCT_VEHICLE_THREADS`. Those threads poll for work between steps
/// (`vehicle-fmu/src/vehicle/car_pool.rs`), so more of them than cores slow every run down.
/// Call it before the jobs start: the FMUs read the variable when they build their train.
pub fn share_cores(jobs: usize) {
    use vehicle_fmu::vehicle::THREADS_ENV;
    if jobs <= 1 || std::env::var_os(THREADS_ENV).is_some() {
        return;
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    std::env::set_var(THREADS_ENV, (cores / jobs).max(1).to_string());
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
