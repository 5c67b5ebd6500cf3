//! Joint-torque sensing (`control::joint_torque`) in the closed loop on the Rust plant: no wrist
//! sensor (its inputs NaN), the wrench estimated from the link-side joint torques the plant
//! reports, which start at 0 (a plant that has received no command yet).

use super::controller::{BOX_START, lift_config, run};
use super::plant::{Plant, default_guesses};
use tandem::control::joint_torque::WrenchSource;
use tandem::control::multi_arm::{Mode, MultiArmConfig, StepStatus};
use tandem::dynamics::spatial::{Vec3, Vec6};

fn joint_torque_config(tare: bool) -> MultiArmConfig {
    let mut cfg = lift_config(Mode::Both);
    for a in cfg.arms.iter_mut() {
        a.sensor.source = WrenchSource::JointTorque;
    }
    cfg.sensing.joint_torque_tare = tare;
    cfg
}

fn lift(cfg: &MultiArmConfig, push: Option<Vec3>) -> (super::controller::Run, Plant) {
    let mut plant = Plant::from_config(cfg, None, BOX_START, &default_guesses());
    for a in plant.arms.iter_mut() {
        a.viscous = vec![0.2; a.model.nv];
    }
    let r = run(cfg, &mut plant, 4.0, |n, p| {
        for a in p.arms.iter_mut() {
            a.sensor = Vec6::repeat(f64::NAN);
        }
        if let Some(f) = push {
            // a constant push on the box from 2.5 s, after the lift and turn
            p.ext_force = if n >= 2500 { f } else { Vec3::zeros() };
        }
    });
    (r, plant)
}

/// Lift and turn with viscous joint friction, no tare: the final box error is the wrist sensor's
/// (the grasp springs' sag, 4.9e-5 m, see `observer.rs`) within 1 µm, every step fmi2OK.
#[test]
fn joint_torques_replace_the_wrist_sensor_in_the_lift() {
    let (r, _) = lift(&joint_torque_config(false), None);
    println!("{r:?}");
    assert!((r.final_pos_error - 4.9e-5).abs() < 1e-6, "{r:?}");
    assert!(r.final_angle_error_deg < 1e-3, "{r:?}");
    assert_eq!(r.statuses, vec![StepStatus::Ok], "{r:?}");
}

/// The tare assumes the arms at rest under the held object over its window (10/K_W = 50 ms).
/// This plant starts with the box on unstrained springs, which sag and ring within the window:
/// the tare takes part of that transient for model error and leaves 9.6e-5 m and 0.087° at the
/// end (the MuJoCo cells start settled, where it removes the link-mass error: docs/cells.md).
#[test]
fn tare_taken_during_a_start_transient_leaves_its_mean() {
    let (r, _) = lift(&joint_torque_config(true), None);
    println!("{r:?}");
    assert!(
        r.final_pos_error < 1.5e-4 && r.final_angle_error_deg < 0.13,
        "{r:?}"
    );
    assert!(r.final_angle_error_deg > 0.05, "{r:?}");
    assert_eq!(r.statuses, vec![StepStatus::Ok], "{r:?}");
}

/// A 10 N push on the box: the object impedance yields F/K_pe as it does with wrist sensors,
/// the displacement read from the plant, within 1 %.
#[test]
fn joint_torque_wrench_drives_the_object_impedance() {
    let f = Vec3::new(0.0, 10.0, 0.0);
    let cfg = joint_torque_config(false);
    let (pushed, plant) = lift(&cfg, Some(f));
    let (rest, rest_plant) = lift(&cfg, None);
    let mut wrist = lift_config(Mode::Both);
    wrist.sensing = cfg.sensing.clone();
    let mut wrist_plant = Plant::from_config(&wrist, None, BOX_START, &default_guesses());
    for a in wrist_plant.arms.iter_mut() {
        a.viscous = vec![0.2; a.model.nv];
    }
    let _ = run(&wrist, &mut wrist_plant, 4.0, |n, p| {
        p.ext_force = if n >= 2500 { f } else { Vec3::zeros() }
    });
    let moved = (plant.pos - rest_plant.pos).y;
    let moved_wrist = (wrist_plant.pos - rest_plant.pos).y;
    println!(
        "pushed {pushed:?}, at rest {rest:?}: moved {moved:.6e} m, wrist sensors {moved_wrist:.6e} m"
    );
    assert!(moved > 1e-4, "{moved}");
    assert!(
        (moved / moved_wrist - 1.0).abs() < 0.01,
        "{moved} vs {moved_wrist}"
    );
}

/// With joint-torque sensing the measured joint torques are checked as a wrench is: NaN or
/// beyond 10 × the torque limit is a bad wrench (status bit 8, the fault policy), while the wrist
/// inputs (NaN here) are not read.
#[test]
fn bad_joint_torques_are_bad_wrenches() {
    use tandem::control::multi_arm::status;
    for bad in [f64::NAN, 1e4] {
        let cfg = joint_torque_config(false);
        let mut plant = Plant::from_config(&cfg, None, BOX_START, &default_guesses());
        let r = run(&cfg, &mut plant, 0.6, |n, p| {
            for a in p.arms.iter_mut() {
                a.sensor = Vec6::repeat(f64::NAN);
            }
            if n >= 300 {
                p.arms[1].joint_torque[2] = bad;
            }
        });
        assert!(r.statuses.contains(&StepStatus::Fault), "{bad}: {r:?}");
        assert!(r.status_bits & status::INVALID_WRENCH != 0, "{bad}: {r:?}");
        assert!(r.peak_tau.is_finite());
    }
}
