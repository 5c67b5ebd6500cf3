//! Inner motion loop (eqs. 8-11): task acceleration realised exactly, null-space property,
//! reduction to eq. (8) for six joints, damped least squares at a singularity, a closed loop
//! on the iiwa14 simulated by forward dynamics, and the short-way quaternion error (eq. 11).

use super::helpers::{Rng, load_iiwa, load_iiwa6};
use nalgebra::{DMatrix, DVector};
use tandem::control::multi_arm::inner_loop::{
    EndEffectorState, InnerLoop, InnerLoopGains, InnerLoopReport, NullSpaceParams,
    SingularityParams,
};
use tandem::control::multi_arm::motion::Motion;
use tandem::control::multi_arm::orientation::Quaternion;
use tandem::control::multi_arm::trajectory::QuinticSegment;
use tandem::dynamics::spatial::{Mat3, Pose, Vec3, Vec6};
use tandem::dynamics::{Data, Model, compute_all_terms, factor_mass_matrix, forward_dynamics};

fn gains(wn: f64) -> InnerLoopGains {
    InnerLoopGains {
        kp_pos: Mat3::identity() * wn * wn,
        kv_pos: Mat3::identity() * 2.0 * wn,
        kp_ori: Mat3::identity() * 2.0 * wn * wn,
        kv_ori: Mat3::identity() * 2.0 * wn,
    }
}

fn null_space(n: usize, k: f64, d: f64, posture: &[f64]) -> NullSpaceParams {
    NullSpaceParams {
        stiffness: DVector::from_element(n, k),
        damping: DVector::from_element(n, d),
        posture: DVector::from_column_slice(posture),
    }
}

/// Damping only within 1e-3 of a singularity (for the exactness checks).
fn exact() -> SingularityParams {
    SingularityParams {
        sigma_threshold: 1e-3,
        max_damping: 0.1,
    }
}

/// Torque for a given task acceleration `a` and wrench `h` at the current state.
fn torque(
    model: &Model,
    data: &mut Data,
    inner: &mut InnerLoop,
    q: &[f64],
    dq: &[f64],
    a: &Vec6,
    h: &Vec6,
) -> (DVector<f64>, InnerLoopReport) {
    compute_all_terms(model, data, q, dq);
    factor_mass_matrix(data).unwrap();
    let ee = inner.read_end_effector(model, data);
    let mut tau = DVector::zeros(model.nv);
    let mut rep = InnerLoopReport::default();
    inner
        .torque(data, q, dq, a, &ee.bias, h, &mut tau, &mut rep)
        .unwrap();
    (tau, rep)
}

fn random_state(rng: &mut Rng, model: &Model) -> (Vec<f64>, Vec<f64>) {
    let q = model
        .joints
        .iter()
        .map(|j| rng.uniform(j.limits.lower * 0.8, j.limits.upper * 0.8))
        .collect();
    let dq = (0..model.nv).map(|_| rng.uniform(-1.0, 1.0)).collect();
    (q, dq)
}

