//! Wrist force/torque sensing: bias (tare) removal, first-order low-pass filter, frozen-sensor
//! detection, and the move of the wrench to the end-effector point in the arm's base frame.
//!
//! **Sign convention.** The sensor reports, in its own frame (a frame of the arm model, default
//! the flange), the wrench [f; μ] that the flange applies to the object, μ about the sensor
//! origin. This is what a MuJoCo `force`/`torque` sensor pair on a sensor body between flange and
//! object reports in the sensor site frame, and it is the paper's h_k of eq. (1):
//! M q̈ + C q̇ + g = τ − Jᵀ h. A sensor with the opposite convention is handled by `negate`.
//!
//! **Filter.** ẏ = ω_c (u − y) with ω_c = 2π f_c, discretised exactly for a held sample:
//! y⁺ = y + (1 − e^{−ω_c dt}) (u − y). A cutoff ≤ 0 or infinite disables the filter. The filter
//! runs on the bias-corrected wrench in the sensor frame (where the noise is). Its state before the
//! first sample is `seed` if the owner gives one (the multi-arm controller seeds it with the
//! wrench its model expects while the object is held at rest, see `MultiArmController`), and the
//! first sample otherwise.

use crate::dynamics::spatial::{Pose, Vec3, Vec6, join6, split6};

/// Parameters of one wrist sensor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FtSensorParams {
    /// bias [f; μ] subtracted from the raw reading, sensor frame, N and N.m (6)
    pub bias: Vec6,
    /// low-pass cutoff f_c, Hz (≤ 0 or ∞: no filter)
    pub cutoff_hz: f64,
    /// the sensor reports the wrench the object applies to the flange (flip the sign)
    pub negate: bool,
}

impl Default for FtSensorParams {
    fn default() -> Self {
        Self {
            bias: Vec6::zeros(),
            cutoff_hz: 0.0,
            negate: false,
        }
    }
}

/// Filter state and frozen-reading counter of one sensor.
#[derive(Clone, Debug, PartialEq)]
pub struct FtSensor {
    pub params: FtSensorParams,
    /// filter gain 1 − e^{−ω_c dt} (1 = no filter)
    gain: f64,
    /// filtered bias-corrected wrench, sensor frame (6)
    pub filtered: Vec6,
    /// the filter has been initialised with a first sample
    pub initialised: bool,
    /// bit patterns of the last raw reading (6)
    pub last_raw_bits: [u64; 6],
    /// consecutive periods with a bit-identical raw reading while the joint state changed
    pub identical_count: u64,
    /// fingerprint of the joint state at the last reading
    pub last_state: u64,
}

impl FtSensor {
    pub fn new(params: FtSensorParams, dt: f64) -> Self {
        Self {
            params,
            gain: filter_gain(params.cutoff_hz, dt),
            filtered: Vec6::zeros(),
            initialised: false,
            last_raw_bits: [u64::MAX; 6],
            identical_count: 0,
            last_state: 0,
        }
    }

    pub fn set_params(&mut self, params: FtSensorParams, dt: f64) {
        self.params = params;
        self.gain = filter_gain(params.cutoff_hz, dt);
    }

    /// Filter gain 1 − e^{−ω_c dt} in use.
    pub fn gain(&self) -> f64 {
        self.gain
    }

    /// Counts the periods in which the arm moved and the raw reading stayed bit-identical (for
    /// the frozen flag); call once per period with a fingerprint of the arm's joint state
    /// ([`state_fingerprint`]). A period in which the joint state is bit-identical too neither
    /// counts nor resets: a master that holds every input (a plant that is paused, a stock
    /// importer stepping with the start values) says nothing about the sensor, while a sensor
    /// that reads the same bits while the arm moves has stopped updating.
    pub fn observe_raw(&mut self, raw: &Vec6, state: u64) {
        let mut same = true;
        for (b, x) in self.last_raw_bits.iter_mut().zip(raw.iter()) {
            let bits = x.to_bits();
            same &= *b == bits;
            *b = bits;
        }
        let moved = state != self.last_state;
        self.last_state = state;
        if !same {
            self.identical_count = 0;
        } else if moved {
            self.identical_count += 1;
        }
    }

    /// The raw reading has been bit-identical for at least `periods` periods (0 = never).
    pub fn is_frozen(&self, periods: u32) -> bool {
        periods > 0 && self.identical_count >= periods as u64
    }

    /// Sets the filter state before the first sample to `w` (bias-corrected, sign-corrected,
    /// sensor frame); the first sample then enters with the filter gain like every later one.
    pub fn seed(&mut self, w: &Vec6) {
        self.filtered = *w;
        self.initialised = true;
    }

    /// s (u − b): the reading with the bias removed and the sign applied, unfiltered.
    pub fn corrected(&self, raw: &Vec6) -> Vec6 {
        let u = raw - self.params.bias;
        if self.params.negate { -u } else { u }
    }

    /// y ← y + g (s (u − b) − y): bias removal, sign, exact first-order low-pass; returns y.
    pub fn filter(&mut self, raw: &Vec6) -> Vec6 {
        let u = self.corrected(raw);
        if !self.initialised {
            self.filtered = u;
            self.initialised = true;
        } else {
            self.filtered += (u - self.filtered) * self.gain;
        }
        self.filtered
    }
}

/// A fingerprint of the bit patterns of joint positions and velocities (equal states give equal
/// fingerprints; a change of any bit changes it except with probability ~2⁻⁶⁴).
#[inline]
pub fn state_fingerprint(q: &[f64], dq: &[f64]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for x in q.iter().chain(dq) {
        h = (h ^ x.to_bits())
            .wrapping_mul(0x0000_0100_0000_01b3)
            .rotate_left(29);
    }
    h
}

/// 1 − e^{−2π f_c dt}, or 1 (pass-through) for f_c ≤ 0, f_c = ∞ or dt ≤ 0.
pub fn filter_gain(cutoff_hz: f64, dt: f64) -> f64 {
    if cutoff_hz > 0.0 && cutoff_hz.is_finite() && dt > 0.0 {
        -(-2.0 * std::f64::consts::PI * cutoff_hz * dt).exp_m1()
    } else {
        1.0
    }
}

/// Inverse of [`wrench_at_end_effector`]: ˢf = R_sᵀ f, ˢμ = R_sᵀ (μ − (p_s − p_ee) × f).
#[inline]
pub fn wrench_at_sensor(sensor: &Pose, ee_pos: &Vec3, w_ee: &Vec6) -> Vec6 {
    let (f, m) = split6(w_ee);
    let rt = sensor.rot.transpose();
    join6(&(rt * f), &(rt * (m - (sensor.pos - ee_pos).cross(&f))))
}

/// Sensor-frame wrench → wrench at the end-effector point in the arm's base frame:
/// f = R_s ˢf, μ = R_s ˢμ + (p_s − p_ee) × f, with `sensor` the sensor frame's base-frame pose.
#[inline]
pub fn wrench_at_end_effector(sensor: &Pose, ee_pos: &Vec3, w_sensor: &Vec6) -> Vec6 {
    let (fs, ms) = split6(w_sensor);
    let f = sensor.rot * fs;
    let m = sensor.rot * ms + (sensor.pos - ee_pos).cross(&f);
    join6(&f, &m)
}
