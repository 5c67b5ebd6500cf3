//! URDF → `Model`: revolute, continuous, prismatic and fixed joints; fixed links merged.
//!
//! URDFs are read as ROS users have them: `package://` and `file://` mesh references, comments,
//! `<gazebo>`, `<transmission>` and `<ros2_control>` blocks are accepted and ignored (meshes play
//! no part in the dynamics and are never opened). Mimic joints are refused (not modelled).
//! The loader is defensive because URDFs arrive from FMU resource folders written by others:
//! it bounds the input size, nesting and element counts, refuses document type declarations
//! (entity expansion) and mesh paths that climb out of the folder the URDF lives in, and names
//! the element behind every rejection ([`load_urdf_file`] adds the file).

use super::model::{Frame, Inertia, Joint, JointKind, JointLimits, MAX_JOINTS, Model, ModelError};
use super::spatial::{Mat3, Pose, Vec3};
use std::collections::HashMap;
use std::path::Path;

/// Largest URDF accepted, bytes.
pub const MAX_URDF_BYTES: usize = 4 << 20;
/// Largest number of links accepted.
pub const MAX_LINKS: usize = 512;

/// Reads and parses a URDF file (size-checked before it is read); every error names the file.
pub fn load_urdf_file(path: &Path) -> Result<Model, ModelError> {
    let in_file = |error: ModelError| ModelError::InFile {
        file: path.display().to_string(),
        error: Box::new(error),
    };
    let meta = std::fs::metadata(path).map_err(|e| in_file(ModelError::Parse(e.to_string())))?;
    if meta.len() > MAX_URDF_BYTES as u64 {
        return Err(in_file(ModelError::Unsafe(format!(
            "{} bytes, more than the {} allowed",
            meta.len(),
            MAX_URDF_BYTES
        ))));
    }
    let text =
        std::fs::read_to_string(path).map_err(|e| in_file(ModelError::Parse(e.to_string())))?;
    parse_urdf(&text).map_err(in_file)
}

/// Parses URDF text into a `Model` (gravity −9.81 m/s2 along base z).
pub fn parse_urdf(text: &str) -> Result<Model, ModelError> {
    if text.len() > MAX_URDF_BYTES {
        return Err(ModelError::Unsafe(format!(
            "URDF is {} bytes, more than the {} allowed",
            text.len(),
            MAX_URDF_BYTES
        )));
    }
    check_tree(text)?;
    let robot = urdf_rs::read_from_string(text).map_err(|e| ModelError::Parse(e.to_string()))?;
    build_model(&robot)
}

/// Deepest element nesting accepted (a URDF needs about 6 levels; the XML deserializer recurses
/// once per level, so a deeper document could overflow the host's stack).
pub const MAX_DEPTH: usize = 64;

/// Joint types the model supports (continuous = revolute without position limits).
const SUPPORTED_JOINTS: [&str; 4] = ["revolute", "continuous", "prismatic", "fixed"];

