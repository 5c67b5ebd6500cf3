//! Small dense kernels the multi-point law needs every step, all in place on preallocated
//! buffers (nalgebra's decompositions allocate). Matrices are used through their top-left
//! `rows x cols` block so one buffer can serve several sizes.

use nalgebra::{DMatrix, DVector};

/// Largest number of Jacobi sweeps; symmetric matrices of the sizes used here converge in < 10.
const MAX_SWEEPS: usize = 60;

/// Cyclic Jacobi: A = V diag(λ) Vᵀ for the symmetric top-left n×n block of `a` (destroyed);
/// eigenvalues into `eig[..n]`, eigenvectors into the columns of `v[..n, ..n]`. Unsorted.
pub fn symmetric_eigen(
    a: &mut DMatrix<f64>,
    n: usize,
    v: &mut DMatrix<f64>,
    eig: &mut DVector<f64>,
) {
    for i in 0..n {
        for j in 0..n {
            v[(i, j)] = if i == j { 1.0 } else { 0.0 };
        }
    }
    let mut scale = 0.0f64;
    for i in 0..n {
        for j in 0..n {
            scale = scale.max(a[(i, j)].abs());
        }
    }
    if scale > 0.0 && scale.is_finite() {
        for _ in 0..MAX_SWEEPS {
            let mut off = 0.0;
            for p in 0..n {
                for q in (p + 1)..n {
                    off += a[(p, q)] * a[(p, q)];
                }
            }
            if off.sqrt() <= 1e-300 + f64::EPSILON * 1e-3 * scale {
                break;
            }
            for p in 0..n {
                for q in (p + 1)..n {
                    let apq = a[(p, q)];
                    if apq.abs() <= 1e-300 {
                        continue;
                    }
                    let (app, aqq) = (a[(p, p)], a[(q, q)]);
                    // rotation angle that zeroes a_pq: t = tan θ, smaller root of t² + 2ζt − 1 = 0
                    let zeta = (aqq - app) / (2.0 * apq);
                    let t = zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt());
                    let t = if zeta == 0.0 { 1.0 } else { t };
                    let c = 1.0 / (1.0 + t * t).sqrt();
                    let s = t * c;
                    for k in 0..n {
                        let (akp, akq) = (a[(k, p)], a[(k, q)]);
                        a[(k, p)] = c * akp - s * akq;
                        a[(k, q)] = s * akp + c * akq;
                    }
                    for k in 0..n {
                        let (apk, aqk) = (a[(p, k)], a[(q, k)]);
                        a[(p, k)] = c * apk - s * aqk;
                        a[(q, k)] = s * apk + c * aqk;
                    }
                    for k in 0..n {
                        let (vkp, vkq) = (v[(k, p)], v[(k, q)]);
                        v[(k, p)] = c * vkp - s * vkq;
                        v[(k, q)] = s * vkp + c * vkq;
                    }
                }
            }
        }
    }
    for i in 0..n {
        eig[i] = a[(i, i)];
    }
}

/// Singular values of the top-left rows×cols block of `a` by one-sided (Hestenes) Jacobi on its
/// columns, or on its rows when rows < cols (work: `w`, at least max×min); into `sv[..min]`,
/// sorted decreasing. Returns min(rows, cols). Works on contiguous columns of `w`; the squared
/// column norms are taken fresh at each sweep and updated in closed form after each rotation
/// (α' = α − tγ, β' = β + tγ), so a pair costs one dot product instead of three.
pub fn singular_values(
    a: &DMatrix<f64>,
    rows: usize,
    cols: usize,
    w: &mut DMatrix<f64>,
    sv: &mut DVector<f64>,
) -> usize {
    // W = A if rows ≥ cols, else Aᵀ: tall, k columns to orthogonalise in an r-dimensional space
    let (r, k) = if rows >= cols {
        (rows, cols)
    } else {
        (cols, rows)
    };
    let ld = w.nrows();
    assert!(
        ld >= r && w.ncols() >= k && sv.len() >= k,
        "singular_values: work too small"
    );
    {
        let ws = w.as_mut_slice();
        for j in 0..k {
            for i in 0..r {
                ws[j * ld + i] = if rows >= cols { a[(i, j)] } else { a[(j, i)] };
            }
        }
    }
    hestenes_sweeps(
        &mut w.as_mut_slice()[..k * ld],
        ld,
        r,
        k,
        None,
        sv.as_mut_slice(),
    );
    k
}

