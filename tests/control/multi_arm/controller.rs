//! The controller end to end: configuration, validation, closed loop on the Rust plant.

use super::helpers::{default_config, models_dir};
use super::plant::{Plant, default_guesses};
use tandem::control::multi_arm::config::WaypointConfig;
use tandem::control::multi_arm::{
    ConfigError, FaultPhase, Matrix3Spec, Mode, MultiArmConfig, MultiArmController, StepStatus,
    status,
};
use tandem::dynamics::spatial::Vec3;

pub const BOX_START: Vec3 = Vec3::new(0.6, 0.0, 0.5);

/// Figures of one closed-loop run.
#[derive(Debug, Default, Clone)]
pub struct Run {
    /// true box pose error from the final desired pose, m and deg
    pub final_pos_error: f64,
    pub final_angle_error_deg: f64,
    /// the controller's object pose error (kinematics) at the end, m and deg
    pub final_measured_pos_error: f64,
    pub final_measured_angle_deg: f64,
    /// internal force norm (controller's estimate, arm 0): peak and final, N
    pub peak_internal: f64,
    pub final_internal: f64,
    /// squeeze force of the plant along the box x axis, (f0 − f1)·x/2, final, N
    pub final_squeeze: f64,
    pub peak_tau: f64,
    pub max_tau_step: f64,
    pub max_tau_step_at: usize,
    pub statuses: Vec<StepStatus>,
    /// OR of the status bits of every step
    pub status_bits: u32,
}

/// Runs the controller against the plant for `seconds`; `each` may perturb the plant per step.
pub fn run(
    cfg: &MultiArmConfig,
    plant: &mut Plant,
    seconds: f64,
    mut each: impl FnMut(usize, &mut Plant),
) -> Run {
    let mut ctrl = MultiArmController::new(cfg, &models_dir()).unwrap();
    let mut inputs = ctrl.new_inputs();
    let mut out = ctrl.new_outputs();
    let dt = cfg.control_period;
    let steps = (seconds / dt).round() as usize;
    let mut r = Run::default();
    let mut prev: Option<Vec<Vec<f64>>> = None;
    plant.write_inputs(&mut inputs);
    for n in 0..steps {
        let st = ctrl.step(&inputs, &mut out);
        r.status_bits |= out.status;
        if !r.statuses.contains(&st) {
            r.statuses.push(st);
        }
        let taus: Vec<Vec<f64>> = out.arms.iter().map(|a| a.tau.clone()).collect();
        for t in &taus {
            r.peak_tau = r.peak_tau.max(t.iter().fold(0.0f64, |m, x| m.max(x.abs())));
        }
        if let Some(p) = &prev {
            for (a, b) in taus.iter().zip(p) {
                let d = super::helpers::max_abs_diff(a, b);
                if d > r.max_tau_step {
                    r.max_tau_step = d;
                    r.max_tau_step_at = n;
                }
            }
        }
        let fi = out.arms[0].internal_force_norm;
        if n > 10 {
            r.peak_internal = r.peak_internal.max(fi);
        }
        r.final_internal = fi;
        let refs: Vec<&[f64]> = taus.iter().map(|t| &t[..]).collect();
        plant.advance(&refs, dt);
        prev = Some(taus);
        each(n, plant);
        plant.write_inputs(&mut inputs);
    }
    let d = out.object_desired;
    r.final_pos_error = (plant.pos - d.pos).norm();
    r.final_angle_error_deg = plant
        .box_quat()
        .relative_to_self(&d.quat)
        .angle()
        .to_degrees();
    r.final_measured_pos_error = out.object_pos_error.norm();
    r.final_measured_angle_deg = out.object_angle_error.to_degrees();
    let f0 = Vec3::new(
        plant.arms[0].wrench[0],
        plant.arms[0].wrench[1],
        plant.arms[0].wrench[2],
    );
    let f1 = Vec3::new(
        plant.arms[1].wrench[0],
        plant.arms[1].wrench[1],
        plant.arms[1].wrench[2],
    );
    r.final_squeeze = (f0 - f1).dot(&(plant.rot * Vec3::x())) / 2.0;
    r
}

/// The default configuration with a given mode and the lift-and-turn of the brief
/// (0.1 m up and 30° about z in 2 s, starting at 0.5 s, then held).
pub fn lift_config(mode: Mode) -> MultiArmConfig {
    let mut cfg = default_config();
    cfg.mode = mode;
    cfg.trajectory.waypoints = vec![WaypointConfig {
        xyz: [0.0, 0.0, 0.1],
        rpy: [0.0, 0.0, 30f64.to_radians()],
        duration: 2.0,
    }];
    cfg
}

fn set_gains(cfg: &mut MultiArmConfig, wn: f64) {
    cfg.inner_loop.kp_pos = Matrix3Spec::Scalar(wn * wn);
    cfg.inner_loop.kv_pos = Matrix3Spec::Scalar(2.0 * wn);
    cfg.inner_loop.kp_ori = Matrix3Spec::Scalar(2.0 * wn * wn);
    cfg.inner_loop.kv_ori = Matrix3Spec::Scalar(2.0 * wn);
}

/// Step response of m ẍ + d ẋ + k x = f from rest (overdamped or underdamped).
fn step_response(m: f64, d: f64, k: f64, f: f64, t: f64) -> f64 {
    let wn = (k / m).sqrt();
    let z = d / (2.0 * (k * m).sqrt());
    if z < 1.0 {
        let wd = wn * (1.0 - z * z).sqrt();
        f / k
            * (1.0
                - (-z * wn * t).exp()
                    * ((wd * t).cos() + z / (1.0 - z * z).sqrt() * (wd * t).sin()))
    } else {
        let s = (z * z - 1.0).sqrt();
        let (r1, r2) = (-wn * (z - s), -wn * (z + s));
        f / k * (1.0 + (r2 * (r1 * t).exp() - r1 * (r2 * t).exp()) / (r1 - r2))
    }
}

