//! Algebraic properties of the law at random states: J M⁻¹ τ_add = 0, the cancellation term,
//! Λ = (J M⁻¹ Jᵀ)⁻¹, J J̄ = I, N Jᵀ = 0; and the polar map against finite differences.

use super::common::*;
use nalgebra::{DMatrix, DVector};
use tandem::control::multi_point::*;

/// planar3 (paper), planar6 with two virtual points, iiwa14 with the elbow point.
fn configs() -> Vec<(&'static str, MultiPointConfig)> {
    let mut p3 = config("MultiPointImpedance.toml");
    p3.trajectory.end_effector = EndEffectorTrajectory::Input;
    p3.trajectory.virtual_points = VirtualTrajectory::Input;
    let mut p6 = cartesian_config(
        "models/planar6.urdf",
        "tip",
        "\"x\", \"y\"",
        1.0,
        10.0,
        100.0,
        &[
            planar_point("j3", "link3", [0.0; 3], 0.3, 5.0, 50.0),
            planar_point("l5", "link5", [0.1, 0.0, 0.0], 0.2, 4.0, 30.0),
        ],
        "",
    );
    p6.trajectory.end_effector = EndEffectorTrajectory::Input;
    p6.trajectory.virtual_points = VirtualTrajectory::Input;
    let mut iiwa = config("MultiPointImpedance_iiwa14.toml");
    iiwa.trajectory.end_effector = EndEffectorTrajectory::Input;
    iiwa.trajectory.virtual_points = VirtualTrajectory::Input;
    vec![("planar3", p3), ("planar6", p6), ("iiwa14", iiwa)]
}

/// Random state, loads and targets for one step (joint angles inside 80 % of the limits).
fn randomise(ctrl: &MultiPointController, rng: &mut Rng, inp: &mut Inputs) {
    for (i, j) in ctrl.model().joints.iter().enumerate() {
        let (lo, hi) = (j.limits.lower.max(-3.0), j.limits.upper.min(3.0));
        inp.q[i] = rng.uniform(0.8 * lo, 0.8 * hi);
        inp.dq[i] = rng.uniform(-1.0, 1.0);
        inp.ddq[i] = rng.uniform(-5.0, 5.0);
    }
    for k in 0..6 {
        inp.ee_wrench[k] = rng.uniform(-5.0, 5.0);
    }
    for f in inp.virtual_forces.iter_mut() {
        *f = [
            rng.uniform(-5.0, 5.0),
            rng.uniform(-5.0, 5.0),
            rng.uniform(-5.0, 5.0),
        ];
    }
    for v in [
        &mut inp.x_d,
        &mut inp.dx_d,
        &mut inp.ddx_d,
        &mut inp.xv_d,
        &mut inp.dxv_d,
        &mut inp.ddxv_d,
    ] {
        for x in v.iter_mut() {
            *x = rng.uniform(-0.3, 0.3);
        }
    }
}

