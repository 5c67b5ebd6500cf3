//! Small dense linear algebra that works in place on preallocated buffers (no allocation).

use nalgebra::DMatrix;

/// The matrix handed to a Cholesky factorisation was not (numerically) positive definite.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("matrix is not positive definite (pivot {pivot} is {value})")]
pub struct NotPositiveDefinite {
    pub pivot: usize,
    pub value: f64,
}

/// Size up to which the factorisation and the solve keep per-pivot scratch on the stack (small,
/// because the scratch is zeroed on every call).
const STACK: usize = 16;

/// A = L Lᵀ in place: the lower triangle of `a` becomes L, the strict upper triangle is zeroed.
/// Up to 16 x 16 through A = L̃ D L̃ᵀ (unit L̃, row-oriented: Dⱼ = Aⱼⱼ − Σₖ L̃ⱼₖ² Dₖ,
/// L̃ᵢⱼ = (Aᵢⱼ − Σₖ L̃ᵢₖ L̃ⱼₖ Dₖ) / Dⱼ), then L = L̃ √D, which keeps the square roots out of the
/// chain of dependent operations; larger matrices by Cholesky-Crout. Only the lower triangle of
/// `a` is read.
pub fn cholesky_in_place(a: &mut DMatrix<f64>) -> Result<(), NotPositiveDefinite> {
    let n = a.nrows();
    assert_eq!(
        n,
        a.ncols(),
        "Cholesky needs a square matrix, got {} x {}",
        n,
        a.ncols()
    );
    if n > STACK {
        return cholesky_crout(a);
    }
    let s = a.as_mut_slice();
    with_fixed_size!(n, N => ldl_to_cholesky::<N>(n, s, |l, idx| l[idx]))
}

/// L with A = L Lᵀ from the lower triangle of `a` into `l` (same algorithm as
/// `cholesky_in_place`, without first copying A).
pub fn cholesky_into(a: &DMatrix<f64>, l: &mut DMatrix<f64>) -> Result<(), NotPositiveDefinite> {
    let n = a.nrows();
    assert_eq!(
        n,
        a.ncols(),
        "Cholesky needs a square matrix, got {} x {}",
        n,
        a.ncols()
    );
    assert_eq!(l.shape(), (n, n), "the factor buffer must be {n} x {n}");
    if n > STACK {
        l.as_mut_slice().copy_from_slice(a.as_slice());
        return cholesky_crout(l);
    }
    let src = a.as_slice();
    let s = l.as_mut_slice();
    with_fixed_size!(n, N => ldl_to_cholesky::<N>(n, s, |_, idx| src[idx]))
}

/// Runs `$body` with the const `$N` equal to `$n` for 1 ≤ n ≤ 8 (loops of known length unroll
/// and keep their operands in registers), and with `$N = 0` (size taken at run time) otherwise.
macro_rules! with_fixed_size {
    ($n:expr, $N:ident => $body:expr) => {
        match $n {
            1 => {
                const $N: usize = 1;
                $body
            }
            2 => {
                const $N: usize = 2;
                $body
            }
            3 => {
                const $N: usize = 3;
                $body
            }
            4 => {
                const $N: usize = 4;
                $body
            }
            5 => {
                const $N: usize = 5;
                $body
            }
            6 => {
                const $N: usize = 6;
                $body
            }
            7 => {
                const $N: usize = 7;
                $body
            }
            8 => {
                const $N: usize = 8;
                $body
            }
            _ => {
                const $N: usize = 0;
                $body
            }
        }
    };
}
use with_fixed_size;

