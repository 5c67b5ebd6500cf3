//! fmu-package: builds the cdylib in release mode and writes one `<ModelIdentifier>.fmu` per
//! configuration.
//!
//! ```text
//! cargo run --release --bin fmu-package -- --all --out build/fmus
//! cargo run --release --bin fmu-package -- configs/GravityPD.toml [more.toml ...]
//! ```
//! Options:
//!   --all                  every configs/*.toml of the repository
//!   --out DIR              output folder (default: build/fmus)
//!   --resources-root DIR   folder the resource paths in the configs are relative to
//!                          (default: the repository root, so `urdf = "models/iiwa14.urdf"`)
//!   --lib PATH             the shared library to ship (default: target/release/libtandem.so)
//!   --no-build             do not run `cargo build --release --lib` first
//!   --md-dir DIR           also write each description to DIR/<id>.xml, unless the file there
//!                          already has the same GUID (default with --all: <repository>/modelDescription)
//!   --no-md                write no description copy
//! generationDateAndTime comes from SOURCE_DATE_EPOCH if set (byte-reproducible FMUs), else the
//! clock; the GUID does not depend on it.

use std::path::PathBuf;
use std::process::{Command, ExitCode};

use tandem::fmi2::description::iso8601_utc;
use tandem::fmi2::package::package;
use tandem::fmus::REGISTRY;

const USAGE: &str = "usage: fmu-package [--all] [--out DIR] [--resources-root DIR] [--lib PATH] [--no-build] [--md-dir DIR | --no-md] [CONFIG.toml ...]";

struct Args {
    all: bool,
    out: PathBuf,
    resources_root: PathBuf,
    lib: Option<PathBuf>,
    build: bool,
    md_dir: Option<PathBuf>,
    no_md: bool,
    configs: Vec<PathBuf>,
}

fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn parse_args() -> Result<Args, String> {
    let mut a = Args {
        all: false,
        out: PathBuf::from("build/fmus"),
        resources_root: repo_root(),
        lib: None,
        build: true,
        md_dir: None,
        no_md: false,
        configs: Vec::new(),
    };
    let mut it = std::env::args().skip(1);
    while let Some(arg) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .map(PathBuf::from)
                .ok_or_else(|| format!("{name} needs a value\n{USAGE}"))
        };
        match arg.as_str() {
            "--all" => a.all = true,
            "--out" => a.out = value("--out")?,
            "--resources-root" => a.resources_root = value("--resources-root")?,
            "--lib" => a.lib = Some(value("--lib")?),
            "--no-build" => a.build = false,
            "--md-dir" => a.md_dir = Some(value("--md-dir")?),
            "--no-md" => a.no_md = true,
            "-h" | "--help" => return Err(USAGE.to_string()),
            s if s.starts_with("--") => return Err(format!("unknown option {s}\n{USAGE}")),
            s => a.configs.push(PathBuf::from(s)),
        }
    }
    if a.all {
        let dir = repo_root().join("configs");
        let mut found: Vec<PathBuf> = std::fs::read_dir(&dir)
            .map_err(|e| format!("{}: {e}", dir.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        found.sort();
        a.configs.extend(found);
        if a.md_dir.is_none() {
            a.md_dir = Some(repo_root().join("modelDescription"));
        }
    }
    if a.no_md {
        a.md_dir = None;
    }
    if a.configs.is_empty() {
        return Err(format!("no configuration given\n{USAGE}"));
    }
    Ok(a)
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo_root().join("target"))
}

/// `cargo build --release --lib` in the repository.
fn build_library() -> Result<(), String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    eprintln!("fmu-package: cargo build --release --lib");
    let status = Command::new(cargo)
        .args(["build", "--release", "--lib"])
        .current_dir(repo_root())
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build --release --lib failed ({status})"));
    }
    Ok(())
}

/// SOURCE_DATE_EPOCH (reproducible builds) if set, else the current time.
fn generation_date() -> String {
    let secs = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|s| s.trim().parse::<i64>().ok())
        .unwrap_or_else(|| {
            std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs() as i64)
                .unwrap_or(0)
        });
    iso8601_utc(secs)
}

/// Writes `dir/<id>.xml` unless it already holds a description with the same GUID (the GUID
/// covers everything but the generation date, so the tracked copy changes only when the
/// description's content does).
fn write_description_copy(
    dir: &std::path::Path,
    id: &str,
    guid: &str,
    text: &str,
) -> Result<(), String> {
    let path = dir.join(format!("{id}.xml"));
    if std::fs::read_to_string(&path).is_ok_and(|old| old.contains(&format!("guid=\"{guid}\""))) {
        return Ok(());
    }
    std::fs::create_dir_all(dir)
        .and_then(|_| std::fs::write(&path, text))
        .map_err(|e| format!("{}: {e}", path.display()))
}

fn run() -> Result<(), String> {
    let args = parse_args()?;
    if args.build && args.lib.is_none() {
        build_library()?;
    }
    let lib = args
        .lib
        .clone()
        .unwrap_or_else(|| target_dir().join("release").join("libtandem.so"));
    if !lib.is_file() {
        return Err(format!(
            "library {} not found (build it with cargo build --release --lib, or pass --lib)",
            lib.display()
        ));
    }
    let date = generation_date();
    let mut failures = Vec::new();
    for config in &args.configs {
        match package(
            config,
            &args.resources_root,
            &lib,
            &args.out,
            Some(&date),
            REGISTRY,
        ) {
            Ok(p) => {
                println!(
                    "{} -> {} (GUID {})",
                    config.display(),
                    p.fmu.display(),
                    p.guid
                );
                if let Some(dir) = &args.md_dir {
                    write_description_copy(dir, &p.identifier, &p.guid, &p.description)?;
                }
            }
            Err(e) => {
                eprintln!("fmu-package: {e}");
                failures.push(config.display().to_string());
            }
        }
    }
    if !failures.is_empty() {
        return Err(format!(
            "{} configuration(s) failed: {}",
            failures.len(),
            failures.join(", ")
        ));
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-package: {e}");
            ExitCode::FAILURE
        }
    }
}
