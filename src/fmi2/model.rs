//! The hooks a model implements to become an FMU. The layer owns everything else: the C ABI,
//! the state machine, argument checks, status escalation, logging, get/set by value reference,
//! FMU states, Reset and the model description.
//!
//! Life cycle of one instance, and which hook runs where:
//!
//! | FMI call                        | hook                                                        |
//! |---------------------------------|-------------------------------------------------------------|
//! | `fmi2Instantiate`, `fmi2Reset`  | [`Model::build`] (Reset rebuilds from the cached resources) |
//! | `fmi2EnterInitializationMode`   | [`Model::experiment_set`]                                   |
//! | Get in initialization mode      | [`Model::calculate_initial_values`] (if a value was set)     |
//! | `fmi2ExitInitializationMode`    | `calculate_initial_values`, then [`Model::exit_initialization`] |
//! | `fmi2SetXxx` of tunables in step mode | [`Model::tunables_changed`]                            |
//! | `fmi2DoStep`                    | [`Model::do_step`]                                          |
//! | `fmi2GetFMUstate`/`Serialize`   | [`Model::save_state`]                                       |
//! | `fmi2SetFMUstate`               | [`Model::load_state`] (after the layer restored the values)  |
//!
//! Rules for implementers: `build` allocates every buffer (`do_step` must not allocate); hooks
//! never panic on bad input but return `Err` with a message naming the parameter, its value and
//! the bound (the layer turns it into fmi2Error plus a log line); outputs are written only in
//! `do_step` and `calculate_initial_values`; inputs are read from `values` (copy them into your
//! workspace first, then compute, then write outputs).

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

use serde::de::DeserializeOwned;

use super::logger::Logger;
use super::snapshot::{StateReader, StateWriter};
use super::variables::{Changes, Values, VariableBuilder};

/// Keys of `config.toml` that belong to the layer; they are removed before a model parses its
/// configuration.
pub const HEADER_KEYS: [&str; 2] = ["model", "identifier"];
/// Largest resource file (configuration, URDF, ...) read, bytes.
pub const MAX_RESOURCE_BYTES: u64 = 16 << 20;
/// Largest number of resource files one model may read.
pub const MAX_RESOURCE_FILES: usize = 256;

/// The experiment as set by `fmi2SetupExperiment`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// `<DefaultExperiment>` attributes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
    pub tolerance: Option<f64>,
}

/// What a model tells the description and the documentation about itself.
#[derive(Clone, Debug, Default)]
pub struct ModelInfo {
    /// one sentence for the `description` attribute
    pub description: String,
    /// the equations in brief, plain text (shown preformatted in documentation/index.html)
    pub equations: String,
    pub default_experiment: DefaultExperiment,
    /// `canHandleVariableCommunicationStepSize`: true only if results do not depend on how
    /// the importer splits time into steps (e.g. a [`crate::fmi2::SampledClock`] controller),
    /// and a test proves it
    pub can_handle_variable_step: bool,
}

/// Result of one `do_step`.
#[derive(Clone, Debug, PartialEq)]
pub enum StepOutcome {
    /// fmi2OK
    Ok,
    /// fmi2Warning: the step completed, outputs are valid, but something is not right
    Warning(String),
    /// fmi2Discard: the step could not be completed; the FMU enters StepFailed and reports the
    /// start of the step as LastSuccessfulTime
    Discard(String),
    /// fmi2Error: the instance cannot continue
    Error(String),
}

