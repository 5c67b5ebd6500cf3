//! `save_state` / `load_state`: everything that carries over between steps, as bytes, so that a
//! restored controller continues bit-identically (every f64 is stored by its bit pattern).

use nalgebra::{DMatrix, DVector};

use super::config::MultiPointError;
use super::controller::{FaultCode, Impedance, MultiPointController, RankClass, RunState};

const MAGIC: &[u8; 8] = b"TNDMMPI4";

/// Input names a saved fault may refer to (kept as `&'static str` in the running state).
const FAULT_INPUTS: [&str; 15] = [
    "",
    "time",
    "q",
    "dq",
    "ddq",
    "ee_wrench",
    "virtual_forces",
    "x_d",
    "dx_d",
    "ddx_d",
    "xv_d",
    "dxv_d",
    "ddxv_d",
    "mass matrix",
    "joint_torque",
];
const FAULT_STAGES: [&str; 1] = ["torque"];

struct Writer<'a>(&'a mut Vec<u8>);

impl Writer<'_> {
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn vec(&mut self, v: &DVector<f64>) {
        v.iter().for_each(|&x| self.f64(x));
    }
    fn mat(&mut self, m: &DMatrix<f64>) {
        m.iter().for_each(|&x| self.f64(x));
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Reader<'_> {
    fn u64(&mut self) -> Result<u64, MultiPointError> {
        let end = self.pos + 8;
        let b = self
            .bytes
            .get(self.pos..end)
            .ok_or_else(|| MultiPointError::State(format!("truncated at byte {}", self.pos)))?;
        self.pos = end;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }
    fn f64(&mut self) -> Result<f64, MultiPointError> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn vec(&mut self, v: &mut DVector<f64>) -> Result<(), MultiPointError> {
        for x in v.iter_mut() {
            *x = self.f64()?;
        }
        Ok(())
    }
    fn mat(&mut self, m: &mut DMatrix<f64>) -> Result<(), MultiPointError> {
        for x in m.iter_mut() {
            *x = self.f64()?;
        }
        Ok(())
    }
}

fn rank_from(v: u64) -> Result<RankClass, MultiPointError> {
    Ok(match v {
        0 => RankClass::NoSubTask,
        1 => RankClass::Redundant,
        2 => RankClass::NonSingular,
        3 => RankClass::OverConstrained,
        4 => RankClass::Singular,
        _ => return Err(MultiPointError::State(format!("rank class {v} unknown"))),
    })
}

fn fault_from(v: u64) -> Result<FaultCode, MultiPointError> {
    Ok(match v {
        0 => FaultCode::None,
        1 => FaultCode::NonFiniteInput,
        2 => FaultCode::JointPositionOutOfRange,
        3 => FaultCode::JointVelocityOutOfRange,
        4 => FaultCode::NumericalFailure,
        5 => FaultCode::InputSize,
        6 => FaultCode::InputBeyondBound,
        _ => return Err(MultiPointError::State(format!("fault code {v} unknown"))),
    })
}

fn name_index(name: &str) -> u64 {
    FAULT_INPUTS
        .iter()
        .chain(FAULT_STAGES.iter())
        .position(|n| *n == name)
        .unwrap_or(0) as u64
}

fn name_from(i: u64) -> Result<&'static str, MultiPointError> {
    FAULT_INPUTS
        .iter()
        .chain(FAULT_STAGES.iter())
        .nth(i as usize)
        .copied()
        .ok_or_else(|| MultiPointError::State(format!("fault input {i} unknown")))
}

