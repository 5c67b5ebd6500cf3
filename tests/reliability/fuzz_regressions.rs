//! Item 5, in the normal test run: every seed and every regression input of the fuzz targets
//! (fuzz/seeds/<target>/, fuzz/regressions/<target>/) runs through the same functions as the
//! cargo-fuzz targets (fuzz/logic/*.rs), so a crash found by fuzzing stays fixed without a fuzzer.
//! Plus a few thousand deterministic pseudo-random inputs per target, so the logic itself is
//! exercised on every run.

use std::path::PathBuf;

use crate::common::repo;

fn inputs(target: &str) -> Vec<(PathBuf, Vec<u8>)> {
    let mut out = Vec::new();
    for dir in ["fuzz/seeds", "fuzz/regressions"] {
        let d = repo().join(dir).join(target);
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        let mut files: Vec<PathBuf> = entries
            .map(|e| e.unwrap().path())
            .filter(|p| p.is_file())
            .collect();
        files.sort();
        for f in files {
            let bytes = std::fs::read(&f).unwrap();
            out.push((f, bytes));
        }
    }
    out
}

/// xorshift bytes: deterministic "random" inputs of length 0..max_len.
fn pseudo_random(n: usize, max_len: usize, seed: u64) -> Vec<Vec<u8>> {
    let mut s = seed;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    (0..n)
        .map(|_| {
            let len = (next() % max_len as u64) as usize;
            (0..len).map(|_| next() as u8).collect()
        })
        .collect()
}

thread_local! {
    /// panics raised on this thread, also those the FMI layer catches and turns into fmi2Error
    /// (libFuzzer aborts on any panic; this makes the replay as strict)
    static PANICS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

fn count_panics() {
    static HOOK: std::sync::Once = std::sync::Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|p| p.set(p.get() + 1));
            previous(info);
        }));
    });
}

fn run_one(target: &str, what: &str, f: fn(&[u8]), bytes: &[u8]) {
    let before = PANICS.with(|p| p.get());
    f(bytes);
    let after = PANICS.with(|p| p.get());
    assert_eq!(
        after, before,
        "{target}: {what} panicked inside the FMU (caught by the layer, a crash under libFuzzer)"
    );
}

fn run_all(target: &str, f: fn(&[u8]), random: usize, max_len: usize, min_files: usize) {
    count_panics();
    let files = inputs(target);
    assert!(
        files.len() >= min_files,
        "{target}: {} seed/regression files, expected at least {min_files}",
        files.len()
    );
    for (path, bytes) in &files {
        eprintln!("{target}: {}", path.display());
        run_one(target, &path.display().to_string(), f, bytes);
    }
    for (i, bytes) in pseudo_random(random, max_len, 0x9e37_79b9_7f4a_7c15 ^ target.len() as u64)
        .iter()
        .enumerate()
    {
        run_one(target, &format!("pseudo-random input {i}"), f, bytes);
    }
    eprintln!(
        "{target}: {} files and {random} pseudo-random inputs ran without a failure",
        files.len()
    );
}

fn urdf_loader(bytes: &[u8]) {
    use tandem::dynamics::{Data, compute_all_terms, parse_urdf};
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    if let Ok(model) = parse_urdf(text) {
        let mut data = Data::new(&model);
        let q = vec![0.1; model.nv];
        compute_all_terms(&model, &mut data, &q, &q);
    }
}

#[test]
fn urdf_loader_seeds_and_regressions() {
    run_all("urdf_loader", urdf_loader, 2000, 512, 3);
}

#[test]
fn config_loader_seeds_and_regressions() {
    run_all("config_loader", crate::config_loader::run, 2000, 512, 4);
}

#[test]
fn fmu_state_seeds_and_regressions() {
    run_all("fmu_state", crate::fmu_state::run, 1000, 2048, 4);
}

#[test]
fn fmi_calls_seeds_and_regressions() {
    run_all("fmi_calls", crate::fmi_calls::run, 2000, 256, 4);
}
