"""Batch sweeps of the MultiArmImpedance gains: a grid or a random sample of impedance parameters,
each run through the closed loop on the MuJoCo dual-iiwa14 plant, in parallel, into one table.

    from tandem_sim import sweep
    points = sweep.grid({"object_stiffness": [750, 1500, 3000], "internal_stiffness": [250, 1000]})
    rows = sweep.run(points)                         # local processes (one per core)
    rows = sweep.run(points, scheduler="tcp://host:8786")   # a Dask distributed cluster
    sweep.write_table(rows, "build/sweeps/sweep")    # sweep.csv and sweep.md

or `scripts/sweep --grid object_stiffness=750,1500,3000 --grid internal_stiffness=250,1000`.

The task of every run (`Task`): the controller's model of arm 1's virtual stick is `stick_error`
too long (so the grasp is strained and internal forces arise, as in scenario (b)), and the built-in
trajectory pushes the box `push` m along +y into the compliant plate (scenario (c)), in mode
"both" (object and internal-force impedance). The figures of a run, all but one from MuJoCo:

- `peak_internal_force_N`: the largest |squeeze| of the box by the two flanges, the signed
  s = ((f_1 - f_2) . x_o) / 2 from the wrist sensors (x_o the box's long axis; s > 0 pressing,
  s < 0 pulling), and `steady_internal_force_N` the mean of s over the last `tail` s;
  `predicted_internal_force_N` = -K_pI e / 2: the controller's model wants the flanges e further
  apart than they are, and at steady state each arm's internal impedance takes half of e, so the
  arms pull with that force; `peak_internal_force_controller_N` is the controller's own estimate
  max_k |f_Ik| (computed with the wrong stick).
- `steady_contact_force_N`: the plate's -K x - D x' (MuJoCo's slide joint) over the last `tail` s;
  `predicted_contact_force_N`: eq. 22 in series with the plate, K_pe K_p / (K_pe + K_p) d with d the
  desired depth of the box face in the plate; `contact_force_error_N` = steady - predicted.
- `tracking_error_mm`: the largest distance between the box (MuJoCo) and the desired position while
  the box is out of contact, and `final_angle_error_deg` the box's orientation error at the end.

Distributed runs: each worker needs this package and its dependencies (the repository checkout with
its .venv, started as `PYTHONPATH=python .venv/bin/dask worker tcp://host:8786`); the FMU is sent
with every task, so the workers need not build it.
"""

from __future__ import annotations

import csv
import hashlib
import itertools
import math
import os
import tempfile
import time as _time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np

from . import paths

FMU_PATH = paths.BUILD_DIR / "fmus" / "MultiArmImpedance.fmu"
SWEEP_DIR = paths.BUILD_DIR / "sweeps"

# sweepable parameters: name -> (FMU base name, how one number becomes its value, unit, description)
PARAMETERS = {
    "object_stiffness": ("object_impedance.stiffness_p.principal", "vec3", "N/m", "K_pe, eq. 22 (isotropic)"),
    "object_damping": ("object_impedance.damping_p", "diag3", "N.s/m", "D_pe, eq. 22 (isotropic)"),
    "object_mass_factor": ("object_impedance.alpha_p", "scalar", "1", "alpha_p: impedance mass alpha_p m_e"),
    "internal_stiffness": ("internal_impedance.stiffness_p.principal", "vec3", "N/m", "K_pI, eq. 26 (isotropic)"),
    "internal_damping": ("internal_impedance.damping_p", "diag3", "N.s/m", "D_pI, eq. 26 (isotropic)"),
    "internal_mass": ("internal_impedance.mass_p", "diag3", "kg", "M_pI, eq. 26 (isotropic)"),
}
# the table's figures, in column order, with units
FIGURES = [
    ("peak_internal_force_N", "N"), ("steady_internal_force_N", "N"), ("predicted_internal_force_N", "N"),
    ("peak_internal_force_controller_N", "N"), ("steady_contact_force_N", "N"), ("predicted_contact_force_N", "N"),
    ("contact_force_error_N", "N"), ("contact_force_error_rel", "1"), ("peak_contact_force_N", "N"),
    ("tracking_error_mm", "mm"), ("final_angle_error_deg", "deg"), ("peak_torque_ratio", "1"),
]
PLATE_SURFACE_Y = 0.125  # m, world y of the plate's surface (scenes/dual_iiwa14.xml)
BOX_HALF_Y = 0.075       # m, half the box's extent along y