/// One streaming pass over the element tree (quick-xml, nothing built) before urdf-rs reads it.
/// Refuses document type declarations (entities), nesting deeper than [`MAX_DEPTH`], more than
/// [`MAX_LINKS`] links or joints, a root other than one `<robot>`, and names the joint whose type
/// is missing or unsupported. As in urdf-rs, only `<link>` and `<joint>` children of `<robot>`
/// count: comments, CDATA, `<gazebo>` (SDF joints), `<transmission>` and `<ros2_control>` (joint
/// references) are not definitions.
fn check_tree(text: &str) -> Result<(), ModelError> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(text);
    let (mut depth, mut roots, mut links, mut joints) = (0usize, 0usize, 0usize, 0usize);
    // the <link> or <joint> being read ("link 'l1'"), for the number check of its elements
    let mut owner: Option<String> = None;
    loop {
        let at = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| xml_error(text, reader.error_position(), &e))?;
        let element = match &event {
            Event::Start(e) | Event::Empty(e) => e,
            Event::End(_) => {
                depth = depth.saturating_sub(1);
                if depth == 1 {
                    owner = None;
                }
                continue;
            }
            Event::DocType(_) => {
                let line = line_at(text, at);
                let cause = "document type declarations and entities are not accepted";
                return Err(ModelError::Unsafe(format!("line {line}: {cause}")));
            }
            Event::Eof => break,
            _ => continue,
        };
        if depth + 1 > MAX_DEPTH {
            let line = line_at(text, at);
            return Err(ModelError::Unsafe(format!(
                "line {line}: elements nested deeper than {MAX_DEPTH} levels"
            )));
        }
        let name = element.local_name();
        let attr = |key: &str| -> Result<Option<String>, ModelError> {
            let bad =
                |e: &dyn std::fmt::Display| ModelError::Parse(format!("attribute '{key}': {e}"));
            let value = element.try_get_attribute(key).map_err(|e| bad(&e))?;
            let value = value.map(|a| {
                a.decode_and_unescape_value(reader.decoder())
                    .map(|v| v.into_owned())
            });
            value.transpose().map_err(|e| bad(&e))
        };
        if depth == 1 {
            owner = None;
        }
        if let Some(owner) = owner.as_deref().filter(|_| depth >= 2) {
            check_numbers(
                owner,
                &String::from_utf8_lossy(name.as_ref()),
                &attr,
                line_at(text, at),
            )?;
        }
        match (depth, name.as_ref()) {
            (0, b"robot") if roots == 0 => roots += 1,
            (0, _) if roots > 0 => {
                return Err(ModelError::Parse("more than one root element".into()));
            }
            (0, other) => {
                let other = String::from_utf8_lossy(other);
                return Err(ModelError::Parse(format!(
                    "the root element is <{other}>, not <robot>"
                )));
            }
            (1, b"link") => {
                links += 1;
                if links > MAX_LINKS {
                    return Err(ModelError::Unsafe(format!("more than {MAX_LINKS} links")));
                }
                owner = Some(format!(
                    "link '{}'",
                    attr("name")?.unwrap_or_else(|| "?".into())
                ));
            }
            (1, b"joint") => {
                joints += 1;
                if joints > MAX_LINKS {
                    return Err(ModelError::Unsafe(format!("more than {MAX_LINKS} joints")));
                }
                let joint = attr("name")?.unwrap_or_else(|| "?".into());
                match attr("type")? {
                    None => {
                        let line = line_at(text, at);
                        let cause =
                            "has no type attribute (revolute, continuous, prismatic or fixed)";
                        return Err(ModelError::Parse(format!(
                            "line {line}: joint '{joint}' {cause}"
                        )));
                    }
                    Some(kind) if !SUPPORTED_JOINTS.contains(&kind.as_str()) => {
                        return Err(ModelError::UnsupportedJointType { joint, kind });
                    }
                    Some(_) => {}
                }
                owner = Some(format!("joint '{joint}'"));
            }
            _ => {}
        }
        if matches!(event, Event::Start(_)) {
            depth += 1;
        }
    }
    if roots == 0 {
        return Err(ModelError::Parse("no <robot> element".into()));
    }
    Ok(())
}

/// The numeric attributes of the URDF elements inside a link or joint, with their count of numbers.
const NUMERIC: &[(&str, &[(&str, usize)])] = &[
    ("origin", &[("xyz", 3), ("rpy", 3)]),
    ("axis", &[("xyz", 3)]),
    ("mass", &[("value", 1)]),
    (
        "inertia",
        &[
            ("ixx", 1),
            ("ixy", 1),
            ("ixz", 1),
            ("iyy", 1),
            ("iyz", 1),
            ("izz", 1),
        ],
    ),
    (
        "limit",
        &[("lower", 1), ("upper", 1), ("effort", 1), ("velocity", 1)],
    ),
    ("dynamics", &[("damping", 1), ("friction", 1)]),
    ("mimic", &[("multiplier", 1), ("offset", 1)]),
    (
        "safety_controller",
        &[
            ("soft_lower_limit", 1),
            ("soft_upper_limit", 1),
            ("k_position", 1),
            ("k_velocity", 1),
        ],
    ),
    ("calibration", &[("rising", 1), ("falling", 1)]),
    ("box", &[("size", 3)]),
    ("cylinder", &[("radius", 1), ("length", 1)]),
    ("capsule", &[("radius", 1), ("length", 1)]),
    ("sphere", &[("radius", 1)]),
    ("mesh", &[("scale", 3)]),
    ("color", &[("rgba", 4)]),
];

