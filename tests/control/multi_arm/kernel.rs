//! `multi_arm::kernel::ArmKernel` (the fixed-size per-arm step the controller runs) against the
//! dynamic path it replaces (`compute_all_terms`, `factor_mass_matrix`,
//! `InnerLoop::read_end_effector`, `InnerLoop::torque`): the same end-effector state, sensor pose,
//! g(q), diagonal of M, singularity report and torque, over a sequence of steps (the σ_min
//! estimate is warm-started from step to step in both), for the exact sizes 6 and 7 and the
//! capacity path (12 joints).

use super::helpers::{Rng, load_iiwa, load_iiwa6, repo_dir};
use nalgebra::DVector;
use tandem::control::multi_arm::inner_loop::{
    InnerLoop, InnerLoopGains, InnerLoopReport, NullSpaceParams, SingularityParams,
};
use tandem::control::multi_arm::kernel::ArmKernel;
use tandem::dynamics::spatial::{Mat3, Pose, Vec6};
use tandem::dynamics::{Data, Model, compute_all_terms, factor_mass_matrix, load_urdf_file};

/// Worst |a − b| / max(1, max |b|).
fn rel(a: &[f64], b: &[f64]) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    d / b.iter().map(|y| y.abs()).fold(1.0, f64::max)
}

fn inner_loop(model: &Model, frame: usize, rng: &mut Rng, threshold: f64) -> InnerLoop {
    let n = model.nv;
    let gains = InnerLoopGains {
        kp_pos: Mat3::identity() * 400.0,
        kv_pos: Mat3::identity() * 40.0,
        kp_ori: Mat3::identity() * 800.0,
        kv_ori: Mat3::identity() * 40.0,
    };
    let null_space = NullSpaceParams {
        stiffness: DVector::from_fn(n, |_, _| rng.uniform(5.0, 20.0)),
        damping: DVector::from_fn(n, |_, _| rng.uniform(1.0, 4.0)),
        posture: DVector::from_fn(n, |_, _| rng.uniform(-1.0, 1.0)),
    };
    InnerLoop::new(
        model,
        frame,
        gains,
        null_space,
        SingularityParams {
            sigma_threshold: threshold,
            max_damping: 0.05,
        },
    )
}

