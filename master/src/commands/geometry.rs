//! `viaduct geometry`: the wheel–rail contact geometry table against the lateral shift Δy (paper
//! §2.5.1), rigid or at the quasi-elastic contact points the vehicle runs on, the equivalent
//! conicity (EN 15302 harmonic) and where the tread ends (the flange-root jump), for the shipped
//! S1002/UIC60 1:40 or for profile files.

use super::CmdResult;
use std::fmt::Write;
use std::path::PathBuf;
use vehicle_fmu::contact::conicity::equivalent_conicity;
use vehicle_fmu::contact::flange_root::first_jump_left;
use vehicle_fmu::contact::geometry::GeometrySolver;
use vehicle_fmu::contact::profile::{Profile, ProfileKind};
use vehicle_fmu::contact::TrackLayout;

#[derive(clap::Args, Debug)]
#[command(
    after_help = "Axes: y to the left, z up; left = +y wheel; dy > 0 moves the wheelset to +y. \
Contact angles are signed: the normal on the wheel is (0, -sin g, cos g), so the left wheel has g > 0. \
Profile files: SIMPACK .prw (wheel) / .prr (rail), or two-column CSV (s h in metres: s toward the track \
centre, h = radius increase for a wheel, surface height for a rail, as laid)."
)]
pub struct GeometryArgs {
    /// Wheel profile file (.prw or CSV); default: the shipped S1002 (Manchester benchmark).
    #[arg(long)]
    pub wheel: Option<PathBuf>,
    /// Rail profile file (.prr or CSV, as laid, i.e. inclined); default: the shipped UIC60 1:40.
    #[arg(long)]
    pub rail: Option<PathBuf>,
    /// Track gauge (m), measured 14 mm below the rail tops.
    #[arg(long, default_value_t = 1.435)]
    pub gauge: f64,
    /// Flange-back spacing (m).
    #[arg(long, default_value_t = 1.360)]
    pub flange_back: f64,
    /// Nominal rolling radius r0 (m).
    #[arg(long, default_value_t = 0.46)]
    pub r0: f64,
    /// Half range of the table (m).
    #[arg(long, default_value_t = 0.010)]
    pub dy_max: f64,
    /// Step of the table (m).
    #[arg(long, default_value_t = 0.0005)]
    pub dy_step: f64,
    /// Amplitude for the equivalent conicity (m).
    #[arg(long, default_value_t = 0.003)]
    pub amplitude: f64,
    /// Virtual penetration factor ε (–) of the quasi-elastic contact points the vehicle runs on
    /// (train file `contact.virtual_penetration_factor`; Kik & Piotrowski's 0.55); 0 = the rigid
    /// single points of paper A10, on which EN 15302 defines the conicity.
    #[arg(long, default_value_t = 0.0)]
    pub virtual_penetration_factor: f64,
    /// Static wheel load Q0 (N) that sets the Hertz approach δ0 of the virtual penetration ε·δ0;
    /// default: half the paper train's static axle load, 152.1 kN.
    #[arg(long, default_value_t = 76.03e3)]
    pub wheel_load: f64,
    /// Print JSON instead of a text table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: GeometryArgs) -> CmdResult {
    let wheel = match &args.wheel {
        Some(p) => Profile::read_file(p, ProfileKind::Wheel)?,
        None => Profile::mbench_s1002(),
    };
    let rail = match &args.rail {
        Some(p) => Profile::read_file(p, ProfileKind::Rail)?,
        None => Profile::mbench_uic60(),
    };
    let layout = TrackLayout {
        gauge: args.gauge,
        flange_back: args.flange_back,
        ..TrackLayout::default()
    };
    // E* scales the Hertz stiffness, which sets δ0 of the virtual penetration: steel G 82 GPa,
    // ν 0.28.
    let solver = GeometrySolver::new(&wheel, &rail, &layout, args.r0, 82e9 / 0.72)?;
    if !(args.virtual_penetration_factor >= 0.0 && args.wheel_load > 0.0) {
        return Err(format!(
            "--virtual-penetration-factor {} must be >= 0 and --wheel-load {} N > 0",
            args.virtual_penetration_factor, args.wheel_load
        )
        .into());
    }
    let eps = solver.virtual_penetration(args.virtual_penetration_factor, args.wheel_load)?;
    // The conicity needs the table to cover the amplitude.
    let dy_max = args.dy_max.max(args.amplitude + args.dy_step);
    let fine = solver.table_quasi_elastic(dy_max, args.dy_step.min(1e-4), eps)?;
    let conicity = equivalent_conicity(&fine, args.amplitude)?;
    let table = solver.table_quasi_elastic(args.dy_max, args.dy_step, eps)?;
    // Where the tread ends: on the rigid points, whose jumps are the profiles' geometry.
    let jump = first_jump_left(&solver.table(args.dy_max, 2.0e-5)?);
    if args.json {
        let rows: Vec<_> = table
            .entries
            .iter()
            .map(|g| {
                let (l, r) = (&g.contact[0], &g.contact[1]);
                serde_json::json!({
                    "dy_m": g.dy, "r_left_m": l.radius, "r_right_m": r.radius,
                    "gamma_left_rad": l.gamma, "gamma_right_rad": r.gamma,
                    "dz_m": g.dz_hat, "droll_rad": g.droll_hat,
                    "y_contact_left_m": l.y_track, "y_contact_right_m": r.y_track,
                    "curv_a_left_per_m": l.curv_a, "curv_b_left_per_m": l.curv_b,
                    "curv_a_right_per_m": r.curv_a, "curv_b_right_per_m": r.curv_b,
                    "k_a_left": l.k_a, "k_b_left": l.k_b, "k_a_right": r.k_a, "k_b_right": r.k_b,
                })
            })
            .collect();
        let out = serde_json::json!({
            "wheel": wheel.name, "rail": rail.name,
            "gauge_m": args.gauge, "flange_back_m": args.flange_back, "r0_m": args.r0,
            "virtual_penetration_m": eps,
            "flange_root_jump_left": jump,
            "conicity": {"amplitude_m": args.amplitude, "value": conicity, "method": "EN 15302 harmonic linearisation"},
            "table": rows,
        });
        super::emit(&(serde_json::to_string_pretty(&out)? + "\n"))?;
    } else {
        let mut text = String::new();
        writeln!(
            text,
            "wheel {} on rail {}; gauge {} m, flange back {} m, r0 {} m",
            wheel.name, rail.name, args.gauge, args.flange_back, args.r0
        )?;
        if eps > 0.0 {
            writeln!(
                text,
                "quasi-elastic contact points: virtual penetration {:.4} mm (factor {} under {} N)",
                eps * 1e3,
                args.virtual_penetration_factor,
                args.wheel_load
            )?;
        }
        writeln!(
            text,
            "equivalent conicity (EN 15302 harmonic) at {} m: {:.4}",
            args.amplitude, conicity
        )?;
        match &jump {
            Some(j) => writeln!(
            text,
                "left wheel leaves its tread (first rigid contact-point jump beyond 1 mm): \
                 dy {:.3}-{:.3} mm, gamma {:.4} -> {:.4} rad, the point moves {:.2} mm across the wheel",
                j.dy_before_m * 1e3,
                j.dy_after_m * 1e3,
                j.gamma_before_rad,
                j.gamma_after_rad,
                j.jump_m * 1e3
            )?,
            None => writeln!(
            text,
                "left wheel: no contact-point jump beyond 1 mm within dy <= {} m",
                args.dy_max
            )?,
        }
        writeln!(
            text,
            "{:>9} {:>10} {:>10} {:>9} {:>9} {:>10} {:>10} {:>9} {:>9}",
            "dy_mm", "rL_mm", "rR_mm", "gL_rad", "gR_rad", "dz_um", "droll_mrad", "yL_mm", "yR_mm"
        )?;
        for g in &table.entries {
            let (l, r) = (&g.contact[0], &g.contact[1]);
            writeln!(
                text,
                "{:>9.3} {:>10.4} {:>10.4} {:>9.4} {:>9.4} {:>10.2} {:>10.4} {:>9.2} {:>9.2}",
                g.dy * 1e3,
                l.radius * 1e3,
                r.radius * 1e3,
                l.gamma,
                r.gamma,
                g.dz_hat * 1e6,
                g.droll_hat * 1e3,
                l.y_track * 1e3,
                r.y_track * 1e3
            )?;
        }
        super::emit(&text)?;
    }
    Ok(())
}
