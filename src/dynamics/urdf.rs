//! URDF → `Model`: revolute, continuous, prismatic and fixed joints; fixed links merged.
//!
//! The loader is defensive because URDFs arrive from FMU resource folders written by others:
//! it bounds the input size, refuses document type declarations (entity expansion), refuses mesh
//! paths that leave the folder the URDF lives in, and names the element behind every rejection.

use super::model::{Frame, Inertia, Joint, JointKind, JointLimits, Model, ModelError, MAX_JOINTS};
use super::spatial::{Mat3, Pose, Vec3};
use std::collections::HashMap;
use std::path::Path;

/// Largest URDF accepted, bytes.
pub const MAX_URDF_BYTES: usize = 4 << 20;
/// Largest number of links accepted.
pub const MAX_LINKS: usize = 512;

/// Reads and parses a URDF file (size-checked before it is read).
pub fn load_urdf_file(path: &Path) -> Result<Model, ModelError> {
    let meta = std::fs::metadata(path).map_err(|e| ModelError::Parse(format!("{}: {e}", path.display())))?;
    if meta.len() > MAX_URDF_BYTES as u64 {
        return Err(ModelError::Unsafe(format!("{} is {} bytes, more than the {} allowed", path.display(), meta.len(), MAX_URDF_BYTES)));
    }
    let text = std::fs::read_to_string(path).map_err(|e| ModelError::Parse(format!("{}: {e}", path.display())))?;
    parse_urdf(&text)
}

/// Parses URDF text into a `Model` (gravity −9.81 m/s2 along base z).
pub fn parse_urdf(text: &str) -> Result<Model, ModelError> {
    if text.len() > MAX_URDF_BYTES {
        return Err(ModelError::Unsafe(format!("URDF is {} bytes, more than the {} allowed", text.len(), MAX_URDF_BYTES)));
    }
    if text.contains("<!DOCTYPE") || text.contains("<!ENTITY") {
        return Err(ModelError::Unsafe("document type declarations and entities are not accepted".into()));
    }
    check_structure(text)?;
    check_joint_types(text)?;
    let robot = urdf_rs::read_from_string(text).map_err(|e| ModelError::Parse(e.to_string()))?;
    build_model(&robot)
}

/// Deepest element nesting accepted (a URDF needs about 6 levels; the XML deserializer recurses
/// once per level, so a deeper document could overflow the host's stack).
pub const MAX_DEPTH: usize = 64;

/// One pass over the text before the XML parser sees it: refuses nesting deeper than
/// [`MAX_DEPTH`], more than [`MAX_LINKS`] `<link>` and more than twice as many `<joint>`
/// elements (so neither a deep document nor a huge number of links costs more than this scan). Comments, CDATA, processing instructions
/// and quoted attribute values are skipped.
fn check_structure(text: &str) -> Result<(), ModelError> {
    let b = text.as_bytes();
    let (mut depth, mut links, mut joints, mut i) = (0usize, 0usize, 0usize, 0usize);
    let skip_to = |from: usize, end: &str| text[from..].find(end).map_or(b.len(), |e| from + e + end.len());
    while let Some(off) = text[i..].find('<') {
        let start = i + off;
        let rest = &text[start..];
        if rest.starts_with("<!--") {
            i = skip_to(start + 4, "-->");
            continue;
        }
        if rest.starts_with("<![CDATA[") {
            i = skip_to(start + 9, "]]>");
            continue;
        }
        if rest.starts_with("<?") || rest.starts_with("<!") {
            i = skip_to(start + 2, ">");
            continue;
        }
        // find the end of the tag, skipping quoted attribute values
        let mut j = start + 1;
        let mut quote = None;
        while j < b.len() {
            match (quote, b[j]) {
                (None, b'"' | b'\'') => quote = Some(b[j]),
                (Some(q), c) if c == q => quote = None,
                (None, b'>') => break,
                _ => {}
            }
            j += 1;
        }
        let closing = rest.starts_with("</");
        let self_closing = j > start + 1 && b[j - 1] == b'/';
        if closing {
            depth = depth.saturating_sub(1);
        } else if !self_closing {
            depth += 1;
            if depth > MAX_DEPTH {
                return Err(ModelError::Unsafe(format!("elements nested deeper than {MAX_DEPTH} levels")));
            }
        }
        let named = |name: &str| {
            rest[1..].starts_with(name)
                && rest[1 + name.len()..].starts_with(|c: char| c.is_whitespace() || c == '/' || c == '>')
        };
        if !closing && named("link") {
            links += 1;
            if links > MAX_LINKS {
                return Err(ModelError::Unsafe(format!("more than {MAX_LINKS} links")));
            }
        }
        // a tree has one joint per link; <transmission> elements refer to joints once more
        if !closing && named("joint") {
            joints += 1;
            if joints > 2 * MAX_LINKS {
                return Err(ModelError::Unsafe(format!("more than {} joint elements", 2 * MAX_LINKS)));
            }
        }
        i = (j + 1).min(b.len());
    }
    Ok(())
}