#[test]
fn default_configuration_loads() {
    let cfg = default_config();
    cfg.validate().unwrap();
    let ctrl = MultiArmController::new(&cfg, &models_dir()).unwrap();
    assert_eq!(ctrl.num_arms(), 2);
    assert_eq!(ctrl.arm_dofs(0), 7);
    assert_eq!(ctrl.mode(), Mode::Both);
    assert_eq!(
        ctrl.params().arms[0].torque_limits.as_slice(),
        &[320.0, 320.0, 176.0, 176.0, 110.0, 40.0, 40.0]
    );
    // the control frame is aligned with the object at the grasp: flange z along +x for arm 0
    let g = ctrl.grasp();
    assert!((g.stick_object(0) - Vec3::new(0.15, 0.0, 0.0)).norm() == 0.0);
    // integers and every matrix spelling are accepted
    let text = std::fs::read_to_string(
        super::helpers::repo_dir().join("tests/control/multi_arm/test_plant.toml"),
    )
    .unwrap();
    let text = text
        .replace("kp_pos = 900.0 ", "kp_pos = 900 ")
        .replace(
            "stiffness_p = 1500.0 ",
            "stiffness_p = [[1500, 0, 0], [0, 1500, 0], [0, 0, 1500]] ",
        )
        .replace("damping_p = 150.0 ", "damping_p = [150, 150.0, 150] ");
    let c2 = MultiArmConfig::from_toml_str(&text).unwrap();
    assert_eq!(c2.inner_loop.kp_pos, Matrix3Spec::Scalar(900.0));
    assert!(matches!(
        c2.object_impedance.stiffness_p,
        Matrix3Spec::Full(_)
    ));
    assert!(matches!(
        c2.object_impedance.damping_p,
        Matrix3Spec::Diagonal(_)
    ));
    let c2 = MultiArmController::new(&c2, &models_dir()).unwrap();
    assert_eq!(
        c2.params().object.stiffness_p,
        ctrl.params().object.stiffness_p
    );
    assert_eq!(c2.params().object.damping_p, ctrl.params().object.damping_p);
}

/// Free space, every mode: 0.1 m up and 30° about z in 2 s, then 1 s held. The true box pose is
/// off only by the static sag of the grasp springs (m g / 2 / k = 4.9e-5 m).
#[test]
fn closed_loop_free_space_all_modes() {
    for mode in [
        Mode::Positional,
        Mode::ObjectImpedance,
        Mode::InternalImpedance,
        Mode::Both,
    ] {
        let cfg = lift_config(mode);
        let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
        let r = run(&cfg, &mut plant, 3.5, |_, _| {});
        println!(
            "free space {mode:?}: true box error {:.2e} m / {:.1e} deg, kinematic error {:.1e} m / {:.1e} deg, peak internal force {:.2} N, peak |tau| {:.1} N.m",
            r.final_pos_error,
            r.final_angle_error_deg,
            r.final_measured_pos_error,
            r.final_measured_angle_deg,
            r.peak_internal,
            r.peak_tau
        );
        assert!(
            r.final_pos_error < 1e-4 && r.final_angle_error_deg < 1e-3,
            "{mode:?}: {r:?}"
        );
        assert!(
            r.final_measured_pos_error < 1e-6 && r.final_measured_angle_deg < 1e-3,
            "{mode:?}: {r:?}"
        );
        assert_eq!(
            r.statuses,
            vec![StepStatus::Ok],
            "{mode:?}: status bits {}",
            r.status_bits
        );
    }
}

/// Grasp geometry error: the plant's stick of arm 0 is 5 mm longer than the controller believes
/// (held still for 2 s). The internal-force impedance bounds the internal force at about
/// K_pI × 2.5 mm independently of the inner-loop gains; positional control builds it up with
/// the gains (without wrench compensation) or up to what the grasp stiffness allows (with it).
#[test]
fn grasp_geometry_error_positional_vs_internal_impedance() {
    let sticks = [Vec3::new(0.155, 0.0, 0.0), Vec3::new(-0.15, 0.0, 0.0)];
    let mut table = Vec::new();
    let mut figures = std::collections::HashMap::new();
    for comp in [true, false] {
        for mode in [Mode::Positional, Mode::InternalImpedance] {
            for wn in [30.0, 60.0] {
                let mut cfg = default_config();
                cfg.mode = mode;
                cfg.sensing.wrench_compensation = comp;
                cfg.trajectory.waypoints.clear();
                set_gains(&mut cfg, wn);
                let mut plant =
                    Plant::from_config(&cfg, Some(&sticks), BOX_START, &default_guesses());
                let r = run(&cfg, &mut plant, 2.0, |_, _| {});
                table.push(format!("compensation {comp:5}, {mode:?}, wn {wn}: internal force peak {:.2} N, steady {:.2} N (plant squeeze {:.2} N)", r.peak_internal, r.final_internal, r.final_squeeze));
                assert!(r.peak_tau.is_finite());
                figures.insert((comp, mode == Mode::Positional, wn as i32), r);
            }
        }
    }
    println!("grasp geometry error 5 mm:\n  {}", table.join("\n  "));
    let f = |comp, pos, wn| figures[&(comp, pos, wn)].final_internal;
    // internal impedance: K_pI (3000 N/m) times 2.5 mm less the grasp-spring share, both gains
    for wn in [30, 60] {
        assert!(
            (f(true, false, wn) - 7.39).abs() < 0.1,
            "{}",
            f(true, false, wn)
        );
    }
    assert!(
        f(true, true, 30) > 400.0 && f(true, true, 60) > 400.0,
        "grasp-stiffness limited"
    );
    assert!(f(true, true, 30) / f(true, false, 30) > 50.0);
    // without compensation the positional internal force grows with the gains
    assert!(f(false, true, 60) > 3.0 * f(false, true, 30));
    assert!(f(false, false, 60) < f(false, true, 60) / 5.0);
    assert!(f(false, false, 30) < f(false, true, 30) / 2.0);
}

