//! `fmuResourceLocation` (a URI) → resources folder, and loading a model from it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::description::{DescriptionInput, documentation_html, guid, render};
use super::model::{BuildContext, ConfigHeader, Model, ModelEntry, ModelInfo, parse_header};
use super::variables::{VariableBuilder, VariableTable};

/// Largest config.toml accepted, bytes.
pub const MAX_CONFIG_BYTES: u64 = 1 << 20;
/// File name of the configuration inside the resources folder.
pub const CONFIG_FILE: &str = "config.toml";

/// The local folder a resource URI names. Accepts `file:///abs`, `file:/abs`,
/// `file://localhost/abs` and, leniently, a plain absolute path; percent-escapes are decoded; a
/// trailing slash is optional.
pub fn resource_dir_from_uri(uri: Option<&[u8]>) -> Result<PathBuf, String> {
    let Some(uri) = uri else {
        return Err("fmuResourceLocation is NULL; the importer must pass the URI of the FMU's resources folder (file:///.../resources)".into());
    };
    if uri.is_empty() {
        return Err("fmuResourceLocation is empty; the importer must pass the URI of the FMU's resources folder (file:///.../resources)".into());
    }
    let text = String::from_utf8_lossy(uri);
    let path_part: &[u8] = if uri.len() >= 5 && uri[..5].eq_ignore_ascii_case(b"file:") {
        let rest = &uri[5..];
        if let Some(after) = rest.strip_prefix(b"//") {
            // authority: empty or "localhost"
            let slash = after.iter().position(|&b| b == b'/').unwrap_or(after.len());
            let host = &after[..slash];
            if !(host.is_empty() || host.eq_ignore_ascii_case(b"localhost")) {
                return Err(format!(
                    "fmuResourceLocation '{text}' names the remote host '{}'; only local files are supported",
                    String::from_utf8_lossy(host)
                ));
            }
            &after[slash..]
        } else {
            rest
        }
    } else if uri[0] == b'/' {
        uri
    } else {
        let scheme_end = uri.iter().position(|&b| b == b':');
        return match scheme_end {
            Some(i) if i > 0 => Err(format!(
                "fmuResourceLocation '{text}': URI scheme '{}' is not supported (use file:)",
                String::from_utf8_lossy(&uri[..i])
            )),
            _ => Err(format!(
                "fmuResourceLocation '{text}' is neither a file: URI nor an absolute path"
            )),
        };
    };
    if path_part.first() != Some(&b'/') {
        return Err(format!(
            "fmuResourceLocation '{text}' does not contain an absolute path"
        ));
    }
    let decoded = crate::uri::percent_decode(path_part)
        .map_err(|e| format!("fmuResourceLocation '{text}': {e}"))?;
    use std::os::unix::ffi::OsStringExt;
    Ok(PathBuf::from(std::ffi::OsString::from_vec(decoded)))
}

/// Reads `dir/config.toml` (size-checked first; a symbolic link that leaves the folder is refused,
/// as for every other resource file).
pub fn read_config(dir: &Path) -> Result<String, String> {
    let path = dir.join(CONFIG_FILE);
    let real = path
        .canonicalize()
        .map_err(|e| format!("cannot read the configuration '{}': {e}", path.display()))?;
    let root = dir
        .canonicalize()
        .map_err(|e| format!("resources folder '{}': {e}", dir.display()))?;
    if !real.starts_with(&root) {
        return Err(format!(
            "'{}' resolves to '{}', outside the resources folder",
            path.display(),
            real.display()
        ));
    }
    let path = real;
    let meta = std::fs::metadata(&path)
        .map_err(|e| format!("cannot read the configuration '{}': {e}", path.display()))?;
    if !meta.is_file() {
        return Err(format!("'{}' is not a file", path.display()));
    }
    if meta.len() > MAX_CONFIG_BYTES {
        return Err(format!(
            "'{}' is {} bytes, more than the {MAX_CONFIG_BYTES} allowed",
            path.display(),
            meta.len()
        ));
    }
    let bytes =
        std::fs::read(&path).map_err(|e| format!("cannot read '{}': {e}", path.display()))?;
    String::from_utf8(bytes).map_err(|_| format!("'{}' is not UTF-8", path.display()))
}

