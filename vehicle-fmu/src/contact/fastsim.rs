//! Kalker's FASTSIM (Kalker 1982, "A fast algorithm for the simplified theory of rolling contact",
//! Vehicle System Dynamics 11, 1–13): the simplified theory u = L p with three flexibilities chosen so
//! that the no-slip limit reproduces the linear theory's C11, C22, C23:
//! L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G), L3 = π a √(a/b)/(4 C23 G).
//!
//! Convention (forces on the wheel, creepages of the wheel relative to the rail, Kalker's): the
//! contact frame has x along rolling (leading edge at x = +a), y lateral, z = normal into the wheel;
//! rigid slip w = (ξ − φ y, η + φ x); in adhesion ∂p/∂x = w_x/L1 − φ y/L3 …, traction zero at the
//! leading edge, bounded by μ p(x, y). Hence small creepages give Fx = −G ab C11 ξ etc.
//!
//! Implementation in normalised coordinates x̃ = x/a, ỹ = y/b, p̃ = p/(μ p0): the result depends
//! only on (u_x, u_y, u_s, a/b) with u_x = aξ/(L1 μ p0), u_y = aη/(L2 μ p0), u_s = a²φ/(L3 μ p0),
//! which is what the USETAB-like table (`usetab.rs`) tabulates. Allocation-free.

use super::kalker::{self, CreepCoefficients};
use super::TractionBound;

/// Peak pressure p0 (Pa) of the pressure distribution that bounds the traction.
pub fn peak_pressure(bound: TractionBound, normal: f64, a: f64, b: f64) -> f64 {
    match bound {
        TractionBound::Elliptic => 1.5 * normal / (std::f64::consts::PI * a * b),
        TractionBound::Parabolic => 2.0 * normal / (std::f64::consts::PI * a * b),
    }
}

/// Normalised inputs of the simplified theory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Normalised {
    pub ux: f64,
    pub uy: f64,
    pub us: f64,
}

/// Flexibilities (L1, L2, L3) in m/Pa (Kalker 1982).
pub fn flexibilities(a: f64, b: f64, g: f64, c: &CreepCoefficients) -> (f64, f64, f64) {
    let l1 = 8.0 * a / (3.0 * c.c11 * g);
    let l2 = 8.0 * a / (3.0 * c.c22 * g);
    let l3 = std::f64::consts::PI * a * (a / b).sqrt() / (4.0 * c.c23 * g);
    (l1, l2, l3)
}

/// Strips integrated side by side in [`normalised`]: the traction along a strip is a serial
/// chain (each element starts from the previous one's traction, through a square root and a
/// division), so independent strips in lockstep keep the processor's pipelines full.
const LANES: usize = 8;

/// Normalised FASTSIM: returns (Fx, Fy)/(μN) and Mz/(μN √(ab)).
/// `grid` strips across y, `grid` elements along x in every strip (grid ≥ 2).
pub fn normalised(
    a_over_b: f64,
    u: Normalised,
    bound: TractionBound,
    grid: usize,
) -> (f64, f64, f64) {
    let n = grid.max(2);
    let dy = 2.0 / n as f64;
    let b_over_a = 1.0 / a_over_b;
    let (mut sx, mut sy, mut sxpy, mut sypx) = (0.0, 0.0, 0.0, 0.0);
    let mut j0 = 0;
    while j0 < n {
        let lanes = LANES.min(n - j0);
        let strips = strips(j0, lanes, n, dy, b_over_a, u, bound);
        // Summed over the strips in order, as one strip after the other.
        for (k, &(y, dx, fxs, fys, mxs)) in strips.iter().take(lanes).enumerate() {
            debug_assert_eq!(y, -1.0 + ((j0 + k) as f64 + 0.5) * dy);
            sx += fxs * dx;
            sy += fys * dx;
            sxpy += mxs * dx;
            sypx += y * fxs * dx;
        }
        j0 += lanes;
    }
    let factor = match bound {
        TractionBound::Elliptic => 1.5 / std::f64::consts::PI,
        TractionBound::Parabolic => 2.0 / std::f64::consts::PI,
    } * dy;
    let mz = factor * (a_over_b.sqrt() * sxpy - b_over_a.sqrt() * sypx);
    (factor * sx, factor * sy, mz)
}

