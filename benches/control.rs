//! Benchmarks of the control steps: the multi-arm controller on two iiwa14 in each mode, the
//! multi-point controller on the paper's planar arm and on the iiwa14, and `fmi2DoStep` through
//! the C ABI of the built cdylib.
//!
//! - `cargo bench --bench control` runs them under criterion.
//! - `cargo bench --bench control -- --latency [STEPS] [case...]`: a latency run of STEPS (default
//!   1e5) steps per case, each step timed on its own; prints `case median p99 p999 max min` in ns.
//! - `cargo bench --bench control -- --table [case...]`: the protocol shared with the Pinocchio
//!   peers (`bench/control_peer.cpp`, `bench/control_peer.py` for `inner_loop/dual_iiwa14`;
//!   `bench/control_peer_full.cpp`, `bench/control_peer_full.py` for `dual_iiwa14/both`): 50 ms warm-up, `SAMPLES` samples of
//!   `ITERS` consecutive steps over the replayed input sequence; prints `case median p99 min` of
//!   the per-sample mean time per step, ns.
//! - `cargo bench --bench control -- --dump DIR`: writes the dual-arm scenario for the peers'
//!   cross-check: `DIR/dual_iiwa14_inner_loop.txt` (the inner-loop step, `support/dump.rs`) and
//!   `DIR/dual_iiwa14_full_step.txt` (the full `dual_iiwa14/both` step from the configured
//!   parameters, `support/dump_full.rs`), inputs and torques of the first period.
//! - `cargo bench --bench control -- --run STEPS [case...]`: STEPS untimed steps (for `perf stat`,
//!   `valgrind --tool=callgrind`).
//! - `cargo bench --bench control -- --lanes [rounds]`: `dual_iiwa14/both` with the two arms
//!   alone (`set_lane_pairs(false)`), as a lane pair with the torques one arm at a time
//!   (`set_lane_torque(false)`) and with the torques in lanes too, interleaved rounds.
//! - `cargo bench --bench control -- --scaling`: the table protocol for 2-4 arms and 6-12 joints.
//!
//! Every case replays a periodic input sequence (`support/scenarios.rs`) so that the controller
//! sees a moving, grasp-consistent state and never a jump. The `dual_iiwa14/<mode>` and
//! `scaling/` cases time `MultiArmController::step_command` (torques, flags and status, as the
//! peers compute them); `dual_iiwa14/both+diagnostics` times `step`, which also forms the
//! diagnostic outputs.

use criterion::Criterion;
use std::hint::black_box;
use std::time::{Duration, Instant};
use tandem::control::multi_arm::{self as ma, Mode};
use tandem::control::multi_point as mp;

#[path = "support/fmu.rs"]
mod fmu;
#[path = "support/scenarios.rs"]
mod scenarios;
// damped-least-squares IK and model loading shared with the controller tests
#[allow(dead_code)]
#[path = "../tests/control/multi_arm/helpers.rs"]
mod helpers;

use scenarios::*;

const SAMPLES: usize = 1001;
const ITERS: usize = 100;

/// Something that runs one control step per call over a replayed input sequence.
trait Case {
    fn step(&mut self);
    /// called outside the timed region when the replay wraps (e.g. reset a controller whose task
    /// is not periodic)
    fn wrap(&mut self) {}
    fn position(&self) -> usize;
    fn len(&self) -> usize;
}

struct MultiArmCase {
    s: MultiArmScenario,
    out: ma::Outputs,
    i: usize,
    /// `step` (command and diagnostics) instead of `step_command`
    diagnostics: bool,
}

impl MultiArmCase {
    fn new(s: MultiArmScenario) -> Self {
        Self::with_diagnostics(s, false)
    }

    fn with_diagnostics(s: MultiArmScenario, diagnostics: bool) -> Self {
        let mut c = MultiArmCase {
            out: s.controller.new_outputs(),
            s,
            i: 0,
            diagnostics,
        };
        // one period first: the impedances and filters are in their steady regime
        for _ in 0..c.len() {
            c.step();
        }
        c.wrap();
        c
    }
}

