//! `modelDescription.xml` and `documentation/index.html`, generated from the variable table and
//! the model's [`ModelInfo`].
//!
//! The GUID is the SHA-256 of the description written with an empty GUID and without the
//! generation date, so it changes whenever anything an importer relies on changes (variables,
//! value references, capabilities, crate version), and `fmi2Instantiate` can recompute it from
//! the FMU's own resources to detect a binary and a description from different builds.

use std::fmt::Write;

use super::logger::CATEGORIES;
use super::model::{ConfigHeader, ModelInfo};
use super::snapshot::sha256;
use super::variables::{Causality, Dependencies, Shape, Start, VarType, Variable, VariableTable};

/// `generationTool` attribute.
pub const GENERATION_TOOL: &str = concat!(
    "tandem ",
    env!("CARGO_PKG_VERSION"),
    " (Rust FMI 2.0 layer)"
);

/// Everything the description is generated from.
pub struct DescriptionInput<'a> {
    pub header: &'a ConfigHeader,
    pub info: &'a ModelInfo,
    pub table: &'a VariableTable,
}

/// Escapes text for an XML attribute or element.
pub fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            '\r' | '\t' => out.push(' '),
            c if (c as u32) < 0x20 => {}
            c => out.push(c),
        }
    }
    out
}

/// An f64 as xs:double text that parses back to the same value.
pub fn xml_f64(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else if x > 0.0 {
        "INF".into()
    } else if x < 0.0 {
        "-INF".into()
    } else {
        "NaN".into()
    }
}

fn bound(v: &Variable, x: f64) -> String {
    if v.ty == VarType::Integer {
        format!("{}", x as i64)
    } else {
        xml_f64(x)
    }
}

