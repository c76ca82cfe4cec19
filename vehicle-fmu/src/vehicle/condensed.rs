//! The car's Newton matrix factorised with its wheelsets condensed onto the bodies.
//!
//! Ordered as [bodies (carbody, bogies) | wheelsets], the matrix is
//!   J = [[A_bb, A_bw], [A_wb, A_ww]]
//! where A_ww is block diagonal: a wheelset is tied to its own bogie by the primary suspension and to
//! the track by its own contact (and its own track layer, already condensed into its block), never to
//! another wheelset. So A_ww⁻¹ costs four 4×4 factorisations and the system reduces to the 15×15
//! Schur complement S = A_bb − A_bw A_ww⁻¹ A_wb (block Gaussian elimination, e.g. Golub & Van Loan,
//! *Matrix Computations*, 4th ed., §3.2.10): about a tenth of the work of a dense 31×31 LU.
//! A matrix whose wheelsets are coupled to each other falls back to the dense LU.

use crate::multibody::layout::{wheelset, BODY_DOFS, BOGIES, CAR_DOFS, WHEELSETS, WHEELSET_DOFS};
use crate::multibody::{CarMatrix, CarVector};
use nalgebra::{Const, SMatrix, SVector, LU};

/// Degrees of freedom of the carbody and the bogies.
const BODIES: usize = BODY_DOFS * (1 + BOGIES);
/// 5-DOF bodies: the carbody and the bogies.
const BODY_BLOCKS: usize = 1 + BOGIES;

type BlockLu = LU<f64, Const<WHEELSET_DOFS>, Const<WHEELSET_DOFS>>;
type Coupling = SMatrix<f64, WHEELSET_DOFS, BODY_DOFS>;

/// A factorised car Newton matrix. Held once per car and built in place of the previous one, so
/// neither variant is boxed: a factorisation in the step loop does not allocate.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)]
pub enum CarLu {
    Condensed(Condensed),
    /// The fallback for a matrix without the car's structure.
    Dense(LU<f64, Const<CAR_DOFS>, Const<CAR_DOFS>>),
}

/// The condensed factors. Each wheelset is tied to one body (its bogie), so A_wb and A_bw of
/// wheelset w are its 4×5 and 5×4 blocks against that body, and the Schur complement changes only
/// in that body's 5×5 diagonal block.
#[derive(Debug, Clone)]
pub struct Condensed {
    /// The body block (0 carbody, 1.. bogies) each wheelset is tied to.
    body: [usize; WHEELSETS],
    blocks: [BlockLu; WHEELSETS],
    /// Y_w = A_ww⁻¹ A_wb (4×5).
    y: [Coupling; WHEELSETS],
    /// A_bw (5×4).
    a_bw: [SMatrix<f64, BODY_DOFS, WHEELSET_DOFS>; WHEELSETS],
    schur: LU<f64, Const<BODIES>, Const<BODIES>>,
}

impl CarLu {
    /// Factorises `j`, whose structure `bodies` is [`wheelset_bodies`] of it (or of any matrix with
    /// the same off-diagonal blocks: the contact and the track layer add only to each wheelset's
    /// own block, so the car's fixed matrix gives it once per step length); `None` if singular.
    pub fn new(j: &CarMatrix, bodies: Option<[usize; WHEELSETS]>) -> Option<Self> {
        let Some(body) = bodies else {
            let lu = LU::new(*j);
            return lu.is_invertible().then_some(CarLu::Dense(lu));
        };
        let blocks: [BlockLu; WHEELSETS] = std::array::from_fn(|w| {
            let o = wheelset(w);
            LU::new(
                j.fixed_view::<WHEELSET_DOFS, WHEELSET_DOFS>(o, o)
                    .into_owned(),
            )
        });
        let mut y = [Coupling::zeros(); WHEELSETS];
        let mut a_bw = [SMatrix::<f64, BODY_DOFS, WHEELSET_DOFS>::zeros(); WHEELSETS];
        let mut schur = j.fixed_view::<BODIES, BODIES>(0, 0).into_owned();
        for w in 0..WHEELSETS {
            let (o, b) = (wheelset(w), BODY_DOFS * body[w]);
            y[w] = j.fixed_view::<WHEELSET_DOFS, BODY_DOFS>(o, b).into_owned();
            if !blocks[w].solve_mut(&mut y[w]) {
                return None;
            }
            a_bw[w] = j.fixed_view::<BODY_DOFS, WHEELSET_DOFS>(b, o).into_owned();
            let mut sb = schur.fixed_view_mut::<BODY_DOFS, BODY_DOFS>(b, b);
            sb -= a_bw[w] * y[w];
        }
        let schur = LU::new(schur);
        if !schur.is_invertible() {
            return None;
        }
        Some(CarLu::Condensed(Condensed {
            body,
            blocks,
            y,
            a_bw,
            schur,
        }))
    }

    /// Solves J x = b in place; false if a pivot vanished.
    pub fn solve_mut(&self, x: &mut CarVector) -> bool {
        match self {
            CarLu::Dense(lu) => lu.solve_mut(x),
            CarLu::Condensed(c) => c.solve_mut(x),
        }
    }
}

