//! Benchmarks of the dynamics kernels on the KUKA iiwa 14 (7 DOF).
//!
//! `cargo bench --bench dynamics` runs them under criterion. `cargo bench --bench dynamics -- --table
//! [kernel...]` instead runs the fixed protocol shared with the C++ Pinocchio peer (`bench/pinocchio_peer.cpp`):
//! per kernel a 50 ms warm-up, then `SAMPLES` samples of `ITERS` calls each, and prints the median
//! and minimum time per call (ns) as `kernel median min` lines; `scripts/bench-dynamics` runs both
//! programs in the same run and prints the comparison. `cargo bench --bench dynamics -- --lanes [rounds]`
//! times two scalar `FixedArm<7>` passes against one two-lane `FixedArmPair<7>` in interleaved rounds.
//! `-- --run CALLS scalar|pair` makes that many untimed calls of one of the two (for callgrind / perf).

use criterion::Criterion;
use nalgebra::DMatrix;
use std::hint::black_box;
use std::time::{Duration, Instant};
use tandem::dynamics::fixed::FixedArm;
use tandem::dynamics::fixed_lanes::{FixedArmPair, L2};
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
        Bench {
            model,
            data,
            frame,
            tau,
            jac,
            rhs: vec![0.0; 7],
        }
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
    black_box(rnea(
        &b.model,
        &mut b.data,
        black_box(&Q),
        black_box(&V),
        black_box(&A),
    ));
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
    black_box(nonlinear_effects(
        &b.model,
        &mut b.data,
        black_box(&Q),
        black_box(&V),
    ));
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
    black_box(
        forward_dynamics(
            &b.model,
            &mut b.data,
            black_box(&Q),
            black_box(&V),
            black_box(&b.tau),
        )
        .expect("M > 0"),
    );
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
fn time_kernel<S>(bench: &mut S, kernel: impl Fn(&mut S)) -> (f64, f64) {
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
    println!(
        "# tandem {} samples x {} calls, ns per call: kernel median min",
        SAMPLES, ITERS
    );
    println!(
        "check_tau {}",
        bench
            .tau
            .iter()
            .map(|x| format!("{x:.12e}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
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

/// Two iiwa14 arms at different states: two scalar `FixedArm<7>` passes against one lane pair.
struct Pair {
    arms: [Box<FixedArm<7>>; 2],
    pair: Box<FixedArmPair<7>>,
    body: usize,
    placement: Pose,
    q: [[f64; 7]; 2],
    v: [[f64; 7]; 2],
    jac: [[[f64; 7]; 6]; 2],
    jac_pair: [[L2; 7]; 6],
}

impl Pair {
    fn new() -> Pair {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/iiwa14.urdf");
        let model = load_urdf_file(&path).expect("iiwa14 model");
        let frame = &model.frames[model.frame_id("iiwa_link_ee").expect("flange frame")];
        let q1 = [-0.4, 0.6, -0.2, 1.1, -0.7, -0.5, 0.9];
        let v1 = [-0.3, 0.2, -0.6, 0.4, -0.1, 0.5, -0.2];
        Pair {
            arms: [
                FixedArm::new(&model).unwrap(),
                FixedArm::new(&model).unwrap(),
            ],
            pair: FixedArmPair::new(&model).unwrap(),
            body: frame.body.expect("flange on a moving body"),
            placement: frame.placement,
            q: [Q, q1],
            v: [V, v1],
            jac: [[[0.0; 7]; 6]; 2],
            jac_pair: [[L2::ZERO; 7]; 6],
        }
    }
}

/// (a) two scalar passes: compute + factor + flange J, twist and J̇q̇, per arm
fn fixed_x2(p: &mut Pair) {
    for k in 0..2 {
        let arm = &mut p.arms[k];
        arm.compute(black_box(&p.q[k]), black_box(&p.v[k]));
        arm.factor().expect("M > 0");
        let pos = arm.body_pose(p.body).compose(&p.placement).pos;
        arm.point_jacobian(p.body, &pos, &mut p.jac[k]);
        black_box(arm.point_velocity(p.body, &pos));
        black_box(arm.point_bias_acceleration(p.body, &pos));
    }
    black_box(&p.jac);
}

/// (b) the same for both arms in one lane pair
fn fixed_pair(p: &mut Pair) {
    let pair = &mut p.pair;
    pair.compute(
        [black_box(&p.q[0]), black_box(&p.q[1])],
        [black_box(&p.v[0]), black_box(&p.v[1])],
    );
    for r in pair.factor() {
        r.expect("M > 0");
    }
    let (r, t) = (&pair.rot[p.body], &pair.pos[p.body]);
    // origin of the flange: oPᵢ + oRᵢ p
    let pos = *t + r.mul_const_v(&p.placement.pos);
    pair.point_jacobian(p.body, &pos, &mut p.jac_pair);
    black_box(pair.point_velocity(p.body, &pos));
    black_box(pair.point_bias_acceleration(p.body, &pos));
    black_box(&p.jac_pair);
}

/// `--lanes [rounds]`: (a) and (b) in interleaved rounds of the table protocol; per round the
/// medians and their ratio, then the median over rounds.
fn lanes(rounds: usize) {
    let mut p = Pair::new();
    // both variants give the same flange Jacobian
    fixed_x2(&mut p);
    fixed_pair(&mut p);
    for k in 0..2 {
        for r in 0..6 {
            for j in 0..7 {
                assert_eq!(p.jac[k][r][j], p.jac_pair[r][j].lane(k), "J lane {k}");
            }
        }
    }
    println!(
        "# two iiwa14 passes (compute + factor + flange J, twist, J̇q̇), {SAMPLES} x {ITERS} calls, ns per call"
    );
    println!("# round scalar_x2_median pair_median ratio");
    let mut ratios = Vec::new();
    let (mut a_all, mut b_all) = (Vec::new(), Vec::new());
    for round in 0..rounds {
        let (a, _) = time_kernel(&mut p, fixed_x2);
        let (b, _) = time_kernel(&mut p, fixed_pair);
        println!("{round} {a:.2} {b:.2} {:.3}", a / b);
        ratios.push(a / b);
        a_all.push(a);
        b_all.push(b);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    println!(
        "median scalar_x2 {:.2} pair {:.2} ratio {:.3}",
        median(&mut a_all),
        median(&mut b_all),
        median(&mut ratios)
    );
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
    if let Some(at) = args.iter().position(|a| a == "--lanes") {
        let rounds = args.get(at + 1).and_then(|r| r.parse().ok()).unwrap_or(7);
        lanes(rounds);
        return;
    }
    if let Some(at) = args.iter().position(|a| a == "--run") {
        // `--run CALLS scalar|pair`: untimed calls of one lane variant (for callgrind / perf stat)
        let calls: usize = args
            .get(at + 1)
            .and_then(|r| r.parse().ok())
            .expect("--run CALLS scalar|pair");
        let mut p = Pair::new();
        let f = match args.get(at + 2).map(String::as_str) {
            Some("scalar") => fixed_x2,
            Some("pair") => fixed_pair,
            other => panic!("--run CALLS scalar|pair, not {other:?}"),
        };
        for _ in 0..calls {
            f(&mut p);
        }
        return;
    }
    if let Some(at) = args.iter().position(|a| a == "--table") {
        let only: Vec<String> = args[at + 1..]
            .iter()
            .filter(|a| !a.starts_with("--"))
            .cloned()
            .collect();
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
