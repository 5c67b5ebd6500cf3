//! Item 4: hostile resources. Each case is a resources folder that a careless or malicious FMU
//! author could ship: missing, truncated, huge or malicious URDF and configuration files. Every
//! case runs fmi2Instantiate in a child process with RLIMIT_AS = 1 GiB (`ulimit -v`), a 60 s
//! timeout, under `strace -f -e trace=%file`; it must return NULL with a clear message (or, for
//! inert content such as an XInclude element, succeed), exit normally, and open no file outside
//! the resources folder between the markers around the call (system libraries aside). The time
//! and memory of each case are printed; see the report for the figures.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::child::*;
use crate::common::*;

/// One hostile resources folder.
struct Case {
    name: &'static str,
    /// builds the folder (the resources dir is `dir/resources`); returns the URI to pass
    build: Box<dyn Fn(&Path) -> PathBuf>,
    /// substrings of the error message; empty = the FMU must instantiate (inert content)
    expect: Vec<&'static str>,
}

fn iiwa() -> String {
    std::fs::read_to_string(repo().join("models/iiwa14.urdf")).unwrap()
}

fn gravity_config() -> String {
    std::fs::read_to_string(repo().join("configs/GravityPD.toml")).unwrap()
}

/// `dir/resources` with config.toml = `config` and models/iiwa14.urdf = `urdf` (if given).
fn folder(dir: &Path, config: &str, urdf: Option<&str>) -> PathBuf {
    let res = dir.join("resources");
    std::fs::create_dir_all(res.join("models")).unwrap();
    std::fs::write(res.join("config.toml"), config).unwrap();
    if let Some(u) = urdf {
        std::fs::write(res.join("models/iiwa14.urdf"), u).unwrap();
    }
    res
}

/// GravityPD with its URDF replaced by `urdf`.
fn with_urdf(urdf: String) -> Box<dyn Fn(&Path) -> PathBuf> {
    Box::new(move |d| folder(d, &gravity_config(), Some(&urdf)))
}

/// GravityPD with its config replaced by `config` (and the normal URDF).
fn with_config(config: String) -> Box<dyn Fn(&Path) -> PathBuf> {
    Box::new(move |d| folder(d, &config, Some(&iiwa())))
}

/// A file of `bytes` bytes whose content is a repeated `chunk` (written, not sparse).
fn big_file(path: &Path, chunk: &str, bytes: usize) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    let mut n = 0;
    while n < bytes {
        f.write_all(chunk.as_bytes()).unwrap();
        n += chunk.len();
    }
}

