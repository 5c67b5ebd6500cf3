"""A user's own cell, from robot descriptions to a verified controller FMU: `python -m tandem_sim.cell
<check|solve|build|verify|demo> CELL.toml` (scripts/cell). See cells/TEMPLATE.toml and docs/cells.md."""
