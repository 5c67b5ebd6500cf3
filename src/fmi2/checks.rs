//! Checks the instance applies to what it is about to accept or deliver: experiment settings,
//! Real outputs (never delivered non-finite, whatever call computed them), parameters within
//! their declared bounds, and the layer's fields of a restored FMU state. The checksum of a state
//! only detects accidents; these checks give a forged state no more reach than the calls that
//! could have built it.

use std::ops::Range;

use super::model::Experiment;
use super::variables::{Causality, Values, VarType, VariableTable};

/// Relative part of the tolerance on `currentCommunicationPoint`: 1e-6 of the step size.
pub const COMM_POINT_REL_TOL: f64 = 1e-6;
/// Absolute part, scaled by max(1, |t|): absorbs rounding of the importer's time.
pub const COMM_POINT_ABS_TOL: f64 = 1e-12;

/// The rules of fmi2SetupExperiment.
pub fn experiment(tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<(), String> {
    if !start.is_finite() {
        return Err(format!("startTime = {start} is not finite"));
    }
    if let Some(stop) = stop {
        if stop.is_nan() || stop < start {
            return Err(format!(
                "stopTime = {stop} s is before startTime = {start} s"
            ));
        }
    }
    if let Some(tol) = tolerance {
        if !(tol.is_finite() && tol > 0.0) {
            return Err(format!("tolerance = {tol} must be positive and finite"));
        }
    }
    Ok(())
}

/// The store ranges of the Real outputs and a copy of their values, to put back when a call
/// produced a non-finite one.
pub struct OutputGuard {
    /// store index ranges of the Real outputs, in store order
    ranges: Vec<Range<usize>>,
    backup: Vec<f64>,
}

impl OutputGuard {
    pub fn new(table: &VariableTable) -> OutputGuard {
        let mut indices: Vec<usize> = table
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| v.index as usize)
            .collect();
        indices.sort_unstable();
        let mut ranges: Vec<Range<usize>> = Vec::new();
        for ix in &indices {
            match ranges.last_mut() {
                Some(r) if r.end == *ix => r.end += 1,
                _ => ranges.push(*ix..*ix + 1),
            }
        }
        OutputGuard {
            ranges,
            backup: vec![0.0; indices.len()],
        }
    }

    /// Copies the current outputs (no allocation).
    pub fn save(&mut self, real: &[f64]) {
        let mut at = 0;
        for r in &self.ranges {
            self.backup[at..at + r.len()].copy_from_slice(&real[r.clone()]);
            at += r.len();
        }
    }

    /// Puts the saved outputs back.
    pub fn restore(&self, real: &mut [f64]) {
        let mut at = 0;
        for r in &self.ranges {
            real[r.clone()].copy_from_slice(&self.backup[at..at + r.len()]);
            at += r.len();
        }
    }

    /// `None` if every Real output is finite, else a message naming the first that is not.
    pub fn non_finite(&self, table: &VariableTable, real: &[f64]) -> Option<String> {
        // branch-free fold: this runs after every step
        let all = self.ranges.iter().all(|r| {
            real[r.clone()]
                .iter()
                .fold(true, |ok, y| ok & y.is_finite())
        });
        if all {
            return None;
        }
        let ix = self
            .ranges
            .iter()
            .flat_map(Clone::clone)
            .find(|&ix| !real[ix].is_finite())?;
        let name = table
            .variables
            .iter()
            .find(|v| v.ty == VarType::Real && v.index as usize == ix)
            .map_or("?", |v| v.name.as_str());
        Some(format!("the non-finite output '{name}' = {}", real[ix]))
    }
}

/// Every Real or Integer parameter of `values` passes the checks of fmi2SetReal/fmi2SetInteger:
/// not NaN, within the declared `min`/`max`.
pub fn parameters_within_bounds(table: &VariableTable, values: &Values) -> Result<(), String> {
    for v in table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let x = match v.ty {
            VarType::Real => values.real.get(v.index as usize).copied(),
            VarType::Integer => values.integer.get(v.index as usize).map(|&i| i as f64),
            _ => continue,
        };
        let Some(x) = x else {
            return Err(format!("parameter '{}' is missing", v.name));
        };
        if x.is_nan() {
            return Err(format!("parameter '{}' = NaN", v.name));
        }
        if let Some(lo) = v.min.filter(|&lo| x < lo) {
            return Err(format!(
                "parameter '{}' = {} is below its minimum {}",
                v.name,
                Num(x),
                Num(lo)
            ));
        }
        if let Some(hi) = v.max.filter(|&hi| x > hi) {
            return Err(format!(
                "parameter '{}' = {} is above its maximum {}",
                v.name,
                Num(x),
                Num(hi)
            ));
        }
    }
    Ok(())
}

/// The layer's time fields of a restored state, against the rules of the calls that set them:
/// SetupExperiment's, a time that starts at startTime and only grows, lastSuccessfulTime set
/// together with it, and no time beyond stopTime (up to DoStep's tolerance).
pub fn restored_times(time: f64, last_successful_time: f64, e: &Experiment) -> Result<(), String> {
    experiment(e.tolerance, e.start_time, e.stop_time)?;
    if !(time.is_finite() && time >= e.start_time) {
        return Err(format!(
            "time = {time} s is not a finite time at or after startTime = {} s",
            e.start_time
        ));
    }
    if last_successful_time.to_bits() != time.to_bits() {
        return Err(format!(
            "lastSuccessfulTime = {last_successful_time} s differs from the time {time} s"
        ));
    }
    if let Some(stop) = e.stop_time {
        // DoStep accepts t + h up to stop + 1e-6 h + 1e-12 max(1, |t|), with h ≲ stop − start
        let slack = 2.0 * COMM_POINT_REL_TOL * (stop - e.start_time)
            + 2.0 * COMM_POINT_ABS_TOL * stop.abs().max(1.0);
        if time > stop + slack {
            return Err(format!("time = {time} s is beyond stopTime = {stop} s"));
        }
    }
    Ok(())
}

/// A number for a message: plain where that is short (`0.000001`, `100`), else in exponent form
/// (`1e308`, not 309 digits).
pub struct Num(pub f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = self.0.abs();
        if a != 0.0 && a.is_finite() && !(1e-6..1e16).contains(&a) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}