/// J M⁻¹ τ_add = 0 and J M⁻¹ (τ_cancel + Σ J_ptᵀ f) = 0 to machine precision, for every source.
#[test]
fn null_space_torque_does_not_reach_the_end_effector() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for (name, base) in configs() {
        for src in [
            AccelerationSource::Model,
            AccelerationSource::Input,
            AccelerationSource::Filtered { cutoff_hz: 50.0 },
        ] {
            let mut cfg = base.clone();
            cfg.acceleration_source = src;
            let mut ctrl = controller(&cfg);
            let mut plant = Plant::new(&ctrl);
            let mut inp = Inputs::new(&ctrl);
            let mut out = Outputs::new(&ctrl);
            let (mut worst_add, mut worst_cancel, mut used) = (0.0f64, 0.0f64, 0);
            for _ in 0..200 {
                randomise(&ctrl, &mut rng, &mut inp);
                ctrl.step(&inp, &mut out);
                assert_eq!(out.fault, FaultCode::None, "{name}");
                if out.near_singular {
                    continue;
                }
                used += 1;
                let t = ctrl.terms();
                let minv = t.mass_matrix.clone().try_inverse().unwrap();
                let jm = &t.jacobian * &minv;
                // ‖I − AΛ‖ ≈ ε cond(A) bounds what any implementation can reach: normalise by it
                let a = &jm * t.jacobian.transpose();
                let cond = a.norm() * a.clone().try_inverse().unwrap().norm();
                let rel = (&jm * &t.tau_add).norm()
                    / (jm.norm() * t.subtask_torque.norm()).max(1e-300)
                    / cond;
                worst_add = worst_add.max(rel);
                // every measured load except the task-direction end-effector force (the virtual
                // forces in full, the wrench outside the task), plus the cancellation torque:
                // no task acceleration
                let loads = Loads {
                    ee_wrench: inp.ee_wrench,
                    virtual_forces: inp.virtual_forces.clone(),
                };
                let tv = plant.load_torque(&inp.q, &loads) - t.jacobian.transpose() * &t.f_task;
                let rel_c = (&jm * (&t.tau_cancel + &tv)).norm()
                    / (jm.norm() * tv.norm()).max(1e-300)
                    / cond;
                worst_cancel = worst_cancel.max(rel_c);
            }
            eprintln!(
                "{name} {src:?}: {used} states, max |J M⁻¹ τ_add| rel/cond(A) {worst_add:.2e}, max |J M⁻¹ (τ_cancel + τ_v)| rel/cond(A) {worst_cancel:.2e}"
            );
            assert!(used >= 150, "{name}: only {used} non-singular states");
            assert!(
                worst_add < 1e-14,
                "{name}: J M⁻¹ τ_add relative {worst_add}"
            );
            assert!(
                worst_cancel < 1e-14,
                "{name}: cancellation relative {worst_cancel}"
            );
        }
    }
}

/// Λ (J M⁻¹ Jᵀ) = I, Λ equals nalgebra's inverse, J J̄ = I, N Jᵀ = 0 (eq. 17), N² = N, away from
/// singularities.
#[test]
fn lambda_and_generalised_inverse() {
    let mut rng = Rng(12345);
    for (name, cfg) in configs() {
        let mut ctrl = controller(&cfg);
        let mut inp = Inputs::new(&ctrl);
        let mut out = Outputs::new(&ctrl);
        let mut worst = [0.0f64; 5];
        for _ in 0..200 {
            randomise(&ctrl, &mut rng, &mut inp);
            ctrl.step(&inp, &mut out);
            if out.near_singular {
                continue;
            }
            let t = ctrl.terms();
            let (m, l) = (ctrl.nv(), ctrl.task_dimension());
            let minv = t.mass_matrix.clone().try_inverse().unwrap();
            let a = &t.jacobian * &minv * t.jacobian.transpose();
            let lam_ref = a.clone().try_inverse().unwrap();
            let cond = lam_ref.norm() * a.norm();
            let checks = [
                (&t.lambda * &a - DMatrix::identity(l, l)).norm() / cond,
                (&t.lambda - &lam_ref).norm() / lam_ref.norm() / cond,
                (&t.jacobian * &t.jbar - DMatrix::identity(l, l)).norm() / cond,
                (&t.projector * t.jacobian.transpose()).norm()
                    / (t.jacobian.norm() * t.projector.norm())
                    / cond,
                (&t.projector * &t.projector - &t.projector).norm() / t.projector.norm() / cond,
            ];
            let _ = m;
            for (w, c) in worst.iter_mut().zip(checks) {
                *w = w.max(c);
            }
        }
        eprintln!(
            "{name}: ΛA−I {:.1e}, Λ−A⁻¹ {:.1e}, JJ̄−I {:.1e}, NJᵀ {:.1e}, N²−N {:.1e} (each / cond(A))",
            worst[0], worst[1], worst[2], worst[3], worst[4]
        );
        for (k, w) in worst.iter().enumerate() {
            assert!(*w < 1e-13, "{name}: check {k} = {w}");
        }
    }
}