/// External force and moment on the box (like MuJoCo's xfrc_applied): with the object impedance
/// the displacement follows mass α_p m_e, damping D_pe, stiffness K_pe (and α_ε J_e, D_εe, K_εe).
#[test]
fn external_wrench_follows_the_object_impedance() {
    let cfg = {
        let mut c = default_config();
        c.mode = Mode::Both;
        c.trajectory.waypoints.clear();
        c
    };
    let (alpha, m, d, k) = (1.5, 2.0, 150.0, 1500.0);
    let (alpha_e, jz, de, ke) = (1.5, 0.0104167, 1.5, 30.0);
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    let (mut z0, mut yaw0) = (0.0, 0.0);
    let (mut worst, mut worst_r, mut steady, mut steady_r) = (0.0f64, 0.0f64, 0.0, 0.0);
    let (f, mu) = (20.0, 0.5);
    let yaw = |p: &Plant| 2.0 * p.box_quat().eps.z.atan2(p.box_quat().eta);
    run(&cfg, &mut plant, 2.5, |n, p| {
        if n == 999 {
            z0 = p.pos.z;
            yaw0 = yaw(p);
            p.ext_force = Vec3::new(0.0, 0.0, -f);
            p.ext_moment = Vec3::new(0.0, 0.0, mu);
        }
        if n > 999 {
            let t = (n - 999) as f64 * 1e-3;
            // the grasp springs add f / (2 k_spring) in series
            let dz = -(p.pos.z - z0) - f / (2.0 * p.k_lin) * (1.0 - (-t * 200.0).exp());
            worst = worst.max((dz - step_response(alpha * m, d, k, f, t)).abs() / (f / k));
            worst_r = worst_r.max(
                ((yaw(p) - yaw0) - step_response(alpha_e * jz, de, ke, mu, t)).abs() / (mu / ke),
            );
            steady = -(p.pos.z - z0);
            steady_r = yaw(p) - yaw0;
        }
    });
    println!(
        "external 20 N / 0.5 N.m step: displacement {:.3} mm (K⁻¹f = {:.3} mm), rotation {:.3} deg (K⁻¹μ = {:.3} deg); max deviation from the target impedance's step response {:.1}% / {:.1}% of the static value",
        steady * 1e3,
        f / k * 1e3,
        steady_r.to_degrees(),
        (mu / ke).to_degrees(),
        worst * 100.0,
        worst_r * 100.0
    );
    assert!((steady - f / k).abs() < 0.01 * f / k);
    assert!((steady_r - mu / ke).abs() < 0.02 * mu / ke);
    assert!(worst < 0.05 && worst_r < 0.05, "{worst} {worst_r}");
}

/// No allocation inside `step`, in every mode, including fault, hold, ramp, safe, recovery and
/// the log messages.
#[test]
fn step_allocates_nothing() {
    for mode in [
        Mode::Positional,
        Mode::ObjectImpedance,
        Mode::InternalImpedance,
        Mode::Both,
    ] {
        let mut cfg = lift_config(mode);
        cfg.fault.ramp_time = 0.02;
        let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
        let mut ctrl = MultiArmController::new(&cfg, &models_dir()).unwrap();
        let mut inputs = ctrl.new_inputs();
        let mut out = ctrl.new_outputs();
        let mut allocations = 0;
        let mut phases = std::collections::HashSet::new();
        for n in 0..400 {
            plant.write_inputs(&mut inputs);
            if (100..150).contains(&n) {
                inputs.arms[0].q[2] = f64::NAN;
            }
            if n == 250 {
                inputs.arms[1].wrench[4] = f64::INFINITY;
            }
            let (_, a) = crate::common::count_allocations(|| ctrl.step(&inputs, &mut out));
            allocations += a;
            phases.insert(out.phase as u8);
            let taus: Vec<&[f64]> = out.arms.iter().map(|a| &a.tau[..]).collect();
            plant.advance(&taus, cfg.control_period);
        }
        assert_eq!(phases.len(), 5, "all five phases visited");
        assert_eq!(
            allocations, 0,
            "{mode:?}: step allocated {allocations} times"
        );
    }
}

