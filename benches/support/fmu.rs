//! `fmi2DoStep` through the C ABI: the built cdylib (`target/<profile>/deps/libtandem.so`, the
//! file the packager ships) loaded with libloading by the FMI test harness, one instance of a
//! controller FMU with the packaged configuration, and per step SetReal of the inputs (from the
//! same replayed sequences as the step benchmarks), DoStep and GetReal of the torques. Logging is
//! off (as in a production run).

#![allow(dead_code)]

#[path = "../../tests/fmi2/common.rs"]
mod common;

use super::scenarios::{dual_iiwa, iiwa_multi_point, planar_multi_point};
use common::*;
use tandem::fmi2::ffi::FMI2_CO_SIMULATION;

/// The FMU cases: dual-iiwa14 impedance controller, planar multi-point, iiwa14 multi-point.
pub fn available() -> Vec<String> {
    ["multi_arm", "multi_point_planar3", "multi_point_iiwa14"]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

pub struct DoStepCase {
    fmu: Fmu<'static>,
    /// value references of the inputs set every step
    inputs: Vec<u32>,
    /// values of `inputs` per step of the replayed period
    values: Vec<Vec<f64>>,
    outputs: Vec<u32>,
    out: Vec<f64>,
    i: usize,
    /// OR of the statuses returned since the last wrap
    status: i32,
    t: f64,
    h: f64,
}

fn resources(name: &str, config: &str, urdf: &str) -> Resources {
    let mut text = std::fs::read_to_string(repo().join("configs").join(config)).unwrap();
    // the replayed inputs carry the desired object motion (as in benches/control.rs's step case)
    text = text.replace("use_builtin = true", "use_builtin = false");
    let bytes = std::fs::read(repo().join(urdf)).unwrap();
    Resources::custom(name, &text, &[(urdf, &bytes)])
}

/// Value references of `base[1]`, `base[2]`, ... in order.
fn vector(res: &Resources, base: &str) -> Vec<u32> {
    let pre = format!("{base}[");
    res.table
        .variables
        .iter()
        .filter(|v| v.name.starts_with(&pre))
        .map(|v| v.vr)
        .collect()
}

impl DoStepCase {
    pub fn new(name: &str) -> Self {
        let (res, inputs, values, outputs) = match name {
            "multi_arm" => {
                // the scenario's own configuration (its geometry, mode both, trajectory from the inputs)
                let s = dual_iiwa(tandem::control::multi_arm::Mode::Both);
                let text = format!(
                    "model = \"MultiArmImpedance\"\nidentifier = \"MultiArmImpedance\"\n{}",
                    toml::to_string(&s.config).expect("config serialises")
                );
                let urdf = std::fs::read(repo().join("models/iiwa14.urdf")).unwrap();
                let res = Resources::custom("bench-multiarm", &text, &[("iiwa14.urdf", &urdf)]);
                let mut vrs = Vec::new();
                let mut outs = Vec::new();
                for k in 1..=2 {
                    for b in ["q", "dq", "ft.force", "ft.torque"] {
                        vrs.extend(vector(&res, &format!("arm{k}.{b}")));
                    }
                    outs.extend(vector(&res, &format!("arm{k}.tau")));
                }
                for b in [
                    "position",
                    "quaternion",
                    "velocity",
                    "omega",
                    "acceleration",
                    "angular_acceleration",
                ] {
                    vrs.extend(vector(&res, &format!("desired.{b}")));
                }
                let values = s
                    .inputs
                    .iter()
                    .map(|inp| {
                        let mut v = Vec::new();
                        for a in &inp.arms {
                            v.extend(a.q.iter());
                            v.extend(a.dq.iter());
                            v.extend(a.wrench.iter());
                        }
                        let d = &inp.desired;
                        v.extend(d.pos.iter());
                        v.extend([d.quat.eta, d.quat.eps.x, d.quat.eps.y, d.quat.eps.z]);
                        for x in [d.lin_vel, d.ang_vel, d.lin_acc, d.ang_acc] {
                            v.extend(x.iter());
                        }
                        v
                    })
                    .collect();
                (res, vrs, values, outs)
            }
            "multi_point_planar3" | "multi_point_iiwa14" => {
                let (cfg, urdf, s) = if name.ends_with("planar3") {
                    (
                        "MultiPointImpedance.toml",
                        "models/planar3.urdf",
                        planar_multi_point(),
                    )
                } else {
                    (
                        "MultiPointImpedance_iiwa14.toml",
                        "models/iiwa14.urdf",
                        iiwa_multi_point(),
                    )
                };
                let res = resources(&format!("bench-{name}"), cfg, urdf);
                let mut vrs = vector(&res, "q");
                vrs.extend(vector(&res, "dq"));
                let values = s
                    .inputs
                    .iter()
                    .map(|inp| inp.q.iter().chain(inp.dq.iter()).copied().collect())
                    .collect();
                let outs = vector(&res, "tau");
                (res, vrs, values, outs)
            }
            _ => panic!("unknown FMU case {name}"),
        };
        assert!(!outputs.is_empty(), "{name}: no tau outputs");
        let (fmu, lines) = Fmu::try_new(
            api(),
            Some("bench"),
            FMI2_CO_SIMULATION,
            Some(&res.guid),
            Some(&res.uri),
            std::env::var_os("TANDEM_BENCH_FMU_LOG").is_some(),
        );
        let fmu = fmu.unwrap_or_else(|| panic!("{name}: instantiation failed: {lines:?}"));
        fmu.init(0.0);
        let out = vec![0.0; outputs.len()];
        let h = 1e-3;
        DoStepCase {
            fmu,
            inputs,
            values,
            outputs,
            out,
            i: 0,
            status: OK,
            t: 0.0,
            h,
        }
    }
}

impl super::Case for DoStepCase {
    #[inline]
    fn step(&mut self) {
        let api = self.fmu.api;
        let c = self.fmu.c;
        let v = &self.values[self.i];
        // SAFETY: valid instance, buffers of the stated lengths
        let st = unsafe {
            (api.set_real)(c, self.inputs.as_ptr(), self.inputs.len(), v.as_ptr())
                | (api.do_step)(c, self.t, self.h, 1)
                | (api.get_real)(
                    c,
                    self.outputs.as_ptr(),
                    self.outputs.len(),
                    self.out.as_mut_ptr(),
                )
        };
        self.status |= st;
        std::hint::black_box(&self.out);
        self.t += self.h;
        self.i += 1;
    }
    fn wrap(&mut self) {
        // checked outside the step (a failing FMU would time an early return)
        assert_eq!(
            self.status,
            OK,
            "an FMU call returned a non-OK status: {:?}",
            self.fmu.lines()
        );
        self.i = 0;
    }
    fn position(&self) -> usize {
        self.i
    }
    fn len(&self) -> usize {
        self.values.len()
    }
}