/// Every numeric attribute of `element` is a list of exactly its count of numbers (urdf-rs would
/// skip a token that is not one: `1 O 0` read as two numbers, `0.1 0.2 oops 0.3` as three).
fn check_numbers(
    owner: &str,
    element: &str,
    attr: &dyn Fn(&str) -> Result<Option<String>, ModelError>,
    line: usize,
) -> Result<(), ModelError> {
    let Some((_, attrs)) = NUMERIC.iter().find(|(e, _)| *e == element) else {
        return Ok(());
    };
    for &(key, count) in attrs.iter() {
        let Some(value) = attr(key)? else { continue };
        let bad = |cause: String| {
            ModelError::Parse(format!(
                "line {line}: {owner} <{element} {key}=\"{value}\">: {cause}"
            ))
        };
        let tokens: Vec<&str> = value.split_whitespace().collect();
        if let Some(t) = tokens.iter().find(|t| t.parse::<f64>().is_err()) {
            return Err(bad(format!("'{t}' is not a number")));
        }
        if tokens.len() != count {
            return Err(bad(format!(
                "{} numbers where {count} are expected",
                tokens.len()
            )));
        }
    }
    Ok(())
}

/// 1-based line of byte offset `pos`.
fn line_at(text: &str, pos: u64) -> usize {
    let end = usize::try_from(pos).unwrap_or(usize::MAX).min(text.len());
    1 + text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// An XML syntax error with its line; `<!` markup that is neither a comment, CDATA nor a
/// document type declaration (e.g. a bare `<!ENTITY`) is refused as unsafe, like a DTD.
fn xml_error(text: &str, pos: u64, e: &quick_xml::Error) -> ModelError {
    let line = line_at(text, pos);
    match e {
        quick_xml::Error::Syntax(quick_xml::errors::SyntaxError::InvalidBangMarkup) => {
            ModelError::Unsafe(format!(
                "line {line}: markup '<!' other than a comment or CDATA: document type declarations and entities are not accepted"
            ))
        }
        _ => ModelError::Parse(format!("line {line}: {e}")),
    }
}

fn finite3(v: [f64; 3], element: &str) -> Result<[f64; 3], ModelError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(v)
    } else {
        Err(ModelError::NonFinite {
            element: element.to_string(),
        })
    }
}

fn pose_of(p: &urdf_rs::Pose, element: &str) -> Result<Pose, ModelError> {
    Ok(Pose::from_xyz_rpy(
        finite3(p.xyz.0, element)?,
        finite3(p.rpy.0, element)?,
    ))
}

/// Mesh references are names for a visualiser; the loader never opens them. Accepted: `package://`
/// and `file://` URIs (resolved by ROS tools) and relative paths that stay inside the URDF's
/// folder; refused, in case another tool opens them from an FMU's resources: paths that climb out
/// with `..` (out of the package for `package://`; at all for `file://`), absolute relative paths,
/// drive letters and other URI schemes. Every percent-decoded form must pass (`%2e%2e` is `..`).
fn check_mesh_path(file: &str, link: &str) -> Result<(), ModelError> {
    let refuse =
        |cause: &str| ModelError::Unsafe(format!("link '{link}' refers to mesh '{file}' {cause}"));
    let forms = crate::uri::decoded_forms(file).map_err(|e| refuse(&format!("that {e}")))?;
    for form in &forms {
        if let Err(cause) = check_mesh_form(form) {
            let decoded = if form == file {
                String::new()
            } else {
                format!(" (percent-decoded: '{form}')")
            };
            return Err(refuse(&format!("{cause}{decoded}")));
        }
    }
    Ok(())
}

/// One form of a mesh reference; the error is the cause.
fn check_mesh_form(file: &str) -> Result<(), String> {
    let climbs = |path: &str| path.split(['/', '\\']).any(|part| part == "..");
    if let Some(rest) = file.strip_prefix("file://") {
        return if climbs(rest) {
            Err("with '..' in a file:// URI".into())
        } else {
            Ok(())
        };
    }
    let (path, folder) = match file.strip_prefix("package://") {
        Some(rest) => match rest.split_once('/') {
            Some((package, path)) if !package.is_empty() => (path, "its package"),
            _ => return Err("without a package name and path (package://<package>/<path>)".into()),
        },
        None => (file, "the resources folder"),
    };
    if path.contains("://") {
        return Err(
            "with an unsupported URI scheme (accepted: package://, file:// and relative paths)"
                .into(),
        );
    }
    if path.starts_with('/') || path.starts_with('\\') || path.contains(':') {
        return Err("outside the resources folder (absolute path or drive)".into());
    }
    let mut depth: i32 = 0;
    for part in path.split(['/', '\\']) {
        match part {
            ".." => depth -= 1,
            "" | "." => {}
            _ => depth += 1,
        }
        if depth < 0 {
            return Err(format!("outside {folder} ('..' climbs above it)"));
        }
    }
    Ok(())
}

