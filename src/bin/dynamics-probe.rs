//! Evaluates the dynamics core on states read as JSON from stdin and prints the results as JSON.
//! Used by the Python cross-checks against MuJoCo and Pinocchio, so that they test the real crate.
//!
//! Input:  {"urdf": path, "frame": name, "gravity": [gx, gy, gz]?, "states": [{"q": [..], "v": [..], "a": [..]}],
//!          "describe": false?}
//! Output: [{"M": [[..]], "nle": [..], "gravity": [..], "tau": [..], "J": [[..] x 6], "dJdq": [6],
//!           "position": [3], "rotation": [[3] x 3], "qdd": [..],
//!           "all_terms": {"M", "nle", "gravity", "J", "dJdq"} from `compute_all_terms`}], in the
//!         model's joint order;
//!         with "describe": true instead what a user needs to check a robot (keys sorted, stable):
//!         {"robot": name, "nv": n, "joints": [names], "frames": [names],
//!          "joint_details": [{"name", "type": "revolute" | "continuous" | "prismatic",
//!                             "lower", "upper" (rad or m), "effort" (N m or N), "velocity" (rad/s or m/s)}],
//!          "total_mass": kg (every link, those welded to the base included),
//!          "links": [{"name", "mass": kg, "moved_by": movable joint carrying it, null if on the base}],
//!          "frame": the requested frame,
//!          "chain": [{"joint", "type", "parent", "child"}] from the root link to the frame's link,
//!                   fixed joints included};
//!         a limit that is absent (continuous joint, URDF effort or velocity 0) is null.
//! Numbers are read with round-trip precision (17 digits give back the same f64).
//! A bad request or model, a frame that does not exist, or a non-finite result (JSON has no
//! NaN or infinity) prints one line on stderr and exits with status 2; errors of the URDF or the frame start with its path, and an unknown frame's
//! ends with "frame '<name>' does not exist; known frames: <a>, <b>, ..." (python/tandem_sim/cell
//! relies on it).

use serde::Deserialize;
use serde_json::json;
use std::io::Read;
use tandem::dynamics::*;

#[derive(Deserialize)]
struct State {
    q: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
}

#[derive(Deserialize)]
struct Request {
    urdf: String,
    frame: String,
    gravity: Option<[f64; 3]>,
    #[serde(default)]
    states: Vec<State>,
    #[serde(default)]
    describe: bool,
}

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| m.row(i).iter().copied().collect())
        .collect()
}

fn fail(message: String) -> ! {
    eprintln!("dynamics-probe: {message}");
    std::process::exit(2)
}

/// The `"describe": true` answer. Link masses, URDF joint types and fixed joints are not kept in
/// the `Model` (fixed links are merged), so they are read from the URDF that `model` was loaded
/// from, which the defensive loader has accepted.
fn describe(model: &Model, path: &std::path::Path, frame: usize) -> serde_json::Value {
    let text =
        std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    let robot = urdf_rs::read_from_string(&text)
        .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    let kind = |j: &urdf_rs::Joint| format!("{:?}", j.joint_type).to_lowercase();
    let urdf_joint = |name: &str| {
        robot
            .joints
            .iter()
            .find(|j| j.name == name)
            .expect("a model joint is a URDF joint")
    };
    let joint_details: Vec<_> = model
        .joints
        .iter()
        .map(|j| {
            let l = &j.limits;
            // infinite limits serialise as null
            json!({"name": j.name, "type": kind(urdf_joint(&j.name)), "lower": l.lower, "upper": l.upper,
                   "effort": l.effort, "velocity": l.velocity})
        })
        .collect();
    let links: Vec<_> = robot
        .links
        .iter()
        .map(|l| {
            let body = model.frame_id(&l.name).ok().and_then(|f| model.frames[f].body);
            json!({"name": l.name, "mass": l.inertial.mass.value, "moved_by": body.map(|b| &model.joints[b].name)})
        })
        .collect();
    // walk from the frame's link up its parent joints to the root
    let mut chain = Vec::new();
    let mut link = model.frames[frame].name.as_str();
    while let Some(j) = robot.joints.iter().find(|j| j.child.link == link) {
        chain.push(json!({"joint": j.name, "type": kind(j), "parent": j.parent.link, "child": j.child.link}));
        link = &j.parent.link;
    }
    chain.reverse();
    json!({
        "robot": model.name,
        "nv": model.nv,
        "joints": model.joints.iter().map(|j| &j.name).collect::<Vec<_>>(),
        "frames": model.frames.iter().map(|f| &f.name).collect::<Vec<_>>(),
        "joint_details": joint_details,
        "total_mass": robot.links.iter().map(|l| l.inertial.mass.value).sum::<f64>(),
        "links": links,
        "frame": model.frames[frame].name,
        "chain": chain,
    })
}

