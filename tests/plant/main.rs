//! Physical invariants of the Rust plant (N arms + grasped object + compliant plate).

use std::path::Path;
use tandem::plant::{MultiArmPlant, PlantConfig};

fn config(extra: &str, grasp_damping: f64) -> PlantConfig {
    let text = format!(
        r#"
        max_substep = 1e-4
        [[arms]]
        urdf = "iiwa14.urdf"
        flange_frame = "iiwa_link_ee"
        base_xyz = [0.0, 0.0, 0.0]
        q0 = [0.0, 0.6, 0.0, -1.2, 0.0, 0.9, 0.0]
        [[arms]]
        urdf = "iiwa14.urdf"
        flange_frame = "iiwa_link_ee"
        base_xyz = [1.2, 0.0, 0.0]
        base_rpy = [0.0, 0.0, 3.141592653589793]
        q0 = [0.0, 0.6, 0.0, -1.2, 0.0, 0.9, 0.0]
        [object]
        mass = 2.0
        inertia = [0.01, 0.02, 0.02]
        size = [0.3, 0.15, 0.15]
        xyz = [0.6, 0.0, 0.5]
        [grasp]
        stiffness = 2e4
        damping = {grasp_damping}
        angular_stiffness = 500.0
        angular_damping = {angular}
        {extra}
        "#,
        angular = grasp_damping * 0.02
    );
    toml::from_str(&text).unwrap()
}

fn models() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/models"))
}

/// Without damping or torques, semi-implicit Euler keeps the total energy bounded near its start.
#[test]
fn undamped_plant_conserves_energy() {
    let mut plant = MultiArmPlant::new(&config("", 0.0), models()).unwrap();
    for (i, v) in plant.arms[0].v.iter_mut().enumerate() {
        *v = 0.3 * (i as f64 + 1.0).sin();
    }
    plant.evaluate_grasps();
    let e0 = plant.energy();
    let zero = [0.0; 14];
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        plant.step(&zero, 1e-3).unwrap();
        worst = worst.max((plant.energy() - e0).abs());
    }
    // the arms fall under gravity from a non-equilibrium posture: tens of joules exchanged
    let scale = plant.arms.iter().map(|a| a.v.norm()).fold(0.0, f64::max);
    assert!(scale > 0.5, "the system should be moving, |v| = {scale}");
    eprintln!("energy {e0} J, worst drift {worst} J, max joint speed {scale} rad/s");
    assert!(
        worst < 0.02 * e0.abs().max(10.0),
        "energy drift {worst} J from {e0} J"
    );
}

/// With damping in the grasp and zero torques the energy never grows (passivity).
#[test]
fn damped_plant_dissipates_energy() {
    let mut plant = MultiArmPlant::new(&config("", 200.0), models()).unwrap();
    let zero = [0.0; 14];
    let mut last = plant.energy();
    for _ in 0..500 {
        plant.step(&zero, 1e-3).unwrap();
        let e = plant.energy();
        assert!(
            e <= last + 1e-6 * last.abs().max(1.0),
            "energy grew from {last} to {e}"
        );
        last = e;
    }
}

/// The plate spring at rest under a constant push settles at F / K, and the contact force equals it.
#[test]
fn plate_settles_at_force_over_stiffness() {
    let plate = r#"
        [plate]
        surface_point = [0.6, 0.0, 0.5]
        direction = [0.0, 0.0, -1.0]
        stiffness = 5000.0
        damping = 200.0
        mass = 1.0
        contact_stiffness = 1e5
        contact_damping = 500.0
    "#;
    // arms held by joint torques equal to their gravity + grasp terms at q0 is not needed here:
    // only the object and plate matter, so use one arm with a very soft grasp and let gravity push
    let mut cfg = config(plate, 50.0);
    cfg.grasp.stiffness = 1e-3;
    cfg.grasp.angular_stiffness = 1e-3;
    cfg.grasp.damping = 0.0;
    cfg.grasp.angular_damping = 0.0;
    // the box bottom face starts on the plate surface
    cfg.plate.as_mut().unwrap().surface_point = [0.6, 0.0, 0.5 - 0.075];
    let mut plant = MultiArmPlant::new(&cfg, models()).unwrap();
    for _ in 0..3000 {
        // keep the arms from falling: their own gravity torques (arms are irrelevant to the plate)
        let taus: Vec<f64> = plant
            .arms
            .iter()
            .flat_map(|a| {
                let mut d = tandem::dynamics::Data::new(&a.model);
                tandem::dynamics::gravity(&a.model, &mut d, a.q.as_slice())
                    .iter()
                    .copied()
                    .collect::<Vec<_>>()
            })
            .collect();
        plant.step(&taus, 1e-3).unwrap();
    }
    let weight = 2.0 * 9.81;
    let expected = weight / 5000.0;
    assert!(
        (plant.plate_x - expected).abs() < 0.01 * expected,
        "plate x {} vs {}",
        plant.plate_x,
        expected
    );
    assert!(
        (plant.contact_force - weight).abs() < 0.01 * weight,
        "contact {} vs {}",
        plant.contact_force,
        weight
    );
}

