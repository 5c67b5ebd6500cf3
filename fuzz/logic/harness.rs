//! Shared by the fuzz targets (fuzz/fuzz_targets/*.rs) and by their regression test
//! (tests/reliability/fuzz_regressions.rs, which includes these files with `#[path]`): the
//! packaged FMUs as resource folders, a logger callback, and a byte reader that turns fuzz input
//! into arguments.

#![allow(dead_code)]

use std::ffi::{c_char, c_int, c_void};
use std::path::PathBuf;
use std::sync::OnceLock;

use tandem::fmi2::ffi::{LoggerFn, fmi2CallbackFunctions};
use tandem::fmi2::resources::build_from_dir;
use tandem::fmi2::variables::VariableTable;
use tandem::fmus::REGISTRY;

/// The repository root (this file is in fuzz/logic/; the including crate is the repository or
/// the fuzz crate).
pub fn repo() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    if here.join("configs").is_dir() {
        here
    } else {
        here.parent().unwrap().to_path_buf()
    }
}

/// One packaged FMU, written to a resources folder once per process.
pub struct Kind {
    pub config_file: String,
    pub config_text: String,
    pub dir: PathBuf,
    pub uri: String,
    pub guid: String,
    pub table: VariableTable,
    /// resource files by resources-relative path (what the packager copies)
    pub files: std::collections::BTreeMap<String, Vec<u8>>,
}

/// Every configs/*.toml with a `model` key, as resources folders under the temp directory.
pub fn kinds() -> &'static [Kind] {
    static KINDS: OnceLock<Vec<Kind>> = OnceLock::new();
    KINDS.get_or_init(|| {
        let root = repo();
        let base = std::env::temp_dir().join(format!("tandem-fuzz-{}", std::process::id()));
        let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("configs"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "toml"))
            .collect();
        files.sort();
        let mut out = Vec::new();
        for p in files {
            let text = std::fs::read_to_string(&p).unwrap();
            if tandem::fmi2::model::parse_header(&text).is_err() {
                continue;
            }
            let built = build_from_dir(&text, &root, REGISTRY)
                .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            let dir = base.join(&name).join("resources");
            for (rel, bytes) in &built.files {
                let f = dir.join(rel);
                std::fs::create_dir_all(f.parent().unwrap()).unwrap();
                std::fs::write(f, bytes).unwrap();
            }
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(dir.join("config.toml"), &text).unwrap();
            out.push(Kind {
                config_file: p.file_name().unwrap().to_string_lossy().into_owned(),
                config_text: text,
                uri: format!("file://{}", dir.display()),
                dir,
                guid: built.guid.clone(),
                table: built.table,
                files: built.files,
            });
        }
        out
    })
}

/// Number of messages the FMUs logged (all categories).
pub static LOGGED: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The logger: checks that every string argument is a NUL-terminated string and counts the call.
/// Defined with the six fixed arguments the FMU passes ("%s" and the text): on x86-64 System V a
/// variadic call passes them in the same registers as this non-variadic definition reads them.
extern "C" fn sink(
    _env: *mut c_void,
    name: *const c_char,
    status: c_int,
    cat: *const c_char,
    fmt: *const c_char,
    text: *const c_char,
) {
    for p in [name, cat, fmt, text] {
        assert!(!p.is_null(), "the FMU passed a NULL string to the logger");
        // SAFETY: the FMU passes NUL-terminated strings; reading them is the check
        let _ = unsafe { std::ffi::CStr::from_ptr(p) }.to_bytes().len();
    }
    assert!((0..=4).contains(&status), "logger status {status}");
    LOGGED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
}

/// Component pointers after fmi2FreeInstance, kept as an importer keeps a stale pointer: the
/// layer never deallocates the 16-byte handle behind a component (so a stale pointer is detected,
/// src/fmi2/exports.rs); holding the pointer here tells LeakSanitizer that this retention is
/// deliberate. The instance the handle owned is dropped by FreeInstance and is not reachable
/// from here, so a leak of it would still be reported.
static RETAINED: std::sync::Mutex<Vec<usize>> = std::sync::Mutex::new(Vec::new());

/// fmi2FreeInstance, then the pointer is retained (see [`RETAINED`]).
pub fn free_instance(c: tandem::fmi2::ffi::fmi2Component) {
    // SAFETY: `c` came from fmi2Instantiate; a second free is detected by the layer
    unsafe { tandem::fmi2::exports::fmi2FreeInstance(c) };
    RETAINED
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .push(c as usize);
}

pub fn callbacks() -> fmi2CallbackFunctions {
    // SAFETY: see `sink` (same registers on x86-64 System V; the fuzz targets build only there)
    let logger: LoggerFn = unsafe { std::mem::transmute(sink as extern "C" fn(_, _, _, _, _, _)) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Turns fuzz bytes into values; past the end every read gives zero.
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data, pos: 0 }
    }
    pub fn is_empty(&self) -> bool {
        self.pos >= self.data.len()
    }
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
    /// A float that is often special: 0, ±1, NaN, ±Inf, huge, tiny, or 8 raw bytes.
    pub fn f64(&mut self) -> f64 {
        match self.u8() % 12 {
            0 => 0.0,
            1 => 1.0,
            2 => -1.0,
            3 => f64::NAN,
            4 => f64::INFINITY,
            5 => f64::NEG_INFINITY,
            6 => 1e300,
            7 => -1e-300,
            8 => self.u16() as f64 * 1e-3,
            9 => (self.u8() as f64 - 128.0) * 0.01,
            _ => f64::from_bits(u64::from_le_bytes(std::array::from_fn(|_| self.u8()))),
        }
    }
    /// The remaining bytes.
    pub fn rest(&mut self) -> &'a [u8] {
        let r = self.data.get(self.pos..).unwrap_or(&[]);
        self.pos = self.data.len();
        r
    }
    pub fn take(&mut self, n: usize) -> &'a [u8] {
        let end = (self.pos + n).min(self.data.len());
        let r = self.data.get(self.pos..end).unwrap_or(&[]);
        self.pos = end;
        r
    }
}