/// Applying τ to the arm under the wrench h gives J q̈ + J̇ q̇ = a exactly, and the posture
/// torque's contribution τ_n satisfies J M⁻¹ τ_n = 0.
#[test]
fn task_acceleration_and_null_space_property() {
    let model = load_iiwa();
    let frame = model.frame_id("iiwa_link_ee").unwrap();
    let mut data = Data::new(&model);
    let mut sim = Data::new(&model);
    let mut rng = Rng(8);
    let (mut worst_task, mut worst_null, mut tested) = (0.0f64, 0.0f64, 0);
    for _ in 0..100 {
        let (q, dq) = random_state(&mut rng, &model);
        let posture: Vec<f64> = (0..7).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let mut with_null = InnerLoop::new(
            &model,
            frame,
            gains(30.0),
            null_space(7, 50.0, 8.0, &posture),
            exact(),
        );
        let mut without = InnerLoop::new(
            &model,
            frame,
            gains(30.0),
            null_space(7, 0.0, 0.0, &posture),
            exact(),
        );
        let a = Vec6::from_iterator(rng.vec3(2.0).iter().chain(rng.vec3(3.0).iter()).copied());
        let h = Vec6::from_iterator(rng.vec3(20.0).iter().chain(rng.vec3(2.0).iter()).copied());
        let (tau, rep) = torque(&model, &mut data, &mut with_null, &q, &dq, &a, &h);
        if rep.near_singular {
            continue;
        }
        tested += 1;
        let (tau0, _) = torque(&model, &mut data, &mut without, &q, &dq, &a, &h);
        // task: q̈ = M⁻¹(τ − Jᵀ h − C q̇ − g)
        let jac = with_null.jacobian.clone();
        let applied = &tau - jac.transpose() * DVector::from_column_slice(h.as_slice());
        let ddq = forward_dynamics(&model, &mut sim, &q, &dq, applied.as_slice())
            .unwrap()
            .clone();
        compute_all_terms(&model, &mut data, &q, &dq);
        let bias = tandem::dynamics::frame_bias_acceleration(&model, &data, frame);
        let achieved = &jac * &ddq + DVector::from_column_slice(bias.as_slice());
        worst_task =
            worst_task.max((achieved - DVector::from_column_slice(a.as_slice())).amax() / a.amax());
        // null space: τ_n = τ − τ(K₀ = D₀ = 0) = (I − Jᵀ J̄ᵀ) τ₀
        let tau_n = &tau - &tau0;
        factor_mass_matrix(&mut data).unwrap();
        let mut minv_tn = tau_n.clone();
        tandem::linalg::cholesky_solve_in_place(&data.mass_chol, minv_tn.as_mut_slice());
        let leak = (&jac * minv_tn).amax();
        // scale: the task acceleration the raw posture torque τ₀ would cause, |J M⁻¹ τ₀|
        let mut minv_t0 =
            DVector::from_iterator(7, (0..7).map(|i| 50.0 * (posture[i] - q[i]) - 8.0 * dq[i]));
        tandem::linalg::cholesky_solve_in_place(&data.mass_chol, minv_t0.as_mut_slice());
        let scale = (&jac * minv_t0).amax();
        worst_null = worst_null.max(leak / scale);
        assert!(
            tau_n.amax() > 1e-3,
            "the posture torque is not trivially zero"
        );
    }
    println!(
        "{tested} random iiwa14 states: max |J q̈ + J̇q̇ − a|/|a| = {worst_task:.2e}, max |J M⁻¹ τ_n|/|J M⁻¹ τ₀| = {worst_null:.2e}"
    );
    assert!(tested > 80);
    assert!(worst_task < 1e-9 && worst_null < 1e-10);
}

/// For six joints the generalised law is eq. (8): τ = M J⁻¹ (a − J̇q̇) + C q̇ + g + Jᵀ h, and the
/// posture torque has no effect.
#[test]
fn six_joints_reduce_to_eq8() {
    let model = load_iiwa6();
    let frame = model.frame_id("iiwa_link_ee").unwrap();
    let mut data = Data::new(&model);
    let mut rng = Rng(6);
    let mut worst = 0.0f64;
    let mut tested = 0;
    for _ in 0..50 {
        let (q, dq) = random_state(&mut rng, &model);
        let mut inner = InnerLoop::new(
            &model,
            frame,
            gains(30.0),
            null_space(6, 80.0, 10.0, &[0.3; 6]),
            exact(),
        );
        let a = Vec6::from_iterator(rng.vec3(2.0).iter().chain(rng.vec3(3.0).iter()).copied());
        let h = Vec6::from_iterator(rng.vec3(20.0).iter().chain(rng.vec3(2.0).iter()).copied());
        let (tau, rep) = torque(&model, &mut data, &mut inner, &q, &dq, &a, &h);
        if rep.near_singular {
            continue;
        }
        tested += 1;
        compute_all_terms(&model, &mut data, &q, &dq);
        let bias = tandem::dynamics::frame_bias_acceleration(&model, &data, frame);
        let jac = inner.jacobian.clone();
        let jinv = jac.clone().try_inverse().unwrap();
        let eq8 = &data.mass_matrix * jinv * DVector::from_column_slice((a - bias).as_slice())
            + &data.nle
            + jac.transpose() * DVector::from_column_slice(h.as_slice());
        worst = worst.max((&tau - &eq8).amax() / eq8.amax());
    }
    println!("6-joint arm, {tested} states: max |τ − eq. 8|/|τ| = {worst:.2e}");
    assert!(tested > 30 && worst < 1e-9);
}

