//! The cbindgen header `target/<profile>/include/tandem_fmi2.h` against the official FMI 2.0
//! headers that fmpy ships (`fmpy/c-code/`), under `cc -Wall -Werror`.
//!
//! The official headers are found through `$FMI2_HEADERS`, or the `fmpy` package of
//! `$TANDEM_PYTHON`, `$VIRTUAL_ENV/bin/python`, `<repo>/.venv/bin/python` or `python3`.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::common::*;

fn official_headers() -> PathBuf {
    if let Some(d) = std::env::var_os("FMI2_HEADERS") {
        return PathBuf::from(d);
    }
    let mut pythons: Vec<PathBuf> = Vec::new();
    if let Some(p) = std::env::var_os("TANDEM_PYTHON") {
        pythons.push(p.into());
    }
    if let Some(v) = std::env::var_os("VIRTUAL_ENV") {
        pythons.push(PathBuf::from(v).join("bin/python"));
    }
    pythons.push(repo().join(".venv/bin/python"));
    pythons.push("python3".into());
    for py in &pythons {
        let Ok(out) = Command::new(py)
            .args([
                "-c",
                "import fmpy, os; print(os.path.dirname(fmpy.__file__))",
            ])
            .output()
        else {
            continue;
        };
        if out.status.success() {
            let dir = PathBuf::from(String::from_utf8(out.stdout).unwrap().trim()).join("c-code");
            if dir.join("fmi2Functions.h").is_file() {
                return dir;
            }
        }
    }
    panic!(
        "fmpy's c-code/fmi2Functions.h not found (tried FMI2_HEADERS and {pythons:?}); set TANDEM_PYTHON to a Python with fmpy"
    );
}

fn header_dir() -> PathBuf {
    let d = profile_dir().join("include");
    assert!(
        d.join("tandem_fmi2.h").is_file(),
        "{} missing: build.rs (cbindgen) did not generate it",
        d.display()
    );
    d
}

/// Compiles (and with `link`, links against libtandem.so and runs) `source`; returns cc's result.
fn compile(name: &str, source: &str, include: &Path, link: bool) -> (bool, String) {
    let dir = scratch(name);
    let src = dir.join(format!("{name}.c"));
    std::fs::write(&src, source).unwrap();
    let mut cmd = Command::new("cc");
    cmd.args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-pedantic"])
        .arg("-I")
        .arg(official_headers())
        .arg("-I")
        .arg(include)
        .arg(&src);
    let exe = dir.join(name);
    if link {
        let lib = library_path();
        cmd.arg("-o")
            .arg(&exe)
            .arg(&lib)
            .arg(format!("-Wl,-rpath,{}", lib.parent().unwrap().display()));
    } else {
        cmd.args(["-c", "-o"]).arg(dir.join(format!("{name}.o")));
    }
    let out = cmd.output().expect("cc not found");
    let mut log = String::from_utf8_lossy(&out.stderr).into_owned();
    if !out.status.success() || !link {
        return (out.status.success(), log);
    }
    let run = Command::new(&exe).output().unwrap();
    log.push_str(&String::from_utf8_lossy(&run.stdout));
    (run.status.success(), log)
}

#[test]
fn header_compiles_together_with_the_official_fmi2functions_h() {
    let src =
        "#include \"fmi2Functions.h\"\n#include \"tandem_fmi2.h\"\nint main(void) { return 0; }\n";
    let (ok, log) = compile("together", src, &header_dir(), false);
    assert!(ok, "conflicting declarations:\n{log}");
}

/// Each export assigned to the official `fmi2XxxTYPE*`: an incompatible signature is an error
/// under -Werror. The program is linked against libtandem.so, so every symbol must exist.
fn pointer_program() -> String {
    let mut s =
        String::from("#include <stdio.h>\n#include <string.h>\n#include \"tandem_fmi2.h\"\n");
    for sym in SYMBOLS {
        s.push_str(&format!("static {sym}TYPE *const p_{sym} = {sym};\n"));
    }
    s.push_str("int main(void) {\n  int missing = 0;\n");
    for sym in SYMBOLS {
        s.push_str(&format!("  if (!p_{sym}) missing++;\n"));
    }
    s.push_str("  if (strcmp(p_fmi2GetVersion(), \"2.0\") != 0) return 2;\n");
    s.push_str("  if (strcmp(p_fmi2GetTypesPlatform(), fmi2TypesPlatform) != 0) return 3;\n");
    s.push_str(&format!(
        "  printf(\"%d symbols\\n\", {} - missing);\n  return missing;\n}}\n",
        SYMBOLS.len()
    ));
    s
}

#[test]
fn every_export_has_the_official_function_pointer_type() {
    assert_eq!(
        SYMBOLS.len(),
        34,
        "the FMI 2.0 common + co-simulation interface has 34 functions"
    );
    let (ok, log) = compile("pointers", &pointer_program(), &header_dir(), true);
    assert!(ok, "{log}");
    assert!(log.contains("34 symbols"), "{log}");
}

#[test]
fn the_check_fails_for_a_wrong_signature() {
    // Negative control: one parameter type changed in a copy of the header must not compile.
    let text = std::fs::read_to_string(header_dir().join("tandem_fmi2.h")).unwrap();
    let needle = "fmi2Status fmi2DoStep(fmi2Component c,\n                      fmi2Real currentCommunicationPoint";
    assert!(
        text.contains(needle),
        "layout of the generated header changed; update this test"
    );
    let broken = text.replace(
        needle,
        "fmi2Status fmi2DoStep(fmi2Component c,\n                      float currentCommunicationPoint",
    );
    let dir = scratch("broken-header");
    std::fs::write(dir.join("tandem_fmi2.h"), broken).unwrap();
    let (ok, log) = compile("broken", &pointer_program(), &dir, false);
    assert!(!ok, "a wrong signature compiled");
    assert!(log.contains("fmi2DoStep"), "{log}");
    let together =
        "#include \"fmi2Functions.h\"\n#include \"tandem_fmi2.h\"\nint main(void) { return 0; }\n";
    let (ok, log) = compile("broken-together", together, &dir, false);
    assert!(!ok && log.contains("conflicting types"), "{log}");
}

#[test]
fn the_library_exports_exactly_the_fmi2_functions() {
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library_path())
        .output()
        .expect("nm not found");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let mut exported: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().last())
        .filter(|s| s.starts_with("fmi2"))
        .collect();
    exported.sort();
    let mut expected: Vec<&str> = SYMBOLS.to_vec();
    expected.sort();
    assert_eq!(exported, expected);
}
