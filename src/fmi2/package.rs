//! Writing `<ModelIdentifier>.fmu`: modelDescription.xml, `binaries/linux64/<id>.so`,
//! resources/ (config.toml and every file the model read while it was built) and
//! documentation/index.html, zipped with deflate.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::CompressionMethod;
use zip::write::{SimpleFileOptions, ZipWriter};

use super::model::ModelEntry;
use super::resources::{Built, build_from_dir};

/// The result of packaging one configuration.
pub struct Packaged {
    pub identifier: String,
    pub fmu: PathBuf,
    pub guid: String,
    pub description: String,
}

/// Builds the model of `config_path`, resolving its resource files against `resources_root`,
/// and writes `<out_dir>/<identifier>.fmu` with `library` as the binary.
pub fn package(
    config_path: &Path,
    resources_root: &Path,
    library: &Path,
    out_dir: &Path,
    date: Option<&str>,
    registry: &[ModelEntry],
) -> Result<Packaged, String> {
    let config_text = std::fs::read_to_string(config_path)
        .map_err(|e| format!("{}: {e}", config_path.display()))?;
    let built: Built = build_from_dir(&config_text, resources_root, registry)
        .map_err(|e| format!("{}: {e}", config_path.display()))?;
    let id = built.header.identifier.clone();
    let description = built.description(date);
    let so = std::fs::read(library)
        .map_err(|e| format!("cannot read the library {}: {e}", library.display()))?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let fmu = out_dir.join(format!("{id}.fmu"));
    let tmp = out_dir.join(format!(".{id}.fmu.tmp"));
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let mut add = |name: &str, bytes: &[u8], mode: u32| -> Result<(), String> {
        zip.start_file(name, opts.unix_permissions(mode))
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(bytes).map_err(|e| format!("{name}: {e}"))
    };
    add("modelDescription.xml", description.as_bytes(), 0o644)?;
    add(&format!("binaries/linux64/{id}.so"), &so, 0o755)?;
    add("resources/config.toml", config_text.as_bytes(), 0o644)?;
    for (rel, bytes) in &built.files {
        if rel == "config.toml" {
            return Err(format!(
                "{}: a model resource may not be called config.toml",
                config_path.display()
            ));
        }
        add(&format!("resources/{rel}"), bytes, 0o644)?;
    }
    add(
        "documentation/index.html",
        built.documentation().as_bytes(),
        0o644,
    )?;
    zip.finish()
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(Packaged {
        identifier: id,
        fmu,
        guid: built.guid.clone(),
        description,
    })
}
