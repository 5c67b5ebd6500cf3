//! Logging through a real C-variadic logger: '%' in messages, categories, NULL callbacks,
//! panics and non-finite outputs.

use std::ffi::c_char;

use tandem::fmi2::ffi::*;
use tandem::fmi2::probe::{MODE_NAN_OUTPUT, MODE_PANIC, MODE_WARNING};

use crate::common::*;

#[test]
fn percent_signs_in_messages_are_passed_literally() {
    let res = Resources::probe(1);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.set_ints(&[res.vr("mode")], &[MODE_WARNING]), OK);
    assert_eq!(f.step(0.0, 1e-3), WARNING);
    let w = f
        .lines()
        .into_iter()
        .find(|l| l.status == WARNING)
        .expect("warning logged");
    assert_eq!(
        w.text,
        "fmi2DoStep at t = 0 s: probe warning with 100% literal %s %d %n"
    );
    assert_eq!(w.category, "logStatusWarning");
    assert_eq!(w.instance, "test");
    // a '%' in a user-supplied string (an unknown log category) as well
    let cat = cstr("%s%s%n%x");
    let cats = [cat.as_ptr()];
    assert_eq!(
        unsafe { (f.api.set_debug_logging)(f.c, 1, 1, cats.as_ptr()) },
        WARNING
    );
    assert!(f.last_text().contains("\"%s%s%n%x\""), "{}", f.last_text());
}

#[test]
fn null_logger_or_callbacks_give_a_null_instance() {
    let res = Resources::probe(1);
    let a = api();
    let name = cstr("x");
    let guid = cstr(&res.guid);
    let uri = cstr(&res.uri);
    let mut cb = Callbacks::new();
    cb.functions.logger = None;
    let c = unsafe {
        (a.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            &cb.functions,
            0,
            1,
        )
    };
    assert!(c.is_null());
    let c = unsafe {
        (a.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            uri.as_ptr(),
            std::ptr::null(),
            0,
            1,
        )
    };
    assert!(c.is_null());
}

#[test]
fn categories_follow_set_debug_logging() {
    let res = Resources::probe(1);
    let (f, lines) = Fmu::try_new(
        api(),
        Some("quiet"),
        FMI2_CO_SIMULATION,
        Some(&res.guid),
        Some(&res.uri),
        false,
    );
    let f = f.unwrap();
    assert!(
        lines.is_empty(),
        "loggingOn = false: no event messages, got {lines:?}"
    );
    f.init(0.0);
    assert!(f.lines().is_empty());
    // errors are always logged
    assert_eq!(f.step(3.0, 1e-3), ERROR);
    assert_eq!(f.lines().len(), 1);
    assert_eq!(f.lines()[0].category, "logStatusError");
    assert_eq!(f.reset(), OK);
    assert!(f.lines().len() == 1, "Reset's event message is filtered");
    let ev = cstr("logEvents");
    let cats: [*const c_char; 1] = [ev.as_ptr()];
    assert_eq!(
        unsafe { (f.api.set_debug_logging)(f.c, 1, 1, cats.as_ptr()) },
        OK
    );
    f.init(0.0);
    assert!(
        f.lines()
            .iter()
            .any(|l| l.category == "logEvents" && l.text.contains("initialized")),
        "{:?}",
        f.lines()
    );
    // warnings still off
    assert_eq!(f.set_ints(&[res.vr("mode")], &[MODE_WARNING]), OK);
    assert_eq!(f.step(0.0, 1e-3), WARNING);
    assert!(!f.lines().iter().any(|l| l.status == WARNING));
    // all on
    assert_eq!(
        unsafe { (f.api.set_debug_logging)(f.c, 1, 0, std::ptr::null()) },
        OK
    );
    assert_eq!(f.step(1e-3, 1e-3), WARNING);
    assert!(f.lines().iter().any(|l| l.status == WARNING));
    // NULL categories with nCategories > 0
    assert_eq!(
        unsafe { (f.api.set_debug_logging)(f.c, 1, 2, std::ptr::null()) },
        ERROR
    );
}

#[test]
fn a_panic_in_the_model_is_an_error_not_an_abort() {
    let res = Resources::probe(1);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.set_ints(&[res.vr("mode")], &[MODE_PANIC]), OK);
    assert_eq!(f.step(0.0, 1e-3), ERROR);
    assert!(
        f.last_text()
            .contains("internal error (panic: probe asked to panic (100% on purpose))"),
        "{}",
        f.last_text()
    );
    assert_eq!(f.reset(), OK);
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e-3), OK);
}

#[test]
fn a_non_finite_output_is_never_delivered() {
    let res = Resources::probe(2);
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    assert_eq!(f.set_ints(&[res.vr("mode")], &[MODE_NAN_OUTPUT]), OK);
    assert_eq!(f.step(0.0, 1e-3), ERROR);
    assert!(
        f.last_text().contains("non-finite output 'y[1]'"),
        "{}",
        f.last_text()
    );
    let y = f.reals(&[res.vr("y[1]"), res.vr("y[2]")]);
    assert!(
        y.iter().all(|x| x.is_finite()),
        "the outputs keep their previous values: {y:?}"
    );
    assert_eq!(
        y,
        vec![0.0, 0.0],
        "the start values, since no step succeeded"
    );
}
