//! `dynamics::fixed::FixedArm` against `compute_all_terms` (same quantities, different
//! arrangement of the sweeps and different storage), on every test model (chains, the branched
//! tree with prismatic and skewed joints, the cart-pole), through both its exact-size and its
//! capacity paths; and its Cholesky factor and solves against M itself.

use super::support::*;
use tandem::dynamics::fixed::{EXACT_MAX, FixedArm};
use tandem::dynamics::*;

/// Worst relative difference of every quantity at `STATES` random states of `model`, with the
/// fixed-size pass of capacity N; and, apart, the worst error of the solve M⁻¹ (M x) = x, which
/// is amplified by the condition number of M.
fn compare<const N: usize>(model: &Model, frame: usize, seed: u64) -> (f64, f64) {
    let mut data = Data::new(model);
    let mut arm = FixedArm::<N>::new(model).expect("fits");
    let n = model.nv;
    let body = model.frames[frame].body.expect("frame on a moving body");
    let mut rng = Rng::new(seed);
    let mut worst = 0.0f64;
    let mut worst_solve = 0.0f64;
    let mut jac_ref = nalgebra::DMatrix::zeros(6, n);
    let mut jac = [[0.0; N]; 6];
    for _ in 0..STATES {
        let (q, v, _) = rng.state(model);
        compute_all_terms(model, &mut data, &q, &v);
        arm.compute(&q, &v);
        let mut e = |a: &[f64], b: &[f64]| worst = worst.max(err(a, b));
        for i in 0..n {
            let p = arm.body_pose(i);
            e(p.rot.as_slice(), data.body_pose[i].rot.as_slice());
            e(p.pos.as_slice(), data.body_pose[i].pos.as_slice());
            e(arm.axis[i].as_slice(), data.axis_world[i].as_slice());
            e(arm.omega[i].as_slice(), data.omega[i].as_slice());
            e(arm.vel[i].as_slice(), data.vel[i].as_slice());
            e(arm.alpha_bias[i].as_slice(), data.alpha_bias[i].as_slice());
            e(arm.acc_bias[i].as_slice(), data.acc_bias[i].as_slice());
            let row: Vec<f64> = (0..n)
                .map(|j| {
                    if j <= i {
                        arm.mass[i][j]
                    } else {
                        arm.mass[j][i]
                    }
                })
                .collect();
            let row_ref: Vec<f64> = (0..n).map(|j| data.mass_matrix[(i, j)]).collect();
            e(&row, &row_ref);
        }
        e(&arm.nle[..n], data.nle.as_slice());
        e(&arm.gravity_torque[..n], data.gravity_torque.as_slice());
        // frame Jacobian, twist and J̇q̇ of the frame's origin
        let point = data.frame_pose[frame].pos;
        frame_jacobian(model, &data, frame, &mut jac_ref);
        arm.point_jacobian(body, &point, &mut jac);
        for r in 0..6 {
            let row_ref: Vec<f64> = (0..n).map(|j| jac_ref[(r, j)]).collect();
            e(&jac[r][..n], &row_ref);
        }
        e(
            arm.point_velocity(body, &point).as_slice(),
            frame_velocity(model, &data, frame).as_slice(),
        );
        e(
            arm.point_bias_acceleration(body, &point).as_slice(),
            frame_bias_acceleration(model, &data, frame).as_slice(),
        );
        // Cholesky: L Lᵀ = M, and M⁻¹ (M x) = x
        arm.factor().expect("M positive definite");
        let mut llt = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                llt[i * n + j] = (0..=i.min(j))
                    .map(|k| arm.chol[i][k] * arm.chol[j][k])
                    .sum();
            }
        }
        let m: Vec<f64> = (0..n * n)
            .map(|k| data.mass_matrix[(k / n, k % n)])
            .collect();
        e(&llt, &m);
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin() + 0.3).collect();
        let mut b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| data.mass_matrix[(i, j)] * x[j]).sum())
            .collect();
        arm.solve(&mut b);
        worst_solve = worst_solve.max(err(&b, &x));
    }
    (worst, worst_solve)
}

/// Every test model through the exact-size path (N = nv) and through a capacity of 16.
#[test]
fn fixed_pass_matches_compute_all_terms() {
    for (name, frame) in MODELS {
        let model = load(name);
        let f = model.frame_id(frame).unwrap();
        let capacity = compare::<16>(&model, f, 11);
        let exact = match model.nv {
            2 => compare::<2>(&model, f, 12),
            3 => compare::<3>(&model, f, 12),
            4 => compare::<4>(&model, f, 12),
            5 => compare::<5>(&model, f, 12),
            6 => compare::<6>(&model, f, 12),
            7 => compare::<7>(&model, f, 12),
            n => panic!("add an exact size for {n} joints"),
        };
        println!(
            "{name}: fixed pass vs compute_all_terms, worst relative difference exact {:.1e}, capacity {:.1e}; \
             solve M⁻¹(M x) exact {:.1e}, capacity {:.1e}",
            exact.0, capacity.0, exact.1, capacity.1
        );
        assert!(
            exact.0 < 1e-13 && capacity.0 < 1e-13,
            "{name}: {exact:?} / {capacity:?}"
        );
        // the solve error grows with cond(M): about 1e-12 on the iiwa at these states
        assert!(
            exact.1 < 1e-10 && capacity.1 < 1e-10,
            "{name}: solve {exact:?} / {capacity:?}"
        );
    }
}

/// A model larger than an exact size or the capacity is refused, not truncated.
#[test]
fn fixed_pass_rejects_a_model_of_another_size() {
    let model = load("iiwa14");
    assert!(FixedArm::<6>::new(&model).is_err());
    assert!(FixedArm::<8>::new(&model).is_err());
    assert!(FixedArm::<EXACT_MAX>::new(&load("planar3")).is_err());
    assert!(FixedArm::<16>::new(&model).is_ok());
}

/// A non-positive-definite M is reported with its pivot.
#[test]
fn fixed_factor_reports_a_failing_pivot() {
    let model = load("planar3");
    let mut arm = FixedArm::<3>::new(&model).unwrap();
    arm.compute(&[0.1, 0.2, 0.3], &[0.0; 3]);
    arm.mass[1][1] = -1.0;
    let e = arm.factor().unwrap_err();
    assert_eq!(e.pivot, 1);
}
