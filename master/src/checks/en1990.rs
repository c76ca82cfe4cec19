//! EN 1990:2002 + A1:2005, Annex A2 (bridges), clause A2.4.4: deformation and vibration limits for
//! railway bridges, and passenger comfort. Clause numbers as in that edition.

use super::{Bound, Check};

/// A2.4.4.2.4(3): the first natural frequency of lateral vibration of a span should be at least
/// 1.2 Hz (to avoid lateral resonance between vehicles and bridge), Hz.
pub const MIN_LATERAL_FREQUENCY_HZ: f64 = 1.2;

pub const SOURCE_FREQUENCY: &str = "EN 1990:2002+A1 Annex A2, A2.4.4.2.4(3): first natural frequency of lateral vibration of a span ≥ 1.2 Hz";
pub const SOURCE_TABLE_A2_8: &str = "EN 1990:2002+A1 Annex A2, A2.4.4.2.4(2), Table A2.8: horizontal rotation and change of radius of curvature of the deck (single deck column)";
pub const SOURCE_TABLE_A2_9: &str = "EN 1990:2002+A1 Annex A2, A2.4.4.3.1, Table A2.9: vertical carbody acceleration b_v 1.0 / 1.3 / 2.0 m/s² (very good / good / acceptable comfort)";

/// Table A2.8, maximum horizontal rotation of the deck, rad, by speed range (km/h):
/// V ≤ 120: 0.0035; 120 < V ≤ 200: 0.0020; V > 200: 0.0015.
pub fn max_horizontal_rotation_rad(speed_kmh: f64) -> f64 {
    if speed_kmh <= 120.0 {
        0.0035
    } else if speed_kmh <= 200.0 {
        0.0020
    } else {
        0.0015
    }
}

/// Table A2.8, minimum radius of curvature of the deck's horizontal deflection, single deck, m:
/// V ≤ 120: 1700; 120 < V ≤ 200: 6000; V > 200: 14000.
pub fn min_radius_of_curvature_m(speed_kmh: f64) -> f64 {
    if speed_kmh <= 120.0 {
        1700.0
    } else if speed_kmh <= 200.0 {
        6000.0
    } else {
        14000.0
    }
}

/// Largest lateral midspan deflection δh of a span of length L that keeps the radius of
/// curvature r = L²/(8 δh) (A2.4.4.2.4(2), note to Table A2.8) at or above the minimum, m.
pub fn max_lateral_deflection_m(span_m: f64, speed_kmh: f64) -> f64 {
    span_m * span_m / (8.0 * min_radius_of_curvature_m(speed_kmh))
}

/// Comfort level of a peak vertical carbody acceleration b_v (Table A2.9), m/s².
pub fn comfort_level(bv: f64) -> &'static str {
    if bv <= 1.0 {
        "very good"
    } else if bv <= 1.3 {
        "good"
    } else if bv <= 2.0 {
        "acceptable"
    } else {
        "beyond acceptable"
    }
}

/// The 1.2 Hz lateral-frequency rule for the bridge's first lateral mode.
pub fn lateral_frequency_check(first_lateral_hz: f64, note: String) -> Check {
    Check::new(
        "en1990.lateral_frequency",
        "first lateral natural frequency of the deck",
        first_lateral_hz,
        MIN_LATERAL_FREQUENCY_HZ,
        "Hz",
        Bound::AtLeast,
        SOURCE_FREQUENCY,
        note,
    )
}

/// Deck horizontal rotation (track yaw under the wheelsets on a perfect track), rad.
pub fn horizontal_rotation_check(rotation_rad: f64, speed_kmh: f64, note: String) -> Check {
    Check::new(
        "en1990.horizontal_rotation",
        "deck horizontal rotation",
        rotation_rad,
        max_horizontal_rotation_rad(speed_kmh),
        "rad",
        Bound::AtMost,
        SOURCE_TABLE_A2_8,
        note,
    )
}

/// Lateral deck deflection δh against L²/(8 r_min), m.
pub fn lateral_deflection_check(
    deflection_m: f64,
    span_m: f64,
    speed_kmh: f64,
    note: String,
) -> Check {
    Check::new(
        "en1990.lateral_deflection",
        "deck lateral deflection (radius of curvature L²/8δh ≥ r_min)",
        deflection_m,
        max_lateral_deflection_m(span_m, speed_kmh),
        "m",
        Bound::AtMost,
        SOURCE_TABLE_A2_8,
        note,
    )
}

/// Peak vertical carbody acceleration against the "very good" level, with its comfort level.
pub fn vertical_comfort_check(bv: f64, note: String) -> Check {
    Check::new(
        "en1990.vertical_comfort",
        "peak vertical carbody acceleration (comfort)",
        bv,
        1.0,
        "m/s²",
        Bound::AtMost,
        SOURCE_TABLE_A2_9,
        format!("comfort level: {}. {note}", comfort_level(bv)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_a2_8_by_speed_range() {
        // EN 1990 Table A2.8 rows: V ≤ 120, 120 < V ≤ 200, V > 200 km/h.
        assert_eq!(max_horizontal_rotation_rad(100.0), 0.0035);
        assert_eq!(max_horizontal_rotation_rad(200.0), 0.0020);
        assert_eq!(max_horizontal_rotation_rad(350.0), 0.0015);
        assert_eq!(min_radius_of_curvature_m(120.0), 1700.0);
        assert_eq!(min_radius_of_curvature_m(160.0), 6000.0);
        assert_eq!(min_radius_of_curvature_m(300.0), 14000.0);
    }

    #[test]
    fn deflection_limit_from_the_radius_of_curvature() {
        // r = L²/(8δ): a 65 m span at V > 200 km/h (r ≥ 14 000 m) allows δ = 4225/112000 m.
        let d = max_lateral_deflection_m(65.0, 350.0);
        assert!((d - 4225.0 / 112_000.0).abs() < 1e-15);
        // And back: the radius of that deflection is the minimum.
        assert!((65.0f64.powi(2) / (8.0 * d) - 14_000.0).abs() < 1e-9);
        let c = lateral_deflection_check(0.009, 65.0, 350.0, String::new());
        assert!(c.passed && (c.ratio - 0.009 / d).abs() < 1e-15);
    }

    #[test]
    fn las_piedras_fails_the_1_2_hz_rule() {
        // Paper section 3.1: the first mode of Las Piedras is lateral at 0.313 Hz < 1.2 Hz,
        // which is why a dynamic study is needed.
        let c = lateral_frequency_check(0.313, String::new());
        assert!(!c.passed);
        assert_eq!(c.bound, Bound::AtLeast);
        assert!(lateral_frequency_check(1.25, String::new()).passed);
    }

    #[test]
    fn comfort_levels_of_table_a2_9() {
        assert_eq!(comfort_level(0.3), "very good");
        assert_eq!(comfort_level(1.2), "good");
        assert_eq!(comfort_level(1.9), "acceptable");
        assert_eq!(comfort_level(2.5), "beyond acceptable");
        let c = vertical_comfort_check(1.2, String::new());
        assert!(!c.passed && c.note.starts_with("comfort level: good"));
    }
}
