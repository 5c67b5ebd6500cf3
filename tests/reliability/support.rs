//! The FMUs as they are packaged (every `configs/*.toml` with a `model` key), generic drivers
//! and state helpers shared by the reliability tests.

#![allow(dead_code)]

use std::path::PathBuf;

use tandem::fmi2::resources::build_from_dir;
use tandem::fmi2::snapshot;
use tandem::fmi2::variables::{Causality, Start, VarType};
use tandem::fmus::REGISTRY;

use crate::common::*;

/// The configurations the packager turns into FMUs (every configs/*.toml with a `model` key),
/// as (file name, modelIdentifier).
pub fn packaged_configs() -> Vec<(String, String)> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(repo().join("configs")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|x| x != "toml") {
            continue;
        }
        let text = std::fs::read_to_string(&p).unwrap();
        if let Ok(h) = tandem::fmi2::model::parse_header(&text) {
            out.push((
                p.file_name().unwrap().to_string_lossy().into_owned(),
                h.identifier,
            ));
        }
    }
    out.sort();
    out
}

/// The FMU of `configs/<file>` as the packager builds it: the configuration, and every resource
/// file the model reads (resolved against the repository root, as the packager does), copied
/// into a fresh resources folder.
pub fn packaged(file: &str) -> Resources {
    let config = std::fs::read_to_string(repo().join("configs").join(file)).unwrap();
    let built =
        build_from_dir(&config, &repo(), REGISTRY).unwrap_or_else(|e| panic!("{file}: {e}"));
    let files: Vec<(String, Vec<u8>)> = built.files.into_iter().collect();
    let refs: Vec<(&str, &[u8])> = files
        .iter()
        .map(|(k, v)| (k.as_str(), v.as_slice()))
        .collect();
    Resources::custom(&file.replace(".toml", ""), &config, &refs)
}

/// The controller FMUs (inputs: joint states; outputs: torques), by configuration file.
pub fn controller_configs() -> Vec<String> {
    packaged_configs()
        .into_iter()
        .filter(|(f, _)| !f.starts_with("MultiArmPlant"))
        .map(|(f, _)| f)
        .collect()
}

/// Value references of `base[1]..base[n]`.
pub fn vec_vrs(res: &Resources, base: &str) -> Vec<u32> {
    (1..)
        .map_while(|i| res.table.by_name(&format!("{base}[{i}]")).map(|v| v.vr))
        .collect()
}

pub fn start_real(res: &Resources, name: &str) -> f64 {
    match &res
        .table
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .start
    {
        Some(Start::Real(x)) => *x,
        s => panic!("{name}: start {s:?}"),
    }
}

/// Value references of the variables of one causality and type.
pub fn vrs_of(res: &Resources, causality: Causality, ty: VarType) -> Vec<u32> {
    res.table
        .variables
        .iter()
        .filter(|v| v.causality == causality && v.ty == ty)
        .map(|v| v.vr)
        .collect()
}

/// Every Real, Integer and Boolean output (Integer/Boolean as f64).
pub fn all_outputs(f: &Fmu, res: &Resources) -> Vec<f64> {
    let mut out = f.reals(&vrs_of(res, Causality::Output, VarType::Real));
    out.extend(
        f.get_ints(&vrs_of(res, Causality::Output, VarType::Integer))
            .1
            .iter()
            .map(|&x| x as f64),
    );
    out.extend(
        f.get_bools(&vrs_of(res, Causality::Output, VarType::Boolean))
            .1
            .iter()
            .map(|&x| x as f64),
    );
    out
}

/// A generic input signal: every Real input at its start value plus a small smooth motion
/// (1e-3 of its unit), the same for every run with the same step index.
pub struct Driver {
    pub inputs: Vec<u32>,
    pub start: Vec<f64>,
    pub values: Vec<f64>,
}

impl Driver {
    pub fn new(res: &Resources) -> Driver {
        let inputs = vrs_of(res, Causality::Input, VarType::Real);
        let start: Vec<f64> = inputs
            .iter()
            .map(|&vr| match &res.table.by_vr(vr).unwrap().start {
                Some(Start::Real(x)) => *x,
                _ => 0.0,
            })
            .collect();
        Driver {
            values: start.clone(),
            inputs,
            start,
        }
    }

    /// Input values at step k (h = 1 ms).
    pub fn at(&mut self, k: usize) -> &[f64] {
        let t = k as f64 * 1e-3;
        for (i, (v, s)) in self.values.iter_mut().zip(&self.start).enumerate() {
            *v = s + 1e-3 * (3.0 * t + 0.7 * i as f64).sin();
        }
        &self.values
    }

