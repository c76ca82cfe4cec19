//! Where a wheel stops running on its tread: the first jump of the rigid contact point across the
//! wheel's profile as the wheelset shifts toward that wheel's rail.
//!
//! With the rigid single contact point of paper A10 a wheel/rail pair whose profiles are not
//! conformal everywhere has contact-point jumps: Δy where the point leaves one part of the profile
//! for another that touches first. On new S1002 on UIC60 1:40 (1435/1360 mm) the left wheel's point
//! jumps 10.5 mm across the wheel between Δy = 4.84 and 4.86 mm, from the tread (γ = 0.128 rad) to
//! the flange root (γ = 0.293 rad), and reaches the flange flank (γ ≈ 1.2 rad) only at ≈ 6.3 mm
//! (`viaduct geometry`). At the flange root the normal force's lateral share alone, Q·tan γ, grows
//! by the ratio of the tangents (≈ 2.3×), so a wheel's lateral force Y depends on which side of
//! that jump its wheelset is. The jumps within ±1 mm of the centred position are the tread's own
//! (the two treads' points trade places) and are skipped.

use super::geometry::GeometryTable;

/// A jump of the left wheel's contact point between two adjacent nodes of a geometry table.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ContactJump {
    /// Δy of the last node before the jump and of the first after it, m.
    pub dy_before_m: f64,
    pub dy_after_m: f64,
    /// Contact angle of the left wheel before and after, rad.
    pub gamma_before_rad: f64,
    pub gamma_after_rad: f64,
    /// How far the contact point moves across the wheel, m (lateral position in the wheelset frame).
    pub jump_m: f64,
}

impl ContactJump {
    /// Δy at which the jump is taken to happen: the midpoint of its two nodes, m.
    pub fn dy_m(&self) -> f64 {
        0.5 * (self.dy_before_m + self.dy_after_m)
    }
}

/// Skip the centred region where the two treads' points trade places, m.
pub const CENTRE_REGION_M: f64 = 1.0e-3;

/// The smallest move across the wheel between adjacent nodes that counts as a jump, m. A point
/// that runs along a tread moves by the tread's own length per Δy (≲ 3 m/m on S1002, i.e. well below
/// 0.1 mm per 20 µm node); a jump moves it by millimetres at once.
pub const MIN_JUMP_M: f64 = 1.0e-3;

/// The first jump of the left wheel's contact point beyond Δy = [`CENTRE_REGION_M`] toward the left
/// rail (Δy > 0) by more than [`MIN_JUMP_M`] across the wheel. The table's nodes must be fine (tens
/// of µm) for the jump's position to be sharp. `None` when the point moves smoothly all the way
/// (a conformal or conical pair).
pub fn first_jump_left(table: &GeometryTable) -> Option<ContactJump> {
    table
        .entries
        .windows(2)
        .filter(|w| w[0].dy >= CENTRE_REGION_M)
        .map(|w| (w[0], w[1]))
        .find(|(a, b)| (b.contact[0].y_wheelset - a.contact[0].y_wheelset).abs() > MIN_JUMP_M)
        .map(|(a, b)| ContactJump {
            dy_before_m: a.dy,
            dy_after_m: b.dy,
            gamma_before_rad: a.contact[0].gamma,
            gamma_after_rad: b.contact[0].gamma,
            jump_m: (b.contact[0].y_wheelset - a.contact[0].y_wheelset).abs(),
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::geometry::{ContactPoint, GeometrySolver, WheelsetGeometry};
    use crate::contact::{Profile, TrackLayout};

    fn node(dy: f64, y: f64, gamma: f64) -> WheelsetGeometry {
        let p = ContactPoint {
            y_wheelset: y,
            gamma,
            ..ContactPoint::default()
        };
        WheelsetGeometry {
            dy,
            contact: [p, p],
            ..WheelsetGeometry::default()
        }
    }

    #[test]
    fn finds_the_first_jump_beyond_the_centre_and_none_on_a_smooth_tread() {
        // A point that runs smoothly (1 m per m of Δy), jumps 8 mm at 3.0 mm and again at 5.0 mm;
        // a jump inside the centre region (0.5 mm) is the treads' own and is skipped.
        let step = 1.0e-4;
        let entries: Vec<WheelsetGeometry> = (0..=70)
            .map(|i| {
                let dy = i as f64 * step;
                let mut y = 0.75 - dy;
                let mut g = 0.05;
                for at in [0.5e-3, 3.0e-3, 5.0e-3] {
                    if dy > at + 1e-9 {
                        y -= 8e-3;
                        g += 0.1;
                    }
                }
                node(dy, y, g)
            })
            .collect();
        let t = GeometryTable {
            dy0: 0.0,
            step,
            entries: entries.clone(),
        };
        let j = first_jump_left(&t).unwrap();
        assert!((j.dy_before_m - 3.0e-3).abs() < 1e-9, "{j:?}");
        assert!((j.dy_after_m - 3.1e-3).abs() < 1e-9);
        assert!((j.jump_m - 8.1e-3).abs() < 1e-9);
        assert!((j.gamma_after_rad - j.gamma_before_rad - 0.1).abs() < 1e-12);
        // The same point without jumps: none.
        let smooth = GeometryTable {
            dy0: 0.0,
            step,
            entries: (0..=70)
                .map(|i| node(i as f64 * step, 0.75 - i as f64 * step, 0.05))
                .collect(),
        };
        assert_eq!(first_jump_left(&smooth), None);
    }

    #[test]
    fn new_s1002_on_uic60_jumps_to_the_flange_root_before_the_flange_touches() {
        // The shipped pair: the first jump beyond 1 mm lies inside the nominal flangeway clearance
        // ((1435 − 1360 − 2·32.5)/2 = 5 mm, EN 13715 nominal flange thickness) and lands on a part
        // of the wheel steeper than the tread but far from the flank (70° = 1.22 rad, EN 13715):
        // the flange root.
        let sol = GeometrySolver::new(
            &Profile::mbench_s1002(),
            &Profile::mbench_uic60(),
            &TrackLayout::default(),
            0.46,
            82e9 / 0.72,
        )
        .unwrap();
        let t = sol.table(0.008, 2.0e-5).unwrap();
        let j = first_jump_left(&t).unwrap();
        assert!(j.dy_m() > 3.0e-3 && j.dy_m() < 5.5e-3, "{j:?}");
        assert!(j.jump_m > 5.0e-3, "{j:?}");
        assert!(
            j.gamma_before_rad < 0.2 && j.gamma_after_rad > 1.5 * j.gamma_before_rad,
            "{j:?}"
        );
        assert!(j.gamma_after_rad < 0.6, "{j:?}");
        // The flank touches later: γ above 1 rad only beyond the jump.
        let flank = t.entries.iter().find(|e| e.contact[0].gamma > 1.0).unwrap();
        assert!(flank.dy > j.dy_after_m, "{} {j:?}", flank.dy);
    }
}
