//! `viaduct modes [--bridge FILE] [--count N] [--json]`: the bridge's natural modes
//! each classed lateral / vertical / torsional / longitudinal by the shares of its
//! kinetic energy in x, y, z translation and x rotation.

use super::CmdResult;
use bridge_fmu::bridge::Bridge;
use std::fmt::Write;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct ModesArgs {
    /// Bridge description (JSON); default: the shipped Las Piedras model.
    #[arg(long)]
    pub bridge: Option<PathBuf>,
    /// Number of modes, lowest first.
    #[arg(long, default_value_t = 10)]
    pub count: usize,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: ModesArgs) -> CmdResult {
    if args.count == 0 {
        return Err("--count must be at least 1".into());
    }
    let bridge = match &args.bridge {
        Some(p) => Bridge::from_file(p)?,
        None => Bridge::las_piedras()?,
    };
    let modes = bridge.modes(args.count)?;
    if args.json {
        let list: Vec<_> = modes
            .iter()
            .enumerate()
            .map(|(i, m)| {
                serde_json::json!({
                    "index": i + 1,
                    "frequency_hz": m.frequency_hz(),
                    "period_s": 1.0 / m.frequency_hz(),
                    "kind": m.kind.as_str(),
                    "mass_share": {"x": m.share.x, "y": m.share.y, "z": m.share.z, "rx": m.share.rx},
                })
            })
            .collect();
        let out = serde_json::json!({
            "bridge": bridge.config.name,
            "dofs": bridge.model.n_dof(),
            "modes": list,
        });
        super::emit(&(serde_json::to_string_pretty(&out)? + "\n"))?;
    } else {
        let mut text = String::new();
        writeln!(
            text,
            "{} ({} DOFs)",
            bridge.config.name,
            bridge.model.n_dof()
        )?;
        writeln!(
            text,
            "{:>5} {:>12} {:>10}  {:<12} {:>6} {:>6} {:>6} {:>6}",
            "mode", "f [Hz]", "T [s]", "kind", "x", "y", "z", "rx"
        )?;
        for (i, m) in modes.iter().enumerate() {
            writeln!(
                text,
                "{:>5} {:>12.4} {:>10.3}  {:<12} {:>6.3} {:>6.3} {:>6.3} {:>6.3}",
                i + 1,
                m.frequency_hz(),
                1.0 / m.frequency_hz(),
                m.kind.as_str(),
                m.share.x,
                m.share.y,
                m.share.z,
                m.share.rx
            )?;
        }
        super::emit(&text)?;
    }
    Ok(())
}