fn link_inertia(link: &urdf_rs::Link) -> Result<Inertia, ModelError> {
    let inertial = &link.inertial;
    let mass = inertial.mass.value;
    let name = &link.name;
    if !mass.is_finite() {
        return Err(ModelError::NonFinite {
            element: format!("link '{name}' mass"),
        });
    }
    if mass < 0.0 {
        return Err(ModelError::NegativeMass {
            link: name.clone(),
            mass,
        });
    }
    let i = &inertial.inertia;
    let raw = Mat3::new(
        i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
    );
    if raw.iter().any(|x| !x.is_finite()) {
        return Err(ModelError::NonFinite {
            element: format!("link '{name}' inertia"),
        });
    }
    let eig = raw.symmetric_eigenvalues();
    let scale = eig.amax().max(1e-12);
    let tol = 1e-9 * scale;
    let mut e = [eig[0], eig[1], eig[2]];
    e.sort_by(|a, b| a.total_cmp(b));
    if e[0] < -tol {
        return Err(ModelError::InertiaNotPositiveDefinite {
            link: name.clone(),
            eigenvalues: e,
        });
    }
    if e[0] + e[1] < e[2] - tol {
        return Err(ModelError::InertiaTriangleInequality {
            link: name.clone(),
            moments: e,
        });
    }
    let origin = pose_of(&inertial.origin, &format!("link '{name}' inertial origin"))?;
    Ok(Inertia {
        mass,
        com: origin.pos,
        inertia: origin.rot * raw * origin.rot.transpose(),
    })
}

fn joint_limits(j: &urdf_rs::Joint, kind: &urdf_rs::JointType) -> Result<JointLimits, ModelError> {
    let l = &j.limit;
    let bad = |reason: String| ModelError::InvalidLimit {
        joint: j.name.clone(),
        reason,
    };
    for (v, what) in [
        (l.lower, "lower"),
        (l.upper, "upper"),
        (l.effort, "effort"),
        (l.velocity, "velocity"),
    ] {
        if v.is_nan() {
            return Err(bad(format!("{what} is NaN")));
        }
    }
    if l.effort < 0.0 || l.velocity < 0.0 {
        return Err(bad(format!(
            "effort {} and velocity {} must not be negative",
            l.effort, l.velocity
        )));
    }
    // URDF writes "no limit" as 0 for effort and velocity.
    let positive_or_inf = |v: f64| if v > 0.0 { v } else { f64::INFINITY };
    let (lower, upper) = match kind {
        urdf_rs::JointType::Continuous => (f64::NEG_INFINITY, f64::INFINITY),
        _ if l.lower == 0.0 && l.upper == 0.0 => (f64::NEG_INFINITY, f64::INFINITY),
        _ => (l.lower, l.upper),
    };
    if lower > upper {
        return Err(bad(format!("lower {lower} is above upper {upper}")));
    }
    Ok(JointLimits {
        lower,
        upper,
        velocity: positive_or_inf(l.velocity),
        effort: positive_or_inf(l.effort),
    })
}

/// Where a URDF link ended up: the body that carries it and its pose in that body's frame.
#[derive(Clone, Copy)]
struct Placement {
    body: Option<usize>,
    pose: Pose,
}

