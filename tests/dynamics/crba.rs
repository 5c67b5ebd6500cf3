//! CRBA (M), its Cholesky factor and solves, and the structure of M on a branched tree.

use crate::support::*;
use nalgebra::{DMatrix, DVector};
use tandem::dynamics::*;
use tandem::linalg::{
    NotPositiveDefinite, cholesky_in_place, cholesky_into, cholesky_solve_columns_in_place,
    cholesky_solve_in_place,
};

#[test]
fn mass_matrix_columns_are_rnea_differences() {
    // M eᵢ = RNEA(q, 0, eᵢ) − RNEA(q, 0, 0)
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(30);
        let zero = vec![0.0; model.nv];
        for _ in 0..STATES {
            let q = rng.q(&model);
            let m = mass_at(&model, &mut data, &q);
            let g = rnea(&model, &mut data, &q, &zero, &zero).clone();
            for i in 0..model.nv {
                let col = rnea(&model, &mut data, &q, &zero, &unit(model.nv, i)).clone() - &g;
                assert_close(
                    m.column(i).as_slice(),
                    col.as_slice(),
                    1e-13,
                    &format!("{name} column {i} of M"),
                );
            }
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(31);
        for _ in 0..STATES {
            let m = mass_at(&model, &mut data, &rng.q(&model));
            assert_eq!(m, m.transpose(), "{name}: M is exactly symmetric");
            let eig = m.clone().symmetric_eigenvalues();
            assert!(eig.min() > 1e-6 * eig.max(), "{name}: eigenvalues {eig:?}");
        }
    }
}

#[test]
fn kinetic_energy_from_mass_matrix_equals_the_sum_over_bodies() {
    // ½ q̇ᵀ M q̇ = Σ ½ m |v_c|² + ½ ωᵀ I ω
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(32);
        for _ in 0..STATES {
            let (q, v, _) = rng.state(&model);
            let m = mass_at(&model, &mut data, &q);
            let vv = dvec(&v);
            let from_m = 0.5 * vv.dot(&(m * &vv));
            forward_velocities(&model, &mut data, &v);
            let mut sum = 0.0;
            for (i, b) in model.inertias.iter().enumerate() {
                let r = data.body_pose[i].rot;
                let w = data.omega[i];
                let vc = data.vel[i] + w.cross(&(r * b.com));
                sum += 0.5 * b.mass * vc.norm_squared()
                    + 0.5 * w.dot(&(r * b.inertia * r.transpose() * w));
            }
            assert_close(&[from_m], &[sum], 1e-13, &format!("{name} kinetic energy"));
        }
    }
}

#[test]
fn bodies_on_different_branches_do_not_couple() {
    let model = load("tree");
    let mut data = Data::new(&model);
    let mut rng = Rng::new(33);
    let id = |n: &str| model.joint_id(n).unwrap();
    for _ in 0..STATES {
        let m = mass_at(&model, &mut data, &rng.q(&model));
        for a in ["j_slide", "j_spin"] {
            for b in ["j_elbow", "j_poke"] {
                assert_eq!(m[(id(a), id(b))], 0.0, "M[{a}, {b}]");
                assert_eq!(m[(id(b), id(a))], 0.0, "M[{b}, {a}]");
            }
        }
        assert!(
            m[(id("j_root"), id("j_poke"))].abs() > 0.0
                && m[(id("j_slide"), id("j_spin"))].abs() > 0.0
        );
    }
}

#[test]
fn cholesky_factor_reproduces_m_and_solves() {
    for (name, _) in MODELS {
        let model = load(name);
        let mut data = Data::new(&model);
        let mut rng = Rng::new(34);
        for _ in 0..STATES {
            let q = rng.q(&model);
            crba(&model, &mut data, &q);
            factor_mass_matrix(&mut data).unwrap();
            let l = data.mass_chol.clone();
            assert!(
                (0..model.nv).all(|i| (i + 1..model.nv).all(|j| l[(i, j)] == 0.0)),
                "L is lower triangular"
            );
            assert_close(
                flat(&(&l * l.transpose())),
                flat(&data.mass_matrix),
                1e-14,
                "L Lᵀ = M",
            );
            let b = rng.vec(model.nv, -10.0, 10.0);
            let mut x = b.clone();
            cholesky_solve_in_place(&data.mass_chol, &mut x);
            assert_close(
                (&data.mass_matrix * dvec(&x)).as_slice(),
                &b,
                1e-12,
                "M x = b",
            );
            let mut inv = DMatrix::identity(model.nv, model.nv);
            cholesky_solve_columns_in_place(&data.mass_chol, &mut inv);
            let ident = DMatrix::<f64>::identity(model.nv, model.nv);
            assert_close(
                flat(&(&data.mass_matrix * inv)),
                flat(&ident),
                1e-11,
                "M M⁻¹ = I",
            );
        }
    }
}

#[test]
fn cholesky_reports_the_failing_pivot() {
    let mut a = DMatrix::from_row_slice(3, 3, &[4.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0]);
    let err = cholesky_in_place(&mut a).unwrap_err();
    assert_eq!(err.pivot, 1);
    assert!(err.to_string().contains("pivot 1"), "{err}");
    let mut nan = DMatrix::from_element(2, 2, f64::NAN);
    assert!(matches!(
        cholesky_in_place(&mut nan),
        Err(NotPositiveDefinite { pivot: 0, .. })
    ));
    let mut neg = DMatrix::from_diagonal(&DVector::from_vec(vec![1.0, -1.0]));
    assert!(cholesky_in_place(&mut neg).is_err());
}

#[test]
fn cholesky_of_every_size_path() {
    // n ≤ 8: sizes fixed at compile time; n ≤ 16: stack scratch; n > 16: general path
    let mut rng = Rng::new(35);
    for n in [1, 2, 3, 5, 7, 8, 9, 16, 17, 40] {
        let b = DMatrix::from_fn(n, n, |_, _| rng.uniform(-1.0, 1.0));
        let m = &b * b.transpose() + DMatrix::identity(n, n) * 0.5;
        let mut l = m.clone();
        cholesky_in_place(&mut l).unwrap();
        assert_close(
            flat(&(&l * l.transpose())),
            flat(&m),
            1e-13,
            &format!("L Lᵀ = M, n = {n}"),
        );
        let expected = m.clone().cholesky().unwrap().l();
        assert_close(
            flat(&l),
            flat(&expected),
            1e-12,
            &format!("same factor as nalgebra, n = {n}"),
        );
        let mut into = DMatrix::from_element(n, n, f64::NAN);
        cholesky_into(&m, &mut into).unwrap();
        assert_eq!(into, l, "out-of-place factor, n = {n}");
        let rhs = rng.vec(n, -1.0, 1.0);
        let mut x = rhs.clone();
        cholesky_solve_in_place(&l, &mut x);
        assert_close(
            (&m * dvec(&x)).as_slice(),
            &rhs,
            1e-12,
            &format!("M x = b, n = {n}"),
        );
        // only the lower triangle is read
        let mut lower_only = m.clone();
        for j in 0..n {
            for i in 0..j {
                lower_only[(i, j)] = f64::NAN;
            }
        }
        cholesky_in_place(&mut lower_only).unwrap();
        assert_eq!(lower_only, l, "n = {n}");
    }
}