fn main() {
    let mut input = String::new();
    if let Err(e) = std::io::stdin().read_to_string(&mut input) {
        fail(format!("cannot read stdin: {e}"));
    }
    let req: Request =
        serde_json::from_str(&input).unwrap_or_else(|e| fail(format!("bad request JSON: {e}")));
    let path = std::path::Path::new(&req.urdf);
    let mut model = load_urdf_file(path).unwrap_or_else(|e| fail(e.to_string()));
    let frame = model.frame_id(&req.frame).unwrap_or_else(|e| {
        let known: Vec<&str> = model.frames.iter().map(|f| f.name.as_str()).collect();
        fail(format!(
            "{}: {e}; known frames: {}",
            path.display(),
            known.join(", ")
        ))
    });
    if req.describe {
        println!("{}", describe(&model, path, frame));
        return;
    }
    if let Some(g) = req.gravity {
        model.gravity = Vec3::new(g[0], g[1], g[2]);
    }
    let mut data = Data::new(&model);
    let mut jac = nalgebra::DMatrix::zeros(6, model.nv);
    let mut out = Vec::new();
    for (k, s) in req.states.iter().enumerate() {
        for (name, x) in [("q", &s.q), ("v", &s.v), ("a", &s.a)] {
            if x.len() != model.nv {
                fail(format!(
                    "state {k}: '{name}' has {} entries, the model {} joints",
                    x.len(),
                    model.nv
                ));
            }
        }
        let tau = rnea(&model, &mut data, &s.q, &s.v, &s.a)
            .as_slice()
            .to_vec();
        let m = rows(crba(&model, &mut data, &s.q));
        let nle = nonlinear_effects(&model, &mut data, &s.q, &s.v)
            .as_slice()
            .to_vec();
        let g = gravity(&model, &mut data, &s.q).as_slice().to_vec();
        forward_kinematics(&model, &mut data, &s.q);
        forward_velocities(&model, &mut data, &s.v);
        frame_jacobian(&model, &data, frame, &mut jac);
        let rows_j = rows(&jac);
        let dj = frame_bias_acceleration(&model, &data, frame);
        let pose = data.frame_pose[frame];
        let qdd = match forward_dynamics(&model, &mut data, &s.q, &s.v, &tau) {
            Ok(qdd) => qdd.as_slice().to_vec(),
            Err(e) => fail(format!("state {k}: forward dynamics: {e}")),
        };
        // the fused pass of a control step, from a fresh workspace
        let mut fresh = Data::new(&model);
        compute_all_terms(&model, &mut fresh, &s.q, &s.v);
        frame_jacobian(&model, &fresh, frame, &mut jac);
        let all_terms = json!({
            "M": rows(&fresh.mass_matrix), "nle": fresh.nle.as_slice(), "gravity": fresh.gravity_torque.as_slice(),
            "J": rows(&jac), "dJdq": frame_bias_acceleration(&model, &fresh, frame).as_slice(),
        });
        out.push(json!({
            "M": m, "nle": nle, "gravity": g, "tau": tau, "J": rows_j,
            "dJdq": dj.as_slice(), "position": pose.pos.as_slice(),
            "rotation": (0..3).map(|i| (0..3).map(|j| pose.rot[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "qdd": qdd, "all_terms": all_terms,
        }));
    }
    // json! turns a non-finite number into null, which no result has otherwise
    for (k, state) in out.iter().enumerate() {
        if let Some(path) = null_at(state) {
            fail(format!(
                "state {k}: the result {} is not finite (JSON cannot carry it)",
                path.trim_start_matches('.')
            ));
        }
    }
    println!("{}", serde_json::to_string(&out).expect("JSON"));
}

/// Where the first null of `v` is, as `.key[i]...`.
fn null_at(v: &serde_json::Value) -> Option<String> {
    use serde_json::Value;
    match v {
        Value::Null => Some(String::new()),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, x)| null_at(x).map(|p| format!("[{i}]{p}"))),
        Value::Object(o) => o
            .iter()
            .find_map(|(key, x)| null_at(x).map(|p| format!(".{key}{p}"))),
        _ => None,
    }
}