/// Names the joint whose `type` is unknown (urdf-rs would only say "unknown variant").
fn check_joint_types(text: &str) -> Result<(), ModelError> {
    const KNOWN: [&str; 7] = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar", "spherical"];
    for (start, _) in text.match_indices("<joint") {
        let rest = &text[start + 6..];
        if !rest.starts_with(|c: char| c.is_whitespace()) {
            continue;
        }
        let tag = &rest[..rest.find('>').unwrap_or(rest.len())];
        // <joint name=".."> without a type is a reference (inside <transmission>), not a definition
        let Some(kind) = attribute(tag, "type") else { continue };
        if !KNOWN.contains(&kind) {
            let name = attribute(tag, "name").unwrap_or("?");
            return Err(ModelError::UnsupportedJointType { joint: name.to_string(), kind: kind.to_string() });
        }
    }
    Ok(())
}

fn attribute<'a>(tag: &'a str, key: &str) -> Option<&'a str> {
    for quote in ['"', '\''] {
        let pat = format!("{key}={quote}");
        if let Some(i) = tag.find(&pat).filter(|&i| i == 0 || tag.as_bytes()[i - 1].is_ascii_whitespace()) {
            let v = &tag[i + pat.len()..];
            return v.find(quote).map(|e| &v[..e]);
        }
    }
    None
}

fn finite3(v: [f64; 3], element: &str) -> Result<[f64; 3], ModelError> {
    if v.iter().all(|x| x.is_finite()) { Ok(v) } else { Err(ModelError::NonFinite { element: element.to_string() }) }
}

fn pose_of(p: &urdf_rs::Pose, element: &str) -> Result<Pose, ModelError> {
    Ok(Pose::from_xyz_rpy(finite3(p.xyz.0, element)?, finite3(p.rpy.0, element)?))
}

/// A mesh path must stay inside the folder of the URDF: relative, no `..` above its start.
fn check_mesh_path(file: &str, link: &str) -> Result<(), ModelError> {
    let path = file.strip_prefix("file://").unwrap_or(file);
    let outside = || ModelError::Unsafe(format!("link '{link}' refers to mesh '{file}' outside the resources folder"));
    if path.contains("://") || path.starts_with('/') || path.starts_with('\\') || path.contains(':') {
        return Err(outside());
    }
    let mut depth: i32 = 0;
    for part in path.split(['/', '\\']) {
        match part {
            ".." => depth -= 1,
            "" | "." => {}
            _ => depth += 1,
        }
        if depth < 0 {
            return Err(outside());
        }
    }
    Ok(())
}

fn link_inertia(link: &urdf_rs::Link) -> Result<Inertia, ModelError> {
    let inertial = &link.inertial;
    let mass = inertial.mass.value;
    let name = &link.name;
    if !mass.is_finite() {
        return Err(ModelError::NonFinite { element: format!("link '{name}' mass") });
    }
    if mass < 0.0 {
        return Err(ModelError::NegativeMass { link: name.clone(), mass });
    }
    let i = &inertial.inertia;
    let raw = Mat3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
    if raw.iter().any(|x| !x.is_finite()) {
        return Err(ModelError::NonFinite { element: format!("link '{name}' inertia") });
    }
    let eig = raw.symmetric_eigenvalues();
    let scale = eig.amax().max(1e-12);
    let tol = 1e-9 * scale;
    let mut e = [eig[0], eig[1], eig[2]];
    e.sort_by(|a, b| a.total_cmp(b));
    if e[0] < -tol {
        return Err(ModelError::InertiaNotPositiveDefinite { link: name.clone(), eigenvalues: e });
    }
    if e[0] + e[1] < e[2] - tol {
        return Err(ModelError::InertiaTriangleInequality { link: name.clone(), moments: e });
    }
    let origin = pose_of(&inertial.origin, &format!("link '{name}' inertial origin"))?;
    Ok(Inertia { mass, com: origin.pos, inertia: origin.rot * raw * origin.rot.transpose() })
}