/// Near a singularity Λ is damped: flag raised, event reported, torque finite and bounded where
/// the exact inverse grows without bound.
#[test]
fn near_singular_damping_keeps_torque_bounded() {
    let mut cfg = config("MultiPointImpedance.toml");
    cfg.trajectory.end_effector = EndEffectorTrajectory::Input;
    cfg.mode = ControlMode::Conventional;
    let mut ctrl = controller(&cfg);
    let mut inp = Inputs::new(&ctrl);
    let mut out = Outputs::new(&ctrl);
    let (mut measures, mut taus, mut exact, mut flags, mut events) =
        (vec![], vec![], vec![], vec![], 0);
    // stretch the arm: q2 = q3 = ε → the tip Jacobian loses rank as ε → 0; the target sits
    // 1 cm (radially) and 0.02 rad away from the actual tip, moving at 0.1 rad/s
    for eps in [0.5f64, 0.1, 0.03, 0.01, 1e-3, 1e-5, 0.0] {
        inp.q.copy_from_slice(&[0.2, eps, eps]);
        inp.dq.fill(0.0);
        ctrl.step(&inp, &mut out);
        events += out
            .events
            .iter()
            .filter(|e| matches!(e, ControllerEvent::NearSingularEntered { .. }))
            .count();
        inp.x_d[0] = out.x[0] + 0.02;
        inp.x_d[1] = out.x[1] - 0.01;
        inp.dx_d[0] = 0.1;
        ctrl.step(&inp, &mut out);
        events += out
            .events
            .iter()
            .filter(|e| matches!(e, ControllerEvent::NearSingularEntered { .. }))
            .count();
        measures.push(out.singularity_measure);
        taus.push(ctrl.terms().tau_unclamped.amax());
        flags.push(out.near_singular);
        assert!(out.tau.iter().all(|t| t.is_finite()));
        // the same law with the exact inverse Λ = A⁻¹ (where it exists)
        let t = ctrl.terms();
        let minv = t.mass_matrix.clone().try_inverse().unwrap();
        let a = &t.jacobian * &minv * t.jacobian.transpose();
        exact.push(a.try_inverse().map(|lam| {
            let ee = ctrl.end_effector_impedance();
            let me_inv = ee.inertia.clone().try_inverse().unwrap();
            let acc = &t.ddx_d
                - &me_inv * (&ee.damping * (&t.x_dot - &t.dx_d) + &ee.stiffness * &out.dx)
                - &t.jdot_qdot;
            (t.jacobian.transpose() * (lam * acc)).amax()
        }));
    }
    eprintln!(
        "measure {measures:?}\nnear_singular {flags:?}\nmax |τ_e| damped {taus:.3?}\nmax |τ_e| exact Λ {exact:?}"
    );
    assert!(
        !flags[0] && flags[6],
        "flag off far from, on at the singularity"
    );
    assert_eq!(events, 1, "entering the damped band is reported once");
    assert!(
        taus.iter().all(|t| *t < 250.0),
        "damped torques stay bounded: {taus:?}"
    );
    assert!(
        exact[5].unwrap() > 1000.0 * taus[5],
        "the exact inverse would have blown up"
    );
}