/// One-sided Jacobi sweeps on the k columns (length r, stride `ld`) of `ws` until no pair
/// rotates (at most MAX_SWEEPS); each rotation is also applied to the columns (length k, stride
/// `ldv`) of `v` if given. The squared column norms are taken fresh at each sweep and updated in
/// closed form after each rotation (α' = α − tγ, β' = β + tγ), so a pair costs one dot product.
/// Leaves the column norms (the singular values) in `norms[..k]`, sorted decreasing.
fn hestenes_sweeps(
    ws: &mut [f64],
    ld: usize,
    r: usize,
    k: usize,
    mut v: Option<(&mut [f64], usize)>,
    norms: &mut [f64],
) {
    for _ in 0..MAX_SWEEPS {
        for j in 0..k {
            let c = &ws[j * ld..j * ld + r];
            norms[j] = c.iter().map(|x| x * x).sum();
        }
        let mut rotated = false;
        for p in 0..k {
            for q in (p + 1)..k {
                let (head, tail) = ws.split_at_mut(q * ld);
                let wp = &mut head[p * ld..p * ld + r];
                let wq = &mut tail[..r];
                let gamma: f64 = wp.iter().zip(wq.iter()).map(|(x, y)| x * y).sum();
                let (alpha, beta) = (norms[p], norms[q]);
                // |γ| ≤ 1e-15 √(αβ), without the square root
                if gamma * gamma <= 1e-30 * (alpha * beta) || gamma == 0.0 {
                    continue;
                }
                rotated = true;
                let zeta = (beta - alpha) / (2.0 * gamma);
                let t = if zeta == 0.0 {
                    1.0
                } else {
                    zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt())
                };
                let c = 1.0 / (1.0 + t * t).sqrt();
                let s = c * t;
                for (x, y) in wp.iter_mut().zip(wq.iter_mut()) {
                    let (xp, xq) = (*x, *y);
                    *x = c * xp - s * xq;
                    *y = s * xp + c * xq;
                }
                if let Some((vs, ldv)) = v.as_mut() {
                    let ldv = *ldv;
                    let (vh, vt) = vs.split_at_mut(q * ldv);
                    for (x, y) in vh[p * ldv..p * ldv + k].iter_mut().zip(vt[..k].iter_mut()) {
                        let (xp, xq) = (*x, *y);
                        *x = c * xp - s * xq;
                        *y = s * xp + c * xq;
                    }
                }
                norms[p] = (alpha - t * gamma).max(0.0);
                norms[q] = (beta + t * gamma).max(0.0);
            }
        }
        if !rotated {
            break;
        }
    }
    for j in 0..k {
        let c = &ws[j * ld..j * ld + r];
        norms[j] = c.iter().map(|x| x * x).sum::<f64>().sqrt();
    }
    // insertion sort, decreasing (k is small)
    for i in 1..k {
        let x = norms[i];
        let mut j = i;
        while j > 0 && norms[j - 1] < x {
            norms[j] = norms[j - 1];
            j -= 1;
        }
        norms[j] = x;
    }
}

/// Smoothly damped reciprocal of an eigenvalue μ ≥ 0 with threshold μ₀ > 0:
/// 1/μ for μ ≥ μ₀, μ / (μ² + μ₀²(1 − μ²/μ₀²)²) below (C¹ at μ₀, 0 at μ = 0, at most 1.04/μ₀).
#[inline]
pub fn damped_reciprocal(mu: f64, mu0: f64) -> f64 {
    let mu = mu.max(0.0);
    if mu >= mu0 {
        1.0 / mu
    } else {
        let x = mu / mu0;
        let damp = (1.0 - x * x) * (1.0 - x * x);
        mu / (mu * mu + mu0 * mu0 * damp)
    }
}

/// out = V diag(f(λ)) Vᵀ on the top-left n×n blocks.
pub fn spectral_apply(v: &DMatrix<f64>, fvals: &DVector<f64>, n: usize, out: &mut DMatrix<f64>) {
    for i in 0..n {
        for j in 0..n {
            let mut s = 0.0;
            for k in 0..n {
                s += v[(i, k)] * fvals[k] * v[(j, k)];
            }
            out[(i, j)] = s;
        }
    }
}

/// Solves L y = b in place (L lower triangular, top-left n×n of `l`).
pub fn forward_substitute(l: &DMatrix<f64>, n: usize, b: &mut [f64]) {
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[(i, k)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
}

/// Solves Lᵀ x = b in place (L lower triangular, top-left n×n of `l`).
pub fn backward_substitute_transposed(l: &DMatrix<f64>, n: usize, b: &mut [f64]) {
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in (i + 1)..n {
            s -= l[(k, i)] * b[k];
        }
        b[i] = s / l[(i, i)];
    }
}