impl Case for MultiArmCase {
    #[inline]
    fn step(&mut self) {
        let inp = &self.s.inputs[self.i];
        let st = if self.diagnostics {
            self.s.controller.step(black_box(inp), &mut self.out)
        } else {
            self.s
                .controller
                .step_command(black_box(inp), &mut self.out)
        };
        black_box((&self.out, st));
        self.i += 1;
    }
    fn wrap(&mut self) {
        // the inputs are periodic: replay from the start
        self.i = 0;
    }
    fn position(&self) -> usize {
        self.i
    }
    fn len(&self) -> usize {
        self.s.inputs.len()
    }
}

struct MultiPointCase {
    s: MultiPointScenario,
    out: mp::Outputs,
    i: usize,
}

impl MultiPointCase {
    fn new(s: MultiPointScenario) -> Self {
        let out = mp::Outputs::new(&s.controller);
        MultiPointCase { s, out, i: 0 }
    }
}

impl Case for MultiPointCase {
    #[inline]
    fn step(&mut self) {
        let inp = &self.s.inputs[self.i];
        self.s.controller.step(black_box(inp), &mut self.out);
        black_box(&self.out);
        self.i += 1;
    }
    fn wrap(&mut self) {
        // the recorded task is not periodic (a circle, or a hold target): restart it
        self.i = 0;
        self.s.controller =
            mp::MultiPointController::new(&self.s.config, &repo()).expect("controller builds");
    }
    fn position(&self) -> usize {
        self.i
    }
    fn len(&self) -> usize {
        self.s.inputs.len()
    }
}

/// Every case by name (constructed lazily: building one runs IK or a closed loop).
fn case_names() -> Vec<String> {
    let mut v: Vec<String> = MODES
        .iter()
        .map(|m| format!("dual_iiwa14/{}", mode_name(*m)))
        .collect();
    v.push(DIAGNOSTICS_CASE.into());
    v.push("multi_point/planar3".into());
    v.push("multi_point/iiwa14".into());
    v.push("inner_loop/dual_iiwa14".into());
    for f in fmu::available() {
        v.push(format!("fmi2DoStep/{f}"));
    }
    v
}

/// `dual_iiwa14/both` with the diagnostics formed every period (`step`); the `dual_iiwa14/<mode>`
/// cases time the control step proper (`step_command`), as the peers do.
const DIAGNOSTICS_CASE: &str = "dual_iiwa14/both+diagnostics";

fn make_case(name: &str) -> Box<dyn Case> {
    if name == DIAGNOSTICS_CASE {
        return Box::new(MultiArmCase::with_diagnostics(dual_iiwa(Mode::Both), true));
    }
    if let Some(m) = name.strip_prefix("dual_iiwa14/") {
        let mode = *MODES
            .iter()
            .find(|x| mode_name(**x) == m)
            .unwrap_or_else(|| panic!("unknown mode {m}"));
        return Box::new(MultiArmCase::new(dual_iiwa(mode)));
    }
    if let Some(k) = name.strip_prefix("scaling/") {
        // scaling/<arms>x<kind>
        let (n, kind) = k.split_once('x').expect("scaling/<arms>x<kind>");
        let kind = match kind {
            "iiwa14" => ArmKind::iiwa14(),
            "iiwa14_6dof" => ArmKind::iiwa14_6dof(),
            "chain12" => ArmKind::chain12(),
            _ => panic!("unknown arm kind {kind}"),
        };
        return Box::new(MultiArmCase::new(multi_arm(
            Mode::Both,
            n.parse().unwrap(),
            &kind,
        )));
    }
    match name {
        "multi_point/planar3" => Box::new(MultiPointCase::new(planar_multi_point())),
        "multi_point/iiwa14" => Box::new(MultiPointCase::new(iiwa_multi_point())),
        "inner_loop/dual_iiwa14" => Box::new(dump::InnerLoopCase::new(&dual_iiwa(Mode::Both))),
        _ => match name.strip_prefix("fmi2DoStep/") {
            Some(f) => Box::new(fmu::DoStepCase::new(f)),
            None => panic!("unknown case {name}"),
        },
    }
}

