//! Evaluates the dynamics core on states read as JSON from stdin and prints the results as JSON.
//! Used by the Python cross-checks against MuJoCo and Pinocchio, so that they test the real crate.
//!
//! Input:  {"urdf": path, "frame": name, "gravity": [gx, gy, gz]?, "states": [{"q": [..], "v": [..], "a": [..]}]}
//! Output: [{"M": [[..]], "nle": [..], "gravity": [..], "tau": [..], "J": [[..] x 6], "dJdq": [6],
//!           "position": [3], "rotation": [[3] x 3], "qdd": [..]}]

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
    states: Vec<State>,
}

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| m.row(i).iter().copied().collect()).collect()
}

fn main() {
    let mut input = String::new();
    std::io::stdin().read_to_string(&mut input).expect("stdin");
    let req: Request = serde_json::from_str(&input).expect("request JSON");
    let mut model = load_urdf_file(std::path::Path::new(&req.urdf)).unwrap_or_else(|e| panic!("{e}"));
    if let Some(g) = req.gravity {
        model.gravity = Vec3::new(g[0], g[1], g[2]);
    }
    let frame = model.frame_id(&req.frame).unwrap_or_else(|e| panic!("{e}"));
    let mut data = Data::new(&model);
    let mut out = Vec::new();
    for s in &req.states {
        let tau = rnea(&model, &mut data, &s.q, &s.v, &s.a).as_slice().to_vec();
        let m = rows(crba(&model, &mut data, &s.q));
        let nle = nonlinear_effects(&model, &mut data, &s.q, &s.v).as_slice().to_vec();
        let g = gravity(&model, &mut data, &s.q).as_slice().to_vec();
        forward_kinematics(&model, &mut data, &s.q);
        forward_velocities(&model, &mut data, &s.v);
        let mut jac = nalgebra::DMatrix::zeros(6, model.nv);
        frame_jacobian(&model, &data, frame, &mut jac);
        let dj = frame_bias_acceleration(&model, &data, frame);
        let pose = data.frame_pose[frame];
        let qdd = forward_dynamics(&model, &mut data, &s.q, &s.v, &tau).expect("M positive definite").as_slice().to_vec();
        out.push(json!({
            "M": m, "nle": nle, "gravity": g, "tau": tau, "J": rows(&jac),
            "dJdq": dj.as_slice(), "position": pose.pos.as_slice(),
            "rotation": (0..3).map(|i| (0..3).map(|j| pose.rot[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "qdd": qdd,
        }));
    }
    println!("{}", serde_json::to_string(&out).expect("JSON"));
}