/// At the stretched-out configuration (a singularity) the arm is flagged, the damping is at its
/// maximum and the torque is finite; the damping fades smoothly to zero at the threshold.
#[test]
fn damped_least_squares_near_singularity() {
    let model = load_iiwa();
    let frame = model.frame_id("iiwa_link_ee").unwrap();
    let mut data = Data::new(&model);
    let sp = SingularityParams::default();
    let mut inner = InnerLoop::new(
        &model,
        frame,
        gains(30.0),
        null_space(7, 10.0, 2.0, &[0.0; 7]),
        sp,
    );
    let a = Vec6::new(0.5, 0.2, -0.3, 0.1, 0.0, 0.2);
    let (tau, rep) = torque(
        &model,
        &mut data,
        &mut inner,
        &[0.0; 7],
        &[0.0; 7],
        &a,
        &Vec6::zeros(),
    );
    assert!(rep.near_singular && rep.manipulability < 1e-12 && rep.sigma_min < 1e-6);
    assert!((rep.damping - sp.max_damping).abs() < 1e-12);
    assert!(tau.iter().all(|x| x.is_finite()));
    println!(
        "stretched iiwa14: manipulability {:.1e}, λ² = {}, |τ|max = {:.1} N.m",
        rep.manipulability,
        rep.damping,
        tau.amax()
    );
    // sweep the elbow from straight to bent: σ_min grows, λ² falls to 0 continuously; the warm
    // started σ_min estimate follows the SVD
    let mut prev_damping = f64::INFINITY;
    let mut crossed = false;
    let mut worst_sigma = 0.0f64;
    for i in 0..=200 {
        let q4 = -1.2 * i as f64 / 200.0;
        let q = [0.0, 0.4, 0.0, q4, 0.0, 0.6, 0.0];
        let (tau, rep) = torque(
            &model,
            &mut data,
            &mut inner,
            &q,
            &[0.0; 7],
            &a,
            &Vec6::zeros(),
        );
        assert!(tau.iter().all(|x| x.is_finite()));
        let svd = inner.jacobian.clone().singular_values();
        let smin = svd.iter().copied().fold(f64::INFINITY, f64::min);
        if i > 0 {
            worst_sigma = worst_sigma.max((rep.sigma_min - smin).abs() / smin.max(1e-3));
        }
        assert!(
            rep.damping <= prev_damping + 1e-12,
            "damping grows while leaving the singularity"
        );
        assert!(rep.damping <= prev_damping.min(sp.max_damping) + 1e-12);
        if prev_damping > 0.0 && rep.damping == 0.0 {
            crossed = true;
            assert!(rep.sigma_min >= sp.sigma_threshold);
        }
        prev_damping = rep.damping;
    }
    println!(
        "elbow sweep: warm-started σ_min estimate vs SVD, max relative error {worst_sigma:.1e}"
    );
    assert!(crossed, "the sweep leaves the damped region");
    assert!(worst_sigma < 1e-3);
}

