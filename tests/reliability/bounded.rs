//! Bounded work per call and outputs that are never non-finite: a too-long DoStep of the plant is
//! refused quickly and changes nothing; a non-finite output at the end of initialization is
//! refused like one after a step.

use std::time::Instant;

use tandem::fmi2::variables::{Causality, VarType};
use tandem::plant::MAX_SUBSTEPS_PER_STEP;

use crate::common::*;
use crate::support::*;

/// A plant DoStep that needs more than MAX_SUBSTEPS_PER_STEP substeps returns fmi2Error at once
/// with the bound in the log line; the plant state and the outputs are those before the call, and
/// a state saved before it resumes as if the call never happened.
#[test]
fn plant_step_beyond_the_substep_bound_is_refused_quickly_and_changes_nothing() {
    let res = packaged("MultiArmPlant.toml");
    let outs = vrs_of(&res, Causality::Output, VarType::Real);
    let max_substep = start_real(&res, "max_substep");
    let reference = Fmu::new(api(), &res);
    reference.init(0.0);
    let expected = drive(&reference, &res, 0, 10);
    // one substep over the bound, a long step and the h = 1e9 s
    let just_over = (MAX_SUBSTEPS_PER_STEP as f64 + 1.0) * max_substep;
    for h in [just_over, 1e5, 1e9] {
        let f = Fmu::new(api(), &res);
        f.init(0.0);
        let first = drive(&f, &res, 0, 5);
        let saved = f.get_state();
        let before_outputs = f.reals(&outs);
        let before_state = model_state(&payload(&res, &serialized(&f)));
        let clock = Instant::now();
        let status = f.step(5e-3, h);
        let took = clock.elapsed().as_secs_f64();
        assert_eq!(status, ERROR, "DoStep(h = {h})");
        assert!(took < 1.0, "DoStep(h = {h}) took {took} s");
        let text = f.last_text();
        assert!(
            text.contains(&format!(
                "at most {MAX_SUBSTEPS_PER_STEP} are run in one step"
            )),
            "{text}"
        );
        assert!(text.contains("the plant did not advance"), "{text}");
        assert!(
            bits_eq(&f.reals(&outs), &before_outputs),
            "outputs changed by a refused step"
        );
        assert_eq!(
            model_state(&payload(&res, &serialized(&f))),
            before_state,
            "plant state changed by a refused step"
        );
        eprintln!("DoStep(h = {h:e} s) refused in {took:.1e} s");
        assert_eq!(f.set_state(saved), OK, "{:?}", f.errors());
        let rest = drive(&f, &res, 5, 5);
        let all: Vec<f64> = first.into_iter().chain(rest).collect();
        assert!(
            bits_eq(&all, &expected),
            "continuation after the refused step differs"
        );
    }
}

/// Parameters that initialization turns into non-finite outputs (finite or infinite values that
/// the set call accepts): fmi2ExitInitializationMode returns fmi2Error (naming the output, or the
/// model's own reason where it has one), and no Real output reads non-finite afterwards.
#[test]
fn non_finite_outputs_at_the_end_of_initialization_are_refused() {
    for (config, name, value) in [
        ("MultiArmPlant.toml", "object.xyz0[1]", f64::INFINITY),
        ("MultiArmPlant.toml", "object.xyz0[2]", f64::INFINITY),
        ("MultiArmImpedance.toml", "gravity[1]", 1e308),
    ] {
        let res = packaged(config);
        let outs = vrs_of(&res, Causality::Output, VarType::Real);
        let f = Fmu::new(api(), &res);
        assert_eq!(f.setup(0.0, None), OK);
        assert_eq!(f.enter(), OK);
        if f.set_reals(&[res.vr(name)], &[value]) != OK {
            // refused where it is set: nothing non-finite can follow
            eprintln!(
                "{config}: {name} = {value} refused by the set call: {:?}",
                f.errors()
            );
            continue;
        }
        assert_eq!(f.exit(), ERROR, "{config}: {name} = {value}");
        let text = f.last_text();
        assert!(text.contains("fmi2ExitInitializationMode"), "{text}");
        let (st, y) = f.get_reals(&outs);
        assert_eq!(st, OK);
        let bad: Vec<&str> = outs
            .iter()
            .zip(&y)
            .filter(|(_, y)| !y.is_finite())
            .map(|(&vr, _)| res.table.by_vr(vr).unwrap().name.as_str())
            .collect();
        assert!(
            bad.is_empty(),
            "{config}: non-finite outputs after the refused initialization: {bad:?}"
        );
        eprintln!("{config}: {text}");
    }
}
