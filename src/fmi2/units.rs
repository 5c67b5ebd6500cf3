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
