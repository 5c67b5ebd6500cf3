//! Issue 21, finding 3: every parameter of every FMU declares a physically meaningful range
//! (min and max in modelDescription.xml, enforced by fmi2SetReal/fmi2SetInteger), and a value
//! inside it either is refused with a message (at fmi2ExitInitializationMode by the model's own
//! checks, or at the set call for a tunable while stepping) or lets the FMU step: no accepted
//! value kills the instance at a later fmi2DoStep.

use tandem::fmi2::variables::{Causality, VarType, Variability};

use crate::common::*;
use crate::support::*;

const STEPS: usize = 200;

/// Every Real and Integer parameter: (name, type, tunable, min, max).
fn parameters(res: &Resources) -> Vec<(String, VarType, bool, Option<f64>, Option<f64>)> {
    res.table
        .variables
        .iter()
        .filter(|v| {
            v.causality == Causality::Parameter && matches!(v.ty, VarType::Real | VarType::Integer)
        })
        .map(|v| {
            (
                v.name.clone(),
                v.ty,
                v.variability == Variability::Tunable,
                v.min,
                v.max,
            )
        })
        .collect()
}

fn set(f: &Fmu, res: &Resources, name: &str, ty: VarType, x: f64) -> i32 {
    let vr = res.vr(name);
    match ty {
        VarType::Real => f.set_reals(&[vr], &[x]),
        _ => f.set_ints(&[vr], &[x as i32]),
    }
}

/// Steps `STEPS` periods; None if no step failed and every Real output stayed finite.
fn steps_fail(f: &Fmu, res: &Resources, k0: usize) -> Option<String> {
    let mut d = Driver::new(res);
    let outs = vrs_of(res, Causality::Output, VarType::Real);
    for k in k0..k0 + STEPS {
        let s = d.step(f, k, 1e-3);
        if !(s == OK || s == WARNING || s == DISCARD) {
            return Some(format!("step {k}: status {s}: {:?}", f.errors()));
        }
        if let Some(x) = f.reals(&outs).iter().find(|x| !x.is_finite()) {
            return Some(format!("step {k}: non-finite output {x}"));
        }
    }
    None
}

/// One parameter at one value inside its range, set before initialization.
fn at_start(config: &str, res: &Resources, name: &str, ty: VarType, x: f64) -> Option<String> {
    let f = Fmu::new(api(), res);
    if set(&f, res, name, ty, x) != OK {
        return Some(format!(
            "refused at the set call inside its range: {:?}",
            f.errors()
        ));
    }
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    if f.exit() != OK {
        let text = f.last_text();
        // refused by the model: acceptable with a message that names a parameter
        return (!text.contains("parameter") && !text.contains(name.split('[').next().unwrap()))
            .then(|| format!("{config}: refused at initialization without naming it: {text}"));
    }
    steps_fail(&f, res, 0)
}

/// A tunable set to `x` while stepping: refused at the call, or the FMU keeps stepping.
fn while_stepping(res: &Resources, name: &str, ty: VarType, x: f64) -> Option<String> {
    let f = Fmu::new(api(), res);
    f.init(0.0);
    drive(&f, res, 0, 5);
    if set(&f, res, name, ty, x) != OK {
        return None;
    }
    steps_fail(&f, res, 5)
}

fn every_parameter_in_range_is_refused_or_works(config: &str) {
    let res = packaged(config);
    let mut failures = Vec::new();
    let params = parameters(&res);
    for (name, ty, tunable, lo, hi) in &params {
        let (Some(lo), Some(hi)) = (*lo, *hi) else {
            failures.push(format!(
                "{name}: no declared range (min {lo:?}, max {hi:?})"
            ));
            continue;
        };
        // the bounds, and the smallest positive value where 0 is the bound (0 may be excluded)
        let tiny = (lo == 0.0 && *ty == VarType::Real).then_some(f64::from_bits(1));
        for x in [lo, hi].into_iter().chain(tiny) {
            if let Some(m) = at_start(config, &res, name, *ty, x) {
                failures.push(format!("{name} = {x:e} (set before initialization): {m}"));
            }
            if *tunable {
                if let Some(m) = while_stepping(&res, name, *ty, x) {
                    failures.push(format!("{name} = {x:e} (set while stepping): {m}"));
                }
            }
        }
    }
    eprintln!(
        "{config}: {} parameters at both bounds, {} failures",
        params.len(),
        failures.len()
    );
    assert!(
        failures.is_empty(),
        "{config}: {} case(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn gravity_pd_parameters_in_range_never_fail_a_step() {
    every_parameter_in_range_is_refused_or_works("GravityPD.toml");
}

#[test]
fn multi_arm_parameters_in_range_never_fail_a_step() {
    every_parameter_in_range_is_refused_or_works("MultiArmImpedance.toml");
}

#[test]
fn multi_point_planar3_parameters_in_range_never_fail_a_step() {
    every_parameter_in_range_is_refused_or_works("MultiPointImpedance.toml");
}

#[test]
fn multi_point_iiwa14_parameters_in_range_never_fail_a_step() {
    every_parameter_in_range_is_refused_or_works("MultiPointImpedance_iiwa14.toml");
}

#[test]
fn multi_arm_plant_parameters_in_range_never_fail_a_step() {
    every_parameter_in_range_is_refused_or_works("MultiArmPlant.toml");
}

/// MultiArmPlant (before: "mass matrix … not positive definite" at a later DoStep, fmi2Error):
/// a finite torque no actuator could give (1e6 N.m) is refused like a non-finite one (fmi2Discard,
/// the state unchanged, the message names the bound); a q0 inside the joint range that puts a
/// flange 0.9 m from the object is refused at initialization, naming the substep, the springs and
/// the lever.
#[test]
fn plant_refuses_absurd_torques_and_configurations_it_cannot_integrate() {
    let res = packaged("MultiArmPlant.toml");
    let outs = vrs_of(&res, Causality::Output, VarType::Real);
    for tau in [1e6, -1e6, 1e308] {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        drive(&f, &res, 0, 5);
        let before = f.reals(&outs);
        assert_eq!(f.set_reals(&[res.vr("arm1.tau[1]")], &[tau]), OK);
        assert_eq!(f.step(5e-3, 1e-3), DISCARD, "tau = {tau}");
        let text = f.last_text();
        assert!(
            text.contains("arm1.tau[1]") && text.contains("effort limit"),
            "{text}"
        );
        assert!(
            bits_eq(&f.reals(&outs), &before),
            "a refused step changed the outputs"
        );
    }
    let g = Fmu::new(api(), &res);
    let vr = res.vr("arm1.q0[1]");
    assert_eq!(
        g.set_reals(&[vr], &[start_real(&res, "arm1.q0[1]") + 1.0]),
        OK
    );
    assert_eq!(g.setup(0.0, None), OK);
    assert_eq!(g.enter(), OK);
    assert_eq!(
        g.exit(),
        ERROR,
        "an inconsistent q0 is refused at initialization"
    );
    let text = g.last_text();
    eprintln!("{text}");
    assert!(
        text.contains("max_substep") && text.contains("lever") && text.contains("q0"),
        "{text}"
    );
    // outside the joint range: refused at the set call, naming the bound
    assert_eq!(g.reset(), OK);
    assert_eq!(g.set_reals(&[vr], &[10.0]), ERROR);
    assert!(
        g.last_text().contains("arm1.q0[1]") && g.last_text().contains("maximum"),
        "{}",
        g.last_text()
    );
}
