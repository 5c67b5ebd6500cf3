//! fmuResourceLocation forms and bad resources: clear messages and a NULL instance.

use tandem::fmi2::ffi::*;

use crate::common::*;

fn try_uri(res: &Resources, uri: Option<&str>) -> (bool, Vec<LogLine>) {
    let (f, lines) = Fmu::try_new(
        api(),
        Some("r"),
        FMI2_CO_SIMULATION,
        Some(&res.guid),
        uri,
        false,
    );
    (f.is_some(), lines)
}

fn error_text(lines: &[LogLine]) -> String {
    lines
        .iter()
        .filter(|l| l.status == ERROR)
        .map(|l| l.text.clone())
        .collect::<Vec<_>>()
        .join(" | ")
}

#[test]
fn resource_uri_forms() {
    // a folder with a space and a non-ASCII character, so percent-encoding matters
    let base = scratch("uri forms é");
    let res0 = Resources::probe(1);
    let dir = base.join("my resources");
    std::fs::create_dir_all(&dir).unwrap();
    for e in std::fs::read_dir(&res0.dir).unwrap() {
        let e = e.unwrap();
        let to = dir.join(e.file_name());
        if e.path().is_dir() {
            std::fs::create_dir_all(&to).unwrap();
            for f in std::fs::read_dir(e.path()).unwrap() {
                let f = f.unwrap();
                std::fs::copy(f.path(), to.join(f.file_name())).unwrap();
            }
        } else {
            std::fs::copy(e.path(), to).unwrap();
        }
    }
    let plain = dir.to_str().unwrap().to_string();
    let encoded = file_uri(&dir);
    assert!(
        encoded.contains("%20") && encoded.contains("%C3%A9"),
        "{encoded}"
    );
    let forms = [
        encoded.clone(),
        format!("{encoded}/"),
        encoded.replacen("file://", "file:", 1),
        encoded.replacen("file://", "file://localhost", 1),
        format!("file://{plain}"), // unencoded characters are taken literally
        plain.clone(),
    ];
    for uri in &forms {
        let (ok, lines) = try_uri(&res0, Some(uri));
        assert!(ok, "{uri} rejected: {}", error_text(&lines));
    }
    let bad: [(Option<&str>, &str); 6] = [
        (None, "fmuResourceLocation is NULL"),
        (Some(""), "fmuResourceLocation is empty"),
        (
            Some("http://example.com/resources"),
            "scheme 'http' is not supported",
        ),
        (
            Some("file://otherhost/tmp/resources"),
            "remote host 'otherhost'",
        ),
        (Some("file:///tmp/%ZZ"), "malformed percent-escape"),
        (
            Some("relative/path"),
            "neither a file: URI nor an absolute path",
        ),
    ];
    for (uri, msg) in bad {
        let (ok, lines) = try_uri(&res0, uri);
        assert!(!ok, "{uri:?} accepted");
        assert!(
            error_text(&lines).contains(msg),
            "{uri:?}: {}",
            error_text(&lines)
        );
        assert!(error_text(&lines).starts_with("fmi2Instantiate: "));
    }
    let missing = format!("{encoded}/nowhere");
    let (ok, lines) = try_uri(&res0, Some(&missing));
    assert!(!ok);
    assert!(
        error_text(&lines).contains("nowhere/config.toml"),
        "{}",
        error_text(&lines)
    );
}

fn instantiate_config(config: &str, files: &[(&str, &[u8])]) -> (bool, String) {
    let dir = scratch("badres").join("resources");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("config.toml"), config).unwrap();
    for (rel, b) in files {
        let p = dir.join(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, b).unwrap();
    }
    let (f, lines) = Fmu::try_new(
        api(),
        Some("r"),
        FMI2_CO_SIMULATION,
        Some("{guid}"),
        Some(&file_uri(&dir)),
        false,
    );
    (f.is_some(), error_text(&lines))
}