/// Strips `j0 .. j0 + lanes` (at most [`LANES`]): for each, its centre y, element length dx and
/// the sums of px, py and x·py over its elements. Lanes past `lanes` repeat the last strip and
/// are not used. Every lane does exactly the arithmetic of a strip integrated alone.
#[inline]
fn strips(
    j0: usize,
    lanes: usize,
    n: usize,
    dy: f64,
    b_over_a: f64,
    u: Normalised,
    bound: TractionBound,
) -> [(f64, f64, f64, f64, f64); LANES] {
    let mut y = [0.0; LANES];
    let mut half = [0.0; LANES];
    let mut dx = [0.0; LANES];
    let mut wx = [0.0; LANES];
    for k in 0..LANES {
        let j = j0 + k.min(lanes - 1);
        y[k] = -1.0 + (j as f64 + 0.5) * dy;
        half[k] = (1.0 - y[k] * y[k]).sqrt();
        dx[k] = 2.0 * half[k] / n as f64;
        wx[k] = u.ux - u.us * b_over_a * y[k]; // constant along the strip
    }
    let (mut px, mut py) = ([0.0_f64; LANES], [0.0_f64; LANES]);
    let (mut fxs, mut fys, mut mxs) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
    let y2 = y.map(|y| y * y);
    for i in 0..n {
        let centre = i as f64 + 0.5;
        // Step from the previous centre (or the leading edge for i = 0) to this centre; ×1 is exact.
        let from = if i == 0 { 0.5 } else { 1.0 };
        for k in 0..LANES {
            let x = half[k] - centre * dx[k];
            let step = from * dx[k];
            let x_mid = x + 0.5 * step;
            px[k] -= wx[k] * step;
            py[k] -= (u.uy + u.us * x_mid) * step;
            let r2 = (1.0 - x * x - y2[k]).max(0.0);
            let g = match bound {
                TractionBound::Elliptic => r2.sqrt(),
                TractionBound::Parabolic => r2,
            };
            let mag = (px[k] * px[k] + py[k] * py[k]).sqrt();
            // Beyond the bound (g ≥ 0, so then mag > 0) the traction is scaled back onto it
            // (slip); a factor of exactly 1 elsewhere leaves it unchanged, without a branch that
            // differs between the lanes.
            let scaled = g / mag;
            let f = if mag > g { scaled } else { 1.0 };
            px[k] *= f;
            py[k] *= f;
            fxs[k] += px[k];
            fys[k] += py[k];
            mxs[k] += x * py[k];
        }
    }
    std::array::from_fn(|k| (y[k], dx[k], fxs[k], fys[k], mxs[k]))
}

/// Dimensional inputs of one contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactInput {
    /// Semi-axes (m): a along rolling, b lateral.
    pub a: f64,
    pub b: f64,
    /// Normal force (N), friction coefficient, shear modulus (Pa), Poisson's ratio.
    pub normal: f64,
    pub mu: f64,
    pub shear_modulus: f64,
    pub poisson: f64,
    /// Creepages ξ, η (–) and spin φ (1/m).
    pub creep_x: f64,
    pub creep_y: f64,
    pub spin: f64,
}

impl ContactInput {
    /// Normalised inputs and the force scale μN (N) for this contact.
    pub fn normalise(&self, c: &CreepCoefficients, bound: TractionBound) -> (Normalised, f64) {
        let (l1, l2, l3) = flexibilities(self.a, self.b, self.shear_modulus, c);
        let mp0 = self.mu * peak_pressure(bound, self.normal, self.a, self.b);
        let u = Normalised {
            ux: self.a * self.creep_x / (l1 * mp0),
            uy: self.a * self.creep_y / (l2 * mp0),
            us: self.a * self.a * self.spin / (l3 * mp0),
        };
        (u, self.mu * self.normal)
    }
}