/// A step a few ulps longer or shorter than 1 ms (libcosim passes h = t_{k+1} − t_k from integer
/// nanoseconds) takes the same number of substeps, so the states stay within rounding of each
/// other; one more substep per step (11 instead of 10) moves them by far more than that.
#[test]
fn step_count_is_robust_to_rounding_of_the_step_size() {
    let new = |max_substep: f64| {
        let mut c = config("", 200.0);
        c.max_substep = max_substep;
        MultiArmPlant::new(&c, models()).unwrap()
    };
    let (mut a, mut b, mut c, mut eleven) = (new(1e-4), new(1e-4), new(1e-4), new(0.95e-4));
    let start = a.arms[0].q.clone();
    let zero = [0.0; 14];
    let (h, up, down) = (
        1e-3,
        1e-3 * (1.0 + 4.0 * f64::EPSILON),
        1e-3 * (1.0 - 4.0 * f64::EPSILON),
    );
    assert!(up > h && down < h);
    for _ in 0..100 {
        a.step(&zero, h).unwrap();
        b.step(&zero, up).unwrap();
        c.step(&zero, down).unwrap();
        eleven.step(&zero, h).unwrap();
    }
    let diff = |x: &MultiArmPlant, y: &MultiArmPlant| {
        x.arms
            .iter()
            .zip(&y.arms)
            .map(|(p, q)| (&p.q - &q.q).abs().max())
            .fold(0.0, f64::max)
    };
    let travel = (&a.arms[0].q - &start).abs().max();
    let (d_up, d_down, d_sub) = (diff(&a, &b), diff(&a, &c), diff(&a, &eleven));
    eprintln!(
        "travel {travel:.3e} rad; steps 4 ulp long/short: {d_up:.1e}, {d_down:.1e} rad; 11 substeps: {d_sub:.1e} rad"
    );
    assert!(
        travel > 1e-3,
        "the arms must move (they fall under gravity)"
    );
    assert!(
        d_sub > 1e-9,
        "an extra substep must be visible at this tolerance"
    );
    assert!(d_up < 1e-12 && d_down < 1e-12);
}

/// With `grasp.preload`, the holding torques keep the preloaded plant at rest at q0 (the springs
/// already carry the weight), the wrist readings add up to the object's weight, and a sensor
/// frame other than the flange reads the same wrench moved there (negated with `sensor_negate`).
#[test]
fn preloaded_plant_rests_under_the_holding_torques() {
    let extra = "preload = true";
    let mut plant = MultiArmPlant::new(&config(extra, 200.0), models()).unwrap();
    let tau: Vec<f64> = plant
        .arms
        .iter()
        .flat_map(|a| a.holding_torque.iter().copied())
        .collect();
    let p0 = plant.object.pos;
    let q0: Vec<f64> = plant
        .arms
        .iter()
        .flat_map(|a| a.q.iter().copied())
        .collect();
    for _ in 0..500 {
        plant.step(&tau, 1e-3).unwrap();
    }
    let q: Vec<f64> = plant
        .arms
        .iter()
        .flat_map(|a| a.q.iter().copied())
        .collect();
    let dq = q
        .iter()
        .zip(&q0)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let dp = (plant.object.pos - p0).norm();
    eprintln!("after 0.5 s at rest: object moved {dp:e} m, joints {dq:e} rad");
    assert!(
        dp < 1e-9 && dq < 1e-9,
        "object moved {dp} m, joints {dq} rad"
    );
    // Σ_k (flange on object) = −m g, read through each sensor (flange frame) and rotated to the world
    let mut total = tandem::dynamics::spatial::Vec3::zeros();
    for (k, arm) in plant.arms.iter().enumerate() {
        total += plant.sensor_pose(k).rot * arm.sensor_wrench.fixed_rows::<3>(0);
    }
    assert!(
        (total - tandem::dynamics::spatial::Vec3::new(0.0, 0.0, 2.0 * 9.81)).norm() < 1e-9,
        "sum of readings {total}"
    );
    // without preload the same torques let the object sag by about m g / (2 k) before it settles
    let mut slack = MultiArmPlant::new(&config("", 200.0), models()).unwrap();
    for _ in 0..500 {
        slack.step(&tau, 1e-3).unwrap();
    }
    let sag = p0.z - slack.object.pos.z;
    assert!(
        sag > 0.2 * 2.0 * 9.81 / (2.0 * 2e4),
        "unpreloaded sag {sag} m"
    );
}

/// A sensor frame on another link reads the flange wrench moved there; `sensor_negate` flips it.
#[test]
fn sensor_frame_and_negation() {
    let base = MultiArmPlant::new(&config("preload = true", 200.0), models()).unwrap();
    let text = |negate: bool| {
        let mut c = config("preload = true", 200.0);
        c.arms[0].sensor_frame = Some("iiwa_link_7".into());
        c.arms[0].sensor_negate = negate;
        MultiArmPlant::new(&c, models()).unwrap()
    };
    let (moved, negated) = (text(false), text(true));
    assert_eq!(negated.arms[0].sensor_wrench, -moved.arms[0].sensor_wrench);
    // the force is the same vector in the world; the moment about the new origin adds r × f
    let fl = base.flange_pose(0);
    let s7 = moved.sensor_pose(0);
    let f_w = fl.rot * base.arms[0].sensor_wrench.fixed_rows::<3>(0);
    let m_w = fl.rot * base.arms[0].sensor_wrench.fixed_rows::<3>(3);
    let f_s = s7.rot * moved.arms[0].sensor_wrench.fixed_rows::<3>(0);
    let m_s = s7.rot * moved.arms[0].sensor_wrench.fixed_rows::<3>(3);
    assert!((f_s - f_w).norm() < 1e-12 * f_w.norm().max(1.0));
    let expected = m_w + (fl.pos - s7.pos).cross(&f_w);
    assert!((m_s - expected).norm() < 1e-9, "{m_s} vs {expected}");
    assert!(
        f_w.norm() > 5.0,
        "the preloaded sensor should read about half the weight, {f_w}"
    );
}
