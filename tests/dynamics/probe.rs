//! The `dynamics-probe` binary that the Python cross-checks call: states read exactly, and no
//! non-finite result printed as if it were one.

use std::io::Write;
use std::process::{Command, Stdio};

/// One prismatic joint along x with the frame on its child: the frame's x position is q itself.
const SLIDER: &str = r#"<robot name="slider"><link name="base"/>
    <joint name="j1" type="prismatic"><parent link="base"/><child link="l1"/><axis xyz="1 0 0"/>
      <limit lower="-1e300" upper="1e300" effort="0" velocity="0"/></joint>
    <link name="l1"><inertial><mass value="10"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link></robot>"#;

/// Runs the probe on `request` (with `urdf` written to a file); returns (exit code, stdout, stderr).
fn probe(name: &str, request: &str) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!("tandem-probe-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("slider.urdf");
    std::fs::write(&urdf, SLIDER).unwrap();
    let request = request.replace("URDF", urdf.to_str().unwrap());
    let mut child = Command::new(env!("CARGO_BIN_EXE_dynamics-probe"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(request.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// 17-digit inputs come back bit for bit (without round-trip parsing about a quarter of them
/// moved by an ulp).
#[test]
fn probe_reads_17_digit_states_exactly() {
    let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
    let values: Vec<String> = (0..300)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v =
                (1.0 + (x >> 11) as f64 / (1u64 << 53) as f64) * 10f64.powi((x % 40) as i32 - 20);
            format!("{:.16e}", if x & 1 == 0 { v } else { -v })
        })
        .collect();
    let states: Vec<String> = values
        .iter()
        .map(|v| format!(r#"{{"q": [{v}], "v": [0], "a": [0]}}"#))
        .collect();
    let request = format!(
        r#"{{"urdf": "URDF", "frame": "l1", "gravity": [0, 0, 0], "states": [{}]}}"#,
        states.join(",")
    );
    let (code, out, err) = probe("roundtrip", &request);
    assert_eq!(code, 0, "{err}");
    let results: serde_json::Value = serde_json::from_str(&out).unwrap();
    let moved: Vec<&String> = values
        .iter()
        .zip(results.as_array().unwrap())
        .filter(|(v, r)| {
            r["position"][0].as_f64().unwrap().to_bits() != v.parse::<f64>().unwrap().to_bits()
        })
        .map(|(v, _)| v)
        .collect();
    assert!(
        moved.is_empty(),
        "{} of {} inputs moved, e.g. {:?}",
        moved.len(),
        values.len(),
        &moved[..moved.len().min(3)]
    );
}

/// A result that overflows (10 kg under a gravity of 1e308 m/s2) is refused with exit status 2
/// and a message naming it, not printed as null.
#[test]
fn probe_refuses_to_print_non_finite_results() {
    let request = r#"{"urdf": "URDF", "frame": "l1", "gravity": [-1e308, 0, 0], "states": [{"q": [0], "v": [0], "a": [0]}]}"#;
    let (code, out, err) = probe("overflow", request);
    assert_eq!(code, 2, "stdout: {out}");
    assert!(out.is_empty(), "{out}");
    assert!(
        err.contains("state 0: the result") && err.contains("is not finite"),
        "{err}"
    );
}
