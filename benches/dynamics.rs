//! Benchmarks of the dynamics kernels on the KUKA iiwa 14 (7 DOF).
//!
//! `cargo bench --bench dynamics` runs them under criterion. `cargo bench --bench dynamics -- --table
//! [kernel...]` instead runs the fixed protocol shared with the C++ Pinocchio peer (`bench/pinocchio_peer.cpp`):
//! per kernel a 50 ms warm-up, then `SAMPLES` samples of `ITERS` calls each, and prints the median
//! and minimum time per call (ns) as `kernel median min` lines; `scripts/bench-dynamics` runs both
//! programs in the same run and prints the comparison.

use criterion::Criterion;
use nalgebra::DMatrix;
use std::hint::black_box;
use std::time::{Duration, Instant};
use tandem::dynamics::*;
use tandem::linalg::cholesky_solve_in_place;

/// Samples per kernel and calls per sample of the shared protocol (same numbers in the C++ peer).
/// Samples stay short (≤ 0.3 ms) so that most of them run without being preempted on a shared
/// machine, which makes the median robust.
const SAMPLES: usize = 1001;
const ITERS: usize = 100;

/// The benchmark state (same numbers in the C++ peer).
const Q: [f64; 7] = [0.3, -0.5, 0.8, -1.2, 0.4, 0.9, -0.6];
const V: [f64; 7] = [0.5, -0.4, 0.3, -0.2, 0.6, -0.7, 0.8];
const A: [f64; 7] = [1.0, -1.0, 0.5, -0.5, 2.0, -2.0, 0.3];

struct Bench {
    model: Model,
    data: Data,
    frame: usize,
    tau: Vec<f64>,
    jac: DMatrix<f64>,
    rhs: Vec<f64>,
}

impl Bench {
    fn new() -> Bench {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/iiwa14.urdf");
        let model = load_urdf_file(&path).expect("iiwa14 model");
        let frame = model.frame_id("iiwa_link_ee").expect("flange frame");
        let mut data = Data::new(&model);
        let tau = rnea(&model, &mut data, &Q, &V, &A).as_slice().to_vec();
        let jac = DMatrix::zeros(6, model.nv);
        crba(&model, &mut data, &Q);
        Bench { model, data, frame, tau, jac, rhs: vec![0.0; 7] }
    }
}

// One call of each kernel; inputs and outputs pass through black_box. Each is its own function
// so that the timing loops are monomorphised per kernel (no dispatch inside the loop).

/// joint poses, world axes and all 10 link frames
fn fk(b: &mut Bench) {
    forward_kinematics(&b.model, &mut b.data, black_box(&Q));
}

/// FK + 6 x 7 frame Jacobian of the flange
fn jacobian(b: &mut Bench) {
    forward_kinematics(&b.model, &mut b.data, black_box(&Q));
    frame_jacobian(&b.model, &b.data, b.frame, &mut b.jac);
    black_box(&b.jac);
}

/// FK + body velocities and bias accelerations + J̇q̇ of the flange
fn jdotqdot(b: &mut Bench) {
    forward_kinematics(&b.model, &mut b.data, black_box(&Q));
    forward_velocities(&b.model, &mut b.data, black_box(&V));
    black_box(frame_bias_acceleration(&b.model, &b.data, b.frame));
}

fn rnea_(b: &mut Bench) {
    black_box(rnea(&b.model, &mut b.data, black_box(&Q), black_box(&V), black_box(&A)));
}

fn crba_(b: &mut Bench) {
    black_box(crba(&b.model, &mut b.data, black_box(&Q)));
}

/// M = L Lᵀ and one solve (M computed beforehand; only data.mass_chol is overwritten)
fn cholesky(b: &mut Bench) {
    factor_mass_matrix(&mut b.data).expect("M positive definite");
    b.rhs.copy_from_slice(black_box(&b.tau));
    cholesky_solve_in_place(&b.data.mass_chol, &mut b.rhs);
    black_box(&b.rhs);
}

