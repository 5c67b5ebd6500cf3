//! The disturbance observer (d̂ of eq. 8) in the closed loop on the Rust plant, whose arms are
//! not the controller's model: every link's mass and inertia scaled, and viscous joint friction.

use super::controller::{BOX_START, lift_config, run};
use super::plant::{Plant, default_guesses};
use tandem::control::multi_arm::{Mode, MultiArmConfig, StepStatus};

/// Link k of arm a scaled by 1 + 0.1·(−1)^(k+a) (alternately heavier and lighter), and 0.2 N.m.s/rad
/// of viscous friction on every joint (explicit in `Plant::advance`: stable for d·dt below 2 I of the
/// lightest joint, 3e-4 kg m² at the wrist).
fn perturb(plant: &mut Plant) {
    for (a, arm) in plant.arms.iter_mut().enumerate() {
        for (k, body) in arm.model.inertias.iter_mut().enumerate() {
            let f = if (k + a) % 2 == 0 { 1.1 } else { 0.9 };
            body.mass *= f;
            body.inertia *= f;
        }
        arm.viscous = vec![0.2; arm.model.nv];
    }
}

fn lift_run(bandwidth: f64, perturbed: bool) -> super::controller::Run {
    let mut cfg: MultiArmConfig = lift_config(Mode::Both);
    cfg.observer.bandwidth = bandwidth;
    let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
    if perturbed {
        perturb(&mut plant);
    }
    run(&cfg, &mut plant, 4.0, |_, _| {})
}

/// Lift and turn, then 1.5 s held: with the perturbed arms the observer takes the final box
/// position error to what the exact model gives (the grasp springs' sag, 4.9e-5 m) and the
/// orientation error from 0.081° to 3e-4°.
#[test]
fn observer_removes_link_and_friction_error() {
    let exact = lift_run(0.0, false);
    let exact_on = lift_run(200.0, false);
    let off = lift_run(0.0, true);
    let on = lift_run(200.0, true);
    println!(
        "box error: exact model {:.2e} m / {:.1e} deg (observer on {:.2e} m / {:.1e} deg); perturbed, observer off {:.2e} m / {:.2e} deg, on {:.2e} m / {:.1e} deg",
        exact.final_pos_error,
        exact.final_angle_error_deg,
        exact_on.final_pos_error,
        exact_on.final_angle_error_deg,
        off.final_pos_error,
        off.final_angle_error_deg,
        on.final_pos_error,
        on.final_angle_error_deg
    );
    // measured: off 2.02e-4 m / 0.081°, on 4.90e-5 m / 3.1e-4°
    assert!(
        off.final_pos_error > 1.5e-4 && off.final_angle_error_deg > 0.05,
        "{off:?}"
    );
    assert!(
        (on.final_pos_error - exact.final_pos_error).abs() < 1e-6,
        "{on:?} vs {exact:?}"
    );
    assert!(on.final_angle_error_deg < 1e-3, "{on:?}");
    // on the exact model the observer changes nothing that matters
    assert!(
        (exact_on.final_pos_error - exact.final_pos_error).abs() < 2e-6,
        "{exact_on:?}"
    );
    for r in [&on, &exact_on] {
        assert_eq!(r.statuses, vec![StepStatus::Ok]);
    }
}
