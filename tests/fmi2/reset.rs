//! fmi2Reset + rerun gives exactly what a fresh instance gives.

use crate::common::*;

fn scenario_probe(f: &Fmu, res: &Resources) -> Vec<f64> {
    assert_eq!(f.set_reals(&[res.vr("gain")], &[-1.5]), OK);
    assert_eq!(f.set_reals(&[res.vr("offset[2]")], &[0.75]), OK);
    f.init(0.25);
    let mut out = run_probe(f, res, 0.25, 30, 1e-3);
    assert_eq!(
        f.set_reals(&[res.vr("gain")], &[3.0]),
        OK,
        "tunable during stepping"
    );
    let t = (0..30).fold(0.25, |t, _| t + 1e-3);
    out.extend(run_probe(f, res, t, 30, 0.7e-3));
    out
}

#[test]
fn reset_and_rerun_equal_a_fresh_instance() {
    let res = Resources::probe(3);
    let fresh = Fmu::new(api(), &res);
    let reference = scenario_probe(&fresh, &res);

    let f = Fmu::new(api(), &res);
    let first = scenario_probe(&f, &res);
    assert!(bits_eq(&first, &reference));
    for state_before_reset in ["step complete", "terminated", "error"] {
        match state_before_reset {
            "terminated" => {
                assert_eq!(f.terminate(), OK);
            }
            "error" => {
                assert_eq!(f.step(-1.0, 1e-3), ERROR);
            }
            _ => {}
        }
        assert_eq!(f.reset(), OK, "{:?}", f.errors());
        // start values are back
        assert_eq!(f.set_ints(&[res.vr("mode")], &[0]), OK);
        let again = scenario_probe(&f, &res);
        assert!(
            bits_eq(&again, &reference),
            "rerun after Reset from {state_before_reset} differs"
        );
    }
}

#[test]
fn reset_restores_start_values_and_needs_no_resource_files() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    assert_eq!(f.set_reals(&[res.vr("gain")], &[4.0]), OK);
    assert_eq!(f.set_strings(&[res.vr("label")], &["changed"]), OK);
    f.init(0.0);
    run_probe(&f, &res, 0.0, 3, 1e-3);
    // the resources folder disappears: Reset rebuilds from what was read at instantiation
    std::fs::remove_dir_all(&res.dir).unwrap();
    assert_eq!(f.reset(), OK, "{:?}", f.errors());
    assert_eq!(f.setup(0.0, None), OK);
    assert_eq!(f.enter(), OK);
    assert_eq!(f.reals(&[res.vr("gain")]), vec![1.0]);
    assert_eq!(
        f.get_strings(&[res.vr("label")]).1,
        vec!["probe".to_string()]
    );
    assert_eq!(
        f.get_strings(&[res.vr("note")]).1,
        vec!["hello from a resource".to_string()]
    );
    assert_eq!(f.get_ints(&[res.vr("ticks")]).1, vec![0]);
}

#[test]
fn gravity_pd_reset_equals_fresh() {
    let res = Resources::gravity_pd();
    let fresh = Fmu::new(api(), &res);
    fresh.init(0.0);
    let reference = run_gravity_pd(&fresh, &res, 0.0, 50, 1e-3);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.set_reals(&[res.vr("Kp[1]")], &[5.0]), OK);
    run_gravity_pd(&f, &res, 0.0, 20, 1e-3);
    assert_eq!(f.reset(), OK);
    f.init(0.0);
    assert!(bits_eq(
        &run_gravity_pd(&f, &res, 0.0, 50, 1e-3),
        &reference
    ));
}