/// Symmetric positive-definite square root and inverse of a small SPD matrix (setup time only).
pub fn spd_sqrt_and_inverse(m: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = m.nrows();
    let mut a = m.clone();
    let mut v = DMatrix::zeros(n, n);
    let mut e = DVector::zeros(n);
    symmetric_eigen(&mut a, n, &mut v, &mut e);
    let mut s = DMatrix::zeros(n, n);
    let mut inv = DMatrix::zeros(n, n);
    let sq = e.map(|x| x.max(0.0).sqrt());
    spectral_apply(&v, &sq, n, &mut s);
    let r = e.map(|x| 1.0 / x);
    spectral_apply(&v, &r, n, &mut inv);
    (s, inv)
}

/// Eigenvalues only of the symmetric top-left n×n block of `a` (destroyed) into `eig[..n]`, any
/// order; `off` (≥ n) is work. n ≤ 2 in closed form (one Jacobi rotation), larger n by Householder
/// tridiagonalisation and implicit QL. About a fifth of the cost of `symmetric_eigen`; false if QL
/// did not converge (the caller then falls back to Jacobi).
pub fn symmetric_eigenvalues(
    a: &mut DMatrix<f64>,
    n: usize,
    eig: &mut DVector<f64>,
    off: &mut DVector<f64>,
) -> bool {
    match n {
        0 => return true,
        1 => {
            eig[0] = a[(0, 0)];
            return eig[0].is_finite();
        }
        2 => {
            let (app, apq, aqq) = (a[(0, 0)], 0.5 * (a[(0, 1)] + a[(1, 0)]), a[(1, 1)]);
            if apq == 0.0 {
                eig[0] = app;
                eig[1] = aqq;
            } else {
                // the rotation of `symmetric_eigen`: t = tan θ, smaller root of t² + 2ζt − 1 = 0
                let zeta = (aqq - app) / (2.0 * apq);
                let t = if zeta == 0.0 {
                    1.0
                } else {
                    zeta.signum() / (zeta.abs() + (1.0 + zeta * zeta).sqrt())
                };
                eig[0] = app - t * apq;
                eig[1] = aqq + t * apq;
            }
            return eig[0].is_finite() && eig[1].is_finite();
        }
        _ => {}
    }
    // Householder reduction to tridiagonal form T (diagonal d = eig, sub-diagonal e = off), on the
    // lower triangle; no transformation accumulated
    for i in (1..n).rev() {
        let l = i - 1;
        let mut h = 0.0;
        if l > 0 {
            let mut scale = 0.0;
            for k in 0..=l {
                scale += a[(i, k)].abs();
            }
            if scale == 0.0 {
                off[i] = a[(i, l)];
            } else {
                for k in 0..=l {
                    a[(i, k)] /= scale;
                    h += a[(i, k)] * a[(i, k)];
                }
                let f = a[(i, l)];
                let g = if f >= 0.0 { -h.sqrt() } else { h.sqrt() };
                off[i] = scale * g;
                h -= f * g;
                a[(i, l)] = f - g;
                let mut f = 0.0;
                for j in 0..=l {
                    let mut g = 0.0;
                    for k in 0..=j {
                        g += a[(j, k)] * a[(i, k)];
                    }
                    for k in (j + 1)..=l {
                        g += a[(k, j)] * a[(i, k)];
                    }
                    off[j] = g / h;
                    f += off[j] * a[(i, j)];
                }
                let hh = f / (h + h);
                for j in 0..=l {
                    let f = a[(i, j)];
                    let g = off[j] - hh * f;
                    off[j] = g;
                    for k in 0..=j {
                        a[(j, k)] -= f * off[k] + g * a[(i, k)];
                    }
                }
            }
        } else {
            off[i] = a[(i, l)];
        }
    }
    for i in 0..n {
        eig[i] = a[(i, i)];
    }
    // implicit QL with Wilkinson shifts on T
    for i in 1..n {
        off[i - 1] = off[i];
    }
    off[n - 1] = 0.0;
    for l in 0..n {
        let mut iter = 0;
        loop {
            let mut m = l;
            while m + 1 < n {
                let dd = eig[m].abs() + eig[m + 1].abs();
                if off[m].abs() <= f64::EPSILON * dd {
                    break;
                }
                m += 1;
            }
            if m == l {
                break;
            }
            iter += 1;
            if iter > 60 {
                return false;
            }
            let mut g = (eig[l + 1] - eig[l]) / (2.0 * off[l]);
            let mut r = (g * g + 1.0).sqrt();
            g = eig[m] - eig[l] + off[l] / (g + if g >= 0.0 { r.abs() } else { -r.abs() });
            let (mut s, mut c, mut p) = (1.0, 1.0, 0.0);
            let mut i = m;
            let mut deflated = false;
            while i > l {
                i -= 1;
                let f = s * off[i];
                let b = c * off[i];
                // √(f² + g²) without hypot's scaling (the entries here are far from overflow)
                r = (f * f + g * g).sqrt();
                off[i + 1] = r;
                if r == 0.0 {
                    eig[i + 1] -= p;
                    off[m] = 0.0;
                    deflated = true;
                    break;
                }
                s = f / r;
                c = g / r;
                g = eig[i + 1] - p;
                r = (eig[i] - g) * s + 2.0 * c * b;
                p = s * r;
                eig[i + 1] = g + p;
                g = c * r - b;
            }
            if deflated {
                continue;
            }
            eig[l] -= p;
            off[l] = g;
            off[m] = 0.0;
        }
    }
    (0..n).all(|i| eig[i].is_finite())
}

