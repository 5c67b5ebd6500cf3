//! The units a variable may carry, with their SI base-unit exponents for `<UnitDefinitions>`.
//! A variable naming a unit not listed here is rejected when the variable table is built, so the
//! description never refers to an undeclared unit. Extend the list when a model needs a new unit.

/// One unit: its FMI name, exponents of (kg, m, s, A, K, mol, cd, rad), and an optional display
/// unit (name, factor) with `display = factor * value`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    /// exponents of kg, m, s, A, K, mol, cd, rad
    pub base: [i8; 8],
    pub display: Option<(&'static str, f64)>,
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

const fn u(name: &'static str, kg: i8, m: i8, s: i8, rad: i8) -> UnitDef {
    UnitDef {
        name,
        base: [kg, m, s, 0, 0, 0, 0, rad],
        display: None,
    }
}

const fn d(
    name: &'static str,
    kg: i8,
    m: i8,
    s: i8,
    rad: i8,
    display: &'static str,
    factor: f64,
) -> UnitDef {
    UnitDef {
        name,
        base: [kg, m, s, 0, 0, 0, 0, rad],
        display: Some((display, factor)),
    }
}

/// Every unit known to the layer.
pub const UNITS: &[UnitDef] = &[
    u("1", 0, 0, 0, 0),
    u("s", 0, 0, 1, 0),
    u("1/s", 0, 0, -1, 0),
    u("Hz", 0, 0, -1, 0),
    u("m", 0, 1, 0, 0),
    u("m/s", 0, 1, -1, 0),
    u("m/s2", 0, 1, -2, 0),
    d("rad", 0, 0, 0, 1, "deg", DEG),
    d("rad/s", 0, 0, -1, 1, "deg/s", DEG),
    d("rad/s2", 0, 0, -2, 1, "deg/s2", DEG),
    u("kg", 1, 0, 0, 0),
    u("kg.m2", 1, 2, 0, 0),
    u("N", 1, 1, -2, 0),
    u("N/s", 1, 1, -3, 0),
    u("N.m", 1, 2, -2, 0),
    u("N.m/s", 1, 2, -3, 0),
    u("N/m", 1, 0, -2, 0),
    u("N.s/m", 1, 0, -1, 0),
    u("N.s2/m", 1, 0, 0, 0),
    u("N.m/rad", 1, 2, -2, -1),
    u("N.m.s/rad", 1, 2, -1, -1),
    u("N.m.s2/rad", 1, 2, 0, -1),
    u("1/s2", 0, 0, -2, 0),
];

/// The largest magnitude a parameter in `unit` may have when its declaration gives no bound of its
/// own: beyond it the value has no physical meaning for a robot cell, and products of such values
/// with bounded states can no longer overflow. The variable table declares ±this as min/max
/// (fmi2SetReal refuses values outside), so every parameter has a range.
pub fn parameter_bound(unit: Option<&str>) -> f64 {
    match unit {
        // lengths ≤ 1 km, angles ≤ 1000 rad (about 160 turns), gravity-like accelerations ≤ 100 m/s²
        Some("m") | Some("rad") | Some("m/s") | Some("rad/s") => 1e3,
        Some("m/s2") => 100.0,
        Some("rad/s2") => 1e6,
        // durations ≤ 11.6 days, rates and frequencies ≤ 100 kHz
        Some("s") => 1e6,
        Some("1/s") | Some("Hz") => 1e5,
        Some("1/s2") => 1e10,
        // masses ≤ 100 t, forces and torques ≤ 1 MN (m), their rates ≤ 1e9 per second
        Some("kg") | Some("kg.m2") | Some("N.s2/m") | Some("N.m.s2/rad") => 1e5,
        Some("N") | Some("N.m") | Some("N.m.s/rad") => 1e6,
        Some("N/s") | Some("N.m/s") | Some("N/m") => 1e9,
        Some("N.s/m") | Some("N.m/rad") => 1e8,
        // ratios, factors and counts (Integer parameters: ≤ 10^6 periods)
        Some("1") => 1e6,
        _ => 1e9,
    }
}

/// The definition of `name`, if known.
pub fn find(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique() {
        for (i, a) in UNITS.iter().enumerate() {
            assert!(
                UNITS[i + 1..].iter().all(|b| b.name != a.name),
                "duplicate unit {}",
                a.name
            );
        }
        assert_eq!(find("N.m").unwrap().base, [1, 2, -2, 0, 0, 0, 0, 0]);
        assert!(find("furlong").is_none());
    }
}