/// FASTSIM forces on the wheel: (Fx, Fy, Mz) in N, N, N·m. Zero if N ≤ 0 or μ ≤ 0.
pub fn forces(inp: &ContactInput, bound: TractionBound, grid: usize) -> (f64, f64, f64) {
    if !(inp.normal > 0.0 && inp.mu > 0.0 && inp.a > 0.0 && inp.b > 0.0) {
        return (0.0, 0.0, 0.0);
    }
    let c = kalker::coefficients(inp.a / inp.b, inp.poisson);
    let (u, mun) = inp.normalise(&c, bound);
    let (fx, fy, mz) = normalised(inp.a / inp.b, u, bound, grid);
    (fx * mun, fy * mun, mz * mun * (inp.a * inp.b).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(a: f64, b: f64, cx: f64, cy: f64, sp: f64) -> ContactInput {
        ContactInput {
            a,
            b,
            normal: 80e3,
            mu: 0.3,
            shear_modulus: 82e9,
            poisson: 0.28,
            creep_x: cx,
            creep_y: cy,
            spin: sp,
        }
    }

    #[test]
    fn tends_to_linear_theory_at_small_creepage() {
        // Kalker 1982: FASTSIM's flexibilities are chosen so that the no-slip limit equals the linear
        // theory (Kalker 1990 table E.3) for Fx(ξ), Fy(η), Fy(φ). Discretisation error at grid 40:
        // a few per cent at most (midpoint rule in x is exact for linear traction; error is in y).
        for (a, b) in [(6e-3, 5e-3), (4e-3, 8e-3), (9e-3, 3e-3)] {
            let g = 82e9;
            for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
                let eps = 1e-7;
                let (fx, _, _) = forces(&input(a, b, eps, 0.0, 0.0), bound, 40);
                let (lx, _, _) = kalker::linear_forces(a, b, g, 0.28, eps, 0.0, 0.0);
                assert!((fx / lx - 1.0).abs() < 0.02, "Fx {fx} vs {lx}");
                let (_, fy, _) = forces(&input(a, b, 0.0, eps, 0.0), bound, 40);
                let (_, ly, _) = kalker::linear_forces(a, b, g, 0.28, 0.0, eps, 0.0);
                assert!((fy / ly - 1.0).abs() < 0.02, "Fy {fy} vs {ly}");
                let sp = 1e-5;
                let (_, fys, _) = forces(&input(a, b, 0.0, 0.0, sp), bound, 40);
                let (_, lys, _) = kalker::linear_forces(a, b, g, 0.28, 0.0, 0.0, sp);
                assert!((fys / lys - 1.0).abs() < 0.03, "Fy(spin) {fys} vs {lys}");
            }
        }
    }

    #[test]
    fn saturates_at_mu_n() {
        // Coulomb: |F| → μN at large creepage (all of the area slips), in the creepage's direction.
        for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
            let inp = input(6e-3, 5e-3, 0.05, 0.03, 0.0);
            let (fx, fy, _) = forces(&inp, bound, 40);
            let mag = (fx * fx + fy * fy).sqrt();
            assert!((mag / (0.3 * 80e3) - 1.0).abs() < 0.01, "|F| {mag}");
            assert!(fx < 0.0 && fy < 0.0);
            let ang = (fy / fx).atan();
            assert!((ang - (0.03f64 / 0.05).atan()).abs() < 0.05);
        }
    }

    #[test]
    fn odd_symmetry() {
        // Reversing all creepages reverses all forces; y-reflection: (ξ, η, φ) → (ξ, −η, −φ) keeps Fx.
        let bound = TractionBound::Elliptic;
        let p = forces(&input(6e-3, 4e-3, 1e-3, -5e-4, 0.3), bound, 20);
        let m = forces(&input(6e-3, 4e-3, -1e-3, 5e-4, -0.3), bound, 20);
        assert!(
            (p.0 + m.0).abs() < 1e-9 * p.0.abs().max(1.0)
                && (p.1 + m.1).abs() < 1e-6
                && (p.2 + m.2).abs() < 1e-9
        );
        let r = forces(&input(6e-3, 4e-3, 1e-3, 5e-4, -0.3), bound, 20);
        assert!((p.0 - r.0).abs() < 1e-6 && (p.1 + r.1).abs() < 1e-6 && (p.2 + r.2).abs() < 1e-9);
    }
}
