//! Item 3: misuse of the API, on every packaged FMU (the layer's own tests in tests/fmi2 cover
//! the same cases on the probe model, and Reset on GravityPD; this runs them on each kind):
//!
//! | case                                   | tests/fmi2 (probe / GravityPD)                          | here, every FMU |
//! |----------------------------------------|----------------------------------------------------------|-----------------|
//! | unknown value references, wrong types  | stepping::unknown_references_wrong_types_null_pointers_and_empty_calls | `misuse_of_the_api_on_every_fmu` |
//! | fixed parameter after initialization   | stepping::set_rules_by_state_causality_and_variability   | idem |
//! | NULL pointers with nvr > 0             | stepping::unknown_references_..., fmu_state::truncated_..., logging::categories_follow_set_debug_logging | idem (every Get/Set type, FMU-state and status calls) |
//! | nvr = 0                                | stepping::unknown_references_...                          | idem |
//! | DoStep wrong point, negative/zero/NaN step | stepping::do_step_checks_the_communication_point_and_the_step_size | idem |
//! | Free twice, calls on a freed handle    | stepping::unknown_references_..., state_table::every_function_in_every_state | idem |
//! | calls after an error                   | state_table::every_function_in_every_state, state_table::an_error_moves_the_instance_to_the_error_state | idem |
//! | Reset + rerun = fresh instance         | reset::reset_and_rerun_equal_a_fresh_instance, reset::gravity_pd_reset_equals_fresh | `reset_and_rerun_equal_a_fresh_instance_for_every_fmu` |

use std::ffi::c_char;

use tandem::fmi2::ffi::*;
use tandem::fmi2::variables::{Causality, VarType, Variability};

use crate::common::*;
use crate::support::*;

fn initialized(res: &Resources) -> Fmu<'static> {
    let f = Fmu::new(api(), res);
    f.init(0.0);
    drive(&f, res, 0, 3);
    f
}

/// Asserts fmi2Error and that the last message contains `msg`.
fn err(f: &Fmu, status: i32, msg: &str, what: &str) {
    assert_eq!(status, ERROR, "{what}");
    assert!(
        f.last_text().contains(msg),
        "{what}: '{msg}' not in {}",
        f.last_text()
    );
}