@dataclass(frozen=True)
class Task:
    """What every run of a sweep does (see the module docstring); times in s, lengths in m."""

    stick_error: float = 0.005
    push: float = 0.08
    start: float = 0.2
    move: float = 0.8
    hold: float = 1.2
    tail: float = 0.3
    mode: str = "both"

    @property
    def duration(self) -> float:
        return self.start + self.move + self.hold


def fmu_parameters(point: Mapping[str, float]) -> dict:
    """FMU start values of one parameter set (names from PARAMETERS)."""
    out = {}
    for name, value in point.items():
        if name not in PARAMETERS:
            raise ValueError(f"unknown sweep parameter {name!r} (known: {', '.join(PARAMETERS)})")
        value = float(value)
        if not math.isfinite(value) or value <= 0.0:
            raise ValueError(f"sweep parameter {name} = {value} must be finite and > 0")
        fmu_name, shape, _, _ = PARAMETERS[name]
        if shape == "vec3":
            out[fmu_name] = [value] * 3
        elif shape == "diag3":
            out[fmu_name] = list((value * np.eye(3)).ravel())
        else:
            out[fmu_name] = value
    return out


def grid(values: Mapping[str, Sequence[float]]) -> list[dict]:
    """Every combination of the given values (the cartesian product, first name slowest)."""
    names = list(values)
    return [dict(zip(names, map(float, combo))) for combo in itertools.product(*(values[n] for n in names))]


def random_sample(ranges: Mapping[str, tuple[float, float]], count: int, seed: int = 0) -> list[dict]:
    """`count` points drawn log-uniformly in each [lo, hi] (gains span decades), reproducible by seed."""
    rng = np.random.default_rng(seed)
    for name, (lo, hi) in ranges.items():
        if not (0.0 < lo <= hi and math.isfinite(hi)):
            raise ValueError(f"range of {name}: need 0 < lo <= hi, got [{lo}, {hi}]")
    return [{n: float(math.exp(rng.uniform(math.log(lo), math.log(hi)))) for n, (lo, hi) in ranges.items()}
            for _ in range(count)]


# ------------------------------------------------------------------------------------------------
# one run
# ------------------------------------------------------------------------------------------------
_FMU_FILES: dict[str, Path] = {}


def _fmu_file(fmu: bytes | str | Path) -> Path:
    """A path to the FMU: given as a path, or as its bytes (written once per worker process)."""
    if not isinstance(fmu, (bytes, bytearray)):
        return Path(fmu)
    digest = hashlib.sha256(fmu).hexdigest()[:16]
    path = _FMU_FILES.get(digest)
    if path is None or not path.is_file():
        path = Path(tempfile.gettempdir()) / f"tandem_sweep_{os.getpid()}_{digest}" / "MultiArmImpedance.fmu"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(fmu)
        _FMU_FILES[digest] = path
    return path