/// Runs `steps` steps of both paths on a smooth random joint motion; returns the worst relative
/// difference over all compared quantities.
fn compare(mut model: Model, flange: &str, seed: u64, threshold: f64) -> f64 {
    let n = model.nv;
    // a control frame rotated and offset from the flange, as the controller adds for a grasp
    let placement = Pose::from_xyz_rpy([0.01, -0.02, 0.08], [0.3, -0.5, 1.1]);
    let control = model.add_frame("control", flange, placement).unwrap();
    let sensor = model.frame_id(flange).unwrap();
    let mut rng = Rng(seed);
    let mut inner_ref = inner_loop(&model, control, &mut rng, threshold);
    let mut inner_fix = inner_ref.clone();
    let mut data = Data::new(&model);
    let mut kernel = ArmKernel::new(&model, control, sensor).expect("kernel builds");
    let (mut tau_ref, mut tau_fix) = (DVector::zeros(n), DVector::zeros(n));
    let q0: Vec<f64> = (0..n).map(|_| rng.uniform(-1.2, 1.2)).collect();
    let freq: Vec<f64> = (0..n).map(|_| rng.uniform(0.5, 2.0)).collect();
    let mut worst = 0.0f64;
    let mut max_tau = 0.0f64;
    for step in 0..200 {
        let t = step as f64 * 1e-2;
        let q: Vec<f64> = (0..n).map(|i| q0[i] + 0.4 * (freq[i] * t).sin()).collect();
        let dq: Vec<f64> = (0..n)
            .map(|i| 0.4 * freq[i] * (freq[i] * t).cos())
            .collect();
        let a = Vec6::from_fn(|_, _| rng.uniform(-3.0, 3.0));
        let h = Vec6::from_fn(|_, _| rng.uniform(-10.0, 10.0));

        compute_all_terms(&model, &mut data, &q, &dq);
        factor_mass_matrix(&mut data).expect("M positive definite");
        let ee_ref = inner_ref.read_end_effector(&model, &data);
        let ee_fix = kernel
            .evaluate(&inner_fix, &q, &dq)
            .expect("M positive definite");
        let mut e = |a: &[f64], b: &[f64]| worst = worst.max(rel(a, b));
        e(ee_fix.pose.rot.as_slice(), ee_ref.pose.rot.as_slice());
        e(ee_fix.pose.pos.as_slice(), ee_ref.pose.pos.as_slice());
        e(&[ee_fix.quat.eta], &[ee_ref.quat.eta]);
        e(ee_fix.quat.eps.as_slice(), ee_ref.quat.eps.as_slice());
        e(ee_fix.twist.as_slice(), ee_ref.twist.as_slice());
        e(ee_fix.bias.as_slice(), ee_ref.bias.as_slice());
        let sp = kernel.sensor_pose();
        e(sp.rot.as_slice(), data.frame_pose[sensor].rot.as_slice());
        e(sp.pos.as_slice(), data.frame_pose[sensor].pos.as_slice());
        e(kernel.gravity_torque(), data.gravity_torque.as_slice());
        let diag: Vec<f64> = (0..n).map(|i| kernel.mass_diagonal(i)).collect();
        let diag_ref: Vec<f64> = (0..n).map(|i| data.mass_matrix[(i, i)]).collect();
        e(&diag, &diag_ref);

        // the quaternion memory of both inner loops advances identically
        let reference = tandem::control::multi_arm::motion::Motion {
            pos: ee_ref.pose.pos,
            quat: ee_ref.quat,
            ..Default::default()
        };
        let _ = inner_ref.resolved_acceleration(&ee_ref, &reference);
        let _ = inner_fix.resolved_acceleration(&ee_fix, &reference);
        let (mut rep_ref, mut rep_fix) = (InnerLoopReport::default(), InnerLoopReport::default());
        inner_ref
            .torque(
                &data,
                &q,
                &dq,
                &a,
                &ee_ref.bias,
                &h,
                &mut tau_ref,
                &mut rep_ref,
            )
            .expect("reference torque");
        kernel
            .torque(
                &mut inner_fix,
                &q,
                &dq,
                &a,
                &ee_fix.bias,
                &h,
                &mut tau_fix,
                &mut rep_fix,
            )
            .expect("kernel torque");
        e(tau_fix.as_slice(), tau_ref.as_slice());
        e(
            &[rep_fix.sigma_min, rep_fix.manipulability, rep_fix.damping],
            &[rep_ref.sigma_min, rep_ref.manipulability, rep_ref.damping],
        );
        e(
            inner_fix.singular_vector.as_slice(),
            inner_ref.singular_vector.as_slice(),
        );
        assert_eq!(rep_fix.near_singular, rep_ref.near_singular);
        max_tau = max_tau.max(tau_ref.amax());
    }
    assert!(
        max_tau > 1.0,
        "the comparison saw non-trivial torques ({max_tau} N.m)"
    );
    worst
}

#[test]
fn kernel_matches_the_dynamic_path() {
    let chain12 =
        load_urdf_file(&repo_dir().join("bench/models/chain12.urdf")).expect("chain12 loads");
    assert_eq!(chain12.nv, 12);
    let cases: [(&str, Model, &str); 3] = [
        ("iiwa14", load_iiwa(), "iiwa_link_ee"),
        ("iiwa14 6 joints", load_iiwa6(), "iiwa_link_ee"),
        ("chain12", chain12, "tool"),
    ];
    for (name, model, flange) in cases {
        // without and with the singularity damping active (threshold above every σ_min seen)
        for threshold in [1e-3, 10.0] {
            let worst = compare(model.clone(), flange, 5, threshold);
            println!(
                "{name} (σ threshold {threshold}): kernel vs dynamic path, worst relative difference {worst:.1e}"
            );
            assert!(worst < 1e-12, "{name}, threshold {threshold}: {worst:e}");
        }
    }
}
