//! Child processes: this test binary runs one of its own tests (`child_entry_point`) in a fresh
//! process, with an address-space limit (`ulimit -v`, i.e. RLIMIT_AS), a wall-clock timeout
//! (`timeout -s KILL`) and optionally under `strace -f`, so that a hostile input that crashes,
//! hangs or exhausts memory shows up as a failed child instead of taking the test run down, and
//! so that the files a call touches can be listed. The child reports one JSON line.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use tandem::fmi2::ffi::FMI2_CO_SIMULATION;

use crate::common::*;

pub const MARK_BEGIN: &str = "/tandem-reliability-marker-begin";
pub const MARK_END: &str = "/tandem-reliability-marker-end";
const CHILD_ENV: &str = "TANDEM_RELIABILITY_CHILD";

/// What a child did.
#[derive(Debug)]
pub struct ChildRun {
    /// exit code (None: killed by a signal, e.g. the timeout's SIGKILL or a crash)
    pub code: Option<i32>,
    pub signal: Option<i32>,
    pub wall_s: f64,
    pub stdout: String,
    pub stderr: String,
    /// the JSON the child printed, if it got that far
    pub result: Option<serde_json::Value>,
    /// the strace log
    pub trace: Option<String>,
}

/// Limits of a child run.
#[derive(Clone, Copy)]
pub struct Limits {
    /// RLIMIT_AS, MiB
    pub address_space_mib: u64,
    pub timeout_s: u64,
    pub strace: bool,
}

/// `strace` on PATH, installed from Debian (apt-get) when missing and the tests run as root.
pub fn ensure_strace() -> PathBuf {
    let find = || {
        std::env::var_os("PATH").and_then(|p| {
            std::env::split_paths(&p)
                .map(|d| d.join("strace"))
                .find(|p| p.is_file())
        })
    };
    if let Some(p) = find() {
        return p;
    }
    static INSTALL: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _guard = INSTALL.lock().unwrap();
    if let Some(p) = find() {
        return p;
    }
    eprintln!("strace is missing: installing Debian's strace package with apt-get");
    let apt = |args: &[&str]| {
        Command::new("apt-get")
            .args(args)
            .env("DEBIAN_FRONTEND", "noninteractive")
            .status()
            .map(|s| s.success())
            .unwrap_or(false)
    };
    let ok = apt(&["install", "-y", "-qq", "--no-install-recommends", "strace"])
        || (apt(&["update", "-qq"])
            && apt(&["install", "-y", "-qq", "--no-install-recommends", "strace"]));
    assert!(
        ok,
        "cannot install strace (apt-get install strace failed: run as root or install it)"
    );
    find().expect("strace installed but not on PATH")
}

/// Runs `child_entry_point` of this binary in a child process with `env` and `limits`.
pub fn run_child(env: &[(&str, String)], limits: Limits) -> ChildRun {
    let exe = std::env::current_exe().unwrap();
    let trace_file = scratch("strace").join("trace.txt");
    let mut inner: Vec<String> = vec![
        "timeout".into(),
        "-s".into(),
        "KILL".into(),
        limits.timeout_s.to_string(),
    ];
    if limits.strace {
        let strace = ensure_strace();
        inner.extend([
            strace.to_string_lossy().into_owned(),
            "-f".into(),
            "-qq".into(),
            "-e".into(),
            "trace=%file".into(),
            "-o".into(),
            trace_file.to_string_lossy().into_owned(),
        ]);
    }
    inner.extend([
        exe.to_string_lossy().into_owned(),
        "--exact".into(),
        "child::child_entry_point".into(),
        "--nocapture".into(),
        "--test-threads=1".into(),
    ]);
    let mut cmd = Command::new("bash");
    cmd.arg("-c")
        .arg("ulimit -v \"$1\" || exit 97; shift; exec \"$@\"")
        .arg("bash")
        .arg((limits.address_space_mib * 1024).to_string())
        .args(&inner)
        .env(CHILD_ENV, "1");
    for (k, v) in env {
        cmd.env(k, v);
    }
    let t0 = Instant::now();
    let out = cmd.output().expect("cannot run bash");
    let wall_s = t0.elapsed().as_secs_f64();
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    let result = stdout
        .lines()
        .find_map(|l| l.find("CHILD-RESULT ").map(|i| &l[i + 13..]))
        .and_then(|j| serde_json::from_str(j).ok());
    use std::os::unix::process::ExitStatusExt;
    ChildRun {
        code: out.status.code(),
        signal: out.status.signal(),
        wall_s,
        stdout,
        stderr,
        result,
        trace: limits
            .strace
            .then(|| std::fs::read_to_string(&trace_file).unwrap_or_default()),
    }
}