def run_point(point: Mapping[str, float], task: Task = Task(), fmu: bytes | str | Path = FMU_PATH) -> dict:
    """One closed-loop run of `point` (sweep parameter -> value); returns the row: the parameters,
    the figures (FIGURES), `status` ("ok" or the error) and `wall_s`."""
    from .scenarios import multiarm as ma

    t0 = _time.perf_counter()
    row: dict = dict(point)
    try:
        params = {"mode": ma.MODES[task.mode], "arm1.stick": [0.15 + task.stick_error, 0.0, 0.0],
                  "trajectory.start_time": task.start, **ma.segments(([0.0, task.push, 0.0], [0.0, 0.0, 0.0], task.move)),
                  **fmu_parameters(point)}
        plant = ma.plant(plate=True)
        ctrl = ma.controller(params, name="sweep", fmu_path=_fmu_file(fmu), plant=plant)
        k_pe = (lambda ax, g: ax.T @ np.diag(g) @ ax)(ctrl.get("object_impedance.stiffness_p.axes").reshape(3, 3),
                                                      ctrl.get("object_impedance.stiffness_p.principal"))
        k_pi = (lambda ax, g: ax.T @ np.diag(g) @ ax)(ctrl.get("internal_impedance.stiffness_p.axes").reshape(3, 3),
                                                      ctrl.get("internal_impedance.stiffness_p.principal"))
        squeeze = []

        def measure(k, t, pl):
            f = [pl.flange_pose(j)[1] @ pl.wrenches()[j][:3] for j in range(2)]
            squeeze.append(ma.squeeze_force(f, pl.object_rotation()))

        rec = ma.closed_loop(plant, ctrl, task.duration, on_step=measure)
        ctrl.free()
        squeeze = np.asarray(squeeze)
        if not np.all(np.isfinite(rec["tau"])):
            raise RuntimeError("non-finite torques")
        tail = slice(-max(1, int(round(task.tail / ma.DT))), None)
        contact = -rec["plate_force"]
        plate = plant.geometry()["plate"]
        k_plate, k_obj = float(plate["stiffness"]), float(k_pe[1, 1])
        depth = (float(rec["object_pos"][0, 1]) + task.push + BOX_HALF_Y) - PLATE_SURFACE_Y
        predicted_contact = k_obj * k_plate / (k_obj + k_plate) * depth
        steady_contact = float(contact[tail].mean())
        free = contact <= 1e-6
        track = np.linalg.norm(rec["object_pos"] - rec["object.desired.position"], axis=1)
        row.update({
            "peak_internal_force_N": float(np.abs(squeeze).max()),
            "steady_internal_force_N": float(squeeze[tail].mean()),
            "predicted_internal_force_N": -float(k_pi[0, 0]) * task.stick_error / 2.0,
            "peak_internal_force_controller_N": float(np.maximum(rec["arm1.internal.force_norm"],
                                                                 rec["arm2.internal.force_norm"]).max()),
            "steady_contact_force_N": steady_contact,
            "predicted_contact_force_N": predicted_contact,
            "contact_force_error_N": steady_contact - predicted_contact,
            "contact_force_error_rel": steady_contact / predicted_contact - 1.0,
            "peak_contact_force_N": float(contact.max()),
            "tracking_error_mm": float(track[free].max() * 1e3) if free.any() else float("nan"),
            "final_angle_error_deg": ma.true_object_error(rec)[1],
            "peak_torque_ratio": float((np.abs(rec["tau"]) / plant.effort_limits[0]).max()),
            "status": "ok",
        })
    except Exception as e:  # a failed point is a row of the table, not the end of the sweep
        row.update({name: float("nan") for name, _ in FIGURES})
        row["status"] = f"{type(e).__name__}: {e}".replace("\n", " ")[:300]
    row["wall_s"] = _time.perf_counter() - t0
    return row


