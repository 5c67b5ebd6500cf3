"""Command line of the cell tools (scripts/cell): one line on stderr and status 2 for a bad cell."""

from __future__ import annotations

import argparse
import sys

from .spec import CellError


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="scripts/cell", description="From a cell file to a verified controller FMU")
    ap.add_argument("command", choices=["check", "solve", "build", "verify", "demo"])
    ap.add_argument("cell", help="the cell file (TOML; see cells/TEMPLATE.toml)")
    ap.add_argument("--only", action="append", default=None, help="verify: run only this scenario (repeatable)")
    args = ap.parse_args(argv)
    try:
        if args.command == "check":
            from .robots import load_robots, summary
            from .spec import load_cell

            cell = load_cell(args.cell)
            for arm in load_robots(cell):
                print(summary(arm))
            o = cell.object
            print(f"object: {o.shape} {o.size.round(4).tolist()} m, {o.mass:g} kg, home {o.xyz.tolist()} m")
            print(f"{cell.name}: {len(cell.arms)} arms, OK")
        elif args.command == "solve":
            from .build import home
            from .solve import posture_report

            h = home(args.cell)
            print(posture_report(h.geo, h.postures))
            for arm, tau, loaded in zip(h.cell.arms, h.holding, h.geo.robots):
                share = abs(tau) / loaded.robot.effort_limits()
                print(f"{arm.name}: holding torque {tau.round(2).tolist()} N m, at most {100 * share.max():.0f} % of effort")
        elif args.command == "build":
            from .build import build

            out = build(args.cell)
            for key in ("controller", "plant", "scene", "ssp"):
                print(f"{key}: {out[key]}")
        elif args.command == "verify":
            from .verify import verify

            report = verify(args.cell, only=args.only)
            for s in report["scenarios"]:
                verdict = "MEASURED" if s["passed"] is None else "PASS" if s["passed"] else "FAIL"
                print(f"{verdict} {s['name']}: {s['summary']}")
            print(f"{'PASSED' if report['passed'] else 'FAILED'}: report in {report['dir']}")
            return 0 if report["passed"] else 1
        elif args.command == "demo":
            from .demo import demo

            for path in demo(args.cell):
                print(path)
    except CellError as e:
        print(f"cell: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
