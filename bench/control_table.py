"""Markdown tables of scripts/bench-control from its raw outputs in build/bench/ (see there)."""

import glob
import os
import statistics
import sys

CASE = "inner_loop/dual_iiwa14"
# the full controller step: tandem's case and the peers' row
FULL_CASE = "dual_iiwa14/both"
FULL_PEER = "full_step/dual_iiwa14"


def rows(path):
    out, checks = {}, {}
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        key, *vals = line.split()
        if key == "check":
            checks = dict(zip(vals[::2], map(float, vals[1::2])))
        else:
            out[key] = [float(v) for v in vals]
    return out, checks


def header(path):
    return open(path).readline().lstrip("# ").strip()


def us(ns):
    return f"{ns / 1000:.2f}"


def comparison(ours, case, peers, peer_case, py, py_check, tandem_label, py_label):
    """The table of tandem (one column per round) against the C++ peer of the same rounds and the
    Python peer (against tandem's last round)."""
    print("| implementation | median µs (rounds) | p99 µs | ratio to tandem | max \\|τ − τ_tandem\\| N.m |")
    print("|---|---|---|---|---|")
    t_med = [o[case][0] for o in ours]
    c_med = [p[0][peer_case][0] for p in peers]
    ratios = [c / t for c, t in zip(c_med, t_med)]
    print(f"| {tandem_label} | {', '.join(us(x) for x in t_med)} | "
          f"{us(statistics.median(o[case][1] for o in ours))} | 1 | — |")
    print(f"| Pinocchio C++ (Eigen, -O3) | {', '.join(us(x) for x in c_med)} | "
          f"{us(statistics.median(p[0][peer_case][1] for p in peers))} | "
          f"{', '.join(f'{r:.2f}x' for r in ratios)} | {max(p[1]['max_abs_tau_diff'] for p in peers):.1e} |")
    print(f"| {py_label} | {us(py[peer_case][0])} | {us(py[peer_case][1])} | "
          f"{py[peer_case][0] / t_med[-1]:.0f}x (vs the last round) | {py_check['max_abs_tau_diff']:.1e} |")


def main():
    d = sys.argv[1]
    ours = [rows(p)[0] for p in sorted(glob.glob(os.path.join(d, "control.tandem.*.txt")))]
    peer_files = sorted(glob.glob(os.path.join(d, "control.peer.*.txt")))
    peers = [rows(p) for p in peer_files]
    py, py_check = rows(os.path.join(d, "control.python.txt"))
    lat = rows(os.path.join(d, "control.latency.txt"))[0]
    n = len(ours)
    print(f"## Control step: tandem vs Pinocchio (same run, {n} alternating rounds)\n")
    print("Dual iiwa14, inner-loop step of both arms (FK, J, twist, J̇q̇, M, C q̇ + g, Cholesky, Λ, σ_min, τ),")
    print("same model, same inputs (one 1 s period replayed). Median of the per-sample mean (1001 samples of")
    print("100 steps; Python 201 x 20), µs per step; ratio = peer / tandem, per round, same round.\n")
    comparison(ours, CASE, peers, CASE, py, py_check, "tandem (Rust, fixed-size kernel)", "Pinocchio Python + numpy")
    print()
    print(f"({header(peer_files[0])}; {header(os.path.join(d, 'control.python.txt'))})\n")
    full_files = sorted(glob.glob(os.path.join(d, "control.peer_full.*.txt")))
    if full_files:
        full(d, ours, full_files)

    print("## Control steps and fmi2DoStep\n")
    print("Table protocol (median and p99 of per-sample means, median over rounds) and a latency run")
    print(f"({header(os.path.join(d, 'control.latency.txt'))}), µs.\n")
    print("| case | table median | table p99 | latency median | latency p99 | latency p99.9 | latency max |")
    print("|---|---|---|---|---|---|---|")
    for case in ours[0]:
        med = statistics.median(o[case][0] for o in ours)
        p99 = statistics.median(o[case][1] for o in ours)
        l = lat.get(case)
        lat_cols = " | ".join(us(x) for x in l[:4]) if l else "— | — | — | —"
        print(f"| {case} | {us(med)} | {us(p99)} | {lat_cols} |")
    if len(sys.argv) > 3 and sys.argv[2] == "--scaling":
        scaling(sys.argv[3], d)


def full(d, ours, full_files):
    peers = [rows(p) for p in full_files]
    py, py_check = rows(os.path.join(d, "control.python_full.txt"))
    print(f"### Full controller step (same run, {len(ours)} alternating rounds)\n")
    print("Dual iiwa14, `MultiArmController::step_command` in mode both (the step without the diagnostic outputs,")
    print("which the peers do not form either; `dual_iiwa14/both+diagnostics` below is `step`): input checks, both arms'")
    print("kinematics and dynamics,")
    print("wrench filters, object pose from the arms, W and W† (h_e, h_I), object impedance, closed chain, internal")
    print("impedances, both inner loops, torque and rate limits, the state carried across steps. The peers build the")
    print("controller from the configured parameters (ZOH by their own matrix exponential) and replay the same period;")
    print("max |τ − τ_tandem| over a cold run of it. µs per step; ratio = peer / tandem, per round, same round.\n")
    comparison(ours, FULL_CASE, peers, FULL_PEER, py, py_check, "tandem (Rust, `dual_iiwa14/both`)",
               "Pinocchio Python + numpy + scipy")
    print()
    checks = [p[1] for p in peers] + [py_check]
    if all("max_abs_reference_diff" in c for c in checks):
        print("Intermediate results tandem reports, over the same cold run: object and arm reference poses (m and")
        print(f"quaternion components) to {max(c['max_abs_reference_diff'] for c in checks):.1e}, filtered wrist wrenches "
              f"h_k to {max(c['max_abs_wrench_diff'] for c in checks):.1e} N or N.m.\n")
    print(f"({header(full_files[0])}; {header(os.path.join(d, 'control.python_full.txt'))})\n")


def scaling(path, d):
    data, _ = rows(path)
    print("\n## Scaling (mode both, full controller step)\n")
    print("| case | arms | joints per arm | median µs | µs per arm | µs per arm-joint |")
    print("|---|---|---|---|---|---|")
    joints = {"iiwa14": 7, "iiwa14_6dof": 6, "chain12": 12}
    pts = []
    for case, (med, _p99, _mn) in data.items():
        k, kind = case.split("/")[1].split("x", 1)
        arms, nj = int(k), joints[kind]
        pts.append((arms, nj, med))
        print(f"| {case} | {arms} | {nj} | {us(med)} | {us(med / arms)} | {med / arms / nj / 1000:.3f} |")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.5))
        by_arms = sorted((a, m) for a, j, m in pts if j == 7)
        a1.plot([a for a, _ in by_arms], [m / 1000 for _, m in by_arms], "o-")
        a1.set_xlabel("arms (iiwa14)")
        a1.set_ylabel("step, µs")
        by_j = sorted((j, m) for a, j, m in pts if a == 2)
        a2.plot([j for j, _ in by_j], [m / 1000 for _, m in by_j], "o-")
        a2.set_xlabel("joints per arm (2 arms)")
        a2.set_ylabel("step, µs")
        for ax in (a1, a2):
            ax.set_ylim(bottom=0)
            ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(d, "scaling.png"), dpi=120)
        print("\n![scaling](scaling.png)")
    except ImportError:
        pass


if __name__ == "__main__":
    main()