/// The small-matrix factorisation into `s` (column-major n x n); `read(s, idx)` gives Aᵢⱼ at
/// idx = i + j n, read once before that entry of `s` is written.
/// `FIXED` is n when known at compile time, 0 otherwise.
#[inline(always)]
fn ldl_to_cholesky<const FIXED: usize>(
    n: usize,
    s: &mut [f64],
    read: impl Fn(&[f64], usize) -> f64,
) -> Result<(), NotPositiveDefinite> {
    let n = if FIXED > 0 { FIXED } else { n };
    let s = &mut s[..n * n];
    let mut pivot = [0.0; STACK];
    let mut row = [0.0; STACK]; // L̃ⱼₖ Dₖ for the current j
    for j in 0..n {
        let mut d = read(s, j + j * n);
        for k in 0..j {
            let l = s[j + k * n];
            row[k] = l * pivot[k];
            d -= l * row[k];
        }
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // also rejects NaN
        if !(d > 0.0) || !d.is_finite() {
            return Err(NotPositiveDefinite { pivot: j, value: d });
        }
        pivot[j] = d;
        let inv = 1.0 / d;
        for i in (j + 1)..n {
            let mut x = read(s, i + j * n);
            for k in 0..j {
                x -= s[i + k * n] * row[k];
            }
            s[i + j * n] = x * inv;
        }
    }
    for j in 0..n {
        let root = pivot[j].sqrt();
        // one pass per column (a separate fill of the upper part would be a memset call each)
        for (i, x) in s[j * n..(j + 1) * n].iter_mut().enumerate() {
            *x = match i.cmp(&j) {
                std::cmp::Ordering::Less => 0.0,
                std::cmp::Ordering::Equal => root,
                std::cmp::Ordering::Greater => *x * root,
            };
        }
    }
    Ok(())
}

/// Cholesky-Crout: L[i, j] = (A[i, j] − Σₖ<ⱼ L[i, k] L[j, k]) / L[j, j].
fn cholesky_crout(a: &mut DMatrix<f64>) -> Result<(), NotPositiveDefinite> {
    let n = a.nrows();
    let s = a.as_mut_slice();
    for j in 0..n {
        let mut d = s[j + j * n];
        for k in 0..j {
            let l = s[j + k * n];
            d -= l * l;
        }
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // also rejects NaN
        if !(d > 0.0) || !d.is_finite() {
            return Err(NotPositiveDefinite { pivot: j, value: d });
        }
        let d = d.sqrt();
        s[j + j * n] = d;
        let inv = 1.0 / d;
        for i in (j + 1)..n {
            let mut x = s[i + j * n];
            for k in 0..j {
                x -= s[i + k * n] * s[j + k * n];
            }
            s[i + j * n] = x * inv;
        }
        s[j * n..j * n + j].fill(0.0);
    }
    Ok(())
}

/// Solves (L Lᵀ) x = b in place, given the factor from `cholesky_in_place`: L y = b then Lᵀ x = y,
/// each unknown as one accumulated sum, yᵢ = (bᵢ − Σₖ<ᵢ Lᵢₖ yₖ) / Lᵢᵢ and
/// xᵢ = (yᵢ − Σₖ>ᵢ Lₖᵢ xₖ) / Lᵢᵢ, with the reciprocals 1/Lᵢᵢ computed up front so that the
/// substitutions chain multiplications rather than divisions.
pub fn cholesky_solve_in_place(l: &DMatrix<f64>, b: &mut [f64]) {
    let n = l.nrows();
    assert_eq!(
        n,
        b.len(),
        "right-hand side has {} entries, the factor {} rows",
        b.len(),
        n
    );
    let s = l.as_slice();
    if n <= STACK {
        let mut inv = [0.0; STACK];
        for (k, x) in inv[..n].iter_mut().enumerate() {
            *x = 1.0 / s[k + k * n];
        }
        with_fixed_size!(n, N => substitute::<N>(s, b, n, |k| inv[k]))
    } else {
        substitute::<0>(s, b, n, |k| 1.0 / s[k + k * n]);
    }
}

/// `FIXED` is n when known at compile time, 0 otherwise.
#[inline(always)]
fn substitute<const FIXED: usize>(s: &[f64], b: &mut [f64], n: usize, inv: impl Fn(usize) -> f64) {
    let n = if FIXED > 0 { FIXED } else { n };
    let (s, b) = (&s[..n * n], &mut b[..n]);
    for i in 0..n {
        let mut x = b[i];
        for k in 0..i {
            x -= s[i + k * n] * b[k];
        }
        b[i] = x * inv(i);
    }
    for i in (0..n).rev() {
        let col = &s[i * n..(i + 1) * n];
        let mut x = b[i];
        for k in (i + 1)..n {
            x -= col[k] * b[k];
        }
        b[i] = x * inv(i);
    }
}

/// Solves (L Lᵀ) X = B in place for every column of `b`.
pub fn cholesky_solve_columns_in_place(l: &DMatrix<f64>, b: &mut DMatrix<f64>) {
    for mut col in b.column_iter_mut() {
        cholesky_solve_in_place(l, col.as_mut_slice());
    }
}
