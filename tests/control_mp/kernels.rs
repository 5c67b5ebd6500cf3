//! The dense kernels of `multi_point::linalg` against nalgebra's decompositions (an independent
//! implementation): Jacobi eigen-decomposition, eigenvalues-only (closed form and Householder-QL),
//! one-sided Jacobi singular values, on random, rank-deficient and clustered matrices.

use super::common::Rng;
use nalgebra::{DMatrix, DVector};
use tandem::control::multi_point::linalg::*;

fn sorted(v: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = v.collect();
    v.sort_by(|a, b| b.total_cmp(a));
    v
}

/// Random symmetric n×n matrices: full, rank-deficient (B Bᵀ of rank n/2), repeated eigenvalues.
fn symmetric_cases(rng: &mut Rng) -> Vec<DMatrix<f64>> {
    let mut v = vec![];
    for n in 1..=8 {
        for kind in 0..4 {
            let b = DMatrix::from_fn(n, n, |_, _| rng.uniform(-1.0, 1.0));
            v.push(match kind {
                0 => &b + b.transpose(),
                1 => {
                    let k = (n / 2).max(1);
                    let c = b.columns(0, k).into_owned();
                    &c * c.transpose()
                }
                2 => {
                    // Q diag(1, 1, 2, 2, ...) Qᵀ
                    let q = b.qr().q();
                    let d = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| (1 + i / 2) as f64));
                    &q * d * q.transpose()
                }
                _ => DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| {
                    if i % 2 == 0 { 1e-9 } else { 3.0 }
                })),
            });
        }
    }
    v
}

#[test]
fn eigen_kernels_match_nalgebra() {
    let mut rng = Rng(7);
    for a in symmetric_cases(&mut rng) {
        let n = a.nrows();
        let reference = sorted(a.clone().symmetric_eigen().eigenvalues.iter().copied());
        let scale = a.amax().max(1e-300);
        // Jacobi with vectors: eigenvalues and A V = V Λ
        let (mut w, mut v, mut e) = (a.clone(), DMatrix::zeros(n, n), DVector::zeros(n));
        symmetric_eigen(&mut w, n, &mut v, &mut e);
        for (x, y) in sorted(e.iter().copied()).iter().zip(&reference) {
            assert!((x - y).abs() <= 1e-13 * scale, "Jacobi n={n}: {x} vs {y}");
        }
        let resid = (&a * &v - &v * DMatrix::from_diagonal(&e)).amax();
        assert!(resid <= 1e-13 * scale, "Jacobi n={n}: |AV − VΛ| {resid}");
        // eigenvalues only
        let (mut w, mut e, mut off) = (a.clone(), DVector::zeros(n), DVector::zeros(n));
        assert!(
            symmetric_eigenvalues(&mut w, n, &mut e, &mut off),
            "QL converges, n={n}"
        );
        for (x, y) in sorted(e.iter().copied()).iter().zip(&reference) {
            assert!(
                (x - y).abs() <= 1e-13 * scale,
                "eigenvalues n={n}: {x} vs {y}\n{a}"
            );
        }
    }
}

#[test]
fn eigenvalues_of_a_top_left_block() {
    // the kernels read only the top-left n×n block of a larger buffer
    let mut rng = Rng(11);
    let b = DMatrix::from_fn(4, 4, |_, _| rng.uniform(-1.0, 1.0));
    let a = &b + b.transpose();
    let mut big = DMatrix::from_element(6, 6, 1e3);
    big.view_mut((0, 0), (4, 4)).copy_from(&a);
    let (mut e, mut off) = (DVector::zeros(6), DVector::zeros(6));
    assert!(symmetric_eigenvalues(&mut big, 4, &mut e, &mut off));
    let reference = sorted(a.symmetric_eigen().eigenvalues.iter().copied());
    for (x, y) in sorted(e.rows(0, 4).iter().copied()).iter().zip(&reference) {
        assert!((x - y).abs() <= 1e-13, "{x} vs {y}");
    }
}