/// `step` = `step_command` + `diagnostics`: a controller stepped with `step_command` and asked
/// for its diagnostics only every third period (and twice in a row once) commands exactly what
/// `step` commands every period, leaves the diagnostic fields alone in between, and its
/// diagnostics equal `step`'s wherever it forms them, through a fault, its hold and ramp, and the
/// recovery. `step_command` allocates nothing either.
#[test]
fn step_command_and_diagnostics_compose_to_step() {
    let mut cfg = lift_config(Mode::Both);
    cfg.fault.ramp_time = 0.02;
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    let mut full = MultiArmController::new(&cfg, &models_dir()).unwrap();
    let mut lean = full.clone();
    let mut inputs = full.new_inputs();
    let (mut o_full, mut o_lean) = (full.new_outputs(), lean.new_outputs());
    let mut phases = std::collections::HashSet::new();
    let mut allocations = 0;
    for n in 0..400 {
        plant.write_inputs(&mut inputs);
        if (100..150).contains(&n) {
            inputs.arms[1].dq[4] = f64::NAN;
        }
        let s_full = full.step(&inputs, &mut o_full);
        let before = o_lean.clone();
        let (s_lean, a) =
            crate::common::count_allocations(|| lean.step_command(&inputs, &mut o_lean));
        allocations += a;
        assert_eq!(s_lean, s_full, "step {n}");
        assert_eq!(
            (o_lean.status, o_lean.phase),
            (o_full.status, o_full.phase),
            "step {n}"
        );
        for (k, (l, f)) in o_lean.arms.iter().zip(&o_full.arms).enumerate() {
            assert_eq!(
                (&l.tau, l.saturated, l.rate_limited, l.sensor_frozen),
                (&f.tau, f.saturated, f.rate_limited, f.sensor_frozen),
                "arm {k}, step {n}"
            );
            assert_eq!(
                l.measured, before.arms[k].measured,
                "step_command left arm {k}'s diagnostics, step {n}"
            );
            assert_eq!(
                l.sigma_min.to_bits(),
                before.arms[k].sigma_min.to_bits(),
                "step {n}"
            );
        }
        assert_eq!(o_lean.object_reference, before.object_reference, "step {n}");
        if n % 3 == 0 {
            lean.diagnostics(&mut o_lean);
            if n == 120 {
                lean.diagnostics(&mut o_lean);
            }
            assert_eq!(o_lean, o_full, "step {n}");
        }
        phases.insert(o_full.phase as u8);
        let taus: Vec<&[f64]> = o_full.arms.iter().map(|a| &a.tau[..]).collect();
        plant.advance(&taus, cfg.control_period);
    }
    assert!(
        phases.len() >= 4,
        "the run passes a fault and its recovery: phases {phases:?}"
    );
    assert_eq!(allocations, 0, "step_command allocated {allocations} times");
}

/// save_state / load_state: a restored controller continues bit-identically, also from inside
/// a fault; malformed states are rejected and leave the controller unchanged.
#[test]
fn save_and_load_state_continue_bit_identically() {
    let mut cfg = lift_config(Mode::Both);
    cfg.fault.ramp_time = 0.05;
    cfg.sensing.cutoff_hz = 50.0;
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    let mut ctrl = MultiArmController::new(&cfg, &models_dir()).unwrap();
    let mut inputs = ctrl.new_inputs();
    let mut out = ctrl.new_outputs();
    let mut recorded = Vec::new();
    let mut outputs = Vec::new();
    let mut saved = Vec::new();
    for save_at in [600usize, 1030] {
        let _ = save_at;
    }
    let mut states = Vec::new();
    for n in 0..1400 {
        plant.write_inputs(&mut inputs);
        if (1000..1040).contains(&n) {
            inputs.arms[1].dq[0] = f64::NAN;
        }
        if n == 600 || n == 1030 {
            ctrl.save_state(&mut saved);
            states.push((n, saved.clone()));
        }
        ctrl.step(&inputs, &mut out);
        recorded.push(inputs.clone());
        outputs.push(out.clone());
        let taus: Vec<&[f64]> = out.arms.iter().map(|a| &a.tau[..]).collect();
        plant.advance(&taus, cfg.control_period);
    }
    for (at, bytes) in &states {
        let mut fresh = MultiArmController::new(&cfg, &models_dir()).unwrap();
        fresh.load_state(bytes).unwrap();
        let mut o = fresh.new_outputs();
        for n in *at..1400 {
            fresh.step(&recorded[n], &mut o);
            for (a, b) in o.arms.iter().zip(&outputs[n].arms) {
                for (x, y) in a.tau.iter().zip(&b.tau) {
                    assert_eq!(x.to_bits(), y.to_bits(), "step {n}");
                }
            }
            assert_eq!(o, outputs[n], "step {n}");
        }
        println!(
            "restored at step {at} ({} bytes): bit-identical for {} steps",
            bytes.len(),
            1400 - at
        );
    }
    // malformed states
    let (_, good) = &states[0];
    let before = {
        let mut b = Vec::new();
        ctrl.save_state(&mut b);
        b
    };
    assert!(
        ctrl.load_state(&good[..good.len() - 3])
            .unwrap_err()
            .contains("truncated")
    );
    let mut bad = good.clone();
    bad[0] ^= 1;
    assert!(ctrl.load_state(&bad).unwrap_err().contains("magic"));
    let mut extra = good.clone();
    extra.push(0);
    assert!(ctrl.load_state(&extra).unwrap_err().contains("trailing"));
    // a parameter block with α_p = 0.5: rejected with the parameter named
    let mut tampered = good.clone();
    let mut flat = Vec::new();
    ctrl.params().flatten(&mut flat);
    let alpha_index = 4 * 9 + 2 + 1 + 9; // position of alpha_p in the flat block
    let block_start = tampered.len() - 8 * flat.len();
    tampered[block_start + 8 * alpha_index..block_start + 8 * alpha_index + 8]
        .copy_from_slice(&0.5f64.to_bits().to_le_bytes());
    let e = ctrl.load_state(&tampered).unwrap_err();
    assert!(e.contains("alpha_p") && e.contains("0.5"), "{e}");
    let mut after = Vec::new();
    ctrl.save_state(&mut after);
    assert_eq!(before, after, "a rejected state changes nothing");
}

fn expect_invalid(cfg: &MultiArmConfig, parameter: &str, value: &str, bound: &str) {
    let e = match MultiArmController::new(cfg, &models_dir()) {
        Err(e) => e,
        Ok(_) => panic!("{parameter} accepted"),
    };
    let msg = e.to_string();
    assert!(
        msg.contains(parameter) && msg.contains(value) && msg.contains(bound),
        "{msg}"
    );
    println!("rejected: {msg}");
}

