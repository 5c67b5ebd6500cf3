//! The generated description agrees with the table, its GUID is deterministic and changes with
//! the configuration, and a packaged FMU instantiates from its own extracted files.

use std::io::Read;

use tandem::fmi2::ffi::FMI2_CO_SIMULATION;
use tandem::fmi2::package::package;
use tandem::fmi2::resources::build_from_dir;
use tandem::fmi2::variables::Causality;
use tandem::fmus::REGISTRY;

use crate::common::*;

fn attr<'a>(tag: &'a str, key: &str) -> Option<&'a str> {
    let pat = format!(" {key}=\"");
    let i = tag.find(&pat)? + pat.len();
    Some(&tag[i..i + tag[i..].find('"')?])
}

#[test]
fn description_lists_the_table_in_value_reference_order() {
    let res = Resources::gravity_pd();
    let config = std::fs::read_to_string(res.dir.join("config.toml")).unwrap();
    let built = build_from_dir(&config, &res.dir, REGISTRY).unwrap();
    let xml = built.description(Some("2024-01-01T00:00:00Z"));
    let vars: Vec<String> = xml
        .split("<ScalarVariable")
        .skip(1)
        .map(String::from)
        .collect();
    assert_eq!(vars.len(), built.table.variables.len());
    for (i, (tag, v)) in vars.iter().zip(&built.table.variables).enumerate() {
        assert_eq!(attr(tag, "valueReference"), Some(i.to_string().as_str()));
        assert_eq!(attr(tag, "name"), Some(v.name.as_str()));
        assert_eq!(attr(tag, "causality"), Some(v.causality.name()));
        assert!(
            attr(tag, "description").is_some_and(|d| !d.is_empty()),
            "{}",
            v.name
        );
        if let Some(u) = v.unit {
            assert!(
                xml.contains(&format!("<Unit name=\"{u}\">")),
                "unit {u} declared"
            );
        }
    }
    // ModelStructure: one Outputs entry per output, indices = vr + 1
    let outputs: Vec<u32> = built
        .table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr + 1)
        .collect();
    let section = &xml[xml.find("<Outputs>").unwrap()..xml.find("</Outputs>").unwrap()];
    let listed: Vec<u32> = section
        .split("index=\"")
        .skip(1)
        .map(|s| s[..s.find('"').unwrap()].parse().unwrap())
        .collect();
    assert_eq!(listed, outputs);
    assert!(xml.contains("variableNamingConvention=\"structured\""));
    assert!(xml.contains("generationDateAndTime=\"2024-01-01T00:00:00Z\""));
    assert!(xml.contains("canHandleVariableCommunicationStepSize=\"true\""));
    assert!(xml.contains("canGetAndSetFMUstate=\"true\""));
    assert!(
        xml.contains("<DefaultExperiment startTime=\"0.0\" stopTime=\"2.0\" stepSize=\"0.001\"/>"),
        "{}",
        &xml[..2000]
    );
}

#[test]
fn guid_is_deterministic_and_tracks_the_configuration() {
    let a = Resources::gravity_pd();
    let b = Resources::gravity_pd();
    assert_eq!(a.guid, b.guid, "same configuration, same GUID");
    let config = std::fs::read_to_string(repo().join("configs/GravityPD.toml"))
        .unwrap()
        .replace("kp = [800.0,", "kp = [801.0,");
    let urdf = std::fs::read(repo().join("models/iiwa14.urdf")).unwrap();
    let c = Resources::custom("guid", &config, &[("models/iiwa14.urdf", &urdf)]);
    assert_ne!(a.guid, c.guid, "a changed start value changes the GUID");
    // the date is not part of the GUID
    let config = std::fs::read_to_string(a.dir.join("config.toml")).unwrap();
    let built = build_from_dir(&config, &a.dir, REGISTRY).unwrap();
    assert!(
        built
            .description(Some("2001-01-01T00:00:00Z"))
            .contains(&a.guid)
    );
    assert!(built.description(None).contains(&a.guid));
}

#[test]
fn a_packaged_fmu_instantiates_from_its_own_files() {
    let out = scratch("package");
    let p = package(
        &repo().join("configs/GravityPD.toml"),
        &repo(),
        &library_path(),
        &out,
        Some("2024-01-01T00:00:00Z"),
        REGISTRY,
    )
    .unwrap();
    assert_eq!(p.fmu, out.join("GravityPD.fmu"));
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&p.fmu).unwrap()).unwrap();
    let mut names: Vec<String> = zip.file_names().map(|n| n.unwrap().to_string()).collect();
    names.sort();
    assert_eq!(
        names,
        [
            "binaries/linux64/GravityPD.so",
            "documentation/index.html",
            "modelDescription.xml",
            "resources/config.toml",
            "resources/models/iiwa14.urdf"
        ]
    );
    let extract = out.join("extracted");
    for i in 0..zip.len() {
        let mut f = zip.by_index(i).unwrap();
        assert_eq!(f.compression(), zip::CompressionMethod::Deflated);
        let path = extract.join(f.name().unwrap().to_string());
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        std::fs::write(path, bytes).unwrap();
    }
    let md = std::fs::read_to_string(extract.join("modelDescription.xml")).unwrap();
    assert_eq!(md, p.description);
    assert!(md.contains(&format!("guid=\"{}\"", p.guid)));
    let doc = std::fs::read_to_string(extract.join("documentation/index.html")).unwrap();
    for needle in [
        "<h2>Inputs</h2>",
        "<h2>Outputs</h2>",
        "<h2>Parameters</h2>",
        "<h2>Equations</h2>",
        "N.m/rad",
        "q[1..7]",
        "measured angle",
    ] {
        assert!(doc.contains(needle), "documentation lacks {needle}");
    }
    // the shipped binary, loaded under its FMU name, instantiates with the shipped GUID
    let so = Api::load(&extract.join("binaries/linux64/GravityPD.so"));
    let uri = file_uri(&extract.join("resources"));
    let (f, lines) = Fmu::try_new(
        &so,
        Some("packaged"),
        FMI2_CO_SIMULATION,
        Some(&p.guid),
        Some(&uri),
        true,
    );
    let f = f.unwrap_or_else(|| panic!("{lines:?}"));
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e-3), OK);
}