/// One iiwa14 simulated with forward dynamics (semi-implicit Euler, 0.25 ms) under the inner loop
/// alone at 1 ms (torque held between control steps): tracking a 0.2 m, 60° quintic in 2 s.
#[test]
fn closed_loop_single_arm_tracking() {
    let model = load_iiwa();
    let frame = model.frame_id("iiwa_link_ee").unwrap();
    let mut data = Data::new(&model);
    let mut sim = Data::new(&model);
    let mut q = vec![0.1, 0.6, -0.1, -1.3, 0.2, 0.9, 0.3];
    let mut dq = vec![0.0; 7];
    let mut inner = InnerLoop::new(
        &model,
        frame,
        gains(30.0),
        null_space(7, 20.0, 5.0, &q),
        SingularityParams::default(),
    );
    compute_all_terms(&model, &mut data, &q, &dq);
    let start = data.frame_pose[frame];
    let q_start = Quaternion::from_rotation_matrix(&start.rot);
    let axis = Vec3::new(0.3, 0.9, -0.3).normalize();
    let goal_q = Quaternion::from_axis_angle(&axis, 60f64.to_radians()).mul(&q_start);
    let seg = QuinticSegment::new(
        start.pos,
        q_start,
        start.pos + Vec3::new(-0.1, 0.15, 0.0866),
        goal_q,
        2.0,
    );
    let (dt, sub) = (1e-3, 4);
    let mut tau = DVector::zeros(7);
    let mut rep = InnerLoopReport::default();
    let (mut max_ep, mut max_eo) = (0.0f64, 0.0f64);
    let steps = 3000;
    for n in 0..steps {
        let t = n as f64 * dt;
        compute_all_terms(&model, &mut data, &q, &dq);
        factor_mass_matrix(&mut data).unwrap();
        let ee = inner.read_end_effector(&model, &data);
        let reference: Motion = seg.evaluate(t);
        let (a, r) = inner.resolved_acceleration(&ee, &reference);
        rep.pos_error = r.pos_error;
        rep.ori_error = r.ori_error;
        inner
            .torque(
                &data,
                &q,
                &dq,
                &a,
                &ee.bias,
                &Vec6::zeros(),
                &mut tau,
                &mut rep,
            )
            .unwrap();
        max_ep = max_ep.max(rep.pos_error.norm());
        max_eo = max_eo.max(2.0 * rep.ori_error.norm());
        for _ in 0..sub {
            let ddq = forward_dynamics(&model, &mut sim, &q, &dq, tau.as_slice()).unwrap();
            for i in 0..7 {
                dq[i] += ddq[i] * dt / sub as f64;
                q[i] += dq[i] * dt / sub as f64;
            }
        }
    }
    compute_all_terms(&model, &mut data, &q, &dq);
    let end = data.frame_pose[frame];
    let final_ep = (end.pos - seg.evaluate(10.0).pos).norm();
    let final_eo = Quaternion::from_rotation_matrix(&end.rot)
        .relative_to_self(&goal_q)
        .angle();
    println!(
        "single iiwa14, 0.2 m + 60 deg in 2 s, inner loop at 1 kHz: max error during motion {:.3} mm / {:.4} deg; after 1 s hold {:.2e} m / {:.2e} deg",
        max_ep * 1e3,
        max_eo.to_degrees(),
        final_ep,
        final_eo.to_degrees(),
    );
    assert!(max_ep < 1e-3 && max_eo.to_degrees() < 0.1);
    assert!(final_ep < 1e-5 && final_eo.to_degrees() < 1e-3);
    let _ = DMatrix::<f64>::zeros(1, 1);
}

/// A reference turned by `theta` about the base z axis from the measured orientation `q_m`:
/// Q_kr = exp(θ z) * Q_k, with fixed velocities and accelerations.
fn turned_reference(q_m: &Quaternion, theta: f64, rng_seed: u64) -> Motion {
    let mut rng = Rng(rng_seed);
    Motion {
        pos: rng.vec3(0.5),
        quat: Quaternion::from_axis_angle(&Vec3::z(), theta).mul(q_m),
        lin_vel: rng.vec3(0.1),
        ang_vel: rng.vec3(0.1),
        lin_acc: rng.vec3(0.1),
        ang_acc: rng.vec3(0.1),
    }
}

/// Issue 18 item 4: with the reference 200° away about z, a_ε after a fresh start equals a_ε after
/// a continuous history that swept the reference through 180° (bitwise), and it turns the short
/// way (−160° about z: a_ε,z < 0 with diagonal gains, zero rates).
#[test]
fn orientation_error_takes_the_short_way_past_180_degrees() {
    let model = load_iiwa();
    let frame = model.frame_id("iiwa_link_ee").unwrap();
    let mut rng = Rng(180);
    let mut g = gains(30.0);
    g.kp_ori = Mat3::from_diagonal(&Vec3::new(900.0, 1400.0, 1800.0));
    for _ in 0..10 {
        let q_m = rng.quaternion();
        let ee = EndEffectorState {
            pose: Pose {
                rot: q_m.to_rotation_matrix(),
                pos: rng.vec3(0.5),
            },
            quat: q_m,
            twist: Vec6::zeros(),
            bias: Vec6::zeros(),
        };
        let fresh_loop = || {
            InnerLoop::new(
                &model,
                frame,
                g,
                null_space(7, 0.0, 0.0, &[0.0; 7]),
                exact(),
            )
        };
        let goal = 200f64.to_radians();
        let (a_fresh, rep_fresh) =
            fresh_loop().resolved_acceleration(&ee, &turned_reference(&q_m, goal, 1));
        let mut inner = fresh_loop();
        let steps = 1000;
        for n in 0..=steps {
            let theta = goal * n as f64 / steps as f64;
            inner.resolved_acceleration(&ee, &turned_reference(&q_m, theta, 1));
        }
        let (a_hist, rep_hist) = inner.resolved_acceleration(&ee, &turned_reference(&q_m, goal, 1));
        assert_eq!(a_fresh, a_hist, "fresh start vs history through 180°");
        assert_eq!(rep_fresh.ori_error, rep_hist.ori_error);
        // short way: R_k ε = sin(−160°/2) z; with zero rates a_ε = ω̇_r + k_Vε ω_r + k_Pε R_k ε
        let e_o = rep_fresh.ori_error;
        assert!(
            (e_o - Vec3::z() * (-80f64.to_radians()).sin()).norm() < 1e-12,
            "{e_o:?}"
        );
        let reference = turned_reference(&q_m, goal, 1);
        let a_rate = reference.ang_acc + g.kv_ori * reference.ang_vel;
        assert!(
            a_fresh[5] - a_rate.z < 0.0
                && (a_fresh[5] - a_rate.z + 1800.0 * 80f64.to_radians().sin()).abs() < 1e-9
        );
    }
}

