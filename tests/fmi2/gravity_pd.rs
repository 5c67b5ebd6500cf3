//! The GravityPD example model: non-finite inputs, and no allocation in the control step.

use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

use tandem::fmi2::Status;
use tandem::fmi2::ffi::FMI2_CO_SIMULATION;
use tandem::fmi2::instance::{Instance, InstantiateArgs};
use tandem::fmi2::state_machine::Call;
use tandem::fmus::REGISTRY;

use crate::common::*;

#[test]
fn a_non_finite_input_holds_the_last_torque_and_warns_once() {
    let res = Resources::gravity_pd();
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    let tau: Vec<u32> = (1..=7).map(|i| res.vr(&format!("tau[{i}]"))).collect();
    let q1 = [res.vr("q[1]")];
    let fault = [res.vr("input_fault")];
    assert_eq!(f.set_reals(&q1, &[0.3]), OK);
    assert_eq!(f.step(0.0, 1e-3), OK);
    let held = f.reals(&tau);
    assert_eq!(
        f.set_reals(&q1, &[f64::NAN]),
        OK,
        "the layer accepts a NaN input; the model's policy handles it"
    );
    assert_eq!(f.step(1e-3, 1e-3), WARNING);
    assert!(
        f.lines()
            .iter()
            .any(|l| l.status == WARNING && l.text.contains("not finite; holding the last torque"))
    );
    assert!(bits_eq(&f.reals(&tau), &held));
    assert_eq!(f.get_bools(&fault).1, vec![1]);
    assert_eq!(f.set_reals(&q1, &[f64::INFINITY]), OK);
    assert_eq!(f.step(2e-3, 1e-3), OK, "warned once, not at every step");
    assert!(bits_eq(&f.reals(&tau), &held));
    assert_eq!(f.set_reals(&q1, &[0.3]), OK);
    assert_eq!(f.step(3e-3, 1e-3), OK);
    assert_eq!(f.get_bools(&fault).1, vec![0]);
    assert!(
        bits_eq(&f.reals(&tau), &held),
        "same inputs as the first step, same torque"
    );
}

// A counting allocator: counts allocations made on threads that opted in (in total, and per
// thread in THREAD_ALLOCATIONS for tests that run in parallel with this one).
struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
thread_local! {
    pub(crate) static COUNTING: Cell<bool> = const { Cell::new(false) };
    pub(crate) static THREAD_ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count_allocation() {
    if COUNTING.with(|c| c.get()) {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        THREAD_ALLOCATIONS.with(|n| n.set(n.get() + 1));
    }
}

unsafe impl std::alloc::GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: std::alloc::Layout) -> *mut u8 {
        count_allocation();
        unsafe { std::alloc::System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: std::alloc::Layout) {
        unsafe { std::alloc::System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: std::alloc::Layout, n: usize) -> *mut u8 {
        count_allocation();
        unsafe { std::alloc::System.realloc(p, l, n) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// SetReal of inputs, DoStep and GetReal of outputs allocate nothing (checked on the Rust side
/// of the C shells, the same code the cdylib runs).
#[test]
fn the_step_loop_does_not_allocate() {
    let res = Resources::gravity_pd();
    let cb = Callbacks::new();
    let args = InstantiateArgs {
        instance_name: Some("alloc"),
        fmu_type: FMI2_CO_SIMULATION,
        guid: Some(&res.guid),
        resource_location: Some(res.uri.as_bytes()),
        callbacks: cb.functions,
        logging_on: false,
    };
    let mut inst = Instance::instantiate(args, REGISTRY).expect("instantiate");
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let q: Vec<u32> = (1..=7).map(|i| res.vr(&format!("q[{i}]"))).collect();
    let tau: Vec<u32> = (1..=7).map(|i| res.vr(&format!("tau[{i}]"))).collect();
    let mut qs = [0.0; 7];
    let mut out = [0.0; 7];
    let mut t = 0.0;
    COUNTING.with(|c| c.set(true));
    for k in 0..1000 {
        for (i, x) in qs.iter_mut().enumerate() {
            // within the joint limits (GravityPD flags angles more than 0.5 rad outside them)
            *x = 0.001 * ((k * (i + 1)) % 1000) as f64;
        }
        let s1 = inst.set::<f64>(Call::SetReal, &q, |i| qs[i]);
        let s2 = inst.do_step(t, 1e-3);
        let s3 = inst.get::<f64, f64>(Call::GetReal, &tau, &mut out, |x| *x);
        assert!(s1 == Status::Ok && s2 == Status::Ok && s3 == Status::Ok);
        t += 1e-3;
    }
    COUNTING.with(|c| c.set(false));
    assert_eq!(
        ALLOCATIONS.load(Ordering::Relaxed),
        0,
        "allocations in 1000 control steps"
    );
    assert!(out.iter().any(|&x| x != 0.0));
    // positive control: the counter does see allocations (a tunable change clones the store)
    COUNTING.with(|c| c.set(true));
    let kp = [res.vr("Kp[1]")];
    assert_eq!(inst.set::<f64>(Call::SetReal, &kp, |_| 10.0), Status::Ok);
    COUNTING.with(|c| c.set(false));
    assert!(ALLOCATIONS.load(Ordering::Relaxed) > 0);
}
