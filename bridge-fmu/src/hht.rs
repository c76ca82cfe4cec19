//! HHT-α time integration (Hilber, Hughes & Taylor 1977) with Rayleigh damping.
//!
//! Convention: α ∈ [0, 1/3] (Hilber's α is −α here); β = (1 + α)²/4, γ = 1/2 + α. The equation
//! solved at t_{n+1} is
//!   M a₁ + (1 − α)(C v₁ + K u₁) + α (C v₀ + K u₀) = (1 − α) F₁ + α F₀
//! with Newmark's updates for u₁, v₁. For linear K, M, C and a fixed step the effective matrix
//!   K* = (1/(βh²) + (1 − α) γ a₀/(βh)) M + (1 − α)(1 + γ a₁/(βh)) K
//! is constant and factorised once; a step is two sparse products, one solve, and vector updates,
//! with no allocation. α = 0 is the trapezoidal rule (energy conserving, second order).

use crate::sparse::{FactorError, Pattern, SparseCholesky};

/// Relative change of the step below which K* is not refactorised, beside the rounding of
/// t_{n+1} − t_n at the step's time ([`HhtIntegrator::set_step_size`]): a few thousand ulps, far
/// below any step change a user makes on purpose.
pub const SAME_STEP: f64 = 1e-12;

/// What a step h = t_{n+1} − t_n computed from times near `t` may differ from the step meant by
/// rounding alone: each time carries up to half an ulp of |t| (≈ 1.1e-16 |t|), so the difference up
/// to about one ulp; four ulps leave margin for a time that is itself a sum. At t = 15 s and
/// h = 1 ms that is 1.3e-11 h, above `SAME_STEP` alone: without it K* would be refactorised at
/// almost every window after t ≈ 4 s.
pub fn step_rounding(t: f64, h: f64) -> f64 {
    4.0 * f64::EPSILON * (t.abs() + h.abs())
}

/// Rayleigh coefficients (a₀, a₁) of C = a₀ M + a₁ K giving ratio ζ at ω₁ and ω₂ (rad/s):
/// ζ(ω) = a₀/(2ω) + a₁ω/2 (Clough & Penzien 1993 eq. 12-33).
pub fn rayleigh_coefficients(zeta: f64, w1: f64, w2: f64) -> (f64, f64) {
    (2.0 * zeta * w1 * w2 / (w1 + w2), 2.0 * zeta / (w1 + w2))
}

/// Damping ratio of a mode at ω (rad/s) under Rayleigh damping (a₀, a₁).
pub fn rayleigh_ratio(a0: f64, a1: f64, w: f64) -> f64 {
    a0 / (2.0 * w) + a1 * w / 2.0
}

/// HHT-α parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HhtParams {
    pub alpha: f64,
    pub beta: f64,
    pub gamma: f64,
}

#[derive(Debug, thiserror::Error)]
pub enum HhtError {
    #[error("HHT alpha = {0} outside [0, 1/3]")]
    Alpha(f64),
    #[error("time step h = {0} s must be finite and > 0")]
    Step(f64),
    #[error(transparent)]
    Factor(#[from] FactorError),
}

impl HhtParams {
    pub fn new(alpha: f64) -> Result<Self, HhtError> {
        if !(0.0..=1.0 / 3.0 + 1e-12).contains(&alpha) {
            return Err(HhtError::Alpha(alpha));
        }
        Ok(Self {
            alpha,
            beta: 0.25 * (1.0 + alpha) * (1.0 + alpha),
            gamma: 0.5 + alpha,
        })
    }