#[test]
fn invalid_parameters_are_rejected_with_a_message() {
    let base = default_config();
    let mut c = base.clone();
    c.object_impedance.alpha_p = 1.0;
    expect_invalid(&c, "object_impedance.alpha_p", "1.0", "> 1");
    let mut c = base.clone();
    c.object_impedance.alpha_eps = 0.5;
    expect_invalid(&c, "object_impedance.alpha_eps", "0.5", "> 1");
    let mut c = base.clone();
    c.object_impedance.stiffness_p =
        Matrix3Spec::Full([[1000.0, 0.0, 0.0], [0.0, -10.0, 0.0], [0.0, 0.0, 1000.0]]);
    expect_invalid(
        &c,
        "object_impedance.stiffness_p",
        "-10",
        "positive definite",
    );
    let mut c = base.clone();
    c.internal_impedance.damping_p =
        Matrix3Spec::Full([[100.0, 5.0, 0.0], [0.0, 100.0, 0.0], [0.0, 0.0, 100.0]]);
    expect_invalid(&c, "internal_impedance.damping_p", "5", "symmetric");
    let mut c = base.clone();
    c.object_impedance.stiffness_eps = Matrix3Spec::Principal {
        principal: [30.0, 30.0, 30.0],
        axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.2], [0.0, 0.0, 1.0]],
    };
    expect_invalid(&c, "object_impedance.stiffness_eps", "0.2", "orthonormal");
    let mut c = base.clone();
    c.object.mass = 0.0;
    expect_invalid(&c, "object.mass", "0.0", "> 0");
    let mut c = base.clone();
    c.object.inertia = Matrix3Spec::Diagonal([0.01, -0.01, 0.01]);
    expect_invalid(&c, "object.inertia", "-0.01", "positive definite");
    let mut c = base.clone();
    c.control_period = -0.001;
    expect_invalid(&c, "control_period", "-0.001", "> 0");
    let mut c = base.clone();
    c.control_period = 0.0;
    expect_invalid(&c, "control_period", "0.0", "> 0");
    let mut c = base.clone();
    c.arms.truncate(1);
    expect_invalid(&c, "arms", "1", "between 2 and");
    let mut c = base.clone();
    c.arms[1].urdf = "../models/iiwa14.urdf".into();
    expect_invalid(
        &c,
        "arms[1].urdf",
        "../models",
        "inside the resources directory",
    );
    let mut c = base.clone();
    c.arms[0].ee_frame = "no_such_frame".into();
    expect_invalid(&c, "arms[0].ee_frame", "no_such_frame", "does not exist");
    let mut c = base.clone();
    c.arms[0].urdf = "missing.urdf".into();
    expect_invalid(&c, "arms[0].urdf", "missing.urdf", "No such file");
    let mut c = base.clone();
    c.arms[0].torque_limits = Some(vec![100.0; 6]);
    expect_invalid(&c, "arms[0].torque_limits", "100.0", "7 entries");
    let mut c = base.clone();
    c.load_shares = Some(vec![1.0, -1.0]);
    expect_invalid(&c, "load_shares[1]", "-1.0", "> 0");
    let mut c = base.clone();
    c.fault.recovery_periods = 0;
    expect_invalid(&c, "fault.recovery_periods", "0", ">= 1");
    let mut c = base.clone();
    c.arms[0].stick = [f64::NAN, 0.0, 0.0];
    expect_invalid(&c, "arms[0].stick", "NaN", "finite");
    // TOML-level problems are reported by the parser with the key
    let e = MultiArmConfig::from_toml_str("control_period = 0.001\nmode = \"sideways\"")
        .unwrap_err()
        .to_string();
    assert!(e.contains("mode") || e.contains("sideways"), "{e}");
    let e = MultiArmConfig::from_toml_str(
        &std::fs::read_to_string(
            super::helpers::repo_dir().join("tests/control/multi_arm/test_plant.toml"),
        )
        .unwrap()
        .replace("alpha_p = 1.5", "alpha_p = 1.5\nalpha_q = 2.0"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("alpha_q"), "{e}");
}

/// Tunables at run time: invalid sets are rejected naming the parameter and keep the old values;
/// valid sets take effect at the next step.
#[test]
fn apply_params_validates_and_keeps_old_values() {
    let cfg = lift_config(Mode::Both);
    let mut ctrl = MultiArmController::new(&cfg, &models_dir()).unwrap();
    let old = ctrl.params().clone();
    let mut p = old.clone();
    p.object.alpha_p = 0.9;
    let e = ctrl.apply_params(&p).unwrap_err();
    assert!(
        matches!(&e, ConfigError::Invalid { parameter, .. } if parameter == "object_impedance.alpha_p"),
        "{e}"
    );
    assert_eq!(ctrl.params(), &old);
    let mut p = old.clone();
    p.internal_p.stiffness[(0, 1)] = 10.0;
    let e = ctrl.apply_params(&p).unwrap_err().to_string();
    assert!(
        e.contains("internal_impedance.stiffness_p") && e.contains("symmetric"),
        "{e}"
    );
    let mut p = old.clone();
    p.arms[1].torque_limits[3] = -1.0;
    let e = ctrl.apply_params(&p).unwrap_err().to_string();
    assert!(e.contains("arms[1].torque_limits[3]"), "{e}");
    let mut p = old.clone();
    p.torque_rate = 0.0;
    assert!(
        ctrl.apply_params(&p)
            .unwrap_err()
            .to_string()
            .contains("limits.torque_rate")
    );
    assert_eq!(ctrl.params(), &old);
    // a valid change: softer object stiffness, lower torque limit
    let mut p = old.clone();
    p.object.stiffness_p = tandem::dynamics::spatial::Mat3::identity() * 500.0;
    p.arms[0].torque_limits[1] = 100.0;
    ctrl.apply_params(&p).unwrap();
    assert_eq!(ctrl.params().object.stiffness_p[(0, 0)], 500.0);
    // and it acts: the external force now displaces the box by f / 500
    let mut cfg2 = cfg.clone();
    cfg2.trajectory.waypoints.clear();
    let mut plant = Plant::from_config(&cfg2, None, BOX_START, &default_guesses());
    let mut ctrl = MultiArmController::new(&cfg2, &models_dir()).unwrap();
    let mut p = ctrl.params().clone();
    p.object.stiffness_p = tandem::dynamics::spatial::Mat3::identity() * 500.0;
    p.object.damping_p = tandem::dynamics::spatial::Mat3::identity() * 80.0;
    ctrl.apply_params(&p).unwrap();
    let mut inputs = ctrl.new_inputs();
    let mut out = ctrl.new_outputs();
    let mut z0 = 0.0;
    for n in 0..2500 {
        if n == 1000 {
            z0 = plant.pos.z;
            plant.ext_force = Vec3::new(0.0, 0.0, -10.0);
        }
        plant.write_inputs(&mut inputs);
        ctrl.step(&inputs, &mut out);
        let taus: Vec<&[f64]> = out.arms.iter().map(|a| &a.tau[..]).collect();
        plant.advance(&taus, cfg2.control_period);
    }
    let dz = z0 - plant.pos.z;
    assert!((dz - 10.0 / 500.0).abs() < 2e-4, "{dz}");
}