/// The hooks of an FMU model (see the module documentation for when each runs).
pub trait Model: Send {
    /// Reads the configuration (`ctx.config()`), loads resource files (`ctx.read_text`),
    /// declares the variables (their number may depend on the configuration) and allocates the
    /// workspace. Called by fmi2Instantiate, fmi2Reset and the packager.
    fn build(ctx: &BuildContext<'_>, vars: &mut VariableBuilder) -> Result<Self, String>
    where
        Self: Sized;

    /// Description text, equations, default experiment, capability flags.
    fn info(&self) -> ModelInfo;

    /// The experiment of the coming run (fmi2EnterInitializationMode, after fmi2SetupExperiment),
    /// for models whose calculated initial values depend on the start time.
    fn experiment_set(&mut self, experiment: &Experiment) {
        let _ = experiment;
    }

    /// Computes calculated outputs and calculated parameters from the current parameters and
    /// inputs during initialization mode (only needed if the model declares any).
    fn calculate_initial_values(&mut self, values: &mut Values) -> Result<(), String> {
        let _ = values;
        Ok(())
    }

    /// Validates all parameters (the message names the parameter, its value and the bound) and
    /// initialises the internal state for a run starting at `experiment.start_time`.
    fn exit_initialization(
        &mut self,
        values: &mut Values,
        experiment: &Experiment,
        log: &Logger,
    ) -> Result<(), String>;

    /// Tunable parameters were set during stepping (their new values are in `values`; update
    /// calculated parameters here). On `Err` the layer restores the whole value store as it was
    /// before the call and returns fmi2Error with the message.
    fn tunables_changed(&mut self, values: &mut Values, changed: &Changes) -> Result<(), String> {
        let _ = (values, changed);
        Ok(())
    }

    /// Advances from `t` to `t + h`: reads inputs from `values`, writes outputs. Must not allocate.
    fn do_step(&mut self, values: &mut Values, t: f64, h: f64, log: &Logger) -> StepOutcome;

    /// Appends the internal state (filters, integrators, clocks, previous outputs) that is not
    /// in the value store. The layer adds time, the value store, a version and a checksum.
    fn save_state(&self, out: &mut StateWriter);

    /// Restores what `save_state` wrote. The layer has already restored the value store, so
    /// quantities derived from parameters can be recomputed from `values`.
    fn load_state(&mut self, values: &Values, input: &mut StateReader<'_>) -> Result<(), String>;
}

/// Type-erased constructor of a model kind, for the registry in `crate::fmus`.
#[derive(Clone, Copy)]
pub struct ModelEntry {
    /// value of `model = "..."` in config.toml
    pub kind: &'static str,
    build: BuildFn,
}

type BuildFn = fn(&BuildContext<'_>, &mut VariableBuilder) -> Result<Box<dyn Model>, String>;

fn build_boxed<M: Model + 'static>(
    ctx: &BuildContext<'_>,
    vars: &mut VariableBuilder,
) -> Result<Box<dyn Model>, String> {
    Ok(Box::new(M::build(ctx, vars)?))
}

impl ModelEntry {
    /// The registry entry of model type `M` under the name `kind`.
    pub const fn of<M: Model + 'static>(kind: &'static str) -> ModelEntry {
        ModelEntry {
            kind,
            build: build_boxed::<M>,
        }
    }

    pub fn build(
        &self,
        ctx: &BuildContext<'_>,
        vars: &mut VariableBuilder,
    ) -> Result<Box<dyn Model>, String> {
        (self.build)(ctx, vars)
    }
}

/// The top-level keys of config.toml that the layer reads.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigHeader {
    /// registry kind
    pub model: String,
    /// modelIdentifier (file names of the FMU and its binary); defaults to `model`
    pub identifier: String,
}

/// Parses the layer's keys of a configuration text.
pub fn parse_header(config_text: &str) -> Result<ConfigHeader, String> {
    let table: toml::Table = config_text
        .parse()
        .map_err(|e| format!("config.toml is not valid TOML: {e}"))?;
    let model = match table.get("model") {
        Some(toml::Value::String(s)) => s.clone(),
        Some(v) => {
            return Err(format!(
                "config.toml: 'model' must be a string, found {}",
                v.type_str()
            ));
        }
        None => {
            return Err("config.toml has no top-level key 'model' (the model kind, e.g. model = \"GravityPD\")".into());
        }
    };
    let identifier = match table.get("identifier") {
        Some(toml::Value::String(s)) => s.clone(),
        Some(v) => {
            return Err(format!(
                "config.toml: 'identifier' must be a string, found {}",
                v.type_str()
            ));
        }
        None => model.clone(),
    };
    let ok = identifier
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && identifier
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_')
        && identifier.len() <= 64;
    if !ok {
        return Err(format!(
            "config.toml: identifier '{identifier}' must be a C identifier of at most 64 characters"
        ));
    }
    Ok(ConfigHeader { model, identifier })
}

