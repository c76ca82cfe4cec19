//! The text reports of `viaduct`: the quasi-elastic table of `viaduct geometry`, and every long
//! report ending quietly when its reader closes the pipe (`viaduct geometry | head`).

use std::io::Read;
use std::process::{Command, Stdio};

fn conicity(args: &[&str]) -> f64 {
    let out = Command::new(env!("CARGO_BIN_EXE_viaduct"))
        .arg("geometry")
        .arg("--json")
        .args(args)
        .output()
        .expect("run viaduct");
    assert!(
        out.status.success(),
        "viaduct geometry {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    v["conicity"]["value"].as_f64().expect("conicity value")
}

#[test]
fn quasi_elastic_points_soften_the_small_amplitude_conicity_only() {
    // The rigid points' steps near the centre make the 1 mm conicity of new S1002/UIC60 1:40
    // large; spreading the contact over Kik & Piotrowski's virtual penetration (0.55 δ0) lowers it,
    // while at 3 mm, on the smooth part of the tread, it moves by a few per cent
    // (docs/contact.md "Quasi-elastic contact point").
    let q = ["--virtual-penetration-factor", "0.55"];
    let (rigid1, soft1) = (
        conicity(&["--amplitude", "0.001"]),
        conicity(&[&q[..], &["--amplitude", "0.001"]].concat()),
    );
    let (rigid3, soft3) = (
        conicity(&["--amplitude", "0.003"]),
        conicity(&[&q[..], &["--amplitude", "0.003"]].concat()),
    );
    assert!(soft1 < 0.8 * rigid1, "1 mm: {soft1} against rigid {rigid1}");
    assert!(
        (soft3 - rigid3).abs() < 0.05 * rigid3,
        "3 mm: {soft3} against rigid {rigid3}"
    );
}

/// Run `viaduct ARGS`, read the first bytes of its output, close the pipe, and return the exit
/// status and standard error.
fn stop_reading_early(args: &[&str]) -> (std::process::ExitStatus, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_viaduct"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run viaduct");
    let mut first = [0u8; 64];
    child
        .stdout
        .as_mut()
        .expect("stdout")
        .read_exact(&mut first)
        .expect("some output");
    drop(child.stdout.take());
    let mut err = String::new();
    child
        .stderr
        .as_mut()
        .expect("stderr")
        .read_to_string(&mut err)
        .expect("stderr");
    (child.wait().expect("wait"), err)
}

#[test]
fn a_reader_that_stops_early_ends_the_report_quietly() {
    // Longer than a pipe's buffer (64 KiB), so the report is still being written when the reader
    // has gone: 2001 rows of geometry, ≈ 200 kB. (`modes` and `stability` write through the same
    // `commands::emit`; their reports are shorter than a pipe's buffer, where a closed pipe is a
    // race rather than a certainty.)
    let args = ["geometry", "--dy-step", "0.00001"];
    let (status, err) = stop_reading_early(&args);
    assert!(
        status.success() && !err.contains("panicked"),
        "viaduct {args:?}: status {status}, stderr: {err}"
    );
}