/// The torque limits are enforced and reported, and the rate limit bounds every change.
#[test]
fn torque_and_rate_limits_are_enforced() {
    let mut cfg = lift_config(Mode::Both);
    let limit = 40.0;
    cfg.arms[0].torque_limits = Some(vec![320.0, limit, 176.0, 176.0, 110.0, 40.0, 40.0]);
    cfg.limits.torque_rate = 20000.0;
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    let mut ctrl = MultiArmController::new(&cfg, &models_dir()).unwrap();
    let mut inputs = ctrl.new_inputs();
    let mut out = ctrl.new_outputs();
    let mut prev: Option<Vec<f64>> = None;
    let (mut saturated, mut messages, mut max_step, mut peak) = (0, 0, 0.0f64, 0.0f64);
    for n in 0..1500 {
        plant.write_inputs(&mut inputs);
        let st = ctrl.step(&inputs, &mut out);
        let tau = &out.arms[0].tau;
        assert!(tau[1].abs() <= limit);
        if let Some(p) = &prev {
            max_step = max_step.max(super::helpers::max_abs_diff(tau, p));
        }
        peak = peak.max(tau[1].abs());
        if out.status & status::TORQUE_SATURATED != 0 {
            saturated += 1;
            assert_eq!(
                st,
                StepStatus::Warning,
                "step {n}: status 0x{:x}, {}",
                out.status,
                ctrl.log_messages()
            );
            assert!(out.arms[0].saturated);
        }
        if ctrl.log_messages().contains("saturated") {
            messages += 1;
            assert!(
                ctrl.log_messages().contains("arm 0"),
                "{}",
                ctrl.log_messages()
            );
        }
        prev = Some(tau.clone());
        let _ = n;
        let taus: Vec<&[f64]> = out.arms.iter().map(|a| &a.tau[..]).collect();
        plant.advance(&taus, cfg.control_period);
    }
    println!(
        "joint 1 of arm 0 limited to {limit} N.m (unlimited peak 52 N.m in the start-up transient): saturated in {saturated} of 1500 steps, logged {messages} time(s); max torque change {max_step:.3} N.m per step (rate limit 20); final object error {:.2e} m",
        out.object_pos_error.norm()
    );
    assert!(saturated > 0 && peak <= limit);
    assert_eq!(messages, 1);
    assert!(max_step <= 20.0 + 1e-9);
    assert!(
        out.object_pos_error.norm() < 1e-5,
        "still tracks after saturating"
    );
}

/// `from_models` (models parsed elsewhere, e.g. by the FMU's resource reader) builds the same
/// controller as `new`; a model count that does not match the arms is rejected.
#[test]
fn from_models_matches_new() {
    let cfg = lift_config(Mode::Both);
    let text = std::fs::read_to_string(models_dir().join("iiwa14.urdf")).unwrap();
    let models: Vec<_> = (0..2)
        .map(|_| tandem::dynamics::parse_urdf(&text).unwrap())
        .collect();
    let mut a = MultiArmController::new(&cfg, &models_dir()).unwrap();
    let mut b = MultiArmController::from_models(&cfg, models.clone()).unwrap();
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    let (mut ia, mut oa) = (a.new_inputs(), a.new_outputs());
    let (mut ib, mut ob) = (b.new_inputs(), b.new_outputs());
    for _ in 0..50 {
        plant.write_inputs(&mut ia);
        plant.write_inputs(&mut ib);
        a.step(&ia, &mut oa);
        b.step(&ib, &mut ob);
        assert_eq!(oa, ob);
        let taus: Vec<&[f64]> = oa.arms.iter().map(|x| &x.tau[..]).collect();
        plant.advance(&taus, cfg.control_period);
    }
    let e = MultiArmController::from_models(&cfg, models[..1].to_vec())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("arms") && e.contains("one parsed model per configured arm (2)"),
        "{e}"
    );
}