impl MultiPointController {
    /// Appends the running state and the tunable impedances to `out` (cleared first).
    pub fn save_state(&self, out: &mut Vec<u8>) {
        out.clear();
        out.extend_from_slice(MAGIC);
        let mut w = Writer(out);
        let st = &self.st;
        w.u64(self.nv() as u64);
        w.u64(self.task_dimension() as u64);
        w.u64(self.virtual_rows() as u64);
        w.u64(self.virtual_points().len() as u64);
        w.u64(
            st.initialized as u64
                | (st.phi_valid as u64) << 1
                | (st.filter_valid as u64) << 2
                | (st.have_last as u64) << 3
                | (st.near_singular as u64) << 4
                | (st.actuation.observer.primed as u64) << 5
                | (st.actuation.subtask.on as u64) << 6
                | (st.actuation.unmet.on as u64) << 7
                | (st.actuation.rank_loss.on as u64) << 8
                | (st.actuation.joint_torque.observer.primed as u64) << 9
                | (st.actuation.joint_torque.seeded as u64) << 10,
        );
        w.u64(st.steps);
        w.vec(&st.ee_hold);
        w.vec(&st.xv_hold);
        w.f64(st.phi_prev);
        w.vec(&st.dq_prev);
        w.vec(&st.acc_filt);
        w.vec(&st.last_tau);
        w.vec(&st.last_q);
        w.u64(st.fault as i32 as u64);
        w.u64(name_index(st.fault_input));
        w.u64(st.fault_index as u64);
        w.u64(st.fault_periods as u64);
        w.u64(st.rank_class as i32 as u64);
        w.u64(st.jc_rotation_rows as u64);
        w.mat(&st.jc_rotation);
        let a = &st.actuation;
        w.vec(&a.observer.estimate);
        w.vec(&a.observer.position_prev);
        w.vec(&a.observer.velocity_prev);
        w.vec(&a.observer.balance_prev);
        for l in [&a.subtask, &a.unmet, &a.rank_loss] {
            w.u64(l.clear as u64);
        }
        let j = &a.joint_torque;
        for v in [
            &j.observer.estimate,
            &j.observer.position_prev,
            &j.observer.velocity_prev,
            &j.observer.balance_prev,
            &j.tare,
            &j.external,
            &j.residual,
            &j.expected,
        ] {
            w.vec(v);
        }
        w.u64(j.periods);
        for imp in std::iter::once(&self.ee_imp).chain(self.vp_imp.iter()) {
            w.mat(&imp.inertia);
            w.mat(&imp.damping);
            w.mat(&imp.stiffness);
        }
    }