fn build_model(robot: &urdf_rs::Robot) -> Result<Model, ModelError> {
    if robot.links.len() > MAX_LINKS {
        return Err(ModelError::Unsafe(format!(
            "{} links, more than the {} allowed",
            robot.links.len(),
            MAX_LINKS
        )));
    }
    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateName(l.name.clone()));
        }
        for mesh in l
            .visual
            .iter()
            .map(|v| &v.geometry)
            .chain(l.collision.iter().map(|c| &c.geometry))
        {
            if let urdf_rs::Geometry::Mesh { filename, .. } = mesh {
                check_mesh_path(filename, &l.name)?;
            }
        }
    }
    let mut parent_joint: Vec<Option<usize>> = vec![None; robot.links.len()];
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); robot.links.len()];
    let mut joint_names = std::collections::HashSet::new();
    for (ji, j) in robot.joints.iter().enumerate() {
        if !joint_names.insert(j.name.as_str()) {
            return Err(ModelError::DuplicateName(j.name.clone()));
        }
        if let Some(m) = &j.mimic {
            return Err(ModelError::MimicJoint {
                joint: j.name.clone(),
                mimics: m.joint.clone(),
            });
        }
        let parent =
            *link_index
                .get(j.parent.link.as_str())
                .ok_or_else(|| ModelError::MissingLink {
                    joint: j.name.clone(),
                    role: "parent",
                    link: j.parent.link.clone(),
                })?;
        let child =
            *link_index
                .get(j.child.link.as_str())
                .ok_or_else(|| ModelError::MissingLink {
                    joint: j.name.clone(),
                    role: "child",
                    link: j.child.link.clone(),
                })?;
        if parent_joint[child].is_some() || parent == child {
            return Err(ModelError::KinematicLoop {
                link: j.child.link.clone(),
            });
        }
        parent_joint[child] = Some(ji);
        children[parent].push(ji);
    }
    let mut roots = (0..robot.links.len()).filter(|&i| parent_joint[i].is_none());
    if robot.links.is_empty() {
        return Err(ModelError::NoLinks);
    }
    let root = roots.next().ok_or(ModelError::NoRoot)?;
    if let Some(other) = roots.next() {
        return Err(ModelError::SeveralRoots(
            robot.links[root].name.clone(),
            robot.links[other].name.clone(),
        ));
    }

    let mut joints: Vec<Joint> = Vec::new();
    let mut inertias: Vec<Inertia> = Vec::new();
    let mut placement: Vec<Option<Placement>> = vec![None; robot.links.len()];
    placement[root] = Some(Placement {
        body: None,
        pose: Pose::IDENTITY,
    });
    // Depth-first in document order, so that parents precede children.
    let mut stack: Vec<usize> = children[root].iter().rev().copied().collect();
    while let Some(ji) = stack.pop() {
        let j = &robot.joints[ji];
        let (p, c) = (
            link_index[j.parent.link.as_str()],
            link_index[j.child.link.as_str()],
        );
        let parent = placement[p].expect("parent placed before child");
        let origin = parent
            .pose
            .compose(&pose_of(&j.origin, &format!("joint '{}' origin", j.name))?);
        let child_inertia = link_inertia(&robot.links[c])?;
        let kind = match j.joint_type {
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => {
                Some(JointKind::Revolute)
            }
            urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
            urdf_rs::JointType::Fixed => None,
            ref other => {
                return Err(ModelError::UnsupportedJointType {
                    joint: j.name.clone(),
                    kind: format!("{other:?}").to_lowercase(),
                });
            }
        };
        match kind {
            None => {
                if let Some(b) = parent.body {
                    inertias[b] = inertias[b].merged(&child_inertia, &origin);
                }
                placement[c] = Some(Placement {
                    body: parent.body,
                    pose: origin,
                });
            }
            Some(kind) => {
                if joints.len() == MAX_JOINTS {
                    return Err(ModelError::TooManyJoints(MAX_JOINTS + 1, MAX_JOINTS));
                }
                let axis = Vec3::from(finite3(j.axis.xyz.0, &format!("joint '{}' axis", j.name))?);
                let norm = axis.norm();
                if norm < 1e-9 {
                    return Err(ModelError::ZeroAxis {
                        joint: j.name.clone(),
                    });
                }
                joints.push(Joint {
                    name: j.name.clone(),
                    kind,
                    parent: parent.body,
                    origin,
                    axis: axis / norm,
                    limits: joint_limits(j, &j.joint_type)?,
                });
                inertias.push(child_inertia);
                placement[c] = Some(Placement {
                    body: Some(joints.len() - 1),
                    pose: Pose::IDENTITY,
                });
            }
        }
        stack.extend(children[c].iter().rev());
    }
    if let Some(unreached) = placement.iter().position(|p| p.is_none()) {
        let (link, root) = (
            robot.links[unreached].name.clone(),
            robot.links[root].name.clone(),
        );
        return Err(ModelError::Detached { link, root });
    }
    let frames = robot
        .links
        .iter()
        .zip(&placement)
        .map(|(l, p)| {
            let p = p.expect("all placed");
            Frame {
                name: l.name.clone(),
                body: p.body,
                placement: p.pose,
            }
        })
        .collect();
    Model::new(&robot.name, joints, inertias, frames)
}
