//! Dense LU factorisation with partial pivoting for the small interface Newton matrix
//! (3 unknowns per wheelset: 12 for one car, 96 for the 8-car ICE 3). Factorised once per
//! Jacobian refresh, solved once per Newton iteration, no allocation after construction.

/// `A = P L U` of an n × n row-major matrix.
pub struct DenseLu {
    n: usize,
    a: Vec<f64>,
    perm: Vec<usize>,
}

/// The matrix has a zero pivot (to rounding): the Newton matrix is singular.
#[derive(Debug, thiserror::Error)]
#[error("singular interface Newton matrix (pivot {pivot:e} in column {column})")]
pub struct Singular {
    pub column: usize,
    pub pivot: f64,
}

impl DenseLu {
    pub fn new(n: usize) -> Self {
        DenseLu {
            n,
            a: vec![0.0; n * n],
            perm: (0..n).collect(),
        }
    }

    /// The matrix to factorise, row-major; fill it, then call [`DenseLu::factorise`].
    pub fn matrix_mut(&mut self) -> &mut [f64] {
        &mut self.a
    }

    pub fn factorise(&mut self) -> Result<(), Singular> {
        let n = self.n;
        let a = &mut self.a;
        let scale = a
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        for (i, p) in self.perm.iter_mut().enumerate() {
            *p = i;
        }
        for c in 0..n {
            let (mut best, mut row) = (0.0, c);
            for r in c..n {
                let v = a[r * n + c].abs();
                if v > best {
                    best = v;
                    row = r;
                }
            }
            if best <= 1e-14 * scale {
                return Err(Singular {
                    column: c,
                    pivot: best,
                });
            }
            if row != c {
                for j in 0..n {
                    a.swap(c * n + j, row * n + j);
                }
                self.perm.swap(c, row);
            }
            let piv = a[c * n + c];
            for r in c + 1..n {
                let f = a[r * n + c] / piv;
                a[r * n + c] = f;
                if f != 0.0 {
                    for j in c + 1..n {
                        a[r * n + j] -= f * a[c * n + j];
                    }
                }
            }
        }
        Ok(())
    }

    /// Solve `A x = b` in place (`b` becomes `x`); `work` has length n.
    pub fn solve(&self, b: &mut [f64], work: &mut [f64]) {
        let n = self.n;
        let a = &self.a;
        for i in 0..n {
            work[i] = b[self.perm[i]];
        }
        for i in 0..n {
            let mut s = work[i];
            for j in 0..i {
                s -= a[i * n + j] * work[j];
            }
            work[i] = s;
        }
        for i in (0..n).rev() {
            let mut s = work[i];
            for j in i + 1..n {
                s -= a[i * n + j] * work[j];
            }
            work[i] = s / a[i * n + i];
        }
        b.copy_from_slice(&work[..n]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_pivoting_system() {
        // A = [[0, 2, 1], [1, 1, 0], [3, 0, 1]], x = [1, -2, 3] → b = A x = [-1, -1, 6].
        let mut lu = DenseLu::new(3);
        lu.matrix_mut()
            .copy_from_slice(&[0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0]);
        lu.factorise().unwrap();
        let mut b = [-1.0, -1.0, 6.0];
        let mut w = [0.0; 3];
        lu.solve(&mut b, &mut w);
        for (x, e) in b.iter().zip([1.0, -2.0, 3.0]) {
            assert!((x - e).abs() < 1e-14, "{b:?}");
        }
    }

    #[test]
    fn reports_a_singular_matrix() {
        let mut lu = DenseLu::new(2);
        lu.matrix_mut().copy_from_slice(&[1.0, 2.0, 2.0, 4.0]);
        assert!(lu.factorise().is_err());
    }
}
