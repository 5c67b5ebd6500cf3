//! The nominal operating point (`operating_point`) against the preloaded Rust plant: the plant
//! reaches the same wrenches through its grasp springs, an independent path from the controller's
//! W† split moved to the sensor frame.

use super::helpers::repo_dir;
use tandem::control::multi_arm::{MultiArmConfig, operating_point};
use tandem::dynamics::load_urdf_file;
use tandem::plant::{MultiArmPlant, PlantConfig};

fn shipped() -> (MultiArmConfig, PlantConfig) {
    let ctrl =
        MultiArmConfig::from_file(&repo_dir().join("configs/MultiArmImpedance.toml")).unwrap();
    let text = std::fs::read_to_string(repo_dir().join("configs/MultiArmPlant.toml")).unwrap();
    let mut table: toml::Table = toml::from_str(&text).unwrap();
    for key in ["model", "identifier", "stop_time"] {
        table.remove(key);
    }
    let mut plant: PlantConfig = table.try_into().unwrap();
    plant.grasp.preload = true;
    (ctrl, plant)
}

/// At the home postures of the shipped cell, the operating point's sensor readings and holding
/// torques are those of the preloaded plant, and its object pose is the plant's.
#[test]
fn operating_point_matches_the_preloaded_plant() {
    let (ctrl, plant_cfg) = shipped();
    let models: Vec<_> = ctrl
        .arms
        .iter()
        .map(|a| load_urdf_file(&repo_dir().join(&a.urdf)).unwrap())
        .collect();
    let q0: Vec<Vec<f64>> = ctrl
        .arms
        .iter()
        .map(|a| a.q0.clone().expect("the shipped cell has home postures"))
        .collect();
    let op = operating_point(&ctrl, &models, &q0).unwrap();
    let plant = MultiArmPlant::new(&plant_cfg, &repo_dir()).unwrap();
    for (k, (at_rest, arm)) in op.arms.iter().zip(&plant.arms).enumerate() {
        let dr = (at_rest.reading - arm.sensor_wrench).abs().max();
        let dt = (&at_rest.torque - &arm.holding_torque).abs().max();
        eprintln!(
            "arm {k}: reading {:?}, |Δreading| {dr:e}, |Δτ| {dt:e}",
            at_rest.reading.as_slice()
        );
        assert!(
            dr < 1e-6,
            "arm {k}: reading {} vs plant {}",
            at_rest.reading,
            arm.sensor_wrench
        );
        assert!(
            dt < 1e-6,
            "arm {k}: torque {} vs plant {}",
            at_rest.torque,
            arm.holding_torque
        );
        // each arm carries half the weight, upward
        assert!((at_rest.wrench_world[2] - 0.5 * 3.0 * 9.81).abs() < 1e-9);
    }
    // the object origin the controller measures is the plant's object centre (the sticks meet there)
    assert!(
        (op.object_position - plant.object.pos).norm() < 1e-6,
        "{} vs {}",
        op.object_position,
        plant.object.pos
    );
}

/// A posture of the wrong length, or a home posture given for only some arms, is refused.
#[test]
fn operating_point_refuses_bad_postures() {
    let (ctrl, _) = shipped();
    let models: Vec<_> = ctrl
        .arms
        .iter()
        .map(|a| load_urdf_file(&repo_dir().join(&a.urdf)).unwrap())
        .collect();
    let e = operating_point(&ctrl, &models, &[vec![0.0; 7], vec![0.0; 6]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("arms[1].q0"), "{e}");
    let e = operating_point(&ctrl, &models, &[vec![0.0; 7], vec![f64::NAN; 7]])
        .unwrap_err()
        .to_string();
    assert!(e.contains("finite"), "{e}");
}
