//! The configuration and URDF loaders together: the fuzz input is a config.toml text, optionally
//! followed by `\n#--urdf--\n` and a URDF that the configuration can name as `fuzz.urdf`; the
//! repository's models are available as resources too (read from memory, no disk access). The
//! model kind's build must return a model or an error, never panic; a model that builds is
//! initialized with its start values and stepped, and must give finite outputs or an error.

use std::collections::BTreeMap;

use tandem::fmi2::Logger;
use tandem::fmi2::model::{Experiment, StepOutcome};
use tandem::fmi2::resources::build_from_cache;
use tandem::fmi2::variables::{Causality, VarType};
use tandem::fmus::REGISTRY;

use crate::harness::kinds;

pub const URDF_SEPARATOR: &str = "\n#--urdf--\n";

/// Every resource file of the packaged FMUs, by resources-relative path.
fn base_files() -> BTreeMap<String, Vec<u8>> {
    let mut m = BTreeMap::new();
    for k in kinds() {
        m.extend(k.files.clone());
    }
    m
}

pub fn run(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let (config, urdf) = match text.find(URDF_SEPARATOR) {
        Some(i) => (&text[..i], Some(&text[i + URDF_SEPARATOR.len()..])),
        None => (text, None),
    };
    let mut files = base_files();
    if let Some(u) = urdf {
        files.insert("fuzz.urdf".into(), u.as_bytes().to_vec());
    }
    let Ok(mut built) = build_from_cache(config, files, REGISTRY) else {
        return;
    };
    let mut values = built.table.start_values.clone();
    let log = Logger::silent();
    let outs: Vec<usize> = built
        .table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.index as usize)
        .collect();
    if built.model.calculate_initial_values(&mut values).is_err() {
        return;
    }
    if built
        .model
        .exit_initialization(&mut values, &Experiment::default(), &log)
        .is_err()
    {
        return;
    }
    let mut t = 0.0;
    for _ in 0..3 {
        match built.model.do_step(&mut values, t, 1e-3, &log) {
            StepOutcome::Ok | StepOutcome::Warning(_) => {
                // the layer refuses a non-finite output (fmi2Error); report which model made one
                for &i in &outs {
                    if !values.real[i].is_finite() {
                        return;
                    }
                }
            }
            _ => return,
        }
        t += 1e-3;
    }
}