fn step_case(c: &mut dyn Case) {
    if c.position() == c.len() {
        c.wrap();
    }
    c.step();
}

/// Per-sample mean ns per step over SAMPLES samples of ITERS steps: (median, p99, min).
fn table_run(c: &mut dyn Case) -> (f64, f64, f64) {
    let start = Instant::now();
    while start.elapsed() < Duration::from_millis(50) {
        step_case(c);
    }
    let mut per_call = Vec::with_capacity(SAMPLES);
    while per_call.len() < SAMPLES {
        // a sample never spans a wrap (the wrap may rebuild a controller)
        if c.len() - c.position() < ITERS {
            while c.position() != c.len() {
                c.step();
            }
            c.wrap();
        }
        let t = Instant::now();
        for _ in 0..ITERS {
            c.step();
        }
        per_call.push(t.elapsed().as_nanos() as f64 / ITERS as f64);
    }
    per_call.sort_by(f64::total_cmp);
    (
        per_call[SAMPLES / 2],
        per_call[SAMPLES * 99 / 100],
        per_call[0],
    )
}

/// Each step timed alone over `steps` steps: sorted ns per step.
fn latency_run(c: &mut dyn Case, steps: usize) -> Vec<f64> {
    for _ in 0..c.len() {
        step_case(c);
    }
    let mut t = Vec::with_capacity(steps);
    for _ in 0..steps {
        if c.position() == c.len() {
            c.wrap();
        }
        let t0 = Instant::now();
        c.step();
        t.push(t0.elapsed().as_nanos() as f64);
    }
    t.sort_by(f64::total_cmp);
    t
}

