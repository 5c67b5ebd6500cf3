//! Test harness: loads the built cdylib `target/<profile>/libtandem.so` with libloading (the
//! same file the packager ships), a real C-variadic logger compiled from `logger.c`, resource
//! folders for the probe and GravityPD models, and a small RAII wrapper around an instance.
//!
//! `cargo test --release --test fmi2` builds the library as part of the test build (the
//! package's lib target has crate-type cdylib + rlib, so the test build also links
//! `target/release/deps/libtandem.so`); no separate build step is needed.

#![allow(dead_code)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

use libloading::Library;
use tandem::fmi2::ffi::*;
use tandem::fmi2::resources::build_from_dir;
use tandem::fmi2::variables::VariableTable;
use tandem::fmus::REGISTRY;

pub const OK: i32 = FMI2_OK;
pub const WARNING: i32 = FMI2_WARNING;
pub const DISCARD: i32 = FMI2_DISCARD;
pub const ERROR: i32 = FMI2_ERROR;

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// target/<profile>, found from the test executable (target/<profile>/deps/fmi2-<hash>).
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent()
        .and_then(Path::parent)
        .expect("test executable in target/<profile>/deps")
        .to_path_buf()
}

/// The cdylib built together with this test: `target/<profile>/deps/libtandem.so` (cargo
/// builds the lib target with both crate types for the test but copies the cdylib up to
/// `target/<profile>/` only for `cargo build`), else `target/<profile>/libtandem.so`.
pub fn library_path() -> PathBuf {
    let fresh = profile_dir().join("deps").join("libtandem.so");
    if fresh.is_file() {
        return fresh;
    }
    let p = profile_dir().join("libtandem.so");
    assert!(
        p.is_file(),
        "{} is missing: build it with `cargo build --release --lib`",
        p.display()
    );
    p
}

/// A fresh scratch folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let d = std::env::temp_dir().join(format!("tandem-fmi2-{}-{n}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

macro_rules! api_struct {
    ($($field:ident : $sym:literal => $ty:ty),* $(,)?) => {
        /// Every exported function, resolved once.
        pub struct Api {
            _lib: Library,
            $(pub $field: $ty,)*
        }
        impl Api {
            pub fn load(path: &Path) -> Api {
                // SAFETY: loading our own library; the types below are the FMI 2.0 signatures.
                unsafe {
                    let lib = Library::new(path).unwrap_or_else(|e| panic!("cannot load {}: {e}", path.display()));
                    $(let $field: $ty = *lib.get::<$ty>(concat!($sym, "\0").as_bytes()).unwrap_or_else(|e| panic!("symbol {} missing: {e}", $sym));)*
                    Api { _lib: lib, $($field,)* }
                }
            }
        }
        /// The C names of all exported functions.
        pub const SYMBOLS: &[&str] = &[$($sym),*];
    };
}

type C = fmi2Component;
type Vr = *const fmi2ValueReference;

api_struct! {
    get_types_platform: "fmi2GetTypesPlatform" => unsafe extern "C" fn() -> *const c_char,
    get_version: "fmi2GetVersion" => unsafe extern "C" fn() -> *const c_char,
    set_debug_logging: "fmi2SetDebugLogging" => unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    instantiate: "fmi2Instantiate" => unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> C,
    free_instance: "fmi2FreeInstance" => unsafe extern "C" fn(C),
    setup_experiment: "fmi2SetupExperiment" => unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status,
    enter_initialization_mode: "fmi2EnterInitializationMode" => unsafe extern "C" fn(C) -> fmi2Status,
    exit_initialization_mode: "fmi2ExitInitializationMode" => unsafe extern "C" fn(C) -> fmi2Status,
    terminate: "fmi2Terminate" => unsafe extern "C" fn(C) -> fmi2Status,
    reset: "fmi2Reset" => unsafe extern "C" fn(C) -> fmi2Status,
    get_real: "fmi2GetReal" => unsafe extern "C" fn(C, Vr, usize, *mut f64) -> fmi2Status,
    get_integer: "fmi2GetInteger" => unsafe extern "C" fn(C, Vr, usize, *mut c_int) -> fmi2Status,
    get_boolean: "fmi2GetBoolean" => unsafe extern "C" fn(C, Vr, usize, *mut fmi2Boolean) -> fmi2Status,
    get_string: "fmi2GetString" => unsafe extern "C" fn(C, Vr, usize, *mut fmi2String) -> fmi2Status,
    set_real: "fmi2SetReal" => unsafe extern "C" fn(C, Vr, usize, *const f64) -> fmi2Status,
    set_integer: "fmi2SetInteger" => unsafe extern "C" fn(C, Vr, usize, *const c_int) -> fmi2Status,
    set_boolean: "fmi2SetBoolean" => unsafe extern "C" fn(C, Vr, usize, *const fmi2Boolean) -> fmi2Status,
    set_string: "fmi2SetString" => unsafe extern "C" fn(C, Vr, usize, *const fmi2String) -> fmi2Status,
    get_fmu_state: "fmi2GetFMUstate" => unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
    set_fmu_state: "fmi2SetFMUstate" => unsafe extern "C" fn(C, fmi2FMUstate) -> fmi2Status,
    free_fmu_state: "fmi2FreeFMUstate" => unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
    serialized_size: "fmi2SerializedFMUstateSize" => unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> fmi2Status,
    serialize: "fmi2SerializeFMUstate" => unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    deserialize: "fmi2DeSerializeFMUstate" => unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    get_directional_derivative: "fmi2GetDirectionalDerivative" => unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const f64, *mut f64) -> fmi2Status,
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => unsafe extern "C" fn(C, Vr, usize, *const c_int, *const f64) -> fmi2Status,
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => unsafe extern "C" fn(C, Vr, usize, *const c_int, *mut f64) -> fmi2Status,
    do_step: "fmi2DoStep" => unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> fmi2Status,
    cancel_step: "fmi2CancelStep" => unsafe extern "C" fn(C) -> fmi2Status,
    get_status: "fmi2GetStatus" => unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
    get_real_status: "fmi2GetRealStatus" => unsafe extern "C" fn(C, fmi2StatusKind, *mut f64) -> fmi2Status,
    get_integer_status: "fmi2GetIntegerStatus" => unsafe extern "C" fn(C, fmi2StatusKind, *mut c_int) -> fmi2Status,
    get_boolean_status: "fmi2GetBooleanStatus" => unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status,
    get_string_status: "fmi2GetStringStatus" => unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
}