/// The polar map's Jacobian, J̇_p Ẋ and force map against finite differences; the controller's
/// J_task and J̇_task q̇ against finite differences of its own X output.
#[test]
fn polar_coordinates_against_finite_differences() {
    let c = [0.7, 0.3];
    let mut rng = Rng(7);
    let mut worst = [0.0f64; 3];
    for _ in 0..100 {
        let p = [rng.uniform(0.0, 1.4), rng.uniform(-0.4, 1.0)];
        let v = [rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)];
        let pm = polar_map(c, p, v, 1e-3);
        if pm.r < 0.05 {
            continue;
        }
        let h = 1e-6;
        let f = |pp: [f64; 2]| {
            let m = polar_map(c, pp, v, 1e-3);
            [unwrap_near(m.phi_wrapped, pm.phi_wrapped), m.r]
        };
        for k in 0..2 {
            let (mut a, mut b) = (p, p);
            a[k] += h;
            b[k] -= h;
            let (fa, fb) = (f(a), f(b));
            for r in 0..2 {
                let fd = (fa[r] - fb[r]) / (2.0 * h);
                worst[0] = worst[0].max((fd - pm.jac[r][k]).abs() / (1.0 + pm.jac[r][k].abs()));
            }
        }
        // d/dt (J_p(p + v t) v) at t = 0
        let jv = |t: f64| {
            let m = polar_map(c, [p[0] + v[0] * t, p[1] + v[1] * t], v, 1e-3);
            [
                m.jac[0][0] * v[0] + m.jac[0][1] * v[1],
                m.jac[1][0] * v[0] + m.jac[1][1] * v[1],
            ]
        };
        let (a, b) = (jv(h), jv(-h));
        for r in 0..2 {
            let fd = (a[r] - b[r]) / (2.0 * h);
            worst[1] = worst[1].max((fd - pm.jdot_xdot[r]).abs() / (1.0 + pm.jdot_xdot[r].abs()));
        }
        // power: F_cartᵀ Ẋ = F_polarᵀ (J_p Ẋ)
        let fc = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        let fp = [
            pm.inv_t[0][0] * fc[0] + pm.inv_t[0][1] * fc[1],
            pm.inv_t[1][0] * fc[0] + pm.inv_t[1][1] * fc[1],
        ];
        let xp = jv(0.0);
        worst[2] =
            worst[2].max((fc[0] * v[0] + fc[1] * v[1] - (fp[0] * xp[0] + fp[1] * xp[1])).abs());
    }
    eprintln!(
        "polar map: J_p {:.1e}, J̇_p Ẋ {:.1e}, power {:.1e}",
        worst[0], worst[1], worst[2]
    );
    assert!(
        worst[0] < 1e-7 && worst[1] < 1e-6 && worst[2] < 1e-12,
        "{worst:?}"
    );

    // the controller's task Jacobian and J̇q̇ (polar, planar3)
    let mut cfg = config("MultiPointImpedance.toml");
    cfg.trajectory.end_effector = EndEffectorTrajectory::Input;
    let mut ctrl = controller(&cfg);
    let mut inp = Inputs::new(&ctrl);
    let mut out = Outputs::new(&ctrl);
    let q0 = DVector::from_vec(cfg.initial_posture.clone().unwrap());
    let dq = DVector::from_vec(vec![0.4, -0.7, 0.9]);
    let mut x_at = |q: &DVector<f64>, dqv: &DVector<f64>| {
        inp.q.copy_from(q);
        inp.dq.copy_from(dqv);
        ctrl.step(&inp, &mut out);
        (
            out.x.clone(),
            ctrl.terms().jacobian.clone(),
            ctrl.terms().jdot_qdot.clone(),
        )
    };
    let (_, j0, jdqd0) = x_at(&q0, &dq);
    let h = 1e-6;
    let mut err_j = 0.0f64;
    for k in 0..3 {
        let mut e = DVector::zeros(3);
        e[k] = h;
        let (xa, _, _) = x_at(&(&q0 + &e), &dq);
        let (xb, _, _) = x_at(&(&q0 - &e), &dq);
        let fd = (xa - xb) / (2.0 * h);
        err_j = err_j.max((fd - j0.column(k)).amax());
    }
    let (_, ja, _) = x_at(&(&q0 + &dq * h), &dq);
    let (_, jb, _) = x_at(&(&q0 - &dq * h), &dq);
    let fd_jdqd = (ja * &dq - jb * &dq) / (2.0 * h);
    let err_jd = (fd_jdqd - &jdqd0).amax();
    eprintln!(
        "controller: J_task vs FD {err_j:.1e}, J̇_task q̇ vs FD {err_jd:.1e} (|J̇q̇| = {:.2})",
        jdqd0.amax()
    );
    assert!(err_j < 1e-7 && err_jd < 1e-6 * (1.0 + jdqd0.amax()));
}
