//! Item 6: concurrency and endurance. Eight instances of each controller FMU stepped in
//! parallel threads give bit-identical outputs to the same instances stepped one after another;
//! 1e6 steps of each controller FMU leave the resident memory where it was (measured from
//! /proc/self/status in a child process, so that no other test shares the process).

use std::path::PathBuf;
use std::time::Instant;

use tandem::fmi2::resources::build_from_dir;
use tandem::fmus::REGISTRY;

use crate::child::*;
use crate::common::*;
use crate::support::*;

/// Instance `i` of a scenario: inputs phase-shifted by 37·i steps, `n` steps of 1 ms; every
/// output after every step.
fn run_instance(res: &Resources, i: usize, n: usize) -> Vec<f64> {
    let f = Fmu::new(api(), res);
    f.init(0.0);
    let mut d = Driver::new(res);
    let mut out = Vec::with_capacity(n * 64);
    for k in 0..n {
        let vals = d.at(k + 37 * i).to_vec();
        assert_eq!(f.set_reals(&d.inputs, &vals), OK);
        let s = f.step(k as f64 * 1e-3, 1e-3);
        assert!(
            s == OK || s == WARNING,
            "instance {i} step {k}: {s} {:?}",
            f.errors()
        );
        out.extend(all_outputs(&f, res));
    }
    out
}

#[test]
fn eight_instances_in_parallel_threads_equal_sequential_runs_for_every_controller() {
    const N: usize = 2000;
    for config in controller_configs() {
        let res = packaged(&config);
        let t0 = Instant::now();
        let sequential: Vec<Vec<f64>> = (0..8).map(|i| run_instance(&res, i, N)).collect();
        let t_seq = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
            let hs: Vec<_> = (0..8)
                .map(|i| {
                    let r = &res;
                    s.spawn(move || run_instance(r, i, N))
                })
                .collect();
            hs.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let t_par = t0.elapsed().as_secs_f64();
        for i in 0..8 {
            assert!(
                bits_eq(&sequential[i], &parallel[i]),
                "{config}: instance {i} differs between threads and sequence"
            );
        }
        assert!(
            !bits_eq(&sequential[0], &sequential[1]),
            "{config}: the instances see different inputs"
        );
        eprintln!(
            "{config}: 8 instances x {N} steps bit-identical in 8 threads and in sequence ({} values each; {t_seq:.2} s sequential, {t_par:.2} s parallel)",
            sequential[0].len()
        );
    }
}

/// Child side of the endurance run: instantiates the FMU in TANDEM_CHILD_DIR, runs 2e4 warm-up
/// steps, reads VmRSS, runs TANDEM_CHILD_STEPS steps (inputs set and every Real output read at
/// each), reads VmRSS again; prints the figures.
pub fn endurance_child() {
    let dir = PathBuf::from(std::env::var("TANDEM_CHILD_DIR").unwrap());
    let steps: usize = std::env::var("TANDEM_CHILD_STEPS")
        .unwrap()
        .parse()
        .unwrap();
    let config = std::fs::read_to_string(dir.join("config.toml")).unwrap();
    let built = build_from_dir(&config, &dir, REGISTRY).unwrap();
    let res = Resources {
        uri: file_uri(&dir),
        guid: built.guid.clone(),
        table: built.table,
        dir,
    };
    let f = Fmu::new(api(), &res);
    f.init(0.0);
    let mut d = Driver::new(&res);
    let outs = vrs_of(
        &res,
        tandem::fmi2::variables::Causality::Output,
        tandem::fmi2::variables::VarType::Real,
    );
    let mut y = vec![0.0; outs.len()];
    let a = f.api;
    let mut run = |k0: usize, n: usize| {
        let mut worst = OK;
        for k in k0..k0 + n {
            let (ptr, len) = (d.inputs.as_ptr(), d.inputs.len());
            let vals = d.at(k);
            unsafe {
                assert_eq!((a.set_real)(f.c, ptr, len, vals.as_ptr()), OK);
                let s = (a.do_step)(f.c, k as f64 * 1e-3, 1e-3, 1);
                assert!(s == OK || s == WARNING, "step {k}: {s}");
                worst = worst.max(s);
                assert_eq!(
                    (a.get_real)(f.c, outs.as_ptr(), outs.len(), y.as_mut_ptr()),
                    OK
                );
            }
            assert!(
                y.iter().all(|x| x.is_finite()),
                "step {k}: non-finite output"
            );
        }
        worst
    };
    let warm = 20_000;
    run(0, warm);
    let rss_before = proc_status_kb("VmRSS");
    let t0 = Instant::now();
    run(warm, steps);
    let seconds = t0.elapsed().as_secs_f64();
    let rss_after = proc_status_kb("VmRSS");
    let r = serde_json::json!({
        "rss_before_kb": rss_before,
        "rss_after_kb": rss_after,
        "hwm_kb": proc_status_kb("VmHWM"),
        "seconds": seconds,
        "steps": steps,
    });
    println!("CHILD-RESULT {r}");
}

#[test]
fn a_million_steps_keep_the_resident_memory_constant() {
    const STEPS: usize = 1_000_000;
    let mut lines = Vec::new();
    for config in controller_configs() {
        let res = packaged(&config);
        let run = run_child(
            &[
                ("TANDEM_CHILD_MODE", "endurance".into()),
                ("TANDEM_CHILD_DIR", res.dir.to_string_lossy().into_owned()),
                ("TANDEM_CHILD_STEPS", STEPS.to_string()),
            ],
            Limits {
                address_space_mib: 2048,
                timeout_s: 300,
                strace: false,
            },
        );
        let r = run.result.unwrap_or_else(|| {
            panic!(
                "{config}: endurance child failed: {} {}",
                run.stdout, run.stderr
            )
        });
        let (before, after) = (
            r["rss_before_kb"].as_u64().unwrap(),
            r["rss_after_kb"].as_u64().unwrap(),
        );
        let us = r["seconds"].as_f64().unwrap() / STEPS as f64 * 1e6;
        let line = format!(
            "{config}: VmRSS {before} kB before, {after} kB after 1e6 steps (diff {} kB), {us:.2} µs per step (SetReal + DoStep + GetReal)",
            after as i64 - before as i64
        );
        eprintln!("{line}");
        // constant: no growth beyond a few pages (the allocator may touch a page or two)
        assert!(after <= before + 64, "{line}");
        lines.push(line);
    }
    eprintln!("{}", lines.join("\n"));
}