/// The shipped FMU configuration (with the FMU header keys `model` and `identifier`, URDF paths
/// relative to the repository root) is a valid controller configuration of the MuJoCo scene.
#[test]
fn the_shipped_fmu_configuration_is_a_controller_configuration() {
    let path = super::helpers::repo_dir().join("configs/MultiArmImpedance.toml");
    let cfg = MultiArmConfig::from_file(&path).unwrap();
    let ctrl = MultiArmController::new(&cfg, &super::helpers::repo_dir()).unwrap();
    assert_eq!(ctrl.num_arms(), 2);
    assert_eq!(cfg.arms[0].base_xyz, [-0.85, 0.0, 0.0]);
    assert_eq!(cfg.arms[1].base_xyz, [0.85, 0.0, 0.0]);
    assert_eq!(cfg.object.mass, 3.0);
    assert_eq!(
        cfg.sensing.internal_compensation,
        tandem::control::multi_arm::InternalCompensation::WithInternalImpedance
    );
    // the header keys are the only extra keys tolerated
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("identifier = ", "identifyer = ");
    let e = MultiArmConfig::from_toml_str(&text)
        .unwrap_err()
        .to_string();
    assert!(e.contains("identifyer"), "{e}");
}

/// Grasp geometry error on the Rust plant, positional mode with wrench compensation: compensating
/// the internal part too (`always`, eq. 8 as written) lets the internal force grow until the grasp
/// springs stop it; compensating only h_M (`never`) leaves it to the inner loops' stiffness, so it
/// is bounded and grows with the gains; `with_internal_impedance` is `never` in positional mode
/// and `always` with the internal impedance (same figures as the explicit settings).
#[test]
fn internal_compensation_bounds_the_positional_internal_force() {
    use tandem::control::multi_arm::InternalCompensation as Ic;
    let sticks = [Vec3::new(0.155, 0.0, 0.0), Vec3::new(-0.15, 0.0, 0.0)];
    let run_case = |mode: Mode, ic: Ic, wn: f64| {
        let mut cfg = default_config();
        cfg.mode = mode;
        cfg.sensing.internal_compensation = ic;
        cfg.trajectory.waypoints.clear();
        set_gains(&mut cfg, wn);
        let mut plant = Plant::from_config(&cfg, Some(&sticks), BOX_START, &default_guesses());
        run(&cfg, &mut plant, 1.5, |_, _| {})
    };
    let always = run_case(Mode::Positional, Ic::Always, 30.0).final_internal;
    let never30 = run_case(Mode::Positional, Ic::Never, 30.0).final_internal;
    let never60 = run_case(Mode::Positional, Ic::Never, 60.0).final_internal;
    let auto30 = run_case(Mode::Positional, Ic::WithInternalImpedance, 30.0).final_internal;
    let imp_auto =
        run_case(Mode::InternalImpedance, Ic::WithInternalImpedance, 30.0).final_internal;
    let imp_always = run_case(Mode::InternalImpedance, Ic::Always, 30.0).final_internal;
    println!(
        "positional, 5 mm stick error: internal force {always:.1} N (always), {never30:.2} N / {never60:.2} N (never, wn 30 / 60), {auto30:.2} N (with_internal_impedance); internal impedance {imp_auto:.3} N / {imp_always:.3} N"
    );
    assert!(always > 400.0, "{always}");
    assert!(
        never30 < always / 10.0 && never60 > 3.0 * never30,
        "{never30} {never60}"
    );
    assert_eq!(auto30, never30);
    assert_eq!(imp_auto, imp_always);
    let e = MultiArmConfig::from_toml_str(
        &std::fs::read_to_string(
            super::helpers::repo_dir().join("tests/control/multi_arm/test_plant.toml"),
        )
        .unwrap()
        .replace(
            "wrench_compensation = true",
            "wrench_compensation = true\ninternal_compensation = \"sometimes\"",
        ),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("sometimes"), "{e}");
}

/// One controller three ways: lane pairs with the torque in lanes (the default), every arm
/// alone, and lane pairs with the torques one arm at a time.
fn three_ways(
    cfg: &MultiArmConfig,
) -> (MultiArmController, MultiArmController, MultiArmController) {
    let on = MultiArmController::new(cfg, &models_dir()).unwrap();
    let mut off = on.clone();
    off.set_lane_pairs(false);
    let mut scalar_torque = on.clone();
    scalar_torque.set_lane_torque(false);
    (on, off, scalar_torque)
}

/// The two iiwa14 arms are evaluated together in SIMD lanes (`lane_pair_count` 1); turning that
/// off gives bit-identical outputs in closed loop, also across steps where one arm's state is
/// invalid (that step evaluates the other arm alone).
#[test]
fn lane_pairs_give_the_same_outputs_as_single_arms() {
    for mode in [
        Mode::Both,
        Mode::Positional,
        Mode::ObjectImpedance,
        Mode::InternalImpedance,
    ] {
        let cfg = lift_config(mode);
        let (mut on, mut off, mut scalar_torque) = three_ways(&cfg);
        assert_eq!(on.lane_pair_count(), 1);
        assert_eq!(off.lane_pair_count(), 0);
        let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
        let (mut inputs, mut o_on, mut o_off) =
            (on.new_inputs(), on.new_outputs(), off.new_outputs());
        let mut o_st = on.new_outputs();
        for n in 0..400 {
            plant.write_inputs(&mut inputs);
            if (200..205).contains(&n) {
                inputs.arms[n % 2].q[3] = f64::NAN;
            }
            let s_on = on.step(&inputs, &mut o_on);
            let s_off = off.step(&inputs, &mut o_off);
            let s_st = scalar_torque.step(&inputs, &mut o_st);
            assert_eq!((s_on, &o_on), (s_off, &o_off), "{mode:?}, step {n}");
            assert_eq!((s_st, &o_st), (s_off, &o_off), "{mode:?}, step {n}");
            let taus: Vec<&[f64]> = o_on.arms.iter().map(|x| &x.tau[..]).collect();
            plant.advance(&taus, cfg.control_period);
        }
    }
}