/// Where resource files come from.
pub(crate) enum Source {
    /// a resources folder (canonical path)
    Dir(PathBuf),
    /// files read before (Reset rebuilds from these, without touching the disk)
    Cache,
}

/// What a model sees while it is built: the configuration text and the resource files.
pub struct BuildContext<'a> {
    config_text: &'a str,
    source: Source,
    /// every file read so far, by resources-relative path
    files: RefCell<BTreeMap<String, Vec<u8>>>,
}

impl<'a> BuildContext<'a> {
    /// A context reading from the resources folder `dir`.
    pub fn from_dir(config_text: &'a str, dir: &Path) -> Result<BuildContext<'a>, String> {
        let root = dir
            .canonicalize()
            .map_err(|e| format!("resources folder '{}': {e}", dir.display()))?;
        Ok(BuildContext {
            config_text,
            source: Source::Dir(root),
            files: RefCell::new(BTreeMap::new()),
        })
    }

    /// A context serving only `files` (what an earlier build read).
    pub fn from_cache(config_text: &'a str, files: BTreeMap<String, Vec<u8>>) -> BuildContext<'a> {
        BuildContext {
            config_text,
            source: Source::Cache,
            files: RefCell::new(files),
        }
    }

    /// The configuration text (whole config.toml).
    pub fn config_text(&self) -> &str {
        self.config_text
    }

    /// Deserializes the model's part of config.toml (the layer's keys `model` and `identifier`
    /// removed, so `#[serde(deny_unknown_fields)]` works).
    pub fn config<T: DeserializeOwned>(&self) -> Result<T, String> {
        let mut table: toml::Table = self
            .config_text
            .parse()
            .map_err(|e| format!("config.toml is not valid TOML: {e}"))?;
        for k in HEADER_KEYS {
            table.remove(k);
        }
        toml::Value::Table(table)
            .try_into()
            .map_err(|e| format!("config.toml: {e}"))
    }

    /// Reads a UTF-8 resource file, `rel` being relative to the resources folder. Absolute
    /// paths, `..`, and symbolic links that leave the folder are rejected; so are files larger
    /// than [`MAX_RESOURCE_BYTES`].
    pub fn read_text(&self, rel: &str) -> Result<String, String> {
        let bytes = self.read_bytes(rel)?;
        String::from_utf8(bytes).map_err(|_| format!("resource '{rel}' is not UTF-8 text"))
    }

    /// Reads a resource file as bytes (same checks as [`BuildContext::read_text`]).
    pub fn read_bytes(&self, rel: &str) -> Result<Vec<u8>, String> {
        let key = normalize_relative(rel)?;
        if let Some(b) = self.files.borrow().get(&key) {
            return Ok(b.clone());
        }
        let Source::Dir(root) = &self.source else {
            return Err(format!(
                "resource '{rel}' was not read when the instance was created"
            ));
        };
        if self.files.borrow().len() >= MAX_RESOURCE_FILES {
            return Err(format!(
                "more than {MAX_RESOURCE_FILES} resource files requested"
            ));
        }
        let path = root.join(&key);
        let real = path
            .canonicalize()
            .map_err(|e| format!("resource '{}': {e}", path.display()))?;
        if !real.starts_with(root) {
            return Err(format!(
                "resource '{rel}' resolves to '{}', outside the resources folder",
                real.display()
            ));
        }
        let meta =
            std::fs::metadata(&real).map_err(|e| format!("resource '{}': {e}", real.display()))?;
        if !meta.is_file() {
            return Err(format!(
                "resource '{}' is not a regular file",
                real.display()
            ));
        }
        if meta.len() > MAX_RESOURCE_BYTES {
            return Err(format!(
                "resource '{}' is {} bytes, more than the {MAX_RESOURCE_BYTES} allowed",
                real.display(),
                meta.len()
            ));
        }
        let bytes =
            std::fs::read(&real).map_err(|e| format!("resource '{}': {e}", real.display()))?;
        self.files.borrow_mut().insert(key, bytes.clone());
        Ok(bytes)
    }

    /// The files read so far, by normalized resources-relative path.
    pub fn into_files(self) -> BTreeMap<String, Vec<u8>> {
        self.files.into_inner()
    }
}

/// Checks a resources-relative path and returns it with '/' separators and no '.' parts.
pub fn normalize_relative(rel: &str) -> Result<String, String> {
    if rel.is_empty() || rel.contains('\0') || rel.contains('\\') {
        return Err(format!(
            "resource path '{rel}' is empty or contains NUL or '\\'"
        ));
    }
    let mut parts = Vec::new();
    for c in Path::new(rel).components() {
        match c {
            Component::Normal(p) => parts.push(
                p.to_str()
                    .ok_or_else(|| format!("resource path '{rel}' is not UTF-8"))?,
            ),
            Component::CurDir => {}
            Component::ParentDir => {
                return Err(format!(
                    "resource path '{rel}' leaves the resources folder ('..')"
                ));
            }
            Component::RootDir | Component::Prefix(_) => {
                return Err(format!(
                    "resource path '{rel}' must be relative to the resources folder"
                ));
            }
        }
    }
    if parts.is_empty() {
        return Err(format!("resource path '{rel}' names no file"));
    }
    // read literally, but a tool that decodes it must not leave the folder either
    let forms = crate::uri::decoded_forms(rel).map_err(|e| format!("resource path '{rel}' {e}"))?;
    for form in &forms[1..] {
        let leaves = form.starts_with(['/', '\\']) || form.split(['/', '\\']).any(|p| p == "..");
        if leaves {
            return Err(format!(
                "resource path '{rel}' leaves the resources folder once percent-decoded ('{form}')"
            ));
        }
    }
    Ok(parts.join("/"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_keys() {
        let h = parse_header("model = \"A\"\n[x]\ny = 1\n").unwrap();
        assert_eq!(
            h,
            ConfigHeader {
                model: "A".into(),
                identifier: "A".into()
            }
        );
        assert!(
            parse_header("identifier = \"B\"")
                .unwrap_err()
                .contains("'model'")
        );
        assert!(parse_header("model = 3").unwrap_err().contains("string"));
        assert!(
            parse_header("model = \"A\"\nidentifier = \"a b\"")
                .unwrap_err()
                .contains("C identifier")
        );
        assert!(parse_header("model = ").unwrap_err().contains("TOML"));
    }

    #[test]
    fn relative_paths() {
        assert_eq!(
            normalize_relative("./models//a.urdf").unwrap(),
            "models/a.urdf"
        );
        for bad in [
            "",
            "/etc/passwd",
            "../x",
            "a/../../x",
            "a\\b",
            ".",
            "%2e%2e/x",
            "%2Fetc/passwd",
            "a/%252e%252e/%252e%252e/x",
            "a%00b",
        ] {
            assert!(normalize_relative(bad).is_err(), "{bad} accepted");
        }
    }

    #[test]
    fn symlinks_out_of_the_folder_are_rejected() {
        let dir = std::env::temp_dir().join(format!("tandem-ctx-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("res")).unwrap();
        std::fs::write(dir.join("secret.txt"), "x").unwrap();
        std::fs::write(dir.join("res/ok.txt"), "fine").unwrap();
        std::os::unix::fs::symlink(dir.join("secret.txt"), dir.join("res/link.txt")).unwrap();
        let ctx = BuildContext::from_dir("model = \"X\"", &dir.join("res")).unwrap();
        assert_eq!(ctx.read_text("ok.txt").unwrap(), "fine");
        assert!(ctx.read_text("link.txt").unwrap_err().contains("outside"));
        assert!(ctx.read_text("missing.txt").is_err());
        let files = ctx.into_files();
        let again = BuildContext::from_cache("", files);
        assert_eq!(again.read_text("ok.txt").unwrap(), "fine");
        assert!(again.read_text("other.txt").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