    /// Restores a state written by `save_state` of a controller with the same configuration.
    /// Checks the header, sizes and the impedances; on any error nothing changes.
    pub fn load_state(&mut self, bytes: &[u8]) -> Result<(), MultiPointError> {
        if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
            return Err(MultiPointError::State(
                "not a multi-point controller state (bad header)".into(),
            ));
        }
        let mut r = Reader {
            bytes,
            pos: MAGIC.len(),
        };
        let dims = [
            self.nv(),
            self.task_dimension(),
            self.virtual_rows(),
            self.virtual_points().len(),
        ];
        for (what, &want) in ["joints", "task dimension", "virtual rows", "virtual points"]
            .iter()
            .zip(&dims)
        {
            let got = r.u64()?;
            if got != want as u64 {
                return Err(MultiPointError::State(format!(
                    "{what}: state has {got}, controller {want}"
                )));
            }
        }
        let mut st: RunState = self.st.clone();
        let flags = r.u64()?;
        if flags >> 11 != 0 {
            return Err(MultiPointError::State(format!("flags {flags:#x} unknown")));
        }
        st.initialized = flags & 1 != 0;
        st.phi_valid = flags & 2 != 0;
        st.filter_valid = flags & 4 != 0;
        st.have_last = flags & 8 != 0;
        st.near_singular = flags & 16 != 0;
        st.actuation.observer.primed = flags & 32 != 0;
        st.actuation.subtask.on = flags & 64 != 0;
        st.actuation.unmet.on = flags & 128 != 0;
        st.actuation.rank_loss.on = flags & 256 != 0;
        st.actuation.joint_torque.observer.primed = flags & 512 != 0;
        st.actuation.joint_torque.seeded = flags & 1024 != 0;
        st.steps = r.u64()?;
        r.vec(&mut st.ee_hold)?;
        r.vec(&mut st.xv_hold)?;
        st.phi_prev = r.f64()?;
        r.vec(&mut st.dq_prev)?;
        r.vec(&mut st.acc_filt)?;
        r.vec(&mut st.last_tau)?;
        r.vec(&mut st.last_q)?;
        st.fault = fault_from(r.u64()?)?;
        st.fault_input = name_from(r.u64()?)?;
        st.fault_index = r.u64()? as usize;
        st.fault_periods = u32::try_from(r.u64()?)
            .map_err(|_| MultiPointError::State("fault period count too large".into()))?;
        st.rank_class = rank_from(r.u64()?)?;
        st.jc_rotation_rows = r.u64()? as usize;
        r.mat(&mut st.jc_rotation)?;
        let a = &mut st.actuation;
        r.vec(&mut a.observer.estimate)?;
        r.vec(&mut a.observer.position_prev)?;
        r.vec(&mut a.observer.velocity_prev)?;
        r.vec(&mut a.observer.balance_prev)?;
        for l in [&mut a.subtask, &mut a.unmet, &mut a.rank_loss] {
            l.clear = u32::try_from(r.u64()?)
                .map_err(|_| MultiPointError::State("latch count too large".into()))?;
        }
        let j = &mut a.joint_torque;
        for v in [
            &mut j.observer.estimate,
            &mut j.observer.position_prev,
            &mut j.observer.velocity_prev,
            &mut j.observer.balance_prev,
            &mut j.tare,
            &mut j.external,
            &mut j.residual,
            &mut j.expected,
        ] {
            r.vec(v)?;
        }
        j.periods = r.u64()?;
        let mut ee = self.ee_imp.clone();
        r.mat(&mut ee.inertia)?;
        r.mat(&mut ee.damping)?;
        r.mat(&mut ee.stiffness)?;
        let mut vps: Vec<Impedance> = self.vp_imp.clone();
        for imp in vps.iter_mut() {
            r.mat(&mut imp.inertia)?;
            r.mat(&mut imp.damping)?;
            r.mat(&mut imp.stiffness)?;
        }
        if r.pos != bytes.len() {
            return Err(MultiPointError::State(format!(
                "{} trailing bytes",
                bytes.len() - r.pos
            )));
        }
        let a = &st.actuation.observer;
        let finite = [
            &st.ee_hold,
            &st.xv_hold,
            &st.dq_prev,
            &st.acc_filt,
            &st.last_tau,
            &st.last_q,
        ]
        .into_iter()
        .chain([
            &a.estimate,
            &a.position_prev,
            &a.velocity_prev,
            &a.balance_prev,
        ])
        .chain({
            let j = &st.actuation.joint_torque;
            [
                &j.observer.estimate,
                &j.observer.position_prev,
                &j.observer.velocity_prev,
                &j.observer.balance_prev,
            ]
        })
        .chain({
            let j = &st.actuation.joint_torque;
            [&j.tare, &j.external, &j.residual, &j.expected]
        })
        .all(|v| v.iter().all(|x| x.is_finite()))
            && st.phi_prev.is_finite()
            && st.jc_rotation.iter().all(|x| x.is_finite());
        if !finite {
            return Err(MultiPointError::State(
                "non-finite value in the saved state".into(),
            ));
        }
        // impedances go through the runtime setters' validation; roll back on failure
        let (old_ee, old_vp) = (self.ee_imp.clone(), self.vp_imp.clone());
        let applied = self.set_end_effector_impedance(&ee).and_then(|_| {
            for (i, imp) in vps.iter().enumerate() {
                self.set_virtual_impedance(i, imp)?;
            }
            Ok(())
        });
        if let Err(e) = applied {
            self.set_end_effector_impedance(&old_ee)
                .expect("previous impedance was valid");
            for (i, imp) in old_vp.iter().enumerate() {
                self.set_virtual_impedance(i, imp)
                    .expect("previous impedance was valid");
            }
            return Err(e);
        }
        self.st = st;
        Ok(())
    }
}