/// A lane pair whose first arm's torque fails (non-finite) while the second arm's succeeds: the
/// pair has already run arm 1's internal impedance and resolved acceleration, which the one-arm
/// order never reaches, so the controller puts arm 1's reference state back. Outputs, fault
/// phases and both arms' internal impedance states stay bit-identical to one arm at a time,
/// through the fault, the hold and ramp, and the recovery after the parameters are fixed.
#[test]
fn lane_pair_first_arm_failure_matches_single_arms() {
    let mut cfg = lift_config(Mode::Both);
    // the bad stiffness in force at once (through the parameter filter it would fade in and out)
    cfg.limits.parameter_time_constant = 0.0;
    let (mut on, mut off, mut scalar_torque) = three_ways(&cfg);
    let good = on.params().clone();
    // arm 0 only: K (q_d − q) overflows to ±∞ on joint 3 (the stiffness is finite, so valid)
    let mut bad = good.clone();
    bad.arms[0].null_stiffness[3] = f64::MAX;
    bad.arms[0].posture[3] += 3.0;
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    let (mut inputs, mut o_on, mut o_off) = (on.new_inputs(), on.new_outputs(), off.new_outputs());
    let mut o_st = on.new_outputs();
    let (mut failed, mut recovered) = (0, false);
    for n in 0..900 {
        plant.write_inputs(&mut inputs);
        let p = match n {
            300 => Some(&bad),
            310 => Some(&good),
            _ => None,
        };
        if let Some(p) = p {
            for c in [&mut on, &mut off, &mut scalar_torque] {
                c.apply_params(p).unwrap();
            }
        }
        let s_on = on.step(&inputs, &mut o_on);
        let s_off = off.step(&inputs, &mut o_off);
        let s_st = scalar_torque.step(&inputs, &mut o_st);
        assert_eq!((s_on, &o_on), (s_off, &o_off), "step {n}");
        assert_eq!((s_st, &o_st), (s_off, &o_off), "step {n}");
        for k in 0..2 {
            let reference = off.internal_impedance_state(k);
            let scalar = scalar_torque.internal_impedance_state(k);
            assert_eq!(
                on.internal_impedance_state(k),
                reference,
                "arm {k}, step {n}"
            );
            assert_eq!(scalar, reference, "arm {k}, step {n}");
        }
        if (300..310).contains(&n) && o_on.status & status::NUMERICAL != 0 {
            if failed == 0 {
                let log = on.log_messages();
                let expected = "arm 0: the control law produced a non-finite torque";
                assert!(log.contains(expected), "{log}");
            }
            failed += 1;
        }
        recovered |= n > 310 && o_on.phase == FaultPhase::Normal;
        let taus: Vec<&[f64]> = o_on.arms.iter().map(|x| &x.tau[..]).collect();
        assert!(
            taus.iter().all(|t| t.iter().all(|x| x.is_finite())),
            "step {n}"
        );
        plant.advance(&taus, cfg.control_period);
    }
    // the failure path ran, the controller came back to normal control
    assert!(failed > 0, "arm 0's torque never failed");
    assert!(recovered, "no recovery after the parameters were fixed");
}

/// The pair's torque in lanes through singular postures: one arm moves through the stretched-out
/// singularity (σ_min → 0, damping on for that arm only), then the other, then both at once and
/// exactly singular (J Jᵀ not factorable); outputs bit-identical to one arm at a time, and the
/// sequence does reach the one-arm-damped and both-damped cases.
#[test]
fn lane_torque_matches_single_arms_through_singular_postures() {
    let cfg = lift_config(Mode::Both);
    let (mut on, mut off, mut scalar_torque) = three_ways(&cfg);
    let plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    let mut inputs = on.new_inputs();
    plant.write_inputs(&mut inputs);
    let q_start: Vec<Vec<f64>> = inputs.arms.iter().map(|a| a.q.clone()).collect();
    let (mut o_on, mut o_off, mut o_st) = (on.new_outputs(), off.new_outputs(), on.new_outputs());
    let (mut one_damped, mut both_damped) = (0, 0);
    for n in 0..300 {
        // scale s ∈ [0, 1] of each arm's start posture: 1 → 0 → 1 over 100 steps
        let ramp = |m: usize| ((m as f64 / 50.0) - 1.0).abs();
        let scales = match n {
            0..100 => [ramp(n), 1.0],
            100..200 => [1.0, ramp(n - 100)],
            _ => [ramp(n - 200), ramp(n - 200)],
        };
        for (k, a) in inputs.arms.iter_mut().enumerate() {
            for (i, (q, q0)) in a.q.iter_mut().zip(&q_start[k]).enumerate() {
                *q = q0 * scales[k];
                a.dq[i] = 0.01 * (n as f64 * 0.1 + i as f64).sin();
            }
        }
        let s_on = on.step(&inputs, &mut o_on);
        let s_off = off.step(&inputs, &mut o_off);
        let s_st = scalar_torque.step(&inputs, &mut o_st);
        assert_eq!((s_on, &o_on), (s_off, &o_off), "step {n}");
        assert_eq!((s_st, &o_st), (s_off, &o_off), "step {n}");
        let damped = [
            o_on.arms[0].dls_damping > 0.0,
            o_on.arms[1].dls_damping > 0.0,
        ];
        one_damped += usize::from(damped[0] != damped[1]);
        both_damped += usize::from(damped[0] && damped[1]);
    }
    assert!(
        one_damped > 10 && both_damped > 5,
        "one arm damped {one_damped} steps, both {both_damped}"
    );
}
