//! Issue 21, finding 2: a persistent bad input (NaN, or finite but beyond any physical meaning:
//! 1e200, 1e308) on any input of a controller FMU, held for 3000 steps through the C ABI. The
//! fault policy must converge: the fault is flagged at every step, the step where it appears is
//! the only fmi2Warning and the only log line of the episode, no step fails, the torque stays
//! finite, and `MultiArmImpedance` reaches its safe phase and stays there (no hold/ramp/resume
//! cycle).

use tandem::fmi2::variables::{Causality, VarType};

use crate::common::*;
use crate::support::*;

const STEPS: usize = 3000;
const BAD: [f64; 3] = [1e308, 1e200, f64::NAN];

/// Integer/Boolean parameters that make each controller read every input it has.
fn reading_every_input(config: &str) -> &'static [(&'static str, i32)] {
    match config {
        "MultiArmImpedance.toml" => &[("trajectory.use_builtin", 0)],
        // inputs ee.x_d..., vp.*.x_d..., ddq
        "MultiPointImpedance.toml" | "MultiPointImpedance_iiwa14.toml" => &[
            ("ee_trajectory", 0),
            ("vp_trajectory", 1),
            ("acceleration_source", 1),
        ],
        _ => &[],
    }
}

/// The joint-torque inputs are read only with the joint-torque sensing source: set it for them.
fn source_for(config: &str, input: &str) -> Vec<(String, i32)> {
    if !input.contains("joint_torque") {
        return Vec::new();
    }
    match config {
        "MultiArmImpedance.toml" => (1..=2)
            .map(|k| (format!("arm{k}.sensing.source"), 1))
            .collect(),
        _ => vec![("ee.sensing.source".to_string(), 1)],
    }
}

/// The first element of every Real input vector (one per input kind), e.g. `desired.position[1]`.
fn input_kinds(res: &Resources) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for v in res.table.variables.iter() {
        if v.causality == Causality::Input && v.ty == VarType::Real {
            let base = v.name.split('[').next().unwrap();
            if !out.iter().any(|n| n.split('[').next().unwrap() == base) {
                out.push(v.name.clone());
            }
        }
    }
    out
}

fn flagged(config: &str, f: &Fmu, res: &Resources) -> bool {
    match config {
        "GravityPD.toml" => f.get_bools(&[res.vr("input_fault")]).1[0] == 1,
        "MultiArmImpedance.toml" => f.get_ints(&[res.vr("status")]).1[0] & 1 != 0,
        _ => f.get_ints(&[res.vr("fault")]).1[0] != 0,
    }
}

/// What one persistent bad input did over `STEPS` steps (None: it behaved as required).
fn persistent_case(config: &str, input: &str, bad: f64) -> Option<String> {
    let res = packaged(config);
    let settings = reading_every_input(config)
        .iter()
        .map(|(n, x)| (n.to_string(), *x))
        .chain(source_for(config, input));
    let f = initialised_with(&res, settings);
    let tau: Vec<u32> = vrs_of(&res, Causality::Output, VarType::Real)
        .into_iter()
        .filter(|&vr| res.table.by_vr(vr).unwrap().name.contains("tau"))
        .collect();
    let phase_vr = res.table.by_name("fault_phase").map(|v| v.vr);
    let mut d = Driver::new(&res);
    let mut k = 0;
    for _ in 0..20 {
        let s = d.step(&f, k, 1e-3);
        assert!(
            s == OK || s == WARNING,
            "{config}: valid step {k}: {s} {:?}",
            f.errors()
        );
        k += 1;
    }
    f.clear_lines();
    let bad_vr = res.vr(input);
    let (mut warnings, mut problems) = (0, Vec::new());
    let mut phases = Vec::with_capacity(STEPS);
    for j in 0..STEPS {
        let vals = d.at(k).to_vec();
        assert_eq!(f.set_reals(&d.inputs, &vals), OK);
        assert_eq!(
            f.set_reals(&[bad_vr], &[bad]),
            OK,
            "the layer accepts any input value"
        );
        let s = f.step(k as f64 * 1e-3, 1e-3);
        k += 1;
        if s == WARNING {
            warnings += 1;
        } else if s != OK {
            problems.push(format!("step {j}: status {s}: {:?}", f.errors()));
            break;
        }
        if !f.reals(&tau).iter().all(|x| x.is_finite()) {
            problems.push(format!("step {j}: non-finite torque"));
        }
        if !flagged(config, &f, &res) {
            problems.push(format!("step {j}: fault not flagged"));
            break;
        }
        if let Some(vr) = phase_vr {
            phases.push(f.get_ints(&[vr]).1[0]);
        }
    }
    let lines = f.lines().len();
    if let Some(first_safe) = phases.iter().position(|&p| p == 3) {
        if let Some(j) = phases[first_safe..].iter().position(|&p| p != 3) {
            problems.push(format!(
                "left the safe phase at step {}: phase {}",
                first_safe + j,
                phases[first_safe + j]
            ));
        }
    } else if phase_vr.is_some() {
        problems.push(format!(
            "never reached the safe phase (last phase {:?})",
            phases.last()
        ));
    }
    if warnings != 1 {
        problems.push(format!("{warnings} fmi2Warning returns"));
    }
    if lines != 1 {
        problems.push(format!(
            "{lines} log lines: {:?}",
            f.lines().iter().take(3).collect::<Vec<_>>()
        ));
    }
    eprintln!(
        "{config} {input} = {bad:e}: {warnings} Warning(s), {lines} log line(s) over {STEPS} steps"
    );
    if bad == 1e200 {
        if let Some(l) = f.lines().first() {
            eprintln!("    {}", l.text);
        }
    }
    (!problems.is_empty()).then(|| format!("{config} {input} = {bad:e}: {}", problems.join("; ")))
}

fn persistent_bad_inputs(config: &str) {
    let res = packaged(config);
    let mut failures = Vec::new();
    for input in input_kinds(&res) {
        for bad in BAD {
            failures.extend(persistent_case(config, &input, bad));
        }
    }
    assert!(
        failures.is_empty(),
        "{} case(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn multi_arm_persistent_bad_input_reaches_the_safe_phase_with_one_warning() {
    persistent_bad_inputs("MultiArmImpedance.toml");
}

#[test]
fn multi_point_planar3_persistent_bad_input_is_one_warning_and_one_log_line() {
    persistent_bad_inputs("MultiPointImpedance.toml");
}

#[test]
fn multi_point_iiwa14_persistent_bad_input_is_one_warning_and_one_log_line() {
    persistent_bad_inputs("MultiPointImpedance_iiwa14.toml");
}

#[test]
fn gravity_pd_persistent_bad_input_is_one_warning_and_one_log_line() {
    persistent_bad_inputs("GravityPD.toml");
}
