//! Proves that no dynamics algorithm touches the heap once `Data::new` has allocated the
//! workspace: every call below is the first of its kind after `Data::new` (no warm-up), on every
//! shipped arm and on the branched test tree, counted by a per-thread counting allocator.

#[path = "../common/alloc_counter.rs"]
mod alloc_counter;

use alloc_counter::{assert_no_heap, count_heap_ops};
use nalgebra::DMatrix;
use std::hint::black_box;
use std::path::PathBuf;
use tandem::dynamics::*;
use tandem::linalg::cholesky_solve_in_place;

#[global_allocator]
static ALLOCATOR: alloc_counter::CountingAllocator = alloc_counter::CountingAllocator;

fn load(rel: &str) -> Model {
    load_urdf_file(&PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(rel)).unwrap()
}

fn check_model(rel: &str, frame: &str) {
    let model = load(rel);
    let f = model.frame_id(frame).unwrap();
    let n = model.nv;
    let q: Vec<f64> = (0..n).map(|i| 0.3 - 0.17 * i as f64).collect();
    let v: Vec<f64> = (0..n).map(|i| 0.5 + 0.1 * i as f64).collect();
    let a: Vec<f64> = (0..n).map(|i| -1.0 + 0.4 * i as f64).collect();
    let mut jac = DMatrix::zeros(6, n);
    let mut rhs = vec![1.0; n];
    let mut data = Data::new(&model);
    let what = |alg: &str| format!("{alg} on {rel}");

    assert_no_heap(&what("forward_kinematics"), || {
        forward_kinematics(&model, &mut data, &q)
    });
    assert_no_heap(&what("forward_velocities"), || {
        forward_velocities(&model, &mut data, &v)
    });
    assert_no_heap(&what("frame_jacobian"), || {
        frame_jacobian(&model, &data, f, &mut jac)
    });
    let body = model.frames[f].body;
    let point = data.frame_pose[f].pos;
    assert_no_heap(&what("point_jacobian"), || {
        point_jacobian(&model, &data, body, &point, &mut jac)
    });
    assert_no_heap(&what("frame_bias_acceleration"), || {
        black_box(frame_bias_acceleration(&model, &data, f))
    });
    assert_no_heap(&what("frame_velocity"), || {
        black_box(frame_velocity(&model, &data, f))
    });
    assert_no_heap(&what("rnea"), || {
        rnea(&model, &mut data, &q, &v, &a);
    });
    assert_no_heap(&what("crba"), || {
        crba(&model, &mut data, &q);
    });
    assert_no_heap(&what("nonlinear_effects"), || {
        nonlinear_effects(&model, &mut data, &q, &v);
    });
    assert_no_heap(&what("gravity"), || {
        gravity(&model, &mut data, &q);
    });
    assert_no_heap(&what("compute_all_terms"), || {
        compute_all_terms(&model, &mut data, &q, &v)
    });
    assert_no_heap(
        &what("factor_mass_matrix + cholesky_solve_in_place"),
        || {
            factor_mass_matrix(&mut data).unwrap();
            cholesky_solve_in_place(&data.mass_chol, &mut rhs);
        },
    );
    let tau = data.tau.as_slice().to_vec();
    assert_no_heap(&what("forward_dynamics"), || {
        forward_dynamics(&model, &mut data, &q, &v, &tau).unwrap();
    });
    // a whole control step, repeated
    assert_no_heap(&what("control step x100"), || {
        for k in 0..100 {
            let qk = black_box(&q);
            compute_all_terms(&model, &mut data, qk, &v);
            frame_jacobian(&model, &data, f, &mut jac);
            black_box(frame_bias_acceleration(&model, &data, f));
            factor_mass_matrix(&mut data).unwrap();
            rhs.fill(k as f64);
            cholesky_solve_in_place(&data.mass_chol, &mut rhs);
        }
    });
    assert!(data.ddq.iter().all(|x| x.is_finite()) && rhs.iter().all(|x| x.is_finite()));
}

#[test]
fn iiwa14_algorithms_do_not_allocate() {
    check_model("models/iiwa14.urdf", "iiwa_link_ee");
}

#[test]
fn planar3_algorithms_do_not_allocate() {
    check_model("models/planar3.urdf", "tip");
}

#[test]
fn planar6_algorithms_do_not_allocate() {
    check_model("models/planar6.urdf", "tip");
}

#[test]
fn branched_tree_algorithms_do_not_allocate() {
    check_model("tests/dynamics/urdf/tree.urdf", "sensor");
}

#[test]
fn the_counter_sees_allocations_reallocations_and_frees() {
    // positive control: without it, a broken counter would make every test above pass
    let (_, ops) = count_heap_ops(|| {
        let mut v: Vec<u64> = Vec::with_capacity(1);
        v.extend([1, 2, 3, 4, 5]);
        drop(v);
    });
    assert_eq!((ops.allocs, ops.reallocs, ops.frees), (1, 1, 1), "{ops:?}");
    let (_, ops) = count_heap_ops(|| Data::new(&load("models/planar3.urdf")));
    assert!(ops.allocs > 10, "Data::new allocates its buffers: {ops:?}");
}

#[test]
fn counts_are_per_thread() {
    let spawn_and_allocate = |n: usize| {
        std::thread::scope(|s| {
            s.spawn(move || {
                count_heap_ops(|| {
                    for i in 0..n {
                        black_box(vec![i; 10]);
                    }
                })
                .1
            })
            .join()
            .unwrap()
        })
    };
    spawn_and_allocate(0); // first spawn of the process may cache settings on the heap
    let (inner_none, spawn_only) = count_heap_ops(|| spawn_and_allocate(0));
    let (inner_many, spawn_busy) = count_heap_ops(|| spawn_and_allocate(100));
    assert_eq!(inner_none.allocs, 0);
    assert_eq!(
        inner_many.allocs, 100,
        "the other thread counts its own allocations"
    );
    // this thread pays for spawning only, not for the 100 allocations of the other thread
    assert!(
        spawn_busy.allocs < spawn_only.allocs + 50,
        "{spawn_busy:?} vs {spawn_only:?}"
    );
}
