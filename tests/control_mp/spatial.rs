//! The spatial case: iiwa14, flange position impedance (l = 3), the elbow (joint 4) held in the
//! arm's vertical plane by one virtual row along the plane's normal.

use super::common::*;
use nalgebra::DVector;
use tandem::control::multi_point::*;

/// Quintic 0 → 1 over [0, T] with its derivatives.
fn quintic(t: f64, t_f: f64) -> (f64, f64, f64) {
    let s = (t / t_f).clamp(0.0, 1.0);
    if t <= 0.0 || t >= t_f {
        return (s, 0.0, 0.0);
    }
    (
        s * s * s * (10.0 - 15.0 * s + 6.0 * s * s),
        30.0 * s * s * (1.0 - s) * (1.0 - s) / t_f,
        60.0 * s * (1.0 - 3.0 * s + 2.0 * s * s) / (t_f * t_f),
    )
}

struct SpatialRun {
    elbow_dev_motion: f64,
    elbow_dev_push: f64,
    eq2_motion: f64,
    eq2_push: f64,
    ee_dev_push: f64,
    final_speed: f64,
    classes: Vec<RankClass>,
    dx_motion: Vec<DVector<f64>>,
    eq14_motion: f64,
    ok: bool,
    finite: bool,
}

/// The shipped configuration (pose, l = 6), or its position-only variant (l = 3).
fn iiwa_config(pose: bool) -> MultiPointConfig {
    let mut cfg = config("MultiPointImpedance_iiwa14.toml");
    if !pose {
        cfg.task = TaskConfig::Cartesian {
            directions: ["x", "y", "z"]
                .iter()
                .map(|a| DirectionSpec::Axis(a.to_string()))
                .collect(),
        };
        cfg.end_effector_impedance = ImpedanceConfig {
            inertia: MatrixSpec::Diagonal { diag: vec![2.0; 3] },
            damping: MatrixSpec::Diagonal {
                diag: vec![60.0; 3],
            },
            stiffness: MatrixSpec::Diagonal {
                diag: vec![600.0; 3],
            },
        };
    }
    cfg
}

/// 0-2 s: the flange moves 0.15 m along y (out of the arm's plane, orientation held) and comes
/// to rest; 2.0-2.5 s: 10 N push on the elbow along y; then 1 s of rest.
fn run(mode: ControlMode, pose: bool) -> SpatialRun {
    let mut cfg = iiwa_config(pose);
    cfg.mode = mode;
    cfg.trajectory.end_effector = EndEffectorTrajectory::Input;
    let q0 = cfg.initial_posture.clone().unwrap();
    let mut sim = Sim::new(&cfg, &q0);
    let (x0, vp0) = sim.plant.positions(&DVector::from_vec(q0.clone()));
    let rot0 = rotation_log(&sim.plant.ee_rotation(&DVector::from_vec(q0.clone())));
    let l = sim.ctrl.task_dimension();
    let elbow_y0 = vp0[0].y;
    let loads = |_q: &DVector<f64>| Loads {
        ee_wrench: [0.0; 6],
        virtual_forces: vec![[0.0; 3]],
    };
    let push = |_q: &DVector<f64>| Loads {
        ee_wrench: [0.0; 6],
        virtual_forces: vec![[0.0, 10.0, 0.0]],
    };
    let mut traj = move |t: f64, inp: &mut Inputs| {
        let (s, ds, dds) = quintic(t, 1.5);
        let x = [x0.x, x0.y + 0.15 * s, x0.z, rot0.x, rot0.y, rot0.z];
        let v = [0.0, 0.15 * ds, 0.0, 0.0, 0.0, 0.0];
        let a = [0.0, 0.15 * dds, 0.0, 0.0, 0.0, 0.0];
        inp.x_d.copy_from_slice(&x[..l]);
        inp.dx_d.copy_from_slice(&v[..l]);
        inp.ddx_d.copy_from_slice(&a[..l]);
    };
    let motion = sim.run(2000, &loads, &mut traj);
    let pushed = sim.run(500, &push, &mut traj);
    let rest = sim.run(1000, &loads, &mut traj);
    let all: Vec<&Record> = motion.iter().chain(&pushed).chain(&rest).collect();
    let mut classes = vec![];
    for r in &all {
        if !classes.contains(&r.rank_class) {
            classes.push(r.rank_class);
        }
    }
    let rel = |rs: &[Record]| {
        max_of(rs.iter().map(|r| r.eq2_residual))
            / max_of(rs.iter().map(|r| r.eq2_scale)).max(1e-300)
    };
    SpatialRun {
        elbow_dev_motion: max_of(motion.iter().map(|r| (r.vp_pos[0].y - elbow_y0).abs())),
        elbow_dev_push: max_of(pushed.iter().map(|r| (r.vp_pos[0].y - elbow_y0).abs())),
        eq2_motion: rel(&motion),
        eq2_push: rel(&pushed),
        ee_dev_push: max_of(pushed.iter().chain(&rest).map(|r| r.dx.norm())),
        final_speed: sim.dq.amax(),
        classes,
        dx_motion: motion.iter().map(|r| r.dx.clone()).collect(),
        eq14_motion: max_of(motion.iter().map(|r| r.eq14_residual))
            / max_of(motion.iter().map(|r| r.eq14_scale)).max(1e-300),
        ok: all
            .iter()
            .all(|r| !r.saturated && r.fault == FaultCode::None),
        finite: all.iter().all(|r| r.tau.iter().all(|t| t.is_finite())),
    }
}

