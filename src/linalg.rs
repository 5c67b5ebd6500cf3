//! Small dense linear algebra that works in place on preallocated buffers (no allocation).

use nalgebra::DMatrix;

/// The matrix handed to a Cholesky factorisation was not (numerically) positive definite.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("matrix is not positive definite (pivot {pivot} is {value})")]
pub struct NotPositiveDefinite {
    pub pivot: usize,
    pub value: f64,
}

/// A = L Lᵀ in place: the lower triangle of `a` becomes L, the strict upper triangle is zeroed.
pub fn cholesky_in_place(a: &mut DMatrix<f64>) -> Result<(), NotPositiveDefinite> {
    let n = a.nrows();
    debug_assert_eq!(n, a.ncols());
    for j in 0..n {
        let mut d = a[(j, j)];
        for k in 0..j {
            d -= a[(j, k)] * a[(j, k)];
        }
        if !(d > 0.0) || !d.is_finite() {
            return Err(NotPositiveDefinite { pivot: j, value: d });
        }
        let d = d.sqrt();
        a[(j, j)] = d;
        let inv = 1.0 / d;
        for i in (j + 1)..n {
            let mut s = a[(i, j)];
            for k in 0..j {
                s -= a[(i, k)] * a[(j, k)];
            }
            a[(i, j)] = s * inv;
        }
        for i in 0..j {
            a[(i, j)] = 0.0;
        }
    }
    Ok(())
}

/// Solves (L Lᵀ) x = b in place, given the factor from `cholesky_in_place`.
pub fn cholesky_solve_in_place(l: &DMatrix<f64>, b: &mut [f64]) {
    let n = l.nrows();
    debug_assert_eq!(n, b.len());
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[(i, k)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= l[(k, i)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
}

/// Solves (L Lᵀ) X = B in place for every column of `b`.
pub fn cholesky_solve_columns_in_place(l: &DMatrix<f64>, b: &mut DMatrix<f64>) {
    for mut col in b.column_iter_mut() {
        cholesky_solve_in_place(l, col.as_mut_slice());
    }
}
