//! Sparse symmetric matrices (both triangles stored, compressed columns) and a sparse Cholesky
//! factor over faer 0.24, factorised once and solved without allocation.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymbolicCholesky};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

/// Column-compressed pattern of a symmetric matrix, both triangles, rows sorted in each column.
#[derive(Debug, Clone)]
pub struct Pattern {
    pub n: usize,
    pub col_ptr: Vec<usize>,
    pub row_idx: Vec<usize>,
}

impl Pattern {
    /// Pattern from (row, col) pairs; symmetric entries are added, duplicates merged.
    pub fn from_entries(n: usize, entries: &[(usize, usize)]) -> Self {
        let mut e: Vec<(usize, usize)> = Vec::with_capacity(2 * entries.len() + n);
        for &(i, j) in entries {
            e.push((j, i));
            e.push((i, j));
        }
        for i in 0..n {
            e.push((i, i));
        }
        e.sort_unstable();
        e.dedup();
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::with_capacity(e.len());
        for &(c, r) in &e {
            col_ptr[c + 1] += 1;
            row_idx.push(r);
        }
        for c in 0..n {
            col_ptr[c + 1] += col_ptr[c];
        }
        Self {
            n,
            col_ptr,
            row_idx,
        }
    }

    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of entry (row, col) in the value array.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let s = self.col_ptr[col];
        let e = self.col_ptr[col + 1];
        self.row_idx[s..e].binary_search(&row).ok().map(|p| s + p)
    }

    /// y = A x for values `vals` on this pattern (no allocation).
    pub fn mul(&self, vals: &[f64], x: &[f64], y: &mut [f64]) {
        // Symmetric: column j of A is row j, so y_j = Σ_i A_ij x_i over column j.
        for (j, yj) in y.iter_mut().enumerate().take(self.n) {
            let (s, e) = (self.col_ptr[j], self.col_ptr[j + 1]);
            let mut sum = 0.0;
            for (a, &i) in vals[s..e].iter().zip(&self.row_idx[s..e]) {
                sum += a * x[i];
            }
            *yj = sum;
        }
    }

    /// A x into `ax` and B z into `bz` for two matrices on this pattern, in one pass over it: the
    /// same sums, in the same order, as `mul` with A and with B.
    pub fn mul2(
        &self,
        (a, x): (&[f64], &[f64]),
        (b, z): (&[f64], &[f64]),
        ax: &mut [f64],
        bz: &mut [f64],
    ) {
        for (j, (yj, wj)) in ax.iter_mut().zip(bz.iter_mut()).enumerate().take(self.n) {
            let (s, e) = (self.col_ptr[j], self.col_ptr[j + 1]);
            let (mut sa, mut sb) = (0.0, 0.0);
            for ((va, vb), &i) in a[s..e].iter().zip(&b[s..e]).zip(&self.row_idx[s..e]) {
                sa += va * x[i];
                sb += vb * z[i];
            }
            *yj = sa;
            *wj = sb;
        }
    }

    #[allow(clippy::needless_range_loop)]
    /// Quadratic form xᵀ A x restricted to the index set where `select(i)` holds.
    pub fn quad_form_on(&self, vals: &[f64], x: &[f64], select: impl Fn(usize) -> bool) -> f64 {
        let mut s = 0.0;
        for j in 0..self.n {
            if !select(j) {
                continue;
            }
            for p in self.col_ptr[j]..self.col_ptr[j + 1] {
                let i = self.row_idx[p];
                if select(i) {
                    s += x[i] * vals[p] * x[j];
                }
            }
        }
        s
    }
}

/// Error of the sparse factorisation.
#[derive(Debug, thiserror::Error)]
pub enum FactorError {
    #[error("symbolic Cholesky factorisation failed: {0:?}")]
    Symbolic(faer::sparse::FaerError),
    #[error("matrix is not positive definite (a mechanism or missing support?): {0:?}")]
    NotPositiveDefinite(faer::linalg::cholesky::llt::factor::LltError),
}

/// Sparse Cholesky factor L Lᵀ = A of a symmetric positive definite matrix on a fixed pattern.
/// The symbolic analysis (AMD ordering) is done once; `refactor` reuses it and the workspace.
pub struct SparseCholesky {
    pattern: Pattern,
    symbolic: SymbolicCholesky<usize>,
    l_values: Vec<f64>,
    buffer: MemBuffer,
}