# ------------------------------------------------------------------------------------------------
# many runs
# ------------------------------------------------------------------------------------------------
def run(points: Sequence[Mapping[str, float]], task: Task = Task(), *, fmu: str | Path = FMU_PATH,
        scheduler: str | None = None, client=None, workers: int | None = None, progress: bool = True) -> list[dict]:
    """Runs every point; rows in the order of `points`, each with its `index`.

    Engine: `client` (a dask.distributed Client) or `scheduler` (its address, e.g. tcp://host:8786)
    for Dask; otherwise a pool of `workers` local processes (default: one per core)."""
    fmu_path = Path(fmu)
    if not fmu_path.is_file():
        raise FileNotFoundError(f"FMU {fmu_path} not found: build it with "
                                "cargo run --release --bin fmu-package -- --all --out build/fmus")
    for p in points:
        fmu_parameters(p)  # bad names or values fail here, before anything is sent
    fmu_bytes = fmu_path.read_bytes()
    rows: list[dict | None] = [None] * len(points)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(points), desc="sweep", unit="run")
    own_client = None
    try:
        if client is None and scheduler is not None:
            from distributed import Client

            client = own_client = Client(scheduler)
        if client is not None:
            from distributed import as_completed as dask_completed

            data = client.scatter(fmu_bytes, broadcast=True)
            futures = [client.submit(run_point, dict(p), task, data, pure=False, key=f"tandem-sweep-{i}-{os.getpid()}-{_time.time_ns()}")
                       for i, p in enumerate(points)]
            index = {f.key: i for i, f in enumerate(futures)}
            for fut in dask_completed(futures):
                rows[index[fut.key]] = fut.result()
                if bar:
                    bar.update()
        else:
            import multiprocessing as mp

            n = workers or os.cpu_count() or 1
            with ProcessPoolExecutor(max_workers=min(n, max(1, len(points))), mp_context=mp.get_context("spawn")) as pool:
                futures = {pool.submit(run_point, dict(p), task, fmu_bytes): i for i, p in enumerate(points)}
                for fut in as_completed(futures):
                    rows[futures[fut]] = fut.result()
                    if bar:
                        bar.update()
    finally:
        if bar:
            bar.close()
        if own_client is not None:
            own_client.close()
    return [{"index": i, **r} for i, r in enumerate(rows)]


def columns(rows: Sequence[Mapping]) -> list[str]:
    """index, the swept parameters (in first-seen order), the figures, status, wall_s."""
    names = []
    for r in rows:
        for k in r:
            if k in PARAMETERS and k not in names:
                names.append(k)
    return ["index", *names, *(n for n, _ in FIGURES), "status", "wall_s"]


def _fmt(x) -> str:
    if isinstance(x, float):
        return "nan" if not math.isfinite(x) else f"{x:.4g}"
    return str(x)