fn misuse(config: &str) {
    let res = packaged(config);
    let n = res.table.variables.len() as u32;
    let a = api();
    let real_out = vrs_of(&res, Causality::Output, VarType::Real)[0];
    let real_in = vrs_of(&res, Causality::Input, VarType::Real)[0];
    let int_vr = res
        .table
        .variables
        .iter()
        .find(|v| v.ty == VarType::Integer)
        .map(|v| v.vr);
    let fixed = res
        .table
        .variables
        .iter()
        .find(|v| {
            v.causality == Causality::Parameter
                && v.variability == Variability::Fixed
                && v.ty == VarType::Real
        })
        .unwrap_or_else(|| panic!("{config}: no fixed Real parameter"));

    // unknown value references, for every type
    for (what, status) in [
        ("GetReal", {
            let f = initialized(&res);
            let s = f.get_reals(&[n + 3]).0;
            (f, s)
        }),
        ("SetReal", {
            let f = initialized(&res);
            let s = f.set_reals(&[u32::MAX], &[1.0]);
            (f, s)
        }),
        ("GetInteger", {
            let f = initialized(&res);
            let s = f.get_ints(&[n]).0;
            (f, s)
        }),
        ("SetBoolean", {
            let f = initialized(&res);
            let s = f.set_bools(&[n + 100], &[1]);
            (f, s)
        }),
        ("GetString", {
            let f = initialized(&res);
            let s = f.get_strings(&[n * 2]).0;
            (f, s)
        }),
    ] {
        let (f, s) = status;
        err(
            &f,
            s,
            "unknown value reference",
            &format!("{config} {what}"),
        );
        assert!(
            f.last_text()
                .contains(&format!("this FMU has {n} variables")),
            "{}",
            f.last_text()
        );
    }
    // a value reference of the wrong type
    let f = initialized(&res);
    err(
        &f,
        f.get_ints(&[real_out]).0,
        "not a Integer variable",
        &format!("{config} GetInteger of a Real"),
    );
    if let Some(iv) = int_vr {
        let f = initialized(&res);
        err(
            &f,
            f.set_reals(&[iv], &[1.0]),
            "not a Real variable",
            &format!("{config} SetReal of an Integer"),
        );
    }
    // a fixed parameter after initialization
    let f = initialized(&res);
    err(
        &f,
        f.set_reals(&[fixed.vr], &[0.0]),
        &format!(
            "cannot set '{}' (causality=parameter, variability=fixed) in state StepComplete",
            fixed.name
        ),
        &format!("{config} fixed parameter after initialization"),
    );
    // NULL pointers with nvr > 0, for every Get/Set type
    let vr1 = [real_in];
    let mut x = [0.0f64];
    let mut xi = [0i32];
    let null_cases: Vec<(&str, Box<dyn Fn(fmi2Component) -> i32>)> = vec![
        (
            "GetReal vr",
            Box::new(move |c| unsafe { (a.get_real)(c, std::ptr::null(), 1, [0.0].as_mut_ptr()) }),
        ),
        (
            "GetReal value",
            Box::new(move |c| unsafe { (a.get_real)(c, vr1.as_ptr(), 1, std::ptr::null_mut()) }),
        ),
        (
            "SetReal value",
            Box::new(move |c| unsafe { (a.set_real)(c, vr1.as_ptr(), 1, std::ptr::null()) }),
        ),
        (
            "GetInteger value",
            Box::new(move |c| unsafe { (a.get_integer)(c, vr1.as_ptr(), 1, std::ptr::null_mut()) }),
        ),
        (
            "SetInteger vr",
            Box::new(move |c| unsafe { (a.set_integer)(c, std::ptr::null(), 2, [0, 0].as_ptr()) }),
        ),
        (
            "GetBoolean value",
            Box::new(move |c| unsafe { (a.get_boolean)(c, vr1.as_ptr(), 1, std::ptr::null_mut()) }),
        ),
        (
            "SetBoolean value",
            Box::new(move |c| unsafe { (a.set_boolean)(c, vr1.as_ptr(), 1, std::ptr::null()) }),
        ),
        (
            "GetString value",
            Box::new(move |c| unsafe { (a.get_string)(c, vr1.as_ptr(), 1, std::ptr::null_mut()) }),
        ),
        (
            "SetString vr",
            Box::new(move |c| unsafe {
                (a.set_string)(
                    c,
                    std::ptr::null(),
                    1,
                    [std::ptr::null::<c_char>()].as_ptr(),
                )
            }),
        ),
        (
            "GetFMUstate",
            Box::new(move |c| unsafe { (a.get_fmu_state)(c, std::ptr::null_mut()) }),
        ),
        (
            "FreeFMUstate",
            Box::new(move |c| unsafe { (a.free_fmu_state)(c, std::ptr::null_mut()) }),
        ),
        (
            "SetFMUstate NULL",
            Box::new(move |c| unsafe { (a.set_fmu_state)(c, std::ptr::null_mut()) }),
        ),
        (
            "SerializeFMUstate",
            Box::new(move |c| unsafe {
                (a.serialize)(c, std::ptr::null_mut(), std::ptr::null_mut(), 64)
            }),
        ),
        (
            "DeSerializeFMUstate",
            Box::new(move |c| unsafe {
                (a.deserialize)(c, std::ptr::null(), 64, &mut std::ptr::null_mut())
            }),
        ),
        (
            "GetRealStatus",
            Box::new(move |c| unsafe {
                (a.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, std::ptr::null_mut())
            }),
        ),
        (
            "SetDebugLogging",
            Box::new(move |c| unsafe { (a.set_debug_logging)(c, 1, 4, std::ptr::null()) }),
        ),
    ];
    for (what, call) in &null_cases {
        let f = initialized(&res);
        assert_eq!(call(f.c), ERROR, "{config}: {what} with NULL");
        assert!(
            f.last_text().contains("NULL"),
            "{config} {what}: {}",
            f.last_text()
        );
    }
    let _ = (&mut x, &mut xi);
    // nvr = 0 with NULL arrays is a no-op
    let f = initialized(&res);
    unsafe {
        assert_eq!(
            (a.get_real)(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!((a.set_real)(f.c, std::ptr::null(), 0, std::ptr::null()), OK);
        assert_eq!(
            (a.get_integer)(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            (a.set_boolean)(f.c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
        assert_eq!(
            (a.get_string)(f.c, std::ptr::null(), 0, std::ptr::null_mut()),
            OK
        );
        assert_eq!(
            (a.set_string)(f.c, std::ptr::null(), 0, std::ptr::null()),
            OK
        );
    }
    assert_eq!(
        f.step(3e-3, 1e-3),
        OK,
        "{config}: the no-op calls left the instance usable"
    );
    // an absurd nvr is refused before any pointer is read
    unsafe {
        assert_eq!(
            (a.get_real)(f.c, vr1.as_ptr(), usize::MAX, [0.0].as_mut_ptr()),
            ERROR
        );
    }
    assert!(f.last_text().contains("exceeds"), "{}", f.last_text());
    // DoStep with a wrong communication point, a negative, zero or NaN step, beyond stopTime
    for (t, h, msg) in [
        (7e-3, 1e-3, "but the FMU is at t = 0.003 s"),
        (0.0, 1e-3, "but the FMU is at t = 0.003 s"),
        (
            3e-3,
            -1e-3,
            "communicationStepSize = -0.001 s must be positive",
        ),
        (3e-3, 0.0, "communicationStepSize = 0 s must be positive"),
        (3e-3, f64::NAN, "communicationStepSize = NaN"),
        (3e-3, f64::INFINITY, "communicationStepSize = inf"),
        (
            f64::NEG_INFINITY,
            1e-3,
            "currentCommunicationPoint = -inf is not finite",
        ),
    ] {
        let f = initialized(&res);
        err(&f, f.step(t, h), msg, &format!("{config} DoStep({t}, {h})"));
        // calls after an error: only reads, FMU-state calls, Reset and Free remain
        err(
            &f,
            f.step(3e-3, 1e-3),
            "Illegal call sequence (the instance is in state Error)",
            "DoStep after an error",
        );
        err(
            &f,
            f.set_reals(&[real_in], &[0.0]),
            "Illegal call sequence",
            "SetReal after an error",
        );
        err(
            &f,
            f.terminate(),
            "Illegal call sequence",
            "Terminate after an error",
        );
        assert_eq!(
            f.get_reals(&[real_out]).0,
            OK,
            "{config}: outputs stay readable after an error"
        );
        assert!(f.reals(&[real_out])[0].is_finite());
    }
    let f = Fmu::new(api(), &res);
    assert_eq!(f.setup(0.0, Some(5e-3)), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.exit(), OK);
    err(
        &f,
        f.step(0.0, 6e-3),
        "goes beyond stopTime = 0.005 s",
        &format!("{config} beyond stopTime"),
    );
    // Free twice, and calls on the freed handle
    let mut f = initialized(&res);
    let c = f.c;
    f.free();
    unsafe {
        (a.free_instance)(c);
        (a.free_instance)(c);
        let mut y = 0.0;
        assert_eq!((a.get_real)(c, [real_out].as_ptr(), 1, &mut y), ERROR);
        assert_eq!((a.do_step)(c, 0.0, 1e-3, 1), ERROR);
        assert_eq!((a.reset)(c), ERROR);
    }
    // a stale FMU state of a freed instance is not accepted by another one
    let g = initialized(&res);
    let s = g.get_state();
    let h = initialized(&res);
    err(
        &h,
        h.set_state(s),
        "not a live FMU state of this instance",
        &format!("{config} foreign FMUstate"),
    );
    eprintln!("{config}: every misuse case answered fmi2Error with a message, nothing crashed");
}

#[test]
fn misuse_of_the_api_on_every_fmu() {
    for (file, _) in packaged_configs() {
        misuse(&file);
    }
}

/// Runs a scenario with a tunable change (if the FMU has a tunable) and variable step sizes;
/// returns every output after every step.
fn scenario(f: &Fmu, res: &Resources) -> Vec<f64> {
    f.init(0.0);
    let mut out = drive(f, res, 0, 40);
    if let Some(t) = res.table.variables.iter().find(|v| {
        v.causality == Causality::Parameter
            && v.variability == Variability::Tunable
            && v.ty == VarType::Real
    }) {
        let x = f.reals(&[t.vr])[0];
        assert_eq!(f.set_reals(&[t.vr], &[x]), OK, "{:?}", f.errors());
    }
    out.extend(drive(f, res, 40, 40));
    out
}

#[test]
fn reset_and_rerun_equal_a_fresh_instance_for_every_fmu() {
    for (file, _) in packaged_configs() {
        let res = packaged(&file);
        let fresh = Fmu::new(api(), &res);
        let reference = scenario(&fresh, &res);
        let f = Fmu::new(api(), &res);
        let first = scenario(&f, &res);
        assert!(
            bits_eq(&first, &reference),
            "{file}: two fresh instances differ"
        );
        for before in [
            "step complete",
            "terminated",
            "error",
            "initialization mode",
            "instantiated",
        ] {
            match before {
                "terminated" => assert_eq!(f.terminate(), OK),
                "error" => assert_eq!(f.step(-1.0, 1e-3), ERROR),
                "initialization mode" => {
                    assert_eq!(f.reset(), OK);
                    assert_eq!(f.setup(0.0, None), OK);
                    assert_eq!(f.enter(), OK);
                }
                "instantiated" => assert_eq!(f.reset(), OK),
                _ => {}
            }
            assert_eq!(
                f.reset(),
                OK,
                "{file}: Reset from {before}: {:?}",
                f.errors()
            );
            let again = scenario(&f, &res);
            assert!(
                bits_eq(&again, &reference),
                "{file}: rerun after Reset from {before} differs from a fresh instance"
            );
        }
        eprintln!(
            "{file}: Reset from 5 states, each rerun bit-identical to a fresh instance ({} values)",
            reference.len()
        );
    }
}