    /// Sets the inputs of step k and steps from t = k·h; returns the status.
    pub fn step(&mut self, f: &Fmu, k: usize, h: f64) -> i32 {
        let vals = self.at(k).to_vec();
        assert_eq!(f.set_reals(&self.inputs, &vals), OK, "{:?}", f.errors());
        f.step(k as f64 * h, h)
    }
}

/// Runs `n` steps of 1 ms from step k0 with the generic driver; asserts fmi2OK; returns every
/// output after every step.
pub fn drive(f: &Fmu, res: &Resources, k0: usize, n: usize) -> Vec<f64> {
    let mut d = Driver::new(res);
    let mut out = Vec::new();
    for k in k0..k0 + n {
        let s = d.step(f, k, 1e-3);
        assert!(
            s == OK || s == WARNING,
            "step {k}: status {s}: {:?}",
            f.errors()
        );
        out.extend(all_outputs(f, res));
    }
    out
}

/// Identity of the FMU (SHA-256 of its GUID), the key that seals its FMU states.
pub fn identity(res: &Resources) -> [u8; 32] {
    snapshot::sha256(res.guid.as_bytes())
}

/// The serialized FMU state of `f` (a new state, freed again).
pub fn serialized(f: &Fmu) -> Vec<u8> {
    let mut s = f.get_state();
    let bytes = f.serialize(s);
    assert_eq!(f.free_state(&mut s), OK);
    bytes
}

/// The payload of a serialized state (framing and checksum removed).
pub fn payload(res: &Resources, bytes: &[u8]) -> Vec<u8> {
    snapshot::open(&identity(res), bytes).unwrap().to_vec()
}

/// The payload without its first byte (the state-machine state): what two instances in
/// different machine states but with the same values and model state share.
pub fn payload_without_machine_state(res: &Resources, f: &Fmu) -> Vec<u8> {
    payload(res, &serialized(f))[1..].to_vec()
}

/// The model's own part of a state payload (after the layer's fields and the value store; see
/// `Instance::encode_state`): for the plant, the physical state.
pub fn model_state(payload: &[u8]) -> Vec<u8> {
    let u64_at = |p: usize| u64::from_le_bytes(payload[p..p + 8].try_into().unwrap()) as usize;
    // machine state, time, last successful time, start, (stop?, stop), (tol?, tol), initial_dirty
    let mut p = 1 + 8 + 8 + 8 + 1 + 8 + 1 + 8 + 1;
    p += 8 + 8 * u64_at(p); // Real store
    p += 8 + 4 * u64_at(p); // Integer store
    p += 8 + u64_at(p); // Boolean store
    let n = u64_at(p); // String store
    p += 8;
    for _ in 0..n {
        p += 8 + u64_at(p);
    }
    let len = u64_at(p);
    assert_eq!(p + 8 + len, payload.len(), "state layout");
    payload[p + 8..].to_vec()
}

/// A sealed state equal to `bytes` but with the machine state replaced (e.g. a state saved in
/// Error made resumable as StepComplete), resealed with this FMU's identity.
pub fn with_machine_state(
    res: &Resources,
    bytes: &[u8],
    state: tandem::fmi2::state_machine::State,
) -> Vec<u8> {
    let mut p = payload(res, bytes);
    p[0] = state as u8;
    snapshot::seal(&identity(res), &p)
}

/// A scratch folder that is not removed automatically.
pub fn scratch_dir(name: &str) -> PathBuf {
    scratch(name)
}

/// Texts of every logged message that contains `needle`.
pub fn lines_with(f: &Fmu, needle: &str) -> Vec<LogLine> {
    f.lines()
        .into_iter()
        .filter(|l| l.text.contains(needle))
        .collect()
}

#[test]
fn every_packaged_fmu_builds_and_is_listed() {
    let configs = packaged_configs();
    eprintln!("packaged FMUs: {configs:?}");
    assert!(configs.len() >= 4, "{configs:?}");
    for (file, _) in &configs {
        let res = packaged(file);
        assert!(!res.table.variables.is_empty());
    }
}

/// `res`'s FMU set up at t = 0 and initialised with the Integer or Boolean `settings` (name,
/// value) set in initialization mode; asserts every call returns fmi2OK.
pub fn initialised_with<'a>(
    res: &'a Resources,
    settings: impl IntoIterator<Item = (String, i32)>,
) -> Fmu<'a> {
    let f = Fmu::new(api(), res);
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    for (n, x) in settings {
        let vr = res.vr(&n);
        let s = if res.table.by_vr(vr).unwrap().ty == VarType::Boolean {
            f.set_bools(&[vr], &[x])
        } else {
            f.set_ints(&[vr], &[x])
        };
        assert_eq!(s, OK, "{n}");
    }
    assert_eq!(f.exit(), OK, "{:?}", f.errors());
    f
}