def markdown(rows: Sequence[Mapping], task: Task | None = None) -> str:
    """The table as GitHub markdown (units in the header), with the task described above it."""
    cols = columns(rows)
    units = {n: u for n, u in FIGURES}
    units.update({n: PARAMETERS[n][2] for n in PARAMETERS})
    units.update({"wall_s": "s"})
    head = [c if c in ("index", "status") else f"{c.removesuffix('_N').removesuffix('_mm').removesuffix('_deg')} ({units.get(c, '')})"
            for c in cols]
    lines = []
    if task is not None:
        lines += [f"Sweep of MultiArmImpedance on the MuJoCo dual-iiwa14 plant: mode {task.mode}, arm 1's stick "
                  f"{task.stick_error * 1e3:g} mm too long in the controller, push {task.push * 1e2:g} cm along +y "
                  f"into the plate over {task.move:g} s from t = {task.start:g} s, {task.duration:g} s in all; "
                  f"steady values over the last {task.tail:g} s.", ""]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(_fmt(r.get(c, "")) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def write_table(rows: Sequence[Mapping], stem: str | Path = SWEEP_DIR / "sweep", task: Task | None = None) -> tuple[Path, Path]:
    """Writes <stem>.csv and <stem>.md; returns both paths."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    cols = columns(rows)
    csv_path, md_path = stem.with_suffix(".csv"), stem.with_suffix(".md")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({c: (repr(r[c]) if isinstance(r.get(c), float) else r.get(c, "")) for c in cols})
    md_path.write_text(markdown(rows, task))
    return csv_path, md_path


def read_csv(path: str | Path) -> list[dict]:
    """The CSV back as rows (numbers as float, index as int)."""
    out = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            row = {}
            for k, v in r.items():
                if k == "index":
                    row[k] = int(v)
                elif k == "status":
                    row[k] = v
                else:
                    row[k] = float(v)
            out.append(row)
    return out


# ------------------------------------------------------------------------------------------------
# command line (scripts/sweep)
# ------------------------------------------------------------------------------------------------
DEFAULT_GRID = {"object_stiffness": [750.0, 1500.0, 3000.0], "internal_stiffness": [250.0, 500.0, 1000.0]}


def _pairs(items: Iterable[str], what: str) -> dict[str, str]:
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not value:
            raise SystemExit(f"--{what} {item!r}: expected NAME=VALUES")
        if name not in PARAMETERS:
            raise SystemExit(f"--{what} {item!r}: unknown parameter {name!r} (known: {', '.join(PARAMETERS)})")
        out[name] = value
    return out


def main(argv: Sequence[str] | None = None) -> int:
    import argparse

    ap = argparse.ArgumentParser(
        prog="scripts/sweep",
        description="Run a grid or random sample of MultiArmImpedance impedance parameters through the closed "
                    "loop on MuJoCo (stick error + push into the plate) and write one table.",
        epilog="parameters: " + "; ".join(f"{n} ({u}): {d}" for n, (_, _, u, d) in PARAMETERS.items()))
    ap.add_argument("--grid", action="append", default=[], metavar="NAME=V1,V2,..",
                    help="grid values of one parameter (repeat for a product grid; default "
                         + " x ".join(f"{n}={','.join(f'{v:g}' for v in vs)}" for n, vs in DEFAULT_GRID.items()) + ")")
    ap.add_argument("--random", type=int, default=0, metavar="N", help="N random points instead of a grid")
    ap.add_argument("--range", action="append", default=[], metavar="NAME=LO:HI",
                    help="log-uniform range of one parameter for --random (repeat)")
    ap.add_argument("--seed", type=int, default=0, help="seed of --random (default 0)")
    ap.add_argument("--scheduler", default=None, metavar="tcp://HOST:PORT",
                    help="run on this Dask distributed scheduler (default: local processes)")
    ap.add_argument("--workers", type=int, default=None, help="local processes (default: one per core)")
    ap.add_argument("--fmu", type=Path, default=FMU_PATH, help=f"controller FMU (default {FMU_PATH})")
    ap.add_argument("--out", type=Path, default=SWEEP_DIR / "sweep", help="table stem: writes STEM.csv and STEM.md")
    for f in ("stick_error", "push", "start", "move", "hold", "tail"):
        ap.add_argument(f"--{f.replace('_', '-')}", type=float, default=getattr(Task(), f), help=f"task {f} (default %(default)s)")
    ap.add_argument("--mode", default=Task().mode, choices=["positional", "object_impedance", "internal_impedance", "both"])
    args = ap.parse_args(argv)

    if args.random:
        ranges = {}
        for name, text in _pairs(args.range, "range").items():
            lo, sep, hi = text.partition(":")
            try:
                ranges[name] = (float(lo), float(hi))
            except ValueError:
                raise SystemExit(f"--range {name}={text}: expected LO:HI") from None
        if not ranges:
            raise SystemExit("--random needs at least one --range NAME=LO:HI")
        points = random_sample(ranges, args.random, args.seed)
    else:
        values = {n: [float(v) for v in text.split(",")] for n, text in _pairs(args.grid, "grid").items()} or DEFAULT_GRID
        points = grid(values)
    task = Task(args.stick_error, args.push, args.start, args.move, args.hold, args.tail, args.mode)
    engine = f"Dask scheduler {args.scheduler}" if args.scheduler else f"{args.workers or os.cpu_count()} local processes"
    print(f"{len(points)} runs of {task.duration:g} s on {engine}", flush=True)
    t0 = _time.perf_counter()
    rows = run(points, task, fmu=args.fmu, scheduler=args.scheduler, workers=args.workers)
    wall = _time.perf_counter() - t0
    csv_path, md_path = write_table(rows, args.out, task)
    print(markdown(rows))
    failed = [r for r in rows if r["status"] != "ok"]
    print(f"{len(rows) - len(failed)} of {len(rows)} runs ok in {wall:.1f} s; wrote {csv_path} and {md_path}")
    return 1 if failed else 0


if __name__ == "__main__":
    raise SystemExit(main())