impl Condensed {
    /// z_w = A_ww⁻¹ b_w, S x_b = b_b − Σ A_bw z_w, x_w = z_w − Y_w x_b(w).
    fn solve_mut(&self, x: &mut CarVector) -> bool {
        let mut z = [SVector::<f64, WHEELSET_DOFS>::zeros(); WHEELSETS];
        let mut xb = x.fixed_rows::<BODIES>(0).into_owned();
        for (w, zw) in z.iter_mut().enumerate() {
            *zw = x.fixed_rows::<WHEELSET_DOFS>(wheelset(w)).into_owned();
            if !self.blocks[w].solve_mut(zw) {
                return false;
            }
            let mut rows = xb.fixed_rows_mut::<BODY_DOFS>(BODY_DOFS * self.body[w]);
            rows -= self.a_bw[w] * *zw;
        }
        if !self.schur.solve_mut(&mut xb) {
            return false;
        }
        for (w, zw) in z.iter().enumerate() {
            let xw = zw - self.y[w] * xb.fixed_rows::<BODY_DOFS>(BODY_DOFS * self.body[w]);
            x.fixed_rows_mut::<WHEELSET_DOFS>(wheelset(w))
                .copy_from(&xw);
        }
        x.fixed_rows_mut::<BODIES>(0).copy_from(&xb);
        true
    }
}

/// The one body each wheelset is tied to, or `None` if some wheelset is tied to another wheelset
/// or to more than one body.
pub fn wheelset_bodies(j: &CarMatrix) -> Option<[usize; WHEELSETS]> {
    let nonzero = |r: usize, c: usize, rows: usize, cols: usize| {
        (r..r + rows).any(|i| (c..c + cols).any(|k| j[(i, k)] != 0.0))
    };
    let mut body = [0; WHEELSETS];
    for (w, bw) in body.iter_mut().enumerate() {
        let o = wheelset(w);
        for v in (0..WHEELSETS).filter(|&v| v != w) {
            if nonzero(o, wheelset(v), WHEELSET_DOFS, WHEELSET_DOFS) {
                return None;
            }
        }
        let mut tied = 0;
        for b in 0..BODY_BLOCKS {
            let c = BODY_DOFS * b;
            if nonzero(o, c, WHEELSET_DOFS, BODY_DOFS) || nonzero(c, o, BODY_DOFS, WHEELSET_DOFS) {
                tied += 1;
                *bw = b;
            }
        }
        if tied > 1 {
            return None;
        }
    }
    Some(body)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic, well-conditioned matrix with the car's structure (bodies dense, each
    /// wheelset tied to its bogie and to itself only), non-symmetric like the creep terms.
    fn structured(seed: u64) -> CarMatrix {
        let mut s = seed;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let mut j = CarMatrix::zeros();
        for r in 0..CAR_DOFS {
            for c in 0..CAR_DOFS {
                // The 5-DOF body block (0 carbody, 1–2 bogies) or the wheelset (3 + w) of a DOF.
                let part = |i: usize| {
                    if i < BODIES {
                        i / BODY_DOFS
                    } else {
                        BODY_BLOCKS + (i - BODIES) / WHEELSET_DOFS
                    }
                };
                let bogie_of = |p: usize| 1 + (p - BODY_BLOCKS) / 2;
                let (pr, pc) = (part(r), part(c));
                let tied = match (pr >= BODY_BLOCKS, pc >= BODY_BLOCKS) {
                    (false, false) => true,
                    (true, true) => pr == pc,
                    (true, false) => pc == bogie_of(pr),
                    (false, true) => pr == bogie_of(pc),
                };
                if tied {
                    j[(r, c)] = next();
                }
            }
            j[(r, r)] += 10.0;
        }
        j
    }

    #[test]
    fn condensed_solve_matches_the_dense_lu() {
        for seed in 1..20 {
            let j = structured(seed);
            let lu = CarLu::new(&j, wheelset_bodies(&j)).expect("invertible");
            assert!(matches!(lu, CarLu::Condensed(_)));
            let b = CarVector::from_fn(|i, _| (i as f64 * 0.37).sin());
            let mut x = b;
            assert!(lu.solve_mut(&mut x));
            let residual = (j * x - b).amax();
            assert!(residual < 1e-12, "seed {seed}: residual {residual}");
            let mut dense = b;
            assert!(LU::new(j).solve_mut(&mut dense));
            assert!((x - dense).amax() < 1e-12);
        }
    }

    /// A wheelset tied to another wheelset, or to two bodies, takes the dense LU.
    #[test]
    fn other_structures_fall_back_to_the_dense_lu() {
        for (seed, entry) in [(3, (wheelset(0), wheelset(2) + 1)), (4, (wheelset(3), 0))] {
            let mut j = structured(seed);
            j[entry] = 0.3;
            let lu = CarLu::new(&j, wheelset_bodies(&j)).expect("invertible");
            assert!(matches!(lu, CarLu::Dense(_)), "entry {entry:?}");
            let b = CarVector::from_fn(|i, _| (i as f64).cos());
            let mut x = b;
            assert!(lu.solve_mut(&mut x));
            assert!((j * x - b).amax() < 1e-12);
        }
    }

    #[test]
    fn a_singular_wheelset_block_or_schur_complement_is_reported() {
        let mut j = structured(5);
        for c in 0..CAR_DOFS {
            j[(wheelset(1) + 2, c)] = 0.0;
        }
        assert!(CarLu::new(&j, wheelset_bodies(&j)).is_none());
        let mut k = structured(6);
        for c in 0..CAR_DOFS {
            k[(1, c)] = 0.0;
        }
        assert!(CarLu::new(&k, wheelset_bodies(&k)).is_none());
    }
}