    /// Coefficients of the step (c0 = 1/(βh²), c1 = γ/(βh), c2 = 1/(βh), c3 = 1/(2β) − 1,
    /// cvv, cva) where C·(cvv v₀ + cva a₀) enters the right-hand side.
    fn coefficients(&self, h: f64) -> StepCoefficients {
        let (a, b, g) = (self.alpha, self.beta, self.gamma);
        StepCoefficients {
            c0: 1.0 / (b * h * h),
            c1: g / (b * h),
            c2: 1.0 / (b * h),
            c3: 0.5 / b - 1.0,
            cvv: (1.0 - a) * (1.0 - g / b) + a,
            cva: (1.0 - a) * h * (1.0 - 0.5 * g / b),
        }
    }
}

#[derive(Debug, Clone, Copy)]
struct StepCoefficients {
    c0: f64,
    c1: f64,
    c2: f64,
    c3: f64,
    cvv: f64,
    cva: f64,
}

/// One HHT-α step of a scalar oscillator m ü + c u̇ + k u = f (used per mode in modal
/// superposition and for the convergence tests). Returns (u₁, v₁, a₁).
#[allow(clippy::too_many_arguments)]
pub fn scalar_step(
    p: &HhtParams,
    h: f64,
    m: f64,
    c: f64,
    k: f64,
    state: (f64, f64, f64),
    f0: f64,
    f1: f64,
) -> (f64, f64, f64) {
    let s = p.coefficients(h);
    let (u0, v0, a0) = state;
    let al = p.alpha;
    let keff = s.c0 * m + (1.0 - al) * s.c1 * c + (1.0 - al) * k;
    let rhs = (1.0 - al) * f1 + al * f0 - k * u0 - c * (s.cvv * v0 + s.cva * a0)
        + m * (s.c2 * v0 + s.c3 * a0);
    let du = rhs / keff;
    let a1 = s.c0 * du - s.c2 * v0 - s.c3 * a0;
    let v1 = v0 + h * ((1.0 - p.gamma) * a0 + p.gamma * a1);
    (u0 + du, v1, a1)
}

/// HHT-α integrator of M ü + C u̇ + K u = F on a sparse system with Rayleigh damping.
pub struct HhtIntegrator {
    pattern: Pattern,
    k: Vec<f64>,
    m: Vec<f64>,
    a0r: f64,
    a1r: f64,
    params: HhtParams,
    h: f64,
    keff: Vec<f64>,
    chol: SparseCholesky,
    /// Displacements, m / rad.
    pub u: Vec<f64>,
    /// Velocities, m/s / rad/s.
    pub v: Vec<f64>,
    /// Accelerations, m/s² / rad/s².
    pub a: Vec<f64>,
    rhs: Vec<f64>,
    t1: Vec<f64>,
    t2: Vec<f64>,
    /// K t1 and M t2 of the last step, which depend only on the start state (u, v, a) and h:
    /// an implicit coupling steps again from the same restored state at every iteration with new
    /// loads only, and then the two products (a pass over both matrices) are reused.
    kt1: Vec<f64>,
    mt2: Vec<f64>,
    /// The start state (u | v | a) and step `kt1`, `mt2` belong to (h NaN: none yet).
    products_of: Vec<f64>,
    products_h: f64,
}

impl std::fmt::Debug for HhtIntegrator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HhtIntegrator")
            .field("n", &self.pattern.n)
            .field("params", &self.params)
            .field("h", &self.h)
            .finish()
    }
}