/// The library under test, loaded once per test process.
pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(|| Api::load(&library_path()))
}

/// The C logger of logger.c (compiled once per test process with `cc`).
pub fn c_logger() -> LoggerFn {
    static LOGGER: OnceLock<(Library, LoggerFn)> = OnceLock::new();
    LOGGER
        .get_or_init(|| {
            let dir = scratch("logger");
            let so = dir.join("libtestlogger.so");
            let src = repo().join("tests/fmi2/logger.c");
            let out = std::process::Command::new("cc")
                .args(["-shared", "-fPIC", "-O1", "-Wall", "-Werror", "-o"])
                .arg(&so)
                .arg(&src)
                .output()
                .expect("cc not found");
            assert!(
                out.status.success(),
                "compiling logger.c failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            // SAFETY: the symbol has the fmi2CallbackLogger signature.
            unsafe {
                let lib = Library::new(&so).unwrap();
                let f: LoggerFn = *lib.get::<LoggerFn>(b"tandem_test_logger\0").unwrap();
                (lib, f)
            }
        })
        .1
}

/// One logged message.
#[derive(Clone, Debug)]
pub struct LogLine {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub text: String,
}

/// Collects the messages of one instance.
#[derive(Default)]
pub struct LogStore {
    pub lines: Mutex<Vec<LogLine>>,
}

#[repr(C)]
struct Sink {
    push: extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *const LogStore,
}

extern "C" fn push(
    user: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    text: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            "<NULL>".to_string()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let store = unsafe { &*(user as *const LogStore) };
    store.lines.lock().unwrap().push(LogLine {
        instance: s(instance),
        status,
        category: s(category),
        text: s(text),
    });
}

/// A callback struct whose environment records into `store` (keep both alive while in use).
pub struct Callbacks {
    sink: Box<Sink>,
    pub store: Arc<LogStore>,
    pub functions: fmi2CallbackFunctions,
}

impl Callbacks {
    pub fn new() -> Callbacks {
        let store = Arc::new(LogStore::default());
        let sink = Box::new(Sink {
            push,
            user: Arc::as_ptr(&store),
        });
        let functions = fmi2CallbackFunctions {
            logger: Some(c_logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*sink as *const Sink as *mut c_void,
        };
        Callbacks {
            sink,
            store,
            functions,
        }
    }
    pub fn lines(&self) -> Vec<LogLine> {
        self.store.lines.lock().unwrap().clone()
    }
}

/// An FMU's resources folder with its config, and what the library computes from it.
pub struct Resources {
    pub dir: PathBuf,
    pub uri: String,
    pub guid: String,
    pub table: VariableTable,
}

/// `file:///...` with spaces and non-ASCII percent-encoded.
pub fn file_uri(p: &Path) -> String {
    let mut s = String::from("file://");
    for b in p.to_str().unwrap().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

impl Resources {
    /// A resources folder with `config` and the given extra files.
    pub fn custom(name: &str, config: &str, files: &[(&str, &[u8])]) -> Resources {
        let dir = scratch(name).join("resources");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("config.toml"), config).unwrap();
        for (rel, bytes) in files {
            let p = dir.join(rel);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, bytes).unwrap();
        }
        let built = build_from_dir(config, &dir, REGISTRY)
            .unwrap_or_else(|e| panic!("config does not build: {e}"));
        Resources {
            uri: file_uri(&dir),
            guid: built.guid.clone(),
            table: built.table,
            dir,
        }
    }

    /// The probe model with vectors of length `n`.
    pub fn probe(n: usize) -> Resources {
        Resources::custom(
            "probe",
            &format!("model = \"Fmi2Probe\"\nn = {n}\nnote_file = \"notes/note.txt\"\n"),
            &[("notes/note.txt", b"hello from a resource\n")],
        )
    }

    /// GravityPD as packaged (config from configs/, URDF from models/).
    pub fn gravity_pd() -> Resources {
        let config = std::fs::read_to_string(repo().join("configs/GravityPD.toml")).unwrap();
        let urdf = std::fs::read(repo().join("models/iiwa14.urdf")).unwrap();
        Resources::custom("gravitypd", &config, &[("models/iiwa14.urdf", &urdf)])
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.table
            .by_name(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }
}

/// An instance with its callbacks; freed on drop.
pub struct Fmu<'a> {
    pub api: &'a Api,
    pub c: fmi2Component,
    pub cb: Callbacks,
    freed: bool,
}

pub fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

impl<'a> Fmu<'a> {
    /// Instantiates with explicit arguments; None if the library returned NULL.
    pub fn try_new(
        api: &'a Api,
        name: Option<&str>,
        fmu_type: i32,
        guid: Option<&str>,
        uri: Option<&str>,
        logging_on: bool,
    ) -> (Option<Fmu<'a>>, Vec<LogLine>) {
        let cb = Callbacks::new();
        let (n, g, u) = (name.map(cstr), guid.map(cstr), uri.map(cstr));
        let p = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        let c = unsafe {
            (api.instantiate)(
                p(&n),
                fmu_type,
                p(&g),
                p(&u),
                &cb.functions,
                0,
                logging_on as i32,
            )
        };
        let lines = cb.lines();
        if c.is_null() {
            (None, lines)
        } else {
            (
                Some(Fmu {
                    api,
                    c,
                    cb,
                    freed: false,
                }),
                lines,
            )
        }
    }

    pub fn new(api: &'a Api, res: &Resources) -> Fmu<'a> {
        let (f, lines) = Fmu::try_new(
            api,
            Some("test"),
            FMI2_CO_SIMULATION,
            Some(&res.guid),
            Some(&res.uri),
            true,
        );
        f.unwrap_or_else(|| panic!("instantiation failed: {lines:?}"))
    }

    pub fn lines(&self) -> Vec<LogLine> {
        self.cb.lines()
    }
    pub fn clear_lines(&self) {
        self.cb.store.lines.lock().unwrap().clear();
    }
    /// Texts of the messages with status fmi2Error.
    pub fn errors(&self) -> Vec<String> {
        self.lines()
            .into_iter()
            .filter(|l| l.status == ERROR)
            .map(|l| l.text)
            .collect()
    }
    pub fn last_text(&self) -> String {
        self.lines()
            .last()
            .map(|l| l.text.clone())
            .unwrap_or_default()
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> i32 {
        unsafe {
            (self.api.setup_experiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn enter(&self) -> i32 {
        unsafe { (self.api.enter_initialization_mode)(self.c) }
    }
    pub fn exit(&self) -> i32 {
        unsafe { (self.api.exit_initialization_mode)(self.c) }
    }
    /// SetupExperiment(start), Enter, Exit; asserts OK.
    pub fn init(&self, start: f64) {
        assert_eq!(self.setup(start, None), OK);
        assert_eq!(self.enter(), OK);
        assert_eq!(self.exit(), OK, "{:?}", self.errors());
    }
    pub fn step(&self, t: f64, h: f64) -> i32 {
        unsafe { (self.api.do_step)(self.c, t, h, 1) }
    }
    pub fn reset(&self) -> i32 {
        unsafe { (self.api.reset)(self.c) }
    }
    pub fn terminate(&self) -> i32 {
        unsafe { (self.api.terminate)(self.c) }
    }

    pub fn get_reals(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe { (self.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let (s, v) = self.get_reals(vrs);
        assert_eq!(s, OK, "GetReal failed: {:?}", self.errors());
        v
    }
    pub fn set_reals(&self, vrs: &[u32], v: &[f64]) -> i32 {
        assert_eq!(vrs.len(), v.len());
        unsafe { (self.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_ints(&self, vrs: &[u32]) -> (i32, Vec<i32>) {
        let mut v = vec![-999; vrs.len()];
        let s = unsafe { (self.api.get_integer)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_ints(&self, vrs: &[u32], v: &[i32]) -> i32 {
        unsafe { (self.api.set_integer)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_bools(&self, vrs: &[u32]) -> (i32, Vec<i32>) {
        let mut v = vec![-1; vrs.len()];
        let s = unsafe { (self.api.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (s, v)
    }
    pub fn set_bools(&self, vrs: &[u32], v: &[i32]) -> i32 {
        unsafe { (self.api.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    pub fn get_strings(&self, vrs: &[u32]) -> (i32, Vec<String>) {
        let mut v = vec![std::ptr::null(); vrs.len()];
        let s = unsafe { (self.api.get_string)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        let out = v
            .iter()
            .map(|&p| {
                if p.is_null() {
                    "<NULL>".into()
                } else {
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect();
        (s, out)
    }
    pub fn set_strings(&self, vrs: &[u32], v: &[&str]) -> i32 {
        let owned: Vec<CString> = v.iter().map(|s| cstr(s)).collect();
        let ptrs: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        unsafe { (self.api.set_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) }
    }

    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            unsafe { (self.api.get_fmu_state)(self.c, &mut s) },
            OK,
            "{:?}",
            self.errors()
        );
        s
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> i32 {
        unsafe { (self.api.set_fmu_state)(self.c, s) }
    }
    pub fn free_state(&self, s: &mut fmi2FMUstate) -> i32 {
        unsafe { (self.api.free_fmu_state)(self.c, s) }
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(unsafe { (self.api.serialized_size)(self.c, s, &mut n) }, OK);
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe { (self.api.serialize)(self.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n) },
            OK
        );
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (i32, fmi2FMUstate) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = unsafe {
            (self.api.deserialize)(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        (st, s)
    }

    /// Frees the instance now (Drop will not free it again).
    pub fn free(&mut self) {
        if !self.freed {
            unsafe { (self.api.free_instance)(self.c) };
            self.freed = true;
        }
    }
}

impl Drop for Fmu<'_> {
    fn drop(&mut self) {
        self.free();
    }
}

/// Bitwise equality of two f64 slices (NaN payloads and signed zeros included).
pub fn bits_eq(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Input u(t) of the probe scenarios: piecewise constant, changing every 5 ms.
pub fn probe_input(t: f64, i: usize) -> f64 {
    let block = (t / 5e-3 + 1e-9).floor();
    ((block + 1.0) * (i as f64 + 1.0) * 0.37).sin()
}

/// Runs the probe from `t0` for `n` steps of `h`, setting u at every communication point;
/// returns y and acc after every step.
pub fn run_probe(f: &Fmu, res: &Resources, t0: f64, n: usize, h: f64) -> Vec<f64> {
    let nu = res
        .table
        .variables
        .iter()
        .filter(|v| v.name.starts_with("u["))
        .count();
    let u: Vec<u32> = (1..=nu).map(|i| res.vr(&format!("u[{i}]"))).collect();
    let mut out_vrs: Vec<u32> = (1..=nu).map(|i| res.vr(&format!("y[{i}]"))).collect();
    out_vrs.push(res.vr("acc"));
    let mut out = Vec::new();
    let mut t = t0;
    for _ in 0..n {
        let vals: Vec<f64> = (0..nu).map(|i| probe_input(t, i)).collect();
        assert_eq!(f.set_reals(&u, &vals), OK);
        assert_eq!(f.step(t, h), OK, "{:?}", f.errors());
        t += h;
        out.extend(f.reals(&out_vrs));
    }
    out
}

/// Runs GravityPD from `t0` for `n` steps of `h` with a joint trajectory; returns τ after every
/// step.
pub fn run_gravity_pd(f: &Fmu, res: &Resources, t0: f64, n: usize, h: f64) -> Vec<f64> {
    let vec = |name: &str| {
        (1..=7)
            .map(|i| res.vr(&format!("{name}[{i}]")))
            .collect::<Vec<u32>>()
    };
    let (q, dq, qd, tau) = (vec("q"), vec("dq"), vec("q_d"), vec("tau"));
    let mut out = Vec::new();
    let mut t = t0;
    for _ in 0..n {
        let qs: Vec<f64> = (0..7).map(|i| 0.3 * (t * (i as f64 + 1.0)).sin()).collect();
        let dqs: Vec<f64> = (0..7)
            .map(|i| 0.3 * (i as f64 + 1.0) * (t * (i as f64 + 1.0)).cos())
            .collect();
        let qds: Vec<f64> = (0..7).map(|i| 0.2 + 0.05 * i as f64).collect();
        assert_eq!(f.set_reals(&q, &qs), OK);
        assert_eq!(f.set_reals(&dq, &dqs), OK);
        assert_eq!(f.set_reals(&qd, &qds), OK);
        assert_eq!(f.step(t, h), OK, "{:?}", f.errors());
        t += h;
        out.extend(f.reals(&tau));
    }
    out
}