fn nle(b: &mut Bench) {
    black_box(nonlinear_effects(&b.model, &mut b.data, black_box(&Q), black_box(&V)));
}

fn gravity_(b: &mut Bench) {
    black_box(gravity(&b.model, &mut b.data, black_box(&Q)));
}

/// FK, velocities, M, C q̇ + g and g in one pass
fn all_terms(b: &mut Bench) {
    compute_all_terms(&b.model, &mut b.data, black_box(&Q), black_box(&V));
    black_box(&b.data.mass_matrix);
}

fn forward_dynamics_(b: &mut Bench) {
    black_box(forward_dynamics(&b.model, &mut b.data, black_box(&Q), black_box(&V), black_box(&b.tau)).expect("M > 0"));
}

/// what one controller step needs: FK + J + J̇q̇ + C q̇ + g + M (and g)
fn control_step(b: &mut Bench) {
    compute_all_terms(&b.model, &mut b.data, black_box(&Q), black_box(&V));
    frame_jacobian(&b.model, &b.data, b.frame, &mut b.jac);
    black_box(frame_bias_acceleration(&b.model, &b.data, b.frame));
    black_box(&b.jac);
}

/// Calls `$visit!(name, function)` for every kernel, in table order (the C++ peer has the same list).
macro_rules! for_each_kernel {
    ($visit:ident) => {
        $visit!("fk", fk);
        $visit!("jacobian", jacobian);
        $visit!("jdotqdot", jdotqdot);
        $visit!("rnea", rnea_);
        $visit!("crba", crba_);
        $visit!("cholesky", cholesky);
        $visit!("nle", nle);
        $visit!("gravity", gravity_);
        $visit!("all_terms", all_terms);
        $visit!("forward_dynamics", forward_dynamics_);
        $visit!("control_step", control_step);
    };
}

/// The protocol shared with the C++ peer: returns (median, min) ns per call.
fn time_kernel(bench: &mut Bench, kernel: impl Fn(&mut Bench)) -> (f64, f64) {
    let start = Instant::now();
    while start.elapsed() < Duration::from_millis(50) {
        for _ in 0..100 {
            kernel(bench);
        }
    }
    let mut per_call: Vec<f64> = (0..SAMPLES)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..ITERS {
                kernel(bench);
            }
            t.elapsed().as_nanos() as f64 / ITERS as f64
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    (per_call[SAMPLES / 2], per_call[0])
}

/// The protocol table; `only` restricts it to the named kernels.
fn table(only: &[String]) {
    let mut bench = Bench::new();
    println!("# tandem {} samples x {} calls, ns per call: kernel median min", SAMPLES, ITERS);
    println!("check_tau {}", bench.tau.iter().map(|x| format!("{x:.12e}")).collect::<Vec<_>>().join(" "));
    macro_rules! row {
        ($name:literal, $f:ident) => {
            if only.is_empty() || only.iter().any(|k| k == $name) {
                let (median, min) = time_kernel(&mut bench, $f);
                println!("{} {median:.2} {min:.2}", $name);
            }
        };
    }
    for_each_kernel!(row);
}

fn criterion_benches(c: &mut Criterion) {
    let mut bench = Bench::new();
    let mut group = c.benchmark_group("iiwa14");
    macro_rules! bench {
        ($name:literal, $f:ident) => {
            group.bench_function($name, |b| b.iter(|| $f(&mut bench)));
        };
    }
    for_each_kernel!(bench);
    group.finish();
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Some(at) = args.iter().position(|a| a == "--table") {
        let only: Vec<String> = args[at + 1..].iter().filter(|a| !a.starts_with("--")).cloned().collect();
        table(&only);
        return;
    }
    let mut c = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .configure_from_args();
    criterion_benches(&mut c);
    c.final_summary();
}