#[test]
fn singular_values_match_nalgebra() {
    let mut rng = Rng(3);
    for rows in 1..=9 {
        for cols in 1..=8 {
            for kind in 0..3 {
                let mut a = DMatrix::from_fn(rows, cols, |_, _| rng.uniform(-1.0, 1.0));
                if kind == 1 && rows > 1 {
                    // a repeated row: rank-deficient
                    let r0 = a.row(0).into_owned();
                    a.row_mut(rows - 1).copy_from(&r0);
                } else if kind == 2 {
                    // widely spread scales
                    for j in 0..cols {
                        a.column_mut(j).scale_mut(10f64.powi(-(j as i32)));
                    }
                }
                let big = rows.max(cols);
                let (mut w, mut sv) = (DMatrix::zeros(big, big), DVector::zeros(big));
                let k = singular_values(&a, rows, cols, &mut w, &mut sv);
                assert_eq!(k, rows.min(cols));
                let reference = sorted(a.clone().svd(false, false).singular_values.iter().copied());
                let smax = reference[0];
                for i in 0..k {
                    assert!(i == 0 || sv[i] <= sv[i - 1], "decreasing");
                    assert!(
                        (sv[i] - reference[i]).abs() <= 1e-13 * smax,
                        "{rows}x{cols} kind {kind}: σ{i} {} vs {}",
                        sv[i],
                        reference[i]
                    );
                }
            }
        }
    }
}

/// The warm-started sweeps from an arbitrary orthogonal start, from the identity, from a start that
/// is not orthogonal (replaced by the identity) and chained along a slowly moving matrix.
#[test]
fn warm_singular_values_match_nalgebra() {
    let mut rng = Rng(5);
    for (rows, cols) in [(3, 3), (7, 7), (4, 7), (7, 4), (9, 6), (2, 6), (1, 3)] {
        let k = rows.min(cols);
        let big = rows.max(cols);
        let a0 = DMatrix::from_fn(rows, cols, |_, _| rng.uniform(-1.0, 1.0));
        let da = DMatrix::from_fn(rows, cols, |_, _| rng.uniform(-1e-3, 1e-3));
        let starts = [
            DMatrix::identity(big, big),
            {
                let q = DMatrix::from_fn(k, k, |_, _| rng.uniform(-1.0, 1.0))
                    .qr()
                    .q();
                let mut v = DMatrix::identity(big, big);
                v.view_mut((0, 0), (k, k)).copy_from(&q);
                v
            },
            DMatrix::from_element(big, big, 0.0),
            DMatrix::from_element(big, big, f64::NAN),
        ];
        for v0 in starts {
            let mut v = v0.clone();
            let (mut w, mut sv) = (DMatrix::zeros(big, big), DVector::zeros(big));
            for step in 0..20 {
                let mut a = &a0 + &da * step as f64;
                if step == 10 && rows > 1 {
                    // one rank-deficient instant
                    let r0 = a.row(0).into_owned();
                    a.row_mut(1).copy_from(&r0);
                }
                assert_eq!(
                    singular_values_warm(&a, rows, cols, &mut w, &mut v, &mut sv),
                    k
                );
                let reference = sorted(a.clone().svd(false, false).singular_values.iter().copied());
                for i in 0..k {
                    assert!(
                        (sv[i] - reference[i]).abs() <= 1e-13 * reference[0],
                        "{rows}x{cols} step {step}: σ{i} {} vs {}",
                        sv[i],
                        reference[i]
                    );
                }
                let vk = v.view((0, 0), (k, k)).into_owned();
                let orth = (vk.transpose() * &vk - DMatrix::identity(k, k)).amax();
                assert!(orth < 1e-13, "V stays orthogonal: {orth:.1e}");
            }
        }
    }
}

#[test]
fn damped_reciprocal_over_is_f_over_mu() {
    let mu0 = 1e-3;
    for &mu in &[1e-9, 1e-6, 3e-4, 9.99e-4, 1e-3, 0.5, 20.0] {
        let a = damped_reciprocal_over(mu, mu0);
        let b = damped_reciprocal(mu, mu0) / mu;
        assert!((a - b).abs() <= 1e-14 * b, "μ = {mu}: {a} vs {b}");
    }
    assert_eq!(damped_reciprocal_over(0.0, mu0), 1.0 / (mu0 * mu0));
    assert_eq!(damped_reciprocal_over(-1e-18, mu0), 1.0 / (mu0 * mu0));
}
