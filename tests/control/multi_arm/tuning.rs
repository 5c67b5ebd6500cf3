//! Smooth parameter changes (`tuning`) in the closed loop: K_pe doubled while an external force
//! holds the object 10 mm off its desired pose.

use super::controller::BOX_START;
use super::helpers::{default_config, models_dir};
use super::plant::{Plant, default_guesses};
use tandem::control::multi_arm::{Mode, MultiArmController};
use tandem::dynamics::spatial::Vec3;

/// (largest per-period torque change in the 0.1 s before the change, in the 0.5 s after it,
/// final box height) for a filter time constant `tau_f`.
fn double_stiffness(tau_f: f64) -> (f64, f64, f64) {
    let mut cfg = default_config();
    cfg.mode = Mode::Both;
    cfg.trajectory.use_builtin = true;
    cfg.trajectory.waypoints.clear();
    cfg.limits.parameter_time_constant = tau_f;
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    plant.ext_force = Vec3::new(0.0, 0.0, 15.0);
    let mut ctrl = MultiArmController::new(&cfg, &models_dir()).unwrap();
    let mut inputs = ctrl.new_inputs();
    let mut out = ctrl.new_outputs();
    let dt = cfg.control_period;
    plant.write_inputs(&mut inputs);
    let (mut before, mut after) = (0.0f64, 0.0f64);
    let mut prev: Option<Vec<f64>> = None;
    for n in 0..3000 {
        if n == 1500 {
            let mut p = ctrl.params().clone();
            p.object.stiffness_p *= 2.0;
            ctrl.apply_params(&p).unwrap();
        }
        ctrl.step(&inputs, &mut out);
        let tau: Vec<f64> = out
            .arms
            .iter()
            .flat_map(|a| a.tau.iter().copied())
            .collect();
        if let Some(p) = &prev {
            let d = tau
                .iter()
                .zip(p)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            if (1400..1500).contains(&n) {
                before = before.max(d);
            } else if (1500..2000).contains(&n) {
                after = after.max(d);
            }
        }
        prev = Some(tau);
        let refs: Vec<&[f64]> = out.arms.iter().map(|a| &a.tau[..]).collect();
        plant.advance(&refs, dt);
        plant.write_inputs(&mut inputs);
    }
    (before, after, plant.pos.z)
}

/// With τ = 50 ms the largest torque change per 1 ms period after the change is at most the
/// filter's share a = 1 − e^(−h/τ) ≈ 2 % of the immediate change's jump, plus what the loop
/// moved by before; both end at the same pose (10 mm / 2 = 5 mm from the desired height).
#[test]
fn doubling_the_object_stiffness_does_not_jump_the_torque() {
    let (base0, jump0, z0) = double_stiffness(0.0);
    let (base1, jump1, z1) = double_stiffness(0.05);
    let a = -(-1e-3f64 / 0.05).exp_m1();
    println!(
        "K_pe x2: largest per-period torque change {jump0:.3} N.m immediate, {jump1:.4} N.m with tau = 50 ms (a = {a:.4}; before the change {base0:.2e}, {base1:.2e}); final z {z0:.6} m, {z1:.6} m"
    );
    // README: 19.3 N.m immediate, 0.52 N.m filtered
    assert!((jump0 - 19.25).abs() < 0.5, "{jump0}");
    assert!((jump1 - 0.523).abs() < 0.03, "{jump1}");
    assert!(jump1 <= 2.0 * a * jump0 + base1, "{jump1} vs {}", a * jump0);
    assert!((z0 - z1).abs() < 1e-6, "{z0} {z1}");
    assert!((z0 - (BOX_START.z + 0.005)).abs() < 2e-4, "{z0}");
}