fn joint_limits(j: &urdf_rs::Joint, kind: &urdf_rs::JointType) -> Result<JointLimits, ModelError> {
    let l = &j.limit;
    let bad = |reason: String| ModelError::InvalidLimit { joint: j.name.clone(), reason };
    for (v, what) in [(l.lower, "lower"), (l.upper, "upper"), (l.effort, "effort"), (l.velocity, "velocity")] {
        if v.is_nan() {
            return Err(bad(format!("{what} is NaN")));
        }
    }
    if l.effort < 0.0 || l.velocity < 0.0 {
        return Err(bad(format!("effort {} and velocity {} must not be negative", l.effort, l.velocity)));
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
    Ok(JointLimits { lower, upper, velocity: positive_or_inf(l.velocity), effort: positive_or_inf(l.effort) })
}

/// Where a URDF link ended up: the body that carries it and its pose in that body's frame.
#[derive(Clone, Copy)]
struct Placement {
    body: Option<usize>,
    pose: Pose,
}

fn build_model(robot: &urdf_rs::Robot) -> Result<Model, ModelError> {
    if robot.links.len() > MAX_LINKS {
        return Err(ModelError::Unsafe(format!("{} links, more than the {} allowed", robot.links.len(), MAX_LINKS)));
    }
    let mut link_index: HashMap<&str, usize> = HashMap::new();
    for (i, l) in robot.links.iter().enumerate() {
        if link_index.insert(l.name.as_str(), i).is_some() {
            return Err(ModelError::DuplicateName(l.name.clone()));
        }
        for mesh in l.visual.iter().map(|v| &v.geometry).chain(l.collision.iter().map(|c| &c.geometry)) {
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
        let parent = *link_index.get(j.parent.link.as_str()).ok_or_else(|| ModelError::MissingLink {
            joint: j.name.clone(),
            role: "parent",
            link: j.parent.link.clone(),
        })?;
        let child = *link_index.get(j.child.link.as_str()).ok_or_else(|| ModelError::MissingLink {
            joint: j.name.clone(),
            role: "child",
            link: j.child.link.clone(),
        })?;
        if parent_joint[child].is_some() || parent == child {
            return Err(ModelError::KinematicLoop { link: j.child.link.clone() });
        }
        parent_joint[child] = Some(ji);
        children[parent].push(ji);
    }
    let mut roots = (0..robot.links.len()).filter(|&i| parent_joint[i].is_none());
    let root = roots.next().ok_or(ModelError::NoRoot)?;
    if let Some(other) = roots.next() {
        return Err(ModelError::SeveralRoots(robot.links[root].name.clone(), robot.links[other].name.clone()));
    }

    let mut joints: Vec<Joint> = Vec::new();
    let mut inertias: Vec<Inertia> = Vec::new();
    let mut placement: Vec<Option<Placement>> = vec![None; robot.links.len()];
    placement[root] = Some(Placement { body: None, pose: Pose::IDENTITY });
    // Depth-first in document order, so that parents precede children.
    let mut stack: Vec<usize> = children[root].iter().rev().copied().collect();
    while let Some(ji) = stack.pop() {
        let j = &robot.joints[ji];
        let (p, c) = (link_index[j.parent.link.as_str()], link_index[j.child.link.as_str()]);
        let parent = placement[p].expect("parent placed before child");
        let origin = parent.pose.compose(&pose_of(&j.origin, &format!("joint '{}' origin", j.name))?);
        let child_inertia = link_inertia(&robot.links[c])?;
        let kind = match j.joint_type {
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => Some(JointKind::Revolute),
            urdf_rs::JointType::Prismatic => Some(JointKind::Prismatic),
            urdf_rs::JointType::Fixed => None,
            ref other => {
                return Err(ModelError::UnsupportedJointType { joint: j.name.clone(), kind: format!("{other:?}").to_lowercase() });
            }
        };
        match kind {
            None => {
                if let Some(b) = parent.body {
                    inertias[b] = inertias[b].merged(&child_inertia, &origin);
                }
                placement[c] = Some(Placement { body: parent.body, pose: origin });
            }
            Some(kind) => {
                if joints.len() == MAX_JOINTS {
                    return Err(ModelError::TooManyJoints(MAX_JOINTS + 1, MAX_JOINTS));
                }
                let axis = Vec3::from(finite3(j.axis.xyz.0, &format!("joint '{}' axis", j.name))?);
                let norm = axis.norm();
                if norm < 1e-9 {
                    return Err(ModelError::ZeroAxis { joint: j.name.clone() });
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
                placement[c] = Some(Placement { body: Some(joints.len() - 1), pose: Pose::IDENTITY });
            }
        }
        stack.extend(children[c].iter().rev());
    }
    if let Some(unreached) = placement.iter().position(|p| p.is_none()) {
        return Err(ModelError::KinematicLoop { link: robot.links[unreached].name.clone() });
    }
    let frames = robot
        .links
        .iter()
        .zip(&placement)
        .map(|(l, p)| {
            let p = p.expect("all placed");
            Frame { name: l.name.clone(), body: p.body, placement: p.pose }
        })
        .collect();
    Model::new(&robot.name, joints, inertias, frames)
}