/// Cost of one `Instant::now()` pair (the floor of every latency sample), ns.
fn timer_overhead() -> f64 {
    let mut v: Vec<f64> = (0..10001)
        .map(|_| {
            let t0 = Instant::now();
            t0.elapsed().as_nanos() as f64
        })
        .collect();
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn pct(v: &[f64], p: f64) -> f64 {
    v[((v.len() as f64 * p) as usize).min(v.len() - 1)]
}

fn selected(args: &[String]) -> Vec<String> {
    let names = case_names();
    if args.is_empty() {
        return names;
    }
    args.iter()
        .flat_map(|a| {
            if a.starts_with("scaling/") {
                return vec![a.clone()];
            }
            let m: Vec<String> = names
                .iter()
                .filter(|n| n.contains(a.as_str()))
                .cloned()
                .collect();
            assert!(!m.is_empty(), "no case matches {a}; cases: {names:?}");
            m
        })
        .collect()
}

fn scaling_cases() -> Vec<String> {
    let mut v = Vec::new();
    for n in [2, 3, 4] {
        v.push(format!("scaling/{n}xiiwa14"));
    }
    for k in ["iiwa14_6dof", "chain12"] {
        v.push(format!("scaling/2x{k}"));
    }
    v
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    match args.first().map(String::as_str) {
        Some("--table") => {
            println!(
                "# tandem control steps, {SAMPLES} samples x {ITERS} steps, ns per step: case median p99 min"
            );
            for name in selected(&args[1..]) {
                let mut c = make_case(&name);
                let (med, p99, min) = table_run(c.as_mut());
                println!("{name} {med:.1} {p99:.1} {min:.1}");
            }
        }
        Some("--lanes") => {
            // dual_iiwa14/both: arms alone (off), a lane pair with the torques one arm at a time
            // (pair), a lane pair with the torques in lanes too (lanes); interleaved rounds
            let rounds = args.get(1).and_then(|r| r.parse().ok()).unwrap_or(7);
            let mut off = MultiArmCase::new(dual_iiwa(Mode::Both));
            let mut pair = MultiArmCase::new(dual_iiwa(Mode::Both));
            let mut lanes = MultiArmCase::new(dual_iiwa(Mode::Both));
            off.s.controller.set_lane_pairs(false);
            pair.s.controller.set_lane_torque(false);
            assert_eq!(
                lanes.s.controller.lane_pair_count(),
                1,
                "the two iiwa14 arms form a pair"
            );
            println!(
                "# dual_iiwa14/both, lane pairs off / pair (scalar torque) / lanes (lane torque)"
            );
            println!("# {SAMPLES} samples x {ITERS} steps, ns per step");
            println!("# round off pair lanes off/lanes pair/lanes");
            let mut rows: [Vec<f64>; 5] = Default::default();
            for round in 0..rounds {
                let (a, _, _) = table_run(&mut off);
                let (b, _, _) = table_run(&mut pair);
                let (c, _, _) = table_run(&mut lanes);
                println!("{round} {a:.1} {b:.1} {c:.1} {:.3} {:.3}", a / c, b / c);
                for (v, x) in rows.iter_mut().zip([a, b, c, a / c, b / c]) {
                    v.push(x);
                }
            }
            let median = |v: &mut Vec<f64>| {
                v.sort_by(f64::total_cmp);
                v[v.len() / 2]
            };
            let m: Vec<f64> = rows.iter_mut().map(median).collect();
            println!(
                "median off {:.1} pair {:.1} lanes {:.1} ratio off/lanes {:.3} pair/lanes {:.3}",
                m[0], m[1], m[2], m[3], m[4]
            );
        }
        Some("--scaling") => {
            println!(
                "# tandem scaling (mode both), {SAMPLES} samples x {ITERS} steps, ns per step: case median p99 min"
            );
            let list = if args.len() > 1 {
                args[1..].to_vec()
            } else {
                scaling_cases()
            };
            for name in list {
                let mut c = make_case(&name);
                let (med, p99, min) = table_run(c.as_mut());
                println!("{name} {med:.1} {p99:.1} {min:.1}");
            }
        }
        Some("--latency") => {
            let (steps, rest) = match args.get(1).and_then(|s| s.parse::<f64>().ok()) {
                Some(n) => (n as usize, &args[2..]),
                None => (100_000, &args[1..]),
            };
            println!(
                "# tandem latency, {steps} steps per case, each timed alone (timer pair {:.0} ns included), ns: case median p99 p999 max min",
                timer_overhead()
            );
            for name in selected(rest) {
                let mut c = make_case(&name);
                let t = latency_run(c.as_mut(), steps);
                println!(
                    "{name} {:.0} {:.0} {:.0} {:.0} {:.0}",
                    pct(&t, 0.5),
                    pct(&t, 0.99),
                    pct(&t, 0.999),
                    t[t.len() - 1],
                    t[0]
                );
            }
        }
        Some("--run") => {
            // STEPS untimed steps of each case after its setup (for perf stat / callgrind)
            let steps: usize = args
                .get(1)
                .and_then(|s| s.parse::<f64>().ok())
                .expect("--run STEPS [case...]") as usize;
            for name in selected(&args[2..]) {
                let mut c = make_case(&name);
                for _ in 0..steps {
                    step_case(c.as_mut());
                }
            }
        }
        Some("--dump") => {
            let dir = std::path::PathBuf::from(args.get(1).expect("--dump DIR"));
            std::fs::create_dir_all(&dir).unwrap();
            let path = dir.join("dual_iiwa14_inner_loop.txt");
            dump::write(&path, dual_iiwa(Mode::Both));
            eprintln!("wrote {}", path.display());
            let path = dir.join("dual_iiwa14_full_step.txt");
            let resources = std::path::PathBuf::from(ArmKind::iiwa14().urdf);
            dump_full::write(&path, dual_iiwa(Mode::Both), resources.parent().unwrap());
            eprintln!("wrote {}", path.display());
        }
        _ => {
            let mut crit = Criterion::default()
                .configure_from_args()
                .warm_up_time(Duration::from_millis(500))
                .measurement_time(Duration::from_secs(2));
            for name in case_names() {
                let mut c = make_case(&name);
                crit.bench_function(&name, |b| b.iter(|| step_case(c.as_mut())));
            }
            crit.final_summary();
        }
    }
}

#[path = "support/dump.rs"]
mod dump;
#[path = "support/dump_full.rs"]
mod dump_full;