/// The description text with the given GUID and optional generation date.
pub fn render(input: &DescriptionInput<'_>, guid: &str, date: Option<&str>) -> String {
    let DescriptionInput {
        header,
        info,
        table,
    } = input;
    let mut x = String::new();
    let id = xml_escape(&header.identifier);
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<fmiModelDescription\n  fmiVersion=\"2.0\"\n");
    let _ = writeln!(x, "  modelName=\"{id}\"");
    let _ = writeln!(x, "  guid=\"{}\"", xml_escape(guid));
    let _ = writeln!(x, "  description=\"{}\"", xml_escape(&info.description));
    let _ = writeln!(x, "  author=\"tandem contributors\"");
    let _ = writeln!(x, "  version=\"{}\"", env!("CARGO_PKG_VERSION"));
    let _ = writeln!(x, "  license=\"{}\"", env!("CARGO_PKG_LICENSE"));
    let _ = writeln!(x, "  generationTool=\"{}\"", xml_escape(GENERATION_TOOL));
    if let Some(d) = date {
        let _ = writeln!(x, "  generationDateAndTime=\"{}\"", xml_escape(d));
    }
    x.push_str("  variableNamingConvention=\"structured\"\n  numberOfEventIndicators=\"0\">\n");

    let _ = writeln!(
        x,
        "  <CoSimulation\n    modelIdentifier=\"{id}\"\n    needsExecutionTool=\"false\"\n    canHandleVariableCommunicationStepSize=\"{}\"\n    canInterpolateInputs=\"false\"\n    maxOutputDerivativeOrder=\"0\"\n    canRunAsynchronuously=\"false\"\n    canBeInstantiatedOnlyOncePerProcess=\"false\"\n    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n    canSerializeFMUstate=\"true\"\n    providesDirectionalDerivative=\"false\"/>",
        info.can_handle_variable_step
    );

    let units = table.used_units();
    if !units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
        for u in units {
            let _ = write!(
                x,
                "    <Unit name=\"{}\">\n      <BaseUnit",
                xml_escape(u.name)
            );
            for (k, e) in BASE.iter().zip(u.base) {
                if e != 0 {
                    let _ = write!(x, " {k}=\"{e}\"");
                }
            }
            x.push_str("/>\n");
            if let Some((name, factor)) = u.display {
                let _ = writeln!(
                    x,
                    "      <DisplayUnit name=\"{}\" factor=\"{}\"/>",
                    xml_escape(name),
                    xml_f64(factor)
                );
            }
            x.push_str("    </Unit>\n");
        }
        x.push_str("  </UnitDefinitions>\n");
    }

    x.push_str("  <LogCategories>\n");
    for (_, name, desc) in CATEGORIES {
        let _ = writeln!(
            x,
            "    <Category name=\"{name}\" description=\"{}\"/>",
            xml_escape(desc)
        );
    }
    x.push_str("  </LogCategories>\n");

    let de = info.default_experiment;
    if de.start_time.is_some()
        || de.stop_time.is_some()
        || de.step_size.is_some()
        || de.tolerance.is_some()
    {
        x.push_str("  <DefaultExperiment");
        for (k, v) in [
            ("startTime", de.start_time),
            ("stopTime", de.stop_time),
            ("tolerance", de.tolerance),
            ("stepSize", de.step_size),
        ] {
            if let Some(v) = v {
                let _ = write!(x, " {k}=\"{}\"", xml_f64(v));
            }
        }
        x.push_str("/>\n");
    }

    x.push_str("  <ModelVariables>\n");
    for v in &table.variables {
        let _ = write!(
            x,
            "    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
            xml_escape(&v.name),
            v.vr,
            xml_escape(&v.description),
            v.causality.name(),
            v.variability.name()
        );
        if let (Some(i), true) = (v.initial, v.initial_explicit) {
            let _ = write!(x, " initial=\"{}\"", i.name());
        }
        let _ = write!(x, ">\n      <{}", v.ty.name());
        if let Some(u) = v.unit {
            let _ = write!(x, " unit=\"{}\"", xml_escape(u));
            if let Some((d, _)) = super::units::find(u).and_then(|u| u.display) {
                let _ = write!(x, " displayUnit=\"{d}\"");
            }
        }
        if let Some(m) = v.min {
            let _ = write!(x, " min=\"{}\"", bound(v, m));
        }
        if let Some(m) = v.max {
            let _ = write!(x, " max=\"{}\"", bound(v, m));
        }
        match &v.start {
            None => {}
            Some(Start::Real(s)) => {
                let _ = write!(x, " start=\"{}\"", xml_f64(*s));
            }
            Some(Start::Integer(s)) => {
                let _ = write!(x, " start=\"{s}\"");
            }
            Some(Start::Boolean(s)) => {
                let _ = write!(x, " start=\"{s}\"");
            }
            Some(Start::String(s)) => {
                let _ = write!(x, " start=\"{}\"", xml_escape(s));
            }
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n");

    x.push_str("  <ModelStructure>\n");
    let outputs: Vec<&Variable> = table
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    if !outputs.is_empty() {
        // Outputs change only inside fmi2DoStep, never when an input is set, so no output
        // depends directly on an input at the same communication point.
        x.push_str("    <Outputs>\n");
        for v in outputs {
            let _ = writeln!(
                x,
                "      <Unknown index=\"{}\" dependencies=\"\"/>",
                v.vr + 1
            );
        }
        x.push_str("    </Outputs>\n");
    }
    let initial: Vec<&Variable> = table
        .variables
        .iter()
        .filter(|v| v.is_initial_unknown())
        .collect();
    if !initial.is_empty() {
        x.push_str("    <InitialUnknowns>\n");
        for v in initial {
            let _ = write!(x, "      <Unknown index=\"{}\"", v.vr + 1);
            if let Dependencies::On(deps) = &v.initial_dependencies {
                let mut d: Vec<u32> = deps.iter().map(|vr| vr + 1).collect();
                d.sort_unstable();
                d.dedup();
                let list: Vec<String> = d.iter().map(|i| i.to_string()).collect();
                let _ = write!(x, " dependencies=\"{}\"", list.join(" "));
            }
            x.push_str("/>\n");
        }
        x.push_str("    </InitialUnknowns>\n");
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

/// The GUID of a description: `{8-4-4-4-12}` hex digits of the SHA-256 of the description
/// rendered with an empty GUID and no date.
pub fn guid(input: &DescriptionInput<'_>) -> String {
    let h = sha256(render(input, "", None).as_bytes());
    let hex: String = h[..16].iter().map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// Civil date and time (UTC, ISO 8601 with 'Z') of a UNIX time in seconds.
pub fn iso8601_utc(secs: i64) -> String {
    let days = secs.div_euclid(86_400);
    let rem = secs.rem_euclid(86_400);
    // Howard Hinnant's days-to-civil algorithm.
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

/// documentation/index.html: inputs, outputs, parameters (with units, start values, bounds and
/// descriptions) and the model's equations.
pub fn documentation_html(input: &DescriptionInput<'_>, guid: &str) -> String {
    let DescriptionInput {
        header,
        info,
        table,
    } = input;
    let mut h = String::new();
    let title = xml_escape(&header.identifier);
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{title}</title>\n<style>\nbody {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; }}\ntable {{ border-collapse: collapse; width: 100%; margin-bottom: 2em; }}\nth, td {{ border: 1px solid #bbb; padding: 0.3em 0.6em; text-align: left; vertical-align: top; }}\nth {{ background: #eee; }}\npre {{ background: #f6f6f6; padding: 1em; white-space: pre-wrap; }}\n</style>\n</head>\n<body>\n<h1>{title}</h1>\n<p>{}</p>\n<p>FMI 2.0 co-simulation FMU, model kind <code>{}</code>, GUID <code>{}</code>, generated by {}.</p>\n",
        xml_escape(&info.description),
        xml_escape(&header.model),
        xml_escape(guid),
        xml_escape(GENERATION_TOOL)
    );
    if !info.equations.trim().is_empty() {
        let _ = write!(
            h,
            "<h2>Equations</h2>\n<pre>{}</pre>\n",
            xml_escape(info.equations.trim()).replace("&#10;", "\n")
        );
    }
    let sections = [
        ("Inputs", vec![Causality::Input]),
        ("Outputs", vec![Causality::Output]),
        (
            "Parameters",
            vec![Causality::Parameter, Causality::CalculatedParameter],
        ),
        ("Other variables", vec![Causality::Local]),
    ];
    for (title, causalities) in sections {
        let groups: Vec<_> = table
            .groups
            .iter()
            .filter(|g| causalities.contains(&table.variables[g.first as usize].causality))
            .collect();
        if groups.is_empty() {
            continue;
        }
        let _ = write!(
            h,
            "<h2>{title}</h2>\n<table>\n<tr><th>Name</th><th>Type</th><th>Unit</th><th>Variability</th><th>Start</th><th>Range</th><th>Description</th></tr>\n"
        );
        for g in groups {
            let vars = &table.variables[g.first as usize..(g.first + g.len) as usize];
            let v0 = &vars[0];
            let name = match g.shape {
                Shape::Scalar => g.name.clone(),
                Shape::Vector(n) => format!("{}[1..{n}]", g.name),
                Shape::Matrix(r, c) => format!("{}[1..{r},1..{c}]", g.name),
            };
            let starts: Vec<String> = vars
                .iter()
                .filter_map(|v| match &v.start {
                    Some(Start::Real(s)) => Some(xml_f64(*s)),
                    Some(Start::Integer(s)) => Some(s.to_string()),
                    Some(Start::Boolean(s)) => Some(s.to_string()),
                    Some(Start::String(s)) => Some(format!("\"{s}\"")),
                    None => None,
                })
                .collect();
            let start = if starts.is_empty() {
                "(calculated)".to_string()
            } else if starts.iter().all(|s| *s == starts[0]) {
                starts[0].clone()
            } else {
                format!("[{}]", starts.join(", "))
            };
            let range = match (v0.min, v0.max) {
                (None, None) => String::new(),
                (lo, hi) => format!(
                    "[{}, {}]",
                    lo.map_or("-∞".to_string(), |x| bound(v0, x)),
                    hi.map_or("∞".to_string(), |x| bound(v0, x))
                ),
            };
            let desc = if g.len == 1 {
                v0.description.clone()
            } else {
                strip_index(&v0.description)
            };
            let _ = writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                xml_escape(&name),
                v0.ty.name(),
                xml_escape(v0.unit.unwrap_or("")),
                v0.variability.name(),
                xml_escape(&start),
                xml_escape(&range),
                xml_escape(&desc)
            );
        }
        h.push_str("</table>\n");
    }
    h.push_str("</body>\n</html>\n");
    h
}

/// "measured angle [3]" → "measured angle".
fn strip_index(d: &str) -> String {
    match d.rfind(" [") {
        Some(i) if d.ends_with(']') => d[..i].to_string(),
        _ => d.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dates_and_numbers() {
        assert_eq!(iso8601_utc(0), "1970-01-01T00:00:00Z");
        assert_eq!(iso8601_utc(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(iso8601_utc(1_700_000_000), "2023-11-14T22:13:20Z");
        for x in [0.001, 1e-7, 1.0, -2.5e300, 0.1 + 0.2] {
            assert_eq!(xml_f64(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(xml_f64(f64::INFINITY), "INF");
        assert_eq!(
            xml_escape("a<b & \"c\"\n"),
            "a&lt;b &amp; &quot;c&quot;&#10;"
        );
    }
}