/// A model built from a configuration, with its variable table and description.
pub struct Built {
    pub header: ConfigHeader,
    pub entry: ModelEntry,
    pub model: Box<dyn Model>,
    pub table: VariableTable,
    pub info: ModelInfo,
    /// resource files the model read, by resources-relative path
    pub files: BTreeMap<String, Vec<u8>>,
    pub guid: String,
}

impl Built {
    fn input(&self) -> DescriptionInput<'_> {
        DescriptionInput {
            header: &self.header,
            info: &self.info,
            table: &self.table,
        }
    }
    /// modelDescription.xml text.
    pub fn description(&self, date: Option<&str>) -> String {
        render(&self.input(), &self.guid, date)
    }
    /// documentation/index.html text.
    pub fn documentation(&self) -> String {
        documentation_html(&self.input(), &self.guid)
    }
}

/// Looks up the model kind of `config_text` in `registry`.
pub fn find_entry(header: &ConfigHeader, registry: &[ModelEntry]) -> Result<ModelEntry, String> {
    registry
        .iter()
        .find(|e| e.kind == header.model)
        .copied()
        .ok_or_else(|| {
            let kinds: Vec<&str> = registry.iter().map(|e| e.kind).collect();
            format!(
                "config.toml: model '{}' is not known to this binary (known: {})",
                header.model,
                kinds.join(", ")
            )
        })
}

fn build_with(
    config_text: &str,
    ctx: BuildContext<'_>,
    registry: &[ModelEntry],
) -> Result<Built, String> {
    let header = parse_header(config_text)?;
    let entry = find_entry(&header, registry)?;
    let mut vars = VariableBuilder::new();
    let model = entry
        .build(&ctx, &mut vars)
        .map_err(|e| format!("model {}: {e}", header.model))?;
    let table = vars
        .finish()
        .map_err(|e| format!("model {}: {e}", header.model))?;
    let info = model.info();
    let files = ctx.into_files();
    let mut built = Built {
        header,
        entry,
        model,
        table,
        info,
        files,
        guid: String::new(),
    };
    built.guid = guid(&built.input());
    Ok(built)
}

/// Builds the model a configuration names, reading resource files from `dir`.
pub fn build_from_dir(
    config_text: &str,
    dir: &Path,
    registry: &[ModelEntry],
) -> Result<Built, String> {
    let ctx = BuildContext::from_dir(config_text, dir)?;
    build_with(config_text, ctx, registry)
}

/// Builds again from the files an earlier build read (fmi2Reset; no disk access).
pub fn build_from_cache(
    config_text: &str,
    files: BTreeMap<String, Vec<u8>>,
    registry: &[ModelEntry],
) -> Result<Built, String> {
    let ctx = BuildContext::from_cache(config_text, files);
    build_with(config_text, ctx, registry)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(s: &str) -> Result<String, String> {
        resource_dir_from_uri(Some(s.as_bytes())).map(|p| p.to_string_lossy().into_owned())
    }

    #[test]
    fn uri_forms() {
        assert_eq!(
            dir("file:///tmp/a%20b/resources").unwrap(),
            "/tmp/a b/resources"
        );
        assert_eq!(
            dir("file:///tmp/x/resources/").unwrap(),
            "/tmp/x/resources/"
        );
        assert_eq!(dir("file:/tmp/x").unwrap(), "/tmp/x");
        assert_eq!(dir("FILE://localhost/tmp/x").unwrap(), "/tmp/x");
        assert_eq!(dir("/tmp/x").unwrap(), "/tmp/x");
        assert_eq!(dir("file:///tmp/%C3%A9").unwrap(), "/tmp/é");
        assert!(
            dir("file://server/share")
                .unwrap_err()
                .contains("remote host")
        );
        assert!(dir("http://x/y").unwrap_err().contains("scheme 'http'"));
        assert!(dir("file:relative/x").unwrap_err().contains("absolute"));
        assert!(dir("file:///tmp/%zz").unwrap_err().contains("malformed"));
        assert!(dir("file:///tmp/%2").unwrap_err().contains("truncated"));
        assert!(dir("file:///tmp/%00").unwrap_err().contains("NUL"));
        assert!(dir("").unwrap_err().contains("empty"));
        assert!(resource_dir_from_uri(None).unwrap_err().contains("NULL"));
    }
}