/// `Name: value kB` of /proc/self/status.
pub fn proc_status_kb(key: &str) -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    s.lines()
        .find_map(|l| {
            l.strip_prefix(key)
                .and_then(|r| r.trim_start_matches(':').trim().split_whitespace().next())
        })
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("{key} not in /proc/self/status"))
}

/// One syscall of a strace log: (name, first path argument, result).
pub fn syscalls(trace: &str) -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    for line in trace.lines() {
        // "<pid> name(args) = result" (strace -f -o)
        let rest = line
            .trim_start_matches(|c: char| c.is_ascii_digit())
            .trim_start();
        let Some(paren) = rest.find('(') else {
            continue;
        };
        let name = &rest[..paren];
        if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            continue;
        }
        let args = &rest[paren + 1..];
        let path = args.find('"').and_then(|a| {
            let s = &args[a + 1..];
            s.find('"').map(|b| s[..b].to_string())
        });
        let result = rest.rsplit(" = ").next().unwrap_or("").to_string();
        out.push((name.to_string(), path.unwrap_or_default(), result));
    }
    out
}

/// The syscalls between the begin and end markers.
pub fn between_markers(trace: &str) -> Vec<(String, String, String)> {
    let all = syscalls(trace);
    let b = all
        .iter()
        .position(|s| s.1 == MARK_BEGIN)
        .expect("begin marker in the trace");
    let e = all
        .iter()
        .rposition(|s| s.1 == MARK_END)
        .expect("end marker in the trace");
    all[b + 1..e].to_vec()
}

/// Child side: instantiates the FMU named by the environment between two marker syscalls and
/// prints the outcome. A no-op in the normal test run (the parent's tests start it as a child).
#[test]
fn child_entry_point() {
    if std::env::var_os(CHILD_ENV).is_none() {
        return;
    }
    if std::env::var("TANDEM_CHILD_MODE").as_deref() == Ok("endurance") {
        crate::endurance::endurance_child();
        return;
    }
    let uri = std::env::var("TANDEM_CHILD_URI").unwrap();
    let guid = std::env::var("TANDEM_CHILD_GUID").unwrap();
    let steps: usize = std::env::var("TANDEM_CHILD_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let a = api();
    let cb = Callbacks::new();
    let (name, g, u) = (cstr("child"), cstr(&guid), cstr(&uri));
    let rss0 = proc_status_kb("VmRSS");
    let _ = std::fs::metadata(MARK_BEGIN);
    let t0 = Instant::now();
    let c = unsafe {
        (a.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            g.as_ptr(),
            u.as_ptr(),
            &cb.functions,
            0,
            0,
        )
    };
    let seconds = t0.elapsed().as_secs_f64();
    let _ = std::fs::metadata(MARK_END);
    let hwm = proc_status_kb("VmHWM");
    let messages: Vec<String> = cb.lines().into_iter().map(|l| l.text).collect();
    let mut stepped = 0;
    if !c.is_null() {
        unsafe {
            (a.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0);
            (a.enter_initialization_mode)(c);
            if (a.exit_initialization_mode)(c) == OK {
                for k in 0..steps {
                    if (a.do_step)(c, k as f64 * 1e-3, 1e-3, 1) > WARNING {
                        break;
                    }
                    stepped += 1;
                }
            }
            (a.free_instance)(c);
        }
    }
    let r = serde_json::json!({
        "null": c.is_null(),
        "seconds": seconds,
        "rss_before_kb": rss0,
        "hwm_kb": hwm,
        "vm_peak_kb": proc_status_kb("VmPeak"),
        "messages": messages,
        "stepped": stepped,
    });
    println!("CHILD-RESULT {r}");
}

/// The canonical form of `p` and every ancestor of it (the paths a realpath walk may touch).
pub fn ancestors(p: &Path) -> Vec<PathBuf> {
    p.ancestors().map(Path::to_path_buf).collect()
}