/// f(μ)/μ for the damped reciprocal f of `damped_reciprocal`: 1/μ² for μ ≥ μ₀, else
/// 1/(μ² + μ₀²(1 − μ²/μ₀²)²); finite (1/μ₀²) at μ = 0. Lets a low-rank form skip the 1/√μ of the
/// eigenvectors of C Cᵀ built from those of Cᵀ C.
#[inline]
pub fn damped_reciprocal_over(mu: f64, mu0: f64) -> f64 {
    let mu = mu.max(0.0);
    if mu >= mu0 {
        1.0 / (mu * mu)
    } else {
        let x = mu / mu0;
        let damp = (1.0 - x * x) * (1.0 - x * x);
        1.0 / (mu * mu + mu0 * mu0 * damp)
    }
}

/// Symmetric positive-semidefinite square root of a small matrix (setup time only; negative
/// round-off eigenvalues count as 0).
pub fn psd_sqrt(m: &DMatrix<f64>) -> DMatrix<f64> {
    let n = m.nrows();
    let mut a = m.clone();
    let mut v = DMatrix::zeros(n, n);
    let mut e = DVector::zeros(n);
    symmetric_eigen(&mut a, n, &mut v, &mut e);
    let mut s = DMatrix::zeros(n, n);
    spectral_apply(&v, &e.map(|x| x.max(0.0).sqrt()), n, &mut s);
    s
}

/// As `singular_values`, preconditioned by the k×k right rotation `v` (top-left block, k =
/// min(rows, cols)) of the previous call: W = A V (or Aᵀ V), then the same sweeps, the rotations
/// also applied to `v`, which returns the new right rotation. A slowly moving A then needs one or two
/// sweeps instead of four or five. `v` is first re-orthonormalised (modified Gram-Schmidt) so that
/// round-off cannot accumulate over steps; a `v` that is not close to orthogonal (or not finite) is
/// replaced by the identity. The singular values do not depend on `v` beyond round-off.
pub fn singular_values_warm(
    a: &DMatrix<f64>,
    rows: usize,
    cols: usize,
    w: &mut DMatrix<f64>,
    v: &mut DMatrix<f64>,
    sv: &mut DVector<f64>,
) -> usize {
    let (r, k) = if rows >= cols {
        (rows, cols)
    } else {
        (cols, rows)
    };
    let (ld, ldv) = (w.nrows(), v.nrows());
    assert!(
        ld >= r && w.ncols() >= k && ldv >= k && v.ncols() >= k && sv.len() >= k,
        "work too small"
    );
    {
        let vs = v.as_mut_slice();
        let mut ok = true;
        'mgs: for j in 0..k {
            for i in 0..j {
                let d: f64 = (0..k).map(|x| vs[i * ldv + x] * vs[j * ldv + x]).sum();
                for x in 0..k {
                    vs[j * ldv + x] -= d * vs[i * ldv + x];
                }
            }
            let n2: f64 = (0..k).map(|x| vs[j * ldv + x] * vs[j * ldv + x]).sum();
            // a column of an orthogonal matrix keeps a norm near 1 after the projections
            if !(n2 > 0.25 && n2 < 4.0) {
                ok = false;
                break 'mgs;
            }
            let inv = 1.0 / n2.sqrt();
            for x in 0..k {
                vs[j * ldv + x] *= inv;
            }
        }
        if !ok {
            for j in 0..k {
                for x in 0..k {
                    vs[j * ldv + x] = if x == j { 1.0 } else { 0.0 };
                }
            }
        }
    }
    {
        let (ws, vs) = (w.as_mut_slice(), v.as_slice());
        for j in 0..k {
            for i in 0..r {
                let mut acc = 0.0;
                for x in 0..k {
                    let at = if rows >= cols { a[(i, x)] } else { a[(x, i)] };
                    acc += at * vs[j * ldv + x];
                }
                ws[j * ld + i] = acc;
            }
        }
    }
    hestenes_sweeps(
        &mut w.as_mut_slice()[..k * ld],
        ld,
        r,
        k,
        Some((&mut v.as_mut_slice()[..k * ldv], ldv)),
        sv.as_mut_slice(),
    );
    k
}