impl HhtIntegrator {
    /// Set up for step `h` (s); factorises K* once. Starts at rest.
    pub fn new(
        pattern: &Pattern,
        k: &[f64],
        m: &[f64],
        rayleigh: (f64, f64),
        alpha: f64,
        h: f64,
    ) -> Result<Self, HhtError> {
        let params = HhtParams::new(alpha)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(HhtError::Step(h));
        }
        let n = pattern.n;
        let mut keff = vec![0.0; k.len()];
        effective_into(&params, h, rayleigh, k, m, &mut keff);
        let chol = SparseCholesky::new(pattern, &keff)?;
        Ok(Self {
            pattern: pattern.clone(),
            k: k.to_vec(),
            m: m.to_vec(),
            a0r: rayleigh.0,
            a1r: rayleigh.1,
            params,
            h,
            keff,
            chol,
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            rhs: vec![0.0; n],
            t1: vec![0.0; n],
            t2: vec![0.0; n],
            kt1: vec![0.0; n],
            mt2: vec![0.0; n],
            products_of: vec![0.0; 3 * n],
            products_h: f64::NAN,
        })
    }

    pub fn n(&self) -> usize {
        self.pattern.n
    }

    pub fn step_size(&self) -> f64 {
        self.h
    }

    pub fn params(&self) -> HhtParams {
        self.params
    }

    /// Change the step of a step starting at time `t` (s); refactorises K* on the same pattern
    /// (no allocation) only if h changed by more than rounding (`SAME_STEP` and
    /// [`step_rounding`]). A step within rounding of the factorised one is taken with the
    /// factorised one: a master's t_{n+1} − t_n on a grid of equal steps varies by a few ulps of t
    /// from window to window, and would otherwise refactorise K* at almost every window.
    pub fn set_step_size(&mut self, h: f64, t: f64) -> Result<(), HhtError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(HhtError::Step(h));
        }
        if (h - self.h).abs() > SAME_STEP * self.h + step_rounding(t, h) {
            self.refactor_to(h)?;
        }
        Ok(())
    }

    /// Make `h` the factorised step exactly (refactorising unless it already is, bit for bit):
    /// restoring a saved state restores the step its K* was factorised for, so that the steps
    /// after a restore, within rounding of it, are taken exactly as they were the first time.
    pub fn restore_step_size(&mut self, h: f64) -> Result<(), HhtError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(HhtError::Step(h));
        }
        if h.to_bits() != self.h.to_bits() {
            self.refactor_to(h)?;
        }
        Ok(())
    }

    fn refactor_to(&mut self, h: f64) -> Result<(), HhtError> {
        let rayleigh = (self.a0r, self.a1r);
        effective_into(&self.params, h, rayleigh, &self.k, &self.m, &mut self.keff);
        self.chol.refactor(&self.keff)?;
        self.h = h;
        Ok(())
    }

    /// Acceleration consistent with the current u, v and load F₀: M a = F₀ − C v − K u.
    /// Factorises M (allocates; call once at initialisation, not in the step loop).
    #[allow(clippy::needless_range_loop)]
    pub fn initialise_acceleration(&mut self, f0: &[f64]) -> Result<(), HhtError> {
        let mut mchol = SparseCholesky::new(&self.pattern, &self.m)?;
        self.pattern.mul(&self.k, &self.u, &mut self.t1);
        self.pattern.mul(&self.k, &self.v, &mut self.t2);
        for i in 0..self.n() {
            self.rhs[i] = f0[i] - self.t1[i] - self.a1r * self.t2[i];
        }
        self.pattern.mul(&self.m, &self.v, &mut self.t2);
        for i in 0..self.n() {
            self.rhs[i] -= self.a0r * self.t2[i];
        }
        self.a.copy_from_slice(&self.rhs);
        mchol.solve_in_place(&mut self.a);
        Ok(())
    }

    /// Advance one step with loads F₀ at t_n and F₁ at t_{n+1} (no allocation).
    #[allow(clippy::needless_range_loop)]
    pub fn step(&mut self, f0: &[f64], f1: &[f64]) {
        let n = self.n();
        let s = self.params.coefficients(self.h);
        let al = self.params.alpha;
        if !self.products_are_current() {
            // t1 = u₀ + a₁ʳ cv, t2 = a₀ʳ cv − p, with cv = cvv v₀ + cva a₀ and p = c2 v₀ + c3 a₀.
            for i in 0..n {
                let cv = s.cvv * self.v[i] + s.cva * self.a[i];
                let p = s.c2 * self.v[i] + s.c3 * self.a[i];
                self.t1[i] = self.u[i] + self.a1r * cv;
                self.t2[i] = self.a0r * cv - p;
            }
            self.pattern.mul2(
                (&self.k, &self.t1),
                (&self.m, &self.t2),
                &mut self.kt1,
                &mut self.mt2,
            );
            let (u, rest) = self.products_of.split_at_mut(n);
            let (v, a) = rest.split_at_mut(n);
            u.copy_from_slice(&self.u);
            v.copy_from_slice(&self.v);
            a.copy_from_slice(&self.a);
            self.products_h = self.h;
        }
        // rhs = F_α − K t1 − M t2 with F_α = (1 − α) F₁ + α F₀.
        for i in 0..n {
            self.rhs[i] = (1.0 - al) * f1[i] + al * f0[i] - self.kt1[i] - self.mt2[i];
        }
        self.chol.solve_in_place(&mut self.rhs);
        let h = self.h;
        let g = self.params.gamma;
        for i in 0..n {
            let du = self.rhs[i];
            let a1 = s.c0 * du - s.c2 * self.v[i] - s.c3 * self.a[i];
            self.v[i] += h * ((1.0 - g) * self.a[i] + g * a1);
            self.a[i] = a1;
            self.u[i] += du;
        }
    }

    /// Whether `kt1`, `mt2` were computed for this step and exactly (bit for bit) this start
    /// state. Comparing the state costs a fifth of recomputing the products, and it cannot be
    /// fooled by a state changed through the public vectors.
    fn products_are_current(&self) -> bool {
        let n = self.n();
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        self.products_h.to_bits() == self.h.to_bits()
            && same(&self.products_of[..n], &self.u)
            && same(&self.products_of[n..2 * n], &self.v)
            && same(&self.products_of[2 * n..], &self.a)
    }

    /// Kinetic plus strain energy ½vᵀMv + ½uᵀKu, J (uses scratch vectors).
    pub fn energy(&mut self) -> f64 {
        self.pattern.mul(&self.m, &self.v, &mut self.t1);
        self.pattern.mul(&self.k, &self.u, &mut self.t2);
        let ek: f64 = self.v.iter().zip(&self.t1).map(|(a, b)| a * b).sum();
        let es: f64 = self.u.iter().zip(&self.t2).map(|(a, b)| a * b).sum();
        0.5 * (ek + es)
    }
}