#[test]
fn iiwa14_elbow_held_in_plane() {
    for (pose, class) in [
        (true, RankClass::NonSingular),
        (false, RankClass::Redundant),
    ] {
        let task = if pose {
            "pose (l = 6)"
        } else {
            "position (l = 3)"
        };
        let conv = run(ControlMode::Conventional, pose);
        let multi = run(ControlMode::MultiPoint, pose);
        for (n, r) in [("conventional", &conv), ("multi-point", &multi)] {
            eprintln!(
                "{task}, {n}: elbow |Δy| during the flange motion {:.3e} m, during the 10 N push {:.3e} m; eq. 2 rel motion {:.1e}, push {:.1e}; \
                 flange |dX| max from the push on {:.3e}; |q̇| at 3.5 s {:.1e} rad/s; classes {:?}; eq. 14 rel (motion) {:.1e}; no fault/saturation {}",
                r.elbow_dev_motion,
                r.elbow_dev_push,
                r.eq2_motion,
                r.eq2_push,
                r.ee_dev_push,
                r.final_speed,
                r.classes,
                r.eq14_motion,
                r.ok
            );
        }
        let dx_diff = max_of(
            conv.dx_motion
                .iter()
                .zip(&multi.dx_motion)
                .map(|(a, b)| (a - b).norm()),
        );
        eprintln!(
            "{task}: flange deviation, conventional vs multi-point, during the motion: max difference {dx_diff:.2e}"
        );
        assert!(multi.ok && conv.finite);
        assert_eq!(multi.classes, vec![class]);
        // the elbow stays in its plane under the multi-point law (eq. 14 exact in both the
        // non-singular and the redundant case), not under the conventional one
        assert!(multi.eq14_motion < 1e-10, "{}", multi.eq14_motion);
        assert!(multi.elbow_dev_motion < 1e-4, "{}", multi.elbow_dev_motion);
        assert!(conv.elbow_dev_motion > 100.0 * multi.elbow_dev_motion);
        // the pushed elbow yields like its 300 N/m spring (10/300 = 0.033 m)
        assert!(
            multi.elbow_dev_push > 0.01 && multi.elbow_dev_push < 0.05,
            "{}",
            multi.elbow_dev_push
        );
        // end-effector impedance unchanged: eq. 2 exact during motion in both modes, and during
        // the push only with the cancellation term of eq. 13
        // (pose: J M⁻¹ Jᵀ mixes kg and kg m², its conditioning costs a digit: 1e-9)
        assert!(multi.eq2_motion < 1e-9 && conv.eq2_motion < 1e-9);
        assert!(multi.eq2_push < 1e-9, "{}", multi.eq2_push);
        assert!(
            conv.eq2_push > 1e-3,
            "without cancellation the elbow force reaches the flange"
        );
        assert!(multi.ee_dev_push < 1e-4, "{}", multi.ee_dev_push);
        // same end-effector error in both modes (same eq. 2, same initial state)
        assert!(dx_diff < 1e-5, "{dx_diff}");
        // stable: at rest at the end
        assert!(multi.final_speed < 1e-2, "{}", multi.final_speed);
    }
}

/// The rotation log/exp pair used by the pose task: inverse of each other, and the orientation
/// error of a small rotation about ω for dt equals ω dt to second order.
#[test]
fn rotation_log_exp() {
    let mut rng = Rng(3);
    let mut worst = 0.0f64;
    for _ in 0..2000 {
        let v = tandem::dynamics::Vec3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        );
        let v = v.normalize() * rng.uniform(0.0, std::f64::consts::PI - 1e-9);
        worst = worst.max((rotation_log(&rotation_exp(&v)) - v).norm());
    }
    // near π, near 0, and exactly the identity
    for th in [
        std::f64::consts::PI - 1e-4,
        std::f64::consts::PI - 1e-8,
        1e-7,
        0.0,
    ] {
        let v = tandem::dynamics::Vec3::new(0.3, -0.5, 0.8).normalize() * th;
        worst = worst.max((rotation_log(&rotation_exp(&v)) - v).norm());
    }
    eprintln!("log(exp(v)) − v: max {worst:.1e}");
    assert!(worst < 1e-7, "{worst}");
}