impl std::fmt::Debug for SparseCholesky {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseCholesky")
            .field("n", &self.pattern.n)
            .field("l_nnz", &self.l_values.len())
            .finish()
    }
}

impl SparseCholesky {
    /// Analyse and factorise A (values on `pattern`).
    pub fn new(pattern: &Pattern, vals: &[f64]) -> Result<Self, FactorError> {
        let n = pattern.n;
        let sym =
            SymbolicSparseColMatRef::new_checked(n, n, &pattern.col_ptr, None, &pattern.row_idx);
        let symbolic =
            factorize_symbolic_cholesky(sym, Side::Lower, Default::default(), Default::default())
                .map_err(FactorError::Symbolic)?;
        let req = symbolic
            .factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default())
            .or(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        let mut this = Self {
            pattern: pattern.clone(),
            l_values: vec![0.0; symbolic.len_val()],
            symbolic,
            buffer: MemBuffer::new(req),
        };
        this.refactor(vals)?;
        Ok(this)
    }

    /// Numeric refactorisation with new values on the same pattern (no allocation).
    pub fn refactor(&mut self, vals: &[f64]) -> Result<(), FactorError> {
        let n = self.pattern.n;
        let sym = SymbolicSparseColMatRef::new_checked(
            n,
            n,
            &self.pattern.col_ptr,
            None,
            &self.pattern.row_idx,
        );
        let a = SparseColMatRef::new(sym, vals);
        self.symbolic
            .factorize_numeric_llt::<f64>(
                &mut self.l_values,
                a,
                Side::Lower,
                LltRegularization::default(),
                Par::Seq,
                MemStack::new(&mut self.buffer),
                Default::default(),
            )
            .map_err(FactorError::NotPositiveDefinite)?;
        Ok(())
    }

    /// Solve A x = b in place (b → x), no allocation.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) {
        let n = self.pattern.n;
        let llt = LltRef::<usize, f64>::new(&self.symbolic, &self.l_values);
        let rhs = MatMut::from_column_major_slice_mut(rhs, n, 1);
        llt.solve_in_place_with_conj(Conj::No, rhs, Par::Seq, MemStack::new(&mut self.buffer));
    }

    /// Number of stored values in the factor L.
    pub fn factor_nnz(&self) -> usize {
        self.l_values.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fused product gives the bits of the two separate products subtracted in turn.
    #[test]
    fn fused_products_equal_the_separate_ones() {
        let n = 7;
        let entries: Vec<(usize, usize)> = (0..n - 1).map(|i| (i + 1, i)).chain([(6, 0)]).collect();
        let p = Pattern::from_entries(n, &entries);
        let vals = |seed: f64| -> Vec<f64> {
            (0..p.nnz())
                .map(|i| (seed * (i as f64 + 1.0)).sin())
                .collect()
        };
        let (a, b) = (vals(0.7), vals(1.3));
        let x: Vec<f64> = (0..n).map(|i| 1.0 + 0.1 * i as f64).collect();
        let z: Vec<f64> = (0..n).map(|i| (i as f64).cos()).collect();
        let (mut ax, mut bz) = (vec![0.0; n], vec![0.0; n]);
        p.mul(&a, &x, &mut ax);
        p.mul(&b, &z, &mut bz);
        let (mut ax2, mut bz2) = (vec![0.0; n], vec![0.0; n]);
        p.mul2((&a, &x), (&b, &z), &mut ax2, &mut bz2);
        for j in 0..n {
            assert_eq!(ax2[j].to_bits(), ax[j].to_bits(), "row {j}");
            assert_eq!(bz2[j].to_bits(), bz[j].to_bits(), "row {j}");
        }
        // And `mul` is A x: the 7-cycle's row 0 has the diagonal and its neighbours 1 and 6.
        let expect0 = a[p.position(0, 0).unwrap()] * x[0]
            + a[p.position(1, 0).unwrap()] * x[1]
            + a[p.position(6, 0).unwrap()] * x[6];
        assert!((ax[0] - expect0).abs() < 1e-15);
    }
}
