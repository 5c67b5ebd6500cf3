//! `step` allocates nothing: every configuration, every acceleration source, the fault path,
//! rank-class and near-singular events, built-in and input trajectories.

use super::alloc::count_allocations;
use super::common::*;
use tandem::control::multi_point::*;

#[test]
fn step_is_allocation_free() {
    let mut cases: Vec<(String, MultiPointConfig)> = vec![];
    for src in [
        AccelerationSource::Model,
        AccelerationSource::Input,
        AccelerationSource::Filtered { cutoff_hz: 50.0 },
    ] {
        for mode in [ControlMode::MultiPoint, ControlMode::Conventional] {
            let mut c = config("MultiPointImpedance.toml");
            c.acceleration_source = src;
            c.mode = mode;
            cases.push((format!("planar3 {mode:?} {src:?}"), c.clone()));
            let mut i = config("MultiPointImpedance_iiwa14.toml");
            i.acceleration_source = src;
            i.mode = mode;
            i.trajectory.end_effector = EndEffectorTrajectory::Input;
            i.trajectory.virtual_points = VirtualTrajectory::Input;
            cases.push((format!("iiwa14 {mode:?} {src:?}"), i));
        }
    }
    for (name, cfg) in cases {
        let mut ctrl = controller(&cfg);
        let mut inp = Inputs::new(&ctrl);
        let mut out = Outputs::new(&ctrl);
        let q0 = cfg.initial_posture.clone().unwrap();
        inp.q.copy_from_slice(&q0);
        ctrl.step(&inp, &mut out);
        let mut rng = Rng(5);
        let ((), n) = count_allocations(|| {
            for k in 0..200 {
                inp.time = k as f64 * 1e-3;
                for (i, q) in q0.iter().enumerate() {
                    inp.q[i] = q + rng.uniform(-0.2, 0.2);
                    inp.dq[i] = rng.uniform(-0.5, 0.5);
                }
                inp.ee_wrench[0] = rng.uniform(-1.0, 1.0);
                match k {
                    50..=60 => inp.q[0] = f64::NAN, // fault path
                    61..=65 => inp.q[1] = 1.0e3,    // absurd q
                    100 => inp.q.fill(0.0),         // stretched: near-singular, class change
                    _ => {}
                }
                ctrl.step(&inp, &mut out);
            }
        });
        eprintln!("{name}: {n} allocations in 200 steps");
        assert_eq!(n, 0, "{name}");
    }
    // the counter does count (a check that could otherwise never fail)
    let (_, n) = count_allocations(|| vec![1u8; 16]);
    assert!(n >= 1);
}
