//! `dynamics::fixed_lanes::FixedArmPair` (two arms of one model, one per SIMD lane) against two
//! scalar `FixedArm`s, each at its own lane's state: every output of `compute`, `factor` and the
//! point Jacobian / twist / J̇q̇, on every test model (iiwa14, planar3, planar6, the branched tree
//! with prismatic and skewed joints, the cart-pole); and a failing Cholesky pivot reported for its
//! lane only.

use super::support::*;
use tandem::dynamics::fixed::FixedArm;
use tandem::dynamics::fixed_lanes::{FixedArmPair, L2, V3L, lane6};
use tandem::dynamics::*;

/// Relative tolerance of every lane against its scalar pass (same algorithm, a few sums in
/// another order).
const TOL: f64 = 1e-12;

fn lane_of(x: &[L2], k: usize) -> Vec<f64> {
    x.iter().map(|v| v.lane(k)).collect()
}

/// Worst `err` of every output over `STATES` pairs of different random states.
fn compare<const N: usize>(model: &Model, frame: usize, seed: u64) -> f64 {
    let mut pair = FixedArmPair::<N>::new(model).expect("exact size");
    let mut arms = [
        FixedArm::<N>::new(model).unwrap(),
        FixedArm::<N>::new(model).unwrap(),
    ];
    let body = model.frames[frame].body.expect("frame on a moving body");
    let placement = model.frames[frame].placement;
    let mut rng = Rng::new(seed);
    let mut worst = 0.0f64;
    let mut jac = [[[0.0; N]; 6]; 2];
    let mut jac_pair = [[L2::ZERO; N]; 6];
    for _ in 0..STATES {
        let (q0, v0, _) = rng.state(model);
        let (q1, v1, _) = rng.state(model);
        assert_ne!(q0, q1);
        pair.compute([&q0, &q1], [&v0, &v1]);
        let status = pair.factor();
        arms[0].compute(&q0, &v0);
        arms[1].compute(&q1, &v1);
        // the lanes really hold different states
        assert!(err(&lane_of(&pair.nle, 0), &lane_of(&pair.nle, 1)) > 1e-6);
        let mut e = |a: &[f64], b: &[f64]| worst = worst.max(err(a, b));
        let mut points = [Vec3::zeros(); 2];
        for (k, arm) in arms.iter_mut().enumerate() {
            arm.factor().expect("M positive definite");
            assert!(status[k].is_ok(), "lane {k}: {:?}", status[k]);
            for i in 0..N {
                let (p, p_ref) = (pair.body_pose(k, i), arm.body_pose(i));
                e(p.rot.as_slice(), p_ref.rot.as_slice());
                e(p.pos.as_slice(), p_ref.pos.as_slice());
                e(pair.axis[i].lane(k).as_slice(), arm.axis[i].as_slice());
                e(pair.omega[i].lane(k).as_slice(), arm.omega[i].as_slice());
                e(pair.vel[i].lane(k).as_slice(), arm.vel[i].as_slice());
                e(
                    pair.alpha_bias[i].lane(k).as_slice(),
                    arm.alpha_bias[i].as_slice(),
                );
                e(
                    pair.acc_bias[i].lane(k).as_slice(),
                    arm.acc_bias[i].as_slice(),
                );
                e(&lane_of(&pair.mass[i][..=i], k), &arm.mass[i][..=i]);
                e(&lane_of(&pair.chol[i][..=i], k), &arm.chol[i][..=i]);
            }
            e(&lane_of(&pair.nle, k), &arm.nle);
            e(&lane_of(&pair.gravity_torque, k), &arm.gravity_torque);
            e(&lane_of(&pair.chol_inv_diag, k), &arm.chol_inv_diag);
            let pose = arm.body_pose(body).compose(&placement);
            points[k] = pose.pos;
            arm.point_jacobian(body, &pose.pos, &mut jac[k]);
        }
        // the frame's origin, each lane at its own pose
        let point = V3L::pack(&points[0], &points[1]);
        pair.point_jacobian(body, &point, &mut jac_pair);
        let twist = pair.point_velocity(body, &point);
        let bias = pair.point_bias_acceleration(body, &point);
        for (k, arm) in arms.iter().enumerate() {
            for r in 0..6 {
                e(&lane_of(&jac_pair[r], k), &jac[k][r]);
            }
            e(
                lane6(&twist, k).as_slice(),
                arm.point_velocity(body, &points[k]).as_slice(),
            );
            e(
                lane6(&bias, k).as_slice(),
                arm.point_bias_acceleration(body, &points[k]).as_slice(),
            );
        }
    }
    worst
}

#[test]
fn lane_pair_matches_two_scalar_passes() {
    for (name, frame) in MODELS {
        let model = load(name);
        let f = model.frame_id(frame).unwrap();
        let worst = match model.nv {
            2 => compare::<2>(&model, f, 21),
            3 => compare::<3>(&model, f, 21),
            5 => compare::<5>(&model, f, 21),
            6 => compare::<6>(&model, f, 21),
            7 => compare::<7>(&model, f, 21),
            n => panic!("add an exact size for {n} joints"),
        };
        println!("{name}: lane pair vs two FixedArm, worst relative difference {worst:.1e}");
        assert!(worst <= TOL, "{name}: {worst:.3e}");
    }
}

/// Only exact sizes: a model of another joint count is refused.
#[test]
fn lane_pair_rejects_a_model_of_another_size() {
    let model = load("iiwa14");
    assert!(FixedArmPair::<6>::new(&model).is_err());
    assert!(FixedArmPair::<8>::new(&model).is_err());
    assert!(FixedArmPair::<16>::new(&model).is_err());
    assert!(FixedArmPair::<7>::new(&model).is_ok());
}

/// A non-positive-definite (or NaN) M in one lane is reported for that lane, with the scalar
/// pass's pivot and value; the other lane's factor is the scalar one.
#[test]
fn lane_pair_reports_a_failing_pivot_per_lane() {
    let model = load("iiwa14");
    let mut pair = FixedArmPair::<7>::new(&model).unwrap();
    let mut arm = FixedArm::<7>::new(&model).unwrap();
    let mut rng = Rng::new(5);
    let q = [rng.q(&model), rng.q(&model)];
    let v = [rng.vec(7, -2.0, 2.0), rng.vec(7, -2.0, 2.0)];
    for (bad, pivot, value) in [(1, 3, -1.0), (0, 5, f64::NAN), (1, 0, 0.0)] {
        pair.compute([&q[0], &q[1]], [&v[0], &v[1]]);
        pair.mass[pivot][pivot].0[bad] = value;
        let status = pair.factor();
        let good = 1 - bad;
        // scalar reference of the failing lane
        arm.compute(&q[bad], &v[bad]);
        arm.mass[pivot][pivot] = value;
        let expected = arm.factor().unwrap_err();
        let got = status[bad].unwrap_err();
        assert_eq!(got.pivot, expected.pivot, "lane {bad}");
        assert!(
            (got.value - expected.value).abs() <= TOL * expected.value.abs().max(1.0)
                || (got.value.is_nan() && expected.value.is_nan()),
            "lane {bad}: {got:?} vs {expected:?}"
        );
        assert!(
            status[good].is_ok(),
            "lane {good} must not fail: {:?}",
            status[good]
        );
        arm.compute(&q[good], &v[good]);
        arm.factor().unwrap();
        for i in 0..7 {
            assert_close(
                &lane_of(&pair.chol[i][..=i], good),
                &arm.chol[i][..=i],
                TOL,
                "good lane's L",
            );
        }
    }
}