/// K* = c_m M + c_k K on the shared pattern, into `out` (one entry per pattern position).
fn effective_into(
    p: &HhtParams,
    h: f64,
    (a0r, a1r): (f64, f64),
    k: &[f64],
    m: &[f64],
    out: &mut [f64],
) {
    let s = p.coefficients(h);
    let al = p.alpha;
    let cm = s.c0 + (1.0 - al) * s.c1 * a0r;
    let ck = (1.0 - al) * (1.0 + s.c1 * a1r);
    for ((e, k), m) in out.iter_mut().zip(k).zip(m) {
        *e = cm * m + ck * k;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// α = 0 is the trapezoidal rule: on m ü + k u = 0 from (1, 0) it is the Cayley transform of
    /// the exact flow, a rotation by θ = 2 arctan(ωh/2) per step (Hughes 1987, "The Finite Element
    /// Method", §9.3: no amplitude error, period elongation ωh / (2 arctan(ωh/2))). So
    /// u_n = cos(nθ) and the energy stays exactly constant.
    #[test]
    fn trapezoidal_rule_rotates_by_its_known_discrete_frequency() {
        let p = HhtParams::new(0.0).unwrap();
        let (m, k): (f64, f64) = (2.0, 800.0);
        let w = (k / m).sqrt();
        let h: f64 = 0.01; // ωh = 0.2
        let theta = 2.0 * (0.5 * w * h).atan();
        let mut s = (1.0, 0.0, -k / m);
        for n in 1..=2000 {
            s = scalar_step(&p, h, m, 0.0, k, s, 0.0, 0.0);
            let exact = (n as f64 * theta).cos();
            assert!((s.0 - exact).abs() < 1e-9, "step {n}: {} vs {exact}", s.0);
        }
        let energy = 0.5 * (m * s.1 * s.1 + k * s.0 * s.0);
        assert!((energy - 0.5 * k).abs() < 1e-9 * k, "{energy}");
        // The period error of that rotation against the exact 2π/ω: ≈ (ωh)²/12 = 0.33 %.
        let elongation = w * h / theta - 1.0;
        assert!(
            (elongation - (w * h).powi(2) / 12.0).abs() < 1e-4,
            "{elongation}"
        );
    }

    /// α > 0 damps the high frequencies: for ωh → ∞ the spectral radius of HHT-α is
    /// (1 − α)/(1 + α) (Hilber, Hughes & Taylor 1977), so a stiff undamped oscillator loses
    /// amplitude by about that factor per step, while α = 0 keeps it.
    #[test]
    fn hht_alpha_damps_the_stiff_limit_by_its_spectral_radius() {
        let (m, k, h): (f64, f64, f64) = (1.0, 1e12, 1e-3); // ωh = 1000
        for alpha in [0.05, 0.1, 0.3] {
            let p = HhtParams::new(alpha).unwrap();
            let rho = (1.0 - alpha) / (1.0 + alpha);
            let mut s = (1.0, 0.0, -k / m);
            // The asymptotic rate per step, between steps 200 and 400 (past the start-up).
            let mut u200 = 0.0;
            for n in 1..=400 {
                s = scalar_step(&p, h, m, 0.0, k, s, 0.0, 0.0);
                if n == 200 {
                    u200 = s.0.abs();
                }
            }
            let rate = (s.0.abs() / u200).powf(1.0 / 200.0);
            assert!(
                (rate - rho).abs() < 0.005 * rho,
                "α = {alpha}: decay {rate} vs ρ∞ {rho}"
            );
        }
        let p = HhtParams::new(0.0).unwrap();
        let mut s = (1.0, 0.0, -k / m);
        for _ in 0..40 {
            s = scalar_step(&p, h, m, 0.0, k, s, 0.0, 0.0);
        }
        let amplitude = (s.0 * s.0 + m * s.1 * s.1 / k).sqrt();
        assert!((amplitude - 1.0).abs() < 1e-9, "{amplitude}");
    }

    /// Two masses on springs: K = [[3e4, −1e4], [−1e4, 1e4]] N/m, M = diag(2, 1) kg, on their
    /// pattern.
    fn two_masses() -> (Pattern, Vec<f64>, Vec<f64>) {
        let pattern = Pattern::from_entries(2, &[(0, 0), (0, 1), (1, 0), (1, 1)]);
        let at = |r: usize, c: usize| pattern.position(r, c).unwrap();
        let mut k = vec![0.0; pattern.nnz()];
        let mut m = vec![0.0; pattern.nnz()];
        for (r, c, kv, mv) in [
            (0, 0, 3e4, 2.0),
            (0, 1, -1e4, 0.0),
            (1, 0, -1e4, 0.0),
            (1, 1, 1e4, 1.0),
        ] {
            k[at(r, c)] = kv;
            m[at(r, c)] = mv;
        }
        (pattern, k, m)
    }

    /// Two masses on springs (a 2×2 system) stepped with jittered steps t_{n+1} − t_n of a grid:
    /// the factorised step is kept (same bits as the exact step), while a real change of the step
    /// refactorises and gives the bits of an integrator built for the new step.
    #[test]
    fn rounding_jitter_of_the_step_keeps_the_factorisation_and_a_real_change_does_not() {
        let (pattern, k, m) = two_masses();
        let h = 1e-3;
        let build = |h: f64| {
            let mut i = HhtIntegrator::new(&pattern, &k, &m, (0.1, 1e-4), 0.05, h).unwrap();
            i.u[0] = 1e-3;
            i
        };
        let (f0, f1) = ([10.0, 0.0], [12.0, -1.0]);
        let mut exact = build(h);
        let mut jittered = build(h);
        // Windows of a 1 ms grid early, after 4 s (where t's ulp makes the jitter exceed
        // SAME_STEP alone) and after 100 s: none refactorises.
        let windows = (0..1000)
            .chain(4000..5000)
            .chain(14_000..15_000)
            .chain(100_000..100_500);
        let mut beyond_same_step = 0;
        for n in windows {
            let t = n as f64 * h;
            let hn = (n + 1) as f64 * h - t;
            beyond_same_step += usize::from((hn - h).abs() > SAME_STEP * h);
            exact.step(&f0, &f1);
            jittered.set_step_size(hn, t).unwrap();
            assert!(jittered.step_size() == h, "window {n}: h = {hn:e}");
            jittered.step(&f0, &f1);
        }
        assert!(
            beyond_same_step > 100,
            "{beyond_same_step} steps beyond SAME_STEP alone"
        );
        assert!(exact.u == jittered.u && exact.v == jittered.v && exact.a == jittered.a);

        let mut changed = build(h);
        let mut fresh = build(2.0 * h);
        changed.set_step_size(2.0 * h, 0.0).unwrap();
        assert!(changed.step_size() == 2.0 * h);
        for _ in 0..100 {
            changed.step(&f0, &f1);
            fresh.step(&f0, &f1);
        }
        assert!(
            changed.u == fresh.u && changed.v == fresh.v,
            "{:?} vs {:?}",
            changed.u,
            fresh.u
        );

        // A state restored into an integrator factorised for a step one ulp away: with the saved
        // factorised step restored too, it goes on with the original's bits.
        let h_ulp = f64::from_bits(h.to_bits() + 1);
        let mut other = build(h_ulp);
        other.u.clone_from(&exact.u);
        other.v.clone_from(&exact.v);
        other.a.clone_from(&exact.a);
        other.restore_step_size(exact.step_size()).unwrap();
        for _ in 0..50 {
            exact.set_step_size(h_ulp, 0.0).unwrap();
            exact.step(&f0, &f1);
            other.set_step_size(h_ulp, 0.0).unwrap();
            other.step(&f0, &f1);
        }
        assert!(exact.u == other.u && exact.v == other.v && exact.a == other.a);
    }

    /// Stepping again from a restored start state with other loads (an implicit coupling's
    /// iteration) reuses K t1 and M t2 and gives the bits of an integrator that never stepped
    /// before; a start state changed in one bit is not taken for the cached one.
    #[test]
    fn a_step_repeated_from_its_start_state_gives_the_bits_of_a_first_step() {
        let (pattern, k, m) = two_masses();
        let start = |i: &mut HhtIntegrator| {
            i.u.copy_from_slice(&[1e-3, -2e-4]);
            i.v.copy_from_slice(&[0.3, 0.1]);
            i.a.copy_from_slice(&[-5.0, 2.0]);
        };
        let build = || {
            let mut i = HhtIntegrator::new(&pattern, &k, &m, (0.1, 1e-4), 0.05, 1e-3).unwrap();
            start(&mut i);
            i
        };
        let bits = |i: &HhtIntegrator| -> Vec<u64> {
            i.u.iter()
                .chain(&i.v)
                .chain(&i.a)
                .map(|x| x.to_bits())
                .collect()
        };
        let (f0, first, second) = ([10.0, 0.0], [12.0, -1.0], [11.0, 3.0]);
        let mut iterated = build();
        iterated.step(&f0, &first);
        start(&mut iterated);
        iterated.step(&f0, &second);
        let mut fresh = build();
        fresh.step(&f0, &second);
        assert_eq!(bits(&iterated), bits(&fresh));
        // One bit of one velocity changed: the products are recomputed.
        start(&mut iterated);
        iterated.v[1] = f64::from_bits(iterated.v[1].to_bits() + 1);
        iterated.step(&f0, &second);
        let mut moved = build();
        moved.v[1] = f64::from_bits(moved.v[1].to_bits() + 1);
        moved.step(&f0, &second);
        assert_eq!(bits(&iterated), bits(&moved));
        assert_ne!(bits(&moved), bits(&fresh));
    }

    /// Rayleigh damping from two frequencies gives exactly ζ at both of them.
    #[test]
    fn rayleigh_coefficients_hit_the_ratio_at_both_frequencies() {
        let (a0, a1) = rayleigh_coefficients(0.02, 2.0, 30.0);
        for w in [2.0, 30.0] {
            assert!((rayleigh_ratio(a0, a1, w) - 0.02).abs() < 1e-12);
        }
        assert!(rayleigh_ratio(a0, a1, 8.0) < 0.02);
    }

    #[test]
    fn alpha_outside_the_unconditionally_stable_range_is_an_error() {
        assert!(HhtParams::new(-0.01).is_err());
        assert!(HhtParams::new(0.34).is_err());
    }
}