/// Negating the measured or the reference quaternion (the same orientations) gives bit-identical
/// accelerations and torques, period after period, including at exactly 180° (η = 0).
#[test]
fn quaternion_sign_flips_give_bit_identical_torques() {
    let model = load_iiwa();
    let frame = model.frame_id("iiwa_link_ee").unwrap();
    let mut data = Data::new(&model);
    let mut rng = Rng(181);
    let posture = [0.1, 0.4, -0.2, -1.2, 0.3, 0.8, 0.0];
    let new_loop = || {
        InnerLoop::new(
            &model,
            frame,
            gains(30.0),
            null_space(7, 20.0, 3.0, &posture),
            exact(),
        )
    };
    let mut loops = [new_loop(), new_loop(), new_loop(), new_loop()];
    let mut flips = 0;
    for n in 0..200 {
        let (q, dq) = random_state(&mut rng, &model);
        compute_all_terms(&model, &mut data, &q, &dq);
        factor_mass_matrix(&mut data).unwrap();
        let theta = rng.uniform(-1.2, 1.2) * std::f64::consts::PI;
        let ee0 = loops[0].read_end_effector(&model, &data);
        let mut reference = turned_reference(&ee0.quat, theta, n);
        reference.quat = Quaternion::from_axis_angle(&rng.unit_vec3(), theta).mul(&ee0.quat);
        if n % 10 == 0 {
            // exactly 180°: measured {1, 0}, reference {0, ±u}: η = ±0 in the error
            reference.quat = Quaternion::new(0.0, rng.unit_vec3());
        }
        let h = Vec6::from_fn(|_, _| rng.uniform(-5.0, 5.0));
        let mut out = Vec::new();
        for (i, inner) in loops.iter_mut().enumerate() {
            let mut ee = inner.read_end_effector(&model, &data);
            let mut r = reference;
            if n % 10 == 0 {
                ee.quat = Quaternion::IDENTITY;
                ee.pose.rot = Mat3::identity();
            }
            // loop 1 flips the measured sign, loop 2 the reference's, loop 3 both, each every other period
            let flip = n % 2 == 1 || n % 10 == 0;
            if flip && (i == 1 || i == 3) {
                ee.quat = ee.quat.negated();
                flips += 1;
            }
            if flip && (i == 2 || i == 3) {
                r.quat = r.quat.negated();
            }
            let (a, _) = inner.resolved_acceleration(&ee, &r);
            let mut tau = DVector::zeros(7);
            let mut rep = InnerLoopReport::default();
            inner
                .torque(&data, &q, &dq, &a, &ee.bias, &h, &mut tau, &mut rep)
                .unwrap();
            out.push((a, tau));
        }
        for (i, o) in out.iter().enumerate().skip(1) {
            let bits = |(a, t): &(Vec6, DVector<f64>)| {
                a.iter()
                    .chain(t.iter())
                    .map(|x| x.to_bits())
                    .collect::<Vec<_>>()
            };
            assert_eq!(bits(o), bits(&out[0]), "period {n}, loop {i}");
        }
    }
    assert!(flips > 100);
}
