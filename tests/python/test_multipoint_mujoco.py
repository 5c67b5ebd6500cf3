"""The multi-point impedance FMUs (Tsuji et al.) on MuJoCo through fmpy, at the plants' 1 ms step:
the paper's Section 5 (stick pictures, tracking error, virtual-point deviation), the null-space
torque, an external force at the end effector against eq. 2, the acceleration sources of eq. 16,
the Fig. 3 rank classes on planar6 and the spatial case on iiwa14.

Every figure is measured on MuJoCo (positions, Jacobians, J̇q̇ by mj_jacDot, the acceleration each
step used, M(q)), not taken from the controller. The figures go to
build/reports/multipoint/summary.json, the pictures to build/reports/multipoint/*.png; the same
runs: scripts/reproduce-multipoint.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "python"))

from tandem_sim.scenarios import multipoint as mp  # noqa: E402

DT = 1e-3


@pytest.fixture(scope="module")
def fmus(fmu_dir):
    """build/fmus/ with both multi-point FMUs (packaged by conftest if missing)."""
    for path in (mp.PLANAR_FMU, mp.IIWA_FMU):
        assert path.parent.resolve() == fmu_dir.resolve() and path.is_file(), path
    return fmu_dir


@pytest.fixture(scope="module")
def section5(fmus):
    return mp.section5()


def test_section5_conventional_vs_multi_point(section5):
    conv, multi = section5["conventional"], section5["multi_point"]
    mp.write_summary("section5", {k: v for k, v in section5.items() if k != "_runs"})
    print(f"\nconventional: {conv}\nmulti-point:  {multi}")
    for name, r in (("conventional", conv), ("multi-point", multi)):
        assert r["faults"] == [0] and r["saturated_steps"] == 0, name
        # eq. 2 holds at every step on MuJoCo's dynamics (the controller's URDF model and MuJoCo's
        # compiled model agree to round-off): measured ~5e-12
        assert r["eq2_residual_rel_max"] < 1e-9, (name, r["eq2_residual_rel_max"])
        # the FMU's dX output is the deviation measured on MuJoCo
        assert r["fmu_vs_mujoco_dx_max"] < 1e-12, name
        # both follow the 0.25 m circle; the error is the sampled loop's (1 ms hold, semi-implicit
        # Euler): measured 4.4 mm / 2.5 mm at up to 1.5 m/s, < 2 % of the radius
        assert r["ee_error_max_m"] < 5e-3, (name, r["ee_error_max_m"])
        assert r["ee_error_final_m"] < 5e-3, name
        assert r["min_singularity_measure"] > 1e-3, "away from the damped band of Λ"
    # joint 3: held in y by the multi-point law (measured 0.16 mm), wandering under conventional
    # control (0.37 m), while it travels freely along x
    assert multi["joint3_y_dev_max_m"] < 1e-3
    assert conv["joint3_y_dev_max_m"] > 0.1
    assert conv["joint3_y_dev_max_m"] > 100 * multi["joint3_y_dev_max_m"]
    assert multi["joint3_x_range_m"] > 0.4
    assert multi["rank_classes"] == [2], "J_c square and full rank: the non-singular class"
    assert conv["rank_classes"] == [0]
    for png in ("fig5_conventional_sticks.png", "fig6_multipoint_sticks.png", "section5_errors.png"):
        p = mp.REPORT_DIR / png
        assert p.is_file() and p.stat().st_size > 10_000, p


def test_mujoco_rk4_matches_the_zero_order_hold_level(fmus):
    """With MuJoCo's RK4 integrator (torque still held over 1 ms) the tracking error drops from the
    semi-implicit Euler level to the zero-order-hold level of the Rust closed loop (RK4 plant on
    the dynamics core: 0.571 / 0.406 mm, joint-3 y 0.371 m / 10.3 µm)."""
    r = mp.integrator_check()
    mp.write_summary("section5_rk4_integrator", r)
    print(f"\n{r}")
    assert r["conventional"]["ee_error_max_m"] < 1e-3 and r["multi_point"]["ee_error_max_m"] < 1e-3
    assert r["multi_point"]["joint3_y_dev_max_m"] < 3e-5
    assert r["conventional"]["joint3_y_dev_max_m"] > 0.1


def test_null_space_torque_leaves_the_end_effector_alone(section5):
    ns = section5["null_space"]
    # τ_add = τ(multi-point) − τ(conventional) at the same inputs: J M⁻¹ τ_add = 0 with MuJoCo's
    # M(q) and task Jacobian (relative to |J| |M⁻¹ τ_add|; measured 2e-13) while τ_add is large
    assert ns["J_Minv_tau_add_rel_max"] < 1e-10, ns
    assert ns["tau_add_max_Nm"] > 1.0
    # in closed loop the end-effector paths of the two modes differ only by the discretisation
    # error of the sampled loop: the gap is of the size of the tracking error and halves with
    # the step (first order), so it vanishes in the continuous-time limit
    cl = mp.null_space_closed_loop(section5["_runs"])
    mp.write_summary("null_space", {"instantaneous": ns, "closed_loop": cl})
    print(f"\n{ns}\n{cl}")
    one = cl["dt_1ms"]
    assert one["ee_path_gap_max_m"] < 1.2 * max(one["ee_error_max_conventional_m"], one["ee_error_max_multi_point_m"])
    assert 0.4 < cl["gap_ratio_half_step"] < 0.6, cl["gap_ratio_half_step"]


def test_external_force_follows_the_target_impedance(fmus):
    """A constant world force on link 3 at the tip (xfrc_applied), end effector held: dX follows
    M_e dẌ + B_e dẊ + K_e dX = F_e (eq. 2, polar) with and without the sub-task.

    Tolerances: eq. 2 holds exactly at every step (residual from MuJoCo's accelerations ~1e-13).
    The trajectory is the sampled loop's: the torque held over Δt and MuJoCo's semi-implicit
    Euler step change a mode of natural frequency ω by O(ω Δt) of its amplitude against the
    continuous response: ω Δt = 4.9 % for φ (ω = 48.9 rad/s), 0.5 % for r (ω = 5 rad/s); the
    same recursion sampled as MuJoCo integrates leaves only the curvature of the polar map
    (measured < 0.2 %), bounded here by 0.5 %."""
    r = mp.external_force()
    mp.write_summary("external_force", r)
    print(f"\n{r}")
    omega_dt = np.array([np.sqrt(32.25 / 13.5e-3), np.sqrt(5.0 / 0.2)]) * DT
    for name in ("conventional", "multi_point"):
        x = r[name]
        assert x["faults"] == [0], name
        assert x["eq2_residual_rel_max"] < 1e-9, name
        assert x["fmu_dx_gap_max"] < 1e-12, name
        assert np.all(np.array(x["error_vs_continuous_target_rel"]) < omega_dt), (name, x)
        assert np.all(np.array(x["error_vs_sampled_target_rel"]) < 5e-3), (name, x)
        # at 1.5 s both axes have settled (r: critically damped at 5 rad/s, 0.5 % left)
        np.testing.assert_allclose(x["final_deviation"], x["steady_state_F_over_K"], rtol=1e-2)
    # the sub-task does not change the end-effector response (gap: the discretisation's, 2e-5)
    assert max(r["mode_gap_rel"]) < 1e-3
    # while the multi-point law still holds joint 3 in y against the push
    assert r["multi_point"]["joint3_y_dev_max_m"] < 1e-2 * r["conventional"]["joint3_y_dev_max_m"]


def test_joint_torque_sensing_replaces_the_force_input(fmus):
    """The end-effector force from the joint torques (ee.sensing.source = 1: ee.force NaN, MuJoCo's
    link-side torques on joint_torque) gives the response of the measured force: the same push from
    0.1 s, dX at 1.5 s within 0.1 % of the measured run's (measured 0.014 %, 0.049 %), and both
    F/K of eq. 2 within 1 % (r, critically damped at 5 rad/s, has 0.75 % left)."""
    r = mp.external_force_joint_torque()
    mp.write_summary("external_force_joint_torque", r)
    print(f"\n{r}")
    for name in ("measured", "joint_torque"):
        x = r[name]
        assert x["faults"] == [0] and x["status_bits"] == 0, (name, x)
        np.testing.assert_allclose(x["final_deviation"], x["steady_state_F_over_K"], rtol=1e-2)
    assert max(r["gap_rel"]) < 1e-3, r["gap_rel"]


def test_acceleration_sources(fmus):
    """q̈ of eq. 16 from the model (solves the algebraic loop), from MuJoCo's acceleration of the
    previous step (the ddq input), or by filtered differentiation of q̇: the model source realises
    eq. 14 (eq. 18) exactly; the delayed or filtered ones cannot, and below ≈ 200 Hz the
    inertia-shaping loop of the null space goes unstable (as the Rust closed loop predicts)."""
    rows = mp.acceleration_sources()
    mp.write_summary("acceleration_sources", rows)
    table = mp.acceleration_table(rows)
    (mp.REPORT_DIR / "acceleration_sources.md").write_text(table + "\n")
    print("\n" + table)
    by = {r["source"].split(" (")[0]: r for r in rows}
    model, inp = by["model"], by["input"]
    assert model["stable"] and model["eq14_residual_rel_max"] < 1e-9
    assert inp["stable"] and 5 * model["joint3_y_dev_max_m"] < inp["joint3_y_dev_max_m"] < 1e-2
    assert inp["eq14_residual_rel_max"] > 1e-2, "a one-step-old q̈ cannot realise eq. 14 exactly"
    for c in ("filtered 400 Hz", "filtered 250 Hz"):
        assert by[c]["stable"] and by[c]["joint3_y_dev_max_m"] < 2e-2, by[c]
    for c in ("filtered 200 Hz", "filtered 100 Hz"):
        assert not by[c]["stable"], by[c]
    # the end-effector impedance stays exact whatever the source, as long as nothing saturates (the
    # limits take the unstable sub-task's torque first, so even the unstable sources keep eq. 2)
    for r in rows:
        if r["saturated_steps"] == 0:
            assert r["eq2_residual_rel_max"] < 1e-9, r
            if r["stable"]:
                assert r["ee_error_max_m"] < 5e-3, r


def test_fig3_rank_classes_on_planar6(fmus, tmp_path):
    """Fig. 3's four cases through the FMU on MuJoCo's planar6 under a push on the first virtual
    point and on the end effector: the rank_class output, eq. 2 exact in all four, eq. 14 exact
    only in the redundant and non-singular cases (Theorem 1)."""
    r = mp.fig3(tmp_path)
    mp.write_summary("fig3_planar6", r)
    for key, x in r.items():
        print(f"\n{key}: {x}")
        assert x["rank_classes"] == [x["expected_class"]], key
        assert x["faults"] == [0] and x["saturated_steps"] == 0, key
        assert x["max_abs_dq"] < 3.0, key
        assert x["eq2_residual_rel_max"] < 1e-9, key
        if key.startswith(("a_", "b_")):
            assert x["eq14_residual_rel_max"] < 1e-9, key
        else:
            assert x["eq14_residual_rel_max"] > 1e-3, key


def test_iiwa14_elbow_held_in_a_plane(fmus):
    """iiwa14 pose task, elbow held along world y: the flange moves 0.15 m out of the arm's plane,
    then a 5 N push on the flange, then a 10 N push on the elbow."""
    r = mp.iiwa14_case()
    mp.write_summary("iiwa14", r)
    print(f"\n{r}")
    conv, multi = r["conventional"], r["multi_point"]
    assert multi["rank_classes"] == [2] and multi["faults"] == [0] and multi["saturated_steps"] == 0
    # elbow in its plane during the motion (eq. 14 exact: measured 1e-16 m) and not without the
    # sub-task (16 mm)
    assert multi["elbow_y_dev_motion_max_m"] < 1e-6
    assert conv["elbow_y_dev_motion_max_m"] > 1e-3
    # the pushed elbow yields like its 300 N/m spring: 10 N / 300 N/m = 33 mm
    assert abs(multi["elbow_y_dev_elbow_push_max_m"] - 10.0 / 300.0) < 0.2 * 10.0 / 300.0
    # end-effector impedance unchanged: the flange's response to its own push is eq. 2's (the
    # 0.6 % is the sampled loop's, ω Δt = 1.7 %) and the same in both modes; the elbow push
    # reaches the flange only without eq. 13's cancellation
    assert r["flange_push_vs_eq2_rel"]["multi_point"] < 0.017
    assert r["flange_push_mode_gap_rel"] < 1e-3
    assert r["flange_motion_dev_mode_gap_m"] < 1e-5
    assert multi["flange_dev_elbow_push_max_m"] < 1e-4
    assert conv["flange_dev_elbow_push_max_m"] > 10 * multi["flange_dev_elbow_push_max_m"]
    assert multi["orientation_dev_max_rad"] < 1e-3
    # stable: at rest 0.5 s after the elbow push
    assert multi["final_speed_rad_s"] < 0.05


# seed of the plant's link factors U(0.9, 1.1): 0.98, 1.04, 0.96 ... (the worst of seeds 1-5, 18)
PERTURB_SEED = 4


def test_observer_on_a_perturbed_plant(fmus):
    """Section 5 (multi-point, model q̈) on a MuJoCo plant whose link masses and inertias are off the
    controller's URDF by seeded factors U(0.9, 1.1): eq. 8's d̂ takes up the model error. Measured:
    end-effector error 22.6 mm off, 2.5 mm with the FMU's default 200 rad/s (nominal plant 2.3 mm);
    joint 3 0.19 / 0.16 mm."""
    bw = mp.make_fmu(mp.PLANAR_FMU, "probe").start("observer.bandwidth")
    assert bw == 200.0, "the shipped default"
    off = mp.section5_metrics(mp.planar_run(1, name="off", perturb=PERTURB_SEED, observer=0.0))
    rec = mp.planar_run(1, name="on", perturb=PERTURB_SEED, observer=float(bw))
    on = mp.section5_metrics(rec)
    nominal = mp.section5_metrics(mp.planar_run(1, name="nom", observer=float(bw)))
    rows = {k: {f: r[f] for f in ("ee_error_max_m", "joint3_y_dev_max_m", "saturated_steps")}
            for k, r in (("observer_off", off), ("observer_on", on), ("nominal_observer_on", nominal))}
    rows["link_factors"] = rec["link_factors"]
    mp.write_summary("perturbed_observer", rows)
    print(f"\n{rows}")
    assert 11e-3 < off["ee_error_max_m"] < 45e-3, off["ee_error_max_m"]
    assert on["ee_error_max_m"] < 5e-3 and on["joint3_y_dev_max_m"] < 1e-3, on
    assert on["faults"] == [0] and on["saturated_steps"] == 0
    # on the nominal plant the observer leaves the Section 5 figures (2.49 / 0.157 mm off) alone
    assert nominal["ee_error_max_m"] < 5e-3 and nominal["joint3_y_dev_max_m"] < 0.3e-3, nominal
    # d̂ is of the size of the model error: |ΔM q̈ + Δn| on links ±4 %, not of the torque limits
    d = np.abs(rec["out:disturbance"]).max()
    assert 0.05 < d < 5.0, d


def test_observer_stabilises_the_measured_acceleration_source(fmus):
    """With q̈ from MuJoCo's last step (the ddq input) and every link x0.9 the null-space
    inertia-shaping loop diverges without d̂ (end effector off by 0.31 m, 352 saturated steps);
    with the default 200 rad/s it tracks within 2.2 mm (joint 3 1.7 mm)."""
    off = mp.section5_metrics(mp.planar_run(1, name="qoff", source=1, perturb=0.9, observer=0.0))
    on = mp.section5_metrics(mp.planar_run(1, name="qon", source=1, perturb=0.9, observer=200.0))
    mp.write_summary("perturbed_measured_acceleration", {
        k: {f: r[f] for f in ("ee_error_max_m", "joint3_y_dev_max_m", "saturated_steps")}
        for k, r in (("observer_off", off), ("observer_on", on))})
    print(f"\noff {off['ee_error_max_m']:.4f} m, on {on['ee_error_max_m'] * 1e3:.3f} mm, "
          f"joint 3 {on['joint3_y_dev_max_m'] * 1e3:.3f} mm")
    assert off["ee_error_max_m"] > 0.1 and off["saturated_steps"] > 100
    assert on["ee_error_max_m"] < 5e-3 and on["saturated_steps"] == 0, on
    assert on["joint3_y_dev_max_m"] < 4e-3, on


def test_subtask_gives_way_near_the_rank_loss_of_jc(fmus):
    """The circle's centre at y = 0.45 with joint 3 held at y = 0.30: at the top link 3 is vertical
    and J_c = [J_v; J] loses rank. The sub-task fades out below σ_min(J_c) = jc_sigma_threshold
    and gives way to the torque limits, so the end effector keeps its impedance (measured 2.3 mm;
    the issue's 1.9 m with the per-joint clamp); joint 3 is let go (0.49 m) and taken back after."""
    r = mp.high_circle()
    m, rec = r["metrics"], r["rec"]
    status = rec["out:status"].astype(int)
    scale = rec["out:subtask_scale"]
    lines = [x[2] for x in rec["messages"]]
    entry = [x for x in lines if "J_c approaches rank loss" in x]
    exit_ = [x for x in lines if "J_c away from rank loss" in x]
    reduced = [x for x in lines if "sub-task torque reduced" in x]
    mp.write_summary("high_circle", {"ee_error_max_m": m["ee_error_max_m"], "joint3_y_dev_max_m": m["joint3_y_dev_max_m"],
                                     "saturated_steps": m["saturated_steps"], "log": entry + exit_ + reduced})
    print(f"\nee {m['ee_error_max_m'] * 1e3:.3f} mm, joint 3 {m['joint3_y_dev_max_m'] * 1e3:.1f} mm, "
          f"saturated {m['saturated_steps']}\n" + "\n".join(entry + exit_ + reduced))
    assert m["ee_error_max_m"] < 5e-3, m["ee_error_max_m"]
    assert m["faults"] == [0]
    # given up (s w = 0) while link 3 passes the vertical, whole again at the end
    assert scale.min() < 1e-6 and scale[-1] == 1.0
    assert np.any(status & 4) and np.any(status & 16) and not np.any(status & 8)
    assert status[-1] == 0
    # one entry and one exit line each, the entry before the top of the circle (t ≈ 1 s)
    assert len(entry) == 1 and len(exit_) == 1 and len(reduced) == 1, lines
    t_in = float(entry[0].split("t = ")[1].split(" s")[0])
    assert 0.3 < t_in < 1.0, t_in
    # the end effector never needed more than the limits allow; joint 3 released, then recovered
    assert m["saturated_steps"] < 20
    assert m["joint3_y_dev_max_m"] > 0.1 and abs(m["joint3_y_deviation"][-1]) < 1e-3
