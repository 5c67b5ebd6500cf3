//! The models exported as FMUs, and the registry that maps the `model = "..."` key of an FMU's
//! `resources/config.toml` to a model type. To add a model: implement [`crate::fmi2::Model`],
//! add one line to [`REGISTRY`], and add a configuration in `configs/`.

pub mod gravity_pd;
pub mod multi_arm;
pub mod multi_arm_plant;
pub mod multi_point;

use crate::fmi2::ModelEntry;

/// Every model kind this binary can instantiate (kind name → constructor).
pub static REGISTRY: &[ModelEntry] = &[
    ModelEntry::of::<gravity_pd::GravityPd>("GravityPD"),
    ModelEntry::of::<multi_arm_plant::MultiArmPlantFmu>("MultiArmPlant"),
    ModelEntry::of::<multi_arm::MultiArmImpedanceFmu>("MultiArmImpedance"),
    ModelEntry::of::<crate::fmi2::probe::Probe>("Fmi2Probe"),
    ModelEntry::of::<multi_point::MultiPointFmu>("MultiPointImpedance"),
];