#[test]
fn bad_configurations_are_named() {
    let urdf = std::fs::read(repo().join("models/iiwa14.urdf")).unwrap();
    let gravity = std::fs::read_to_string(repo().join("configs/GravityPD.toml")).unwrap();
    type Case<'a> = (String, Vec<(&'a str, &'a [u8])>, &'a str);
    let cases: Vec<Case> = vec![
        ("model = ".into(), vec![], "not valid TOML"),
        ("n = 3".into(), vec![], "no top-level key 'model'"),
        (
            "model = \"Nope\"".into(),
            vec![],
            "model 'Nope' is not known to this binary (known: GravityPD",
        ),
        (
            "model = \"Fmi2Probe\"\nn = 2\nextra = 1\n".into(),
            vec![],
            "unknown field `extra`",
        ),
        (
            "model = \"Fmi2Probe\"\nn = 2\nnote_file = \"../secret.txt\"\n".into(),
            vec![],
            "leaves the resources folder",
        ),
        (
            "model = \"Fmi2Probe\"\nn = 2\nnote_file = \"/etc/hostname\"\n".into(),
            vec![],
            "must be relative",
        ),
        (
            "model = \"Fmi2Probe\"\nn = 2\nnote_file = \"missing.txt\"\n".into(),
            vec![],
            "missing.txt",
        ),
        (
            gravity.replace("models/iiwa14.urdf", "models/none.urdf"),
            vec![],
            "models/none.urdf",
        ),
        (
            gravity.clone(),
            vec![(
                "models/iiwa14.urdf",
                b"<robot name=\"x\"><link name=\"a\"/>",
            )],
            "models/iiwa14.urdf",
        ),
        (
            gravity.replace("kp = [800.0, 800.0,", "kp = [800.0,"),
            vec![("models/iiwa14.urdf", &urdf)],
            "'control.kp' has 6 entries but the robot has 7 joints",
        ),
        (
            gravity.clone(),
            vec![("models/iiwa14.urdf", &urdf)],
            "does not match",
        ),
    ];
    for (config, files, msg) in cases {
        let (ok, text) = instantiate_config(&config, &files);
        assert!(!ok, "accepted: {config}");
        assert!(text.contains(msg), "expected '{msg}' in: {text}");
        assert!(
            text.contains("config.toml") || msg == "does not match",
            "the file is named: {text}"
        );
    }
}

#[test]
fn guid_type_and_name_are_checked() {
    let res = Resources::probe(1);
    let (f, lines) = Fmu::try_new(
        api(),
        Some("r"),
        FMI2_MODEL_EXCHANGE,
        Some(&res.guid),
        Some(&res.uri),
        false,
    );
    assert!(f.is_none());
    assert!(error_text(&lines).contains("co-simulation only"));
    let (f, lines) = Fmu::try_new(
        api(),
        Some("r"),
        FMI2_CO_SIMULATION,
        Some("{00000000-0000-0000-0000-000000000000}"),
        Some(&res.uri),
        false,
    );
    assert!(f.is_none());
    assert!(
        error_text(&lines).contains("does not match"),
        "{}",
        error_text(&lines)
    );
    let (f, lines) = Fmu::try_new(
        api(),
        Some("r"),
        FMI2_CO_SIMULATION,
        None,
        Some(&res.uri),
        false,
    );
    assert!(f.is_none() && error_text(&lines).contains("fmuGUID is NULL"));
    let (f, lines) = Fmu::try_new(
        api(),
        None,
        FMI2_CO_SIMULATION,
        Some(&res.guid),
        Some(&res.uri),
        false,
    );
    assert!(f.is_none() && error_text(&lines).contains("instanceName is NULL"));
    let (f, _) = Fmu::try_new(
        api(),
        Some("r"),
        FMI2_CO_SIMULATION,
        Some(&res.guid),
        Some(&res.uri),
        false,
    );
    assert!(f.is_some());
}