/// A URDF of `n` links chained by `kind` joints.
fn chain_urdf(n: usize, kind: &str) -> String {
    let mut s = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for i in 1..n {
        s.push_str(&format!(
            "<link name=\"l{i}\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n\
             <joint name=\"j{i}\" type=\"{kind}\"><parent link=\"l{}\"/><child link=\"l{i}\"/><axis xyz=\"0 0 1\"/><limit effort=\"10\" velocity=\"1\" lower=\"-1\" upper=\"1\"/></joint>\n",
            i - 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

/// The iiwa14 URDF with `extra` inserted after the opening <robot ...> tag.
fn iiwa_with(extra: &str) -> String {
    let u = iiwa();
    let i = u.find("<robot").unwrap();
    let j = i + u[i..].find('>').unwrap() + 1;
    format!("{}{extra}{}", &u[..j], &u[j..])
}

/// A file outside the resources folder that the hostile content points at (its name is
/// checked in the trace: it must never be opened).
fn outside_secret(dir: &Path) -> PathBuf {
    let p = dir.join("outside-secret.txt");
    std::fs::write(&p, "model = \"GravityPD\"\n").unwrap();
    p
}

fn cases() -> Vec<Case> {
    let mut v: Vec<Case> = Vec::new();
    let mut add = |name, build, expect: &[&'static str]| {
        v.push(Case {
            name,
            build,
            expect: expect.to_vec(),
        })
    };
    add(
        "missing resources folder",
        Box::new(|d: &Path| d.join("nowhere")),
        &["cannot read the configuration", "nowhere/config.toml"],
    );
    add(
        "missing config.toml",
        Box::new(|d: &Path| {
            let r = d.join("resources");
            std::fs::create_dir_all(&r).unwrap();
            r
        }),
        &["cannot read the configuration", "config.toml"],
    );
    add(
        "config.toml is a directory",
        Box::new(|d: &Path| {
            let r = d.join("resources");
            std::fs::create_dir_all(r.join("config.toml")).unwrap();
            r
        }),
        &["config.toml' is not a file"],
    );
    add(
        "missing URDF",
        with_config(gravity_config().replace("models/iiwa14.urdf", "models/none.urdf")),
        &["models/none.urdf", "No such file"],
    );
    add(
        "truncated URDF",
        with_urdf(iiwa()[..iiwa().len() / 2].to_string()),
        &["models/iiwa14.urdf", "could not be parsed"],
    );
    add(
        "empty URDF",
        with_urdf(String::new()),
        &["models/iiwa14.urdf", "could not be parsed"],
    );
    add(
        "truncated config.toml",
        with_config(gravity_config()[..gravity_config().len() / 2].to_string()),
        &["config.toml"],
    );
    add(
        "URDF not UTF-8",
        Box::new(|d: &Path| {
            let r = folder(d, &gravity_config(), None);
            std::fs::write(r.join("models/iiwa14.urdf"), b"<robot name=\"\xff\xfe\"/>").unwrap();
            r
        }),
        &["models/iiwa14.urdf", "not UTF-8"],
    );
    add(
        "100 MB URDF",
        Box::new(|d: &Path| {
            let r = folder(d, &gravity_config(), None);
            big_file(
                &r.join("models/iiwa14.urdf"),
                "<link name=\"x\"/>\n",
                100 << 20,
            );
            r
        }),
        &[
            "models/iiwa14.urdf",
            "bytes, more than the 16777216 allowed",
        ],
    );
    add(
        "100 MB config.toml",
        Box::new(|d: &Path| {
            let r = d.join("resources");
            std::fs::create_dir_all(&r).unwrap();
            big_file(
                &r.join("config.toml"),
                "# padding padding padding padding padding\n",
                100 << 20,
            );
            r
        }),
        &["config.toml", "more than the 1048576 allowed"],
    );
    add(
        "URDF of 1e6 links (25 MB)",
        Box::new(|d: &Path| {
            let r = folder(d, &gravity_config(), None);
            let mut f = std::io::BufWriter::new(
                std::fs::File::create(r.join("models/iiwa14.urdf")).unwrap(),
            );
            writeln!(f, "<robot name=\"many\">").unwrap();
            for i in 0..1_000_000 {
                writeln!(f, "<link name=\"l{i}\"/>").unwrap();
            }
            writeln!(f, "</robot>").unwrap();
            r
        }),
        &["models/iiwa14.urdf", "more than the 16777216 allowed"],
    );
    add(
        "URDF of 4 MB links (200k links)",
        Box::new(|d: &Path| {
            let mut s = String::from("<robot name=\"many\">\n");
            let mut i = 0;
            while s.len() < (4 << 20) - 64 {
                s.push_str(&format!("<link name=\"l{i}\"/>\n"));
                i += 1;
            }
            s.push_str("</robot>\n");
            folder(d, &gravity_config(), Some(&s))
        }),
        &["models/iiwa14.urdf", "more than 512 links"],
    );
    add(
        "URDF of 500 revolute joints",
        with_urdf(chain_urdf(500, "revolute")),
        &["models/iiwa14.urdf", "more than the supported 64"],
    );
    add(
        "billion laughs",
        with_urdf(format!(
            "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [\n<!ENTITY lol \"lol\">\n{}]>\n<robot name=\"&lol9;\"/>",
            (1..10)
                .map(|i| format!(
                    "<!ENTITY lol{i} \"{}\">\n",
                    format!(
                        "&lol{};",
                        if i == 1 {
                            String::new()
                        } else {
                            (i - 1).to_string()
                        }
                    )
                    .repeat(10)
                ))
                .collect::<String>()
        )),
        &[
            "models/iiwa14.urdf",
            "document type declarations and entities are not accepted",
        ],
    );
    add(
        "external entity",
        Box::new(|d: &Path| {
            let secret = outside_secret(d);
            let urdf = format!(
                "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY xxe SYSTEM \"file://{}\">]>\n<robot name=\"&xxe;\"><link name=\"a\"/></robot>",
                secret.display()
            );
            folder(d, &gravity_config(), Some(&urdf))
        }),
        &[
            "models/iiwa14.urdf",
            "document type declarations and entities are not accepted",
        ],
    );
    add(
        "external entity in lower case",
        with_urdf(
            "<!doctype robot [<!entity xxe SYSTEM \"file:///etc/passwd\">]><robot name=\"&xxe;\"/>"
                .into(),
        ),
        &["models/iiwa14.urdf"],
    );
    add("links forming a loop (no root)", with_urdf(
        "<robot name=\"loop\"><link name=\"a\"/><link name=\"b\"/>\
         <joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\
         <joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/></joint></robot>".into()
    ), &["models/iiwa14.urdf", "no root link"]);
    add("links forming a loop (closed chain under a root)", with_urdf(
        "<robot name=\"loop\"><link name=\"base\"/><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\
         <joint name=\"j0\" type=\"fixed\"><parent link=\"base\"/><child link=\"a\"/></joint>\
         <joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\
         <joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 1\"/></joint>\
         <joint name=\"j3\" type=\"revolute\"><parent link=\"c\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/></joint></robot>".into()
    ), &["models/iiwa14.urdf", "kinematic loop"]);
    add("self-parented link", with_urdf(
        "<robot name=\"self\"><link name=\"base\"/><link name=\"a\"/>\
         <joint name=\"j0\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/></joint>\
         <joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/></joint></robot>".into()
    ), &["models/iiwa14.urdf", "kinematic loop"]);
    add(
        "deeply nested XML (100k levels)",
        with_urdf(format!(
            "<robot name=\"deep\"><link name=\"a\">{}{}</link></robot>",
            "<x>".repeat(100_000),
            "</x>".repeat(100_000)
        )),
        &[
            "models/iiwa14.urdf",
            "elements nested deeper than 64 levels",
        ],
    );
    add(
        "URDF of 4 MB joints (100k joints)",
        Box::new(|d: &Path| {
            let mut s = String::from("<robot name=\"many\"><link name=\"a\"/>\n");
            let mut i = 0;
            while s.len() < (4 << 20) - 128 {
                s.push_str(&format!("<joint name=\"j{i}\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"));
                i += 1;
            }
            s.push_str("</robot>\n");
            folder(d, &gravity_config(), Some(&s))
        }),
        &["models/iiwa14.urdf", "more than 512 joints"],
    );
    add(
        "mesh path with ..",
        with_urdf(iiwa_with(
            "<link name=\"evil\"><visual><geometry><mesh filename=\"../../outside-secret.txt\"/></geometry></visual></link>",
        )),
        &["mesh '../../outside-secret.txt' outside the resources folder"],
    );
    add(
        "mesh absolute path",
        with_urdf(iiwa_with(
            "<link name=\"evil\"><collision><geometry><mesh filename=\"/etc/passwd\"/></geometry></collision></link>",
        )),
        &["mesh '/etc/passwd' outside the resources folder"],
    );
    add(
        "mesh package URI climbing out of its package",
        with_urdf(iiwa_with(
            "<link name=\"evil\"><visual><geometry><mesh filename=\"package://other/../../x.stl\"/></geometry></visual></link>",
        )),
        &["mesh 'package://other/../../x.stl' outside its package"],
    );
    // mesh URIs are names for a ROS visualiser: accepted, never opened (the trace checks it)
    add(
        "mesh file:// and package:// URIs (inert)",
        Box::new(|d: &Path| {
            let secret = outside_secret(d);
            let urdf = iiwa_with(&format!(
                "<link name=\"evil\"><visual><geometry><mesh filename=\"file://{}\"/></geometry></visual>\
             <collision><geometry><mesh filename=\"package://other/meshes/x.stl\"/></geometry></collision></link>\
             <joint name=\"evil_fixed\" type=\"fixed\"><parent link=\"iiwa_link_ee\"/><child link=\"evil\"/></joint>",
                secret.display()
            ));
            folder(d, &gravity_config(), Some(&urdf))
        }),
        &[],
    );
    add(
        "URDF path with ..",
        with_config(gravity_config().replace("models/iiwa14.urdf", "../outside-secret.txt")),
        &["leaves the resources folder"],
    );
    add(
        "URDF path absolute",
        with_config(gravity_config().replace("models/iiwa14.urdf", "/etc/passwd")),
        &["must be relative to the resources folder"],
    );
    add(
        "URDF is a symlink out of the folder",
        Box::new(|d: &Path| {
            let outside = d.join("outside.urdf");
            std::fs::write(&outside, iiwa()).unwrap();
            let r = folder(d, &gravity_config(), None);
            std::os::unix::fs::symlink(&outside, r.join("models/iiwa14.urdf")).unwrap();
            r
        }),
        &["outside the resources folder"],
    );
    add(
        "models folder is a symlink out of the folder",
        Box::new(|d: &Path| {
            let outside = d.join("outside-models");
            std::fs::create_dir_all(&outside).unwrap();
            std::fs::write(outside.join("iiwa14.urdf"), iiwa()).unwrap();
            let r = d.join("resources");
            std::fs::create_dir_all(&r).unwrap();
            std::fs::write(r.join("config.toml"), gravity_config()).unwrap();
            std::os::unix::fs::symlink(&outside, r.join("models")).unwrap();
            r
        }),
        &["outside the resources folder"],
    );
    add(
        "URDF is a symlink to /dev/zero",
        Box::new(|d: &Path| {
            let r = folder(d, &gravity_config(), None);
            std::os::unix::fs::symlink("/dev/zero", r.join("models/iiwa14.urdf")).unwrap();
            r
        }),
        &["outside the resources folder"],
    );
    add(
        "URDF is a FIFO",
        Box::new(|d: &Path| {
            let r = folder(d, &gravity_config(), None);
            let st = std::process::Command::new("mkfifo")
                .arg(r.join("models/iiwa14.urdf"))
                .status()
                .unwrap();
            assert!(st.success());
            r
        }),
        &["is not a regular file"],
    );
    add(
        "config.toml is a symlink out of the folder",
        Box::new(|d: &Path| {
            let outside = d.join("outside-config.toml");
            std::fs::write(&outside, gravity_config()).unwrap();
            let r = folder(d, "", Some(&iiwa()));
            std::fs::remove_file(r.join("config.toml")).unwrap();
            std::os::unix::fs::symlink(&outside, r.join("config.toml")).unwrap();
            r
        }),
        &["outside the resources folder"],
    );
    add(
        "config.toml is a FIFO",
        Box::new(|d: &Path| {
            let r = d.join("resources");
            std::fs::create_dir_all(&r).unwrap();
            let st = std::process::Command::new("mkfifo")
                .arg(r.join("config.toml"))
                .status()
                .unwrap();
            assert!(st.success());
            r
        }),
        &["is not a file"],
    );
    add(
        "deeply nested TOML array (100k levels)",
        with_config(format!(
            "model = \"GravityPD\"\nx = {}{}\n",
            "[".repeat(100_000),
            "]".repeat(100_000)
        )),
        &["config.toml"],
    );
    add(
        "deeply nested TOML tables (20k levels)",
        with_config(format!(
            "model = \"GravityPD\"\n[{}]\nx = 1\n",
            vec!["a"; 20_000].join(".")
        )),
        &["config.toml"],
    );
    add(
        "deeply nested TOML inline tables (50k levels)",
        with_config(format!(
            "model = \"GravityPD\"\nx = {}{}\n",
            "{a = ".repeat(50_000),
            format!("1{}", "}".repeat(50_000))
        )),
        &["config.toml"],
    );
    add(
        "TOML vector of 1e9 elements (cut at the size bound)",
        Box::new(|d: &Path| {
            let r = d.join("resources");
            std::fs::create_dir_all(&r).unwrap();
            let mut f =
                std::io::BufWriter::new(std::fs::File::create(r.join("config.toml")).unwrap());
            write!(
                f,
                "model = \"GravityPD\"\n[control]\nperiod = 0.001\nkp = ["
            )
            .unwrap();
            for _ in 0..4_000_000 {
                write!(f, "0.0,").unwrap();
            }
            writeln!(f, "0.0]").unwrap();
            r
        }),
        &["config.toml", "more than the 1048576 allowed"],
    );
    add(
        "TOML vector of 250k elements (under the size bound)",
        with_config(gravity_config().replace(
            "kp = [800.0, 800.0, 500.0, 500.0, 200.0, 100.0, 50.0]",
            &format!("kp = [{}0.0]", "0.0,".repeat(250_000)),
        )),
        &["'control.kp' has 250001 entries but the robot has 7 joints"],
    );
    add(
        "absurd vector size in the probe",
        Box::new(|d: &Path| {
            let r = d.join("resources");
            std::fs::create_dir_all(&r).unwrap();
            std::fs::write(
                r.join("config.toml"),
                "model = \"Fmi2Probe\"\nn = 1000000000\n",
            )
            .unwrap();
            r
        }),
        &["config 'n' = 1000000000 must be in [1, 1000]"],
    );
    add(
        "plant with 5000 arms",
        Box::new(|d: &Path| {
            let text = std::fs::read_to_string(repo().join("configs/MultiArmPlant.toml")).unwrap();
            let i = text.find("[[arms]]").unwrap();
            let j = text[i + 1..].find("[[arms]]").unwrap() + i + 1;
            let arm = &text[i..j];
            let rest = &text[j..];
            let rest_start = rest.find("[object]").unwrap();
            let config = format!("{}{}{}", &text[..i], arm.repeat(5000), &rest[rest_start..]);
            folder(d, &config, Some(&iiwa()))
        }),
        &["config.toml", "more than the 1048576 allowed"],
    );
    add(
        "plant with 4000 arms (under the size bound)",
        Box::new(|d: &Path| {
            let text = std::fs::read_to_string(repo().join("configs/MultiArmPlant.toml")).unwrap();
            let i = text.find("[[arms]]").unwrap();
            let j = text[i + 1..].find("[[arms]]").unwrap() + i + 1;
            let rest = &text[j..];
            let config = format!(
                "{}{}{}",
                &text[..i],
                text[i..j].repeat(4000),
                &rest[rest.find("[object]").unwrap()..]
            );
            folder(d, &config, Some(&iiwa()))
        }),
        &["arms", "4000", "between 1 and 16 arms"],
    );
    add(
        "XInclude of a file outside (inert)",
        Box::new(|d: &Path| {
            let secret = outside_secret(d);
            let urdf = iiwa_with(&format!(
                "<xi:include xmlns:xi=\"http://www.w3.org/2001/XInclude\" href=\"file://{}\" parse=\"text\"/>",
                secret.display()
            ));
            folder(d, &gravity_config(), Some(&urdf))
        }),
        &[],
    );
    add(
        "xacro include of a file outside (inert)",
        Box::new(|d: &Path| {
            let secret = outside_secret(d);
            let urdf = iiwa_with(&format!(
                "<xacro:include xmlns:xacro=\"http://ros.org/wiki/xacro\" filename=\"{}\"/>",
                secret.display()
            ));
            folder(d, &gravity_config(), Some(&urdf))
        }),
        &[],
    );
    v
}

/// Paths a file may be opened under besides the resources folder: the dynamic loader and
/// system libraries.
fn is_system(path: &str) -> bool {
    [
        "/lib/",
        "/lib64/",
        "/usr/lib/",
        "/usr/lib64/",
        "/etc/ld.so",
        "/usr/share/locale",
        "/usr/share/zoneinfo",
    ]
    .iter()
    .any(|p| path.starts_with(p))
}

const OPENING: [&str; 6] = ["open", "openat", "openat2", "creat", "execve", "truncate"];

#[test]
fn hostile_resources_give_a_null_instance_in_bounded_time_and_memory_and_read_nothing_outside() {
    let mut report = Vec::new();
    let mut failures = Vec::new();
    for case in cases() {
        let dir = scratch("hostile");
        let res_dir = (case.build)(&dir);
        // the GUID of an inert case is that of the folder as built (computed here, in the parent)
        let guid = if case.expect.is_empty() {
            let cfg = std::fs::read_to_string(res_dir.join("config.toml")).unwrap();
            tandem::fmi2::resources::build_from_dir(&cfg, &res_dir, tandem::fmus::REGISTRY)
                .unwrap_or_else(|e| panic!("{}: {e}", case.name))
                .guid
        } else {
            "{guid-of-a-hostile-case}".to_string()
        };
        let limits = Limits {
            address_space_mib: 1024,
            timeout_s: 60,
            strace: true,
        };
        let run = run_child(
            &[
                ("TANDEM_CHILD_URI", file_uri(&res_dir)),
                ("TANDEM_CHILD_GUID", guid),
            ],
            limits,
        );
        let Some(r) = &run.result else {
            failures.push(format!(
                "{}: the child did not finish (exit {:?}, signal {:?}, {:.1} s): {}",
                case.name,
                run.code,
                run.signal,
                run.wall_s,
                run.stderr
                    .lines()
                    .rev()
                    .take(8)
                    .collect::<Vec<_>>()
                    .join(" / ")
            ));
            continue;
        };
        let messages: Vec<String> = r["messages"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m.as_str().unwrap().to_string())
            .collect();
        let text = messages.join(" | ");
        let null = r["null"].as_bool().unwrap();
        if case.expect.is_empty() {
            if null {
                failures.push(format!("{}: inert content rejected: {text}", case.name));
            }
        } else {
            if !null {
                failures.push(format!("{}: instantiated", case.name));
            }
            if !text.starts_with("fmi2Instantiate: ") || text.contains("does not match") {
                failures.push(format!(
                    "{}: not the expected kind of message: {text}",
                    case.name
                ));
            }
            for e in &case.expect {
                if !text.contains(e) {
                    failures.push(format!("{}: '{e}' missing in: {text}", case.name));
                }
            }
        }
        // files opened during fmi2Instantiate
        let trace = run.trace.as_deref().unwrap_or("");
        let calls = between_markers(trace);
        let canon = res_dir.canonicalize().unwrap_or(res_dir.clone());
        let inside =
            |p: &str| Path::new(p).starts_with(&canon) || Path::new(p).starts_with(&res_dir);
        let mut opened = Vec::new();
        let mut touched_outside = Vec::new();
        for (name, path, result) in &calls {
            if path.is_empty() {
                continue;
            }
            if OPENING.contains(&name.as_str()) {
                opened.push(path.clone());
                // the file the kernel opened: the path with its symlinks resolved (the folder is
                // still there); a link inside the folder that points out of it counts as outside
                let real = std::fs::canonicalize(path)
                    .map(|p| p.to_string_lossy().into_owned())
                    .unwrap_or(path.clone());
                if (!inside(path) || !inside(&real)) && !is_system(path) {
                    failures.push(format!(
                        "{}: {name}(\"{path}\") = {result}: opened outside the resources folder",
                        case.name
                    ));
                }
            } else if !inside(path) && !canon.starts_with(path) && !res_dir.starts_with(path) {
                touched_outside.push(format!("{name}({path}) = {result}"));
            }
        }
        let mb = |k: &serde_json::Value| k.as_u64().unwrap_or(0) as f64 / 1024.0;
        let line = format!(
            "{:<52} {:>8.3} s {:>8.1} MB peak RSS (+{:>6.1}) {:>3} file syscalls, opened {:?}{}",
            case.name,
            r["seconds"].as_f64().unwrap(),
            mb(&r["hwm_kb"]),
            mb(&r["hwm_kb"]) - mb(&r["rss_before_kb"]),
            calls.len(),
            opened
                .iter()
                .map(|p| p
                    .strip_prefix(&format!("{}/", canon.display()))
                    .unwrap_or(p))
                .collect::<Vec<_>>(),
            if touched_outside.is_empty() {
                String::new()
            } else {
                format!(" metadata outside: {touched_outside:?}")
            }
        );
        eprintln!("{line}\n    message: {text}");
        report.push(line);
    }
    eprintln!(
        "\nhostile resources (child limits: RLIMIT_AS 1 GiB, timeout 60 s):\n{}",
        report.join("\n")
    );
    assert!(
        failures.is_empty(),
        "{} failure(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The child mechanism itself: a limit that is too small is seen as a failed child, not as a
/// passing case (so the cases above cannot pass by not running).
#[test]
fn a_child_under_a_tiny_address_space_fails_visibly() {
    let res = Resources::gravity_pd();
    let ok = run_child(
        &[
            ("TANDEM_CHILD_URI", res.uri.clone()),
            ("TANDEM_CHILD_GUID", res.guid.clone()),
        ],
        Limits {
            address_space_mib: 1024,
            timeout_s: 60,
            strace: false,
        },
    );
    let r = ok
        .result
        .as_ref()
        .unwrap_or_else(|| panic!("child failed: {}", ok.stderr));
    assert_eq!(r["null"].as_bool(), Some(false), "{r}");
    let tiny = run_child(
        &[
            ("TANDEM_CHILD_URI", res.uri.clone()),
            ("TANDEM_CHILD_GUID", res.guid.clone()),
        ],
        Limits {
            address_space_mib: 8,
            timeout_s: 60,
            strace: false,
        },
    );
    assert!(
        tiny.result.is_none(),
        "a child with 8 MiB of address space cannot run: {tiny:?}"
    );
}
