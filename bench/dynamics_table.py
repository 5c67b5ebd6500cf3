"""Formats the runs of scripts/bench-dynamics as a markdown table (tandem vs Pinocchio C++).

Usage: python bench/dynamics_table.py <out_dir> [--criterion]   (reads tandem.*.txt, peer.*.txt,
python.txt and, with --criterion, criterion's estimates of the same run). Per kernel, the median of the per-round medians.
"""

import json
import math
import platform
import statistics
import sys
from pathlib import Path

# kernel, what it computes, Pinocchio calls that do the same work (the fastest is the peer)
ROWS = [
    ("fk", "forward kinematics (tandem: joints, axes, all 10 link frames)", ["fk"], "forwardKinematics + updateFramePlacement"),
    ("jacobian", "FK + 6x7 flange Jacobian, world axes", ["jacobian"], "computeFrameJacobian(LOCAL_WORLD_ALIGNED)"),
    ("jdotqdot", "FK + velocities + J̇q̇ of the flange", ["jdotqdot"], "forwardKinematics(q, v, 0) + getFrameClassicalAcceleration"),
    ("rnea", "inverse dynamics τ = M q̈ + C q̇ + g", ["rnea"], "rnea"),
    ("crba", "joint-space inertia M", ["crba", "crba_local"], "crba (faster of WORLD/LOCAL; upper triangle only)"),
    ("cholesky", "factor M and solve once", ["cholesky"], "cholesky::decompose + cholesky::solve"),
    ("nle", "C q̇ + g", ["nle"], "nonLinearEffects"),
    ("gravity", "g", ["gravity"], "computeGeneralizedGravity"),
    ("all_terms", "M, C q̇ + g and g", ["all_terms", "compute_all_terms"], "crba + nonLinearEffects + computeGeneralizedGravity, or computeAllTerms"),
    ("forward_dynamics", "q̈ = M⁻¹(τ − C q̇ − g)", ["forward_dynamics", "forward_dynamics_crba"], "aba, or crba + nonLinearEffects + cholesky"),
    ("control_step", "one controller step: FK, J, J̇q̇, C q̇ + g, M (fused)", ["control_step"], "forwardKinematics(q, v, 0) + classical acc. + computeJointJacobians + getFrameJacobian + nonLinearEffects + crba"),
]
SUM = ["fk", "jacobian", "jdotqdot", "rnea", "crba"]


def read_runs(files):
    """{kernel: [median per round]} and the check line of the first file."""
    medians, check = {}, None
    for f in files:
        for line in f.read_text().splitlines():
            if line.startswith("#") or not line.strip():
                continue
            name, *rest = line.split()
            if name == "check_tau":
                check = check or [float(x) for x in rest]
                continue
            medians.setdefault(name, []).append(float(rest[0]))
    return {k: statistics.median(v) for k, v in medians.items()}, check


def pick(results, names):
    found = [(results[n], n) for n in names if n in results]
    return min(found) if found else (math.nan, "")


def main(out: Path, with_criterion: bool):
    ours, our_check = read_runs(sorted(out.glob("tandem.*.txt")))
    peer, peer_check = read_runs(sorted(out.glob("peer.*.txt")))
    python, _ = read_runs([out / "python.txt"]) if (out / "python.txt").exists() else ({}, None)
    rounds = len(list(out.glob("tandem.*.txt")))
    if our_check is None or peer_check is None:
        sys.exit("missing check_tau lines: did both programs run?")
    err = max(abs(a - b) / max(abs(b), 1e-12) for a, b in zip(our_check, peer_check))
    if not err < 1e-9:
        sys.exit(f"tandem and the Pinocchio peer disagree on RNEA at the benchmark state (rel. {err:.1e})")
    crit = {}
    for k, *_ in ROWS if with_criterion else []:
        est = Path("target/criterion/iiwa14") / k / "new" / "estimates.json"
        if est.exists():
            crit[k] = json.loads(est.read_text())["median"]["point_estimate"]

    cpu = next((l.split(":", 1)[1].strip() for l in Path("/proc/cpuinfo").read_text().splitlines() if l.startswith("model name")), platform.processor())
    lines = [
        f"KUKA iiwa 14 (7 DOF), one state, ns per call: median over {rounds} rounds of the median of 1001 samples x 100 calls;",
        f"{cpu}, {platform.system()} {platform.release()}; both sides -O3 for baseline x86-64 (no -march=native).",
        "",
        "| kernel | computes | tandem (ns) | Pinocchio C++ (ns) | tandem / Pinocchio | Pinocchio Python (ns) |" + (" tandem criterion (ns) |" if crit else ""),
        "|---|---|---:|---:|---:|---:|" + ("---:|" if crit else ""),
    ]
    for k, what, names, _ in ROWS:
        t = ours.get(k, math.nan)
        p, chosen = pick(peer, names)
        py, _ = pick(python, names)
        extra = f" {crit[k]:.0f} |" if k in crit else (" |" if crit else "")
        lines.append(f"| {k} | {what} | {t:.0f} | {p:.0f} | {t / p:.2f} | {py:.0f} |" + extra)
    t_sum = sum(ours[k] for k in SUM)
    p_sum = sum(pick(peer, n)[0] for k, _, n, _ in ROWS if k in SUM)
    lines.append(f"| FK + J + J̇q̇ + RNEA + CRBA | sum of the five separate kernels above | {t_sum:.0f} | {p_sum:.0f} | {t_sum / p_sum:.2f} | |" + (" |" if crit else ""))
    lines += ["", "Pinocchio calls timed per row (the faster where two are listed):", ""]
    for k, _, names, calls in ROWS:
        chosen = pick(peer, names)[1]
        lines.append(f"- {k}: {calls}" + (f" → {chosen}" if len(names) > 1 else ""))
    if "binding_overhead" in python:
        lines += ["", f"Pinocchio's Python figures include the binding overhead of every call (here "
                  f"{python['binding_overhead']:.0f} ns to read `model.nv` through the bindings on this machine; several calls per kernel)."]
    if crit:
        lines += ["", "The criterion column (`cargo bench --bench dynamics`, median of its samples) uses samples of "
                  "up to milliseconds, which on a shared machine include preemption; the protocol columns use "
                  "samples of at most 0.3 ms."]
    print("\n".join(lines))


if __name__ == "__main__":
    main(Path(sys.argv[1]), "--criterion" in sys.argv[2:])
