"""Shared pytest fixtures: the repository root, the FMU folder build/fmus/, and the packager.

FMUs missing from build/fmus/ are built once per pytest run with
``cargo run --release --bin fmu-package -- --all --out build/fmus`` (scripts/test runs the
packager before pytest, so this only matters when pytest is run alone).
"""

from __future__ import annotations

import subprocess
import tomllib
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = REPO / "build" / "fmus"


def configured_identifiers() -> list[str]:
    """ModelIdentifiers of configs/*.toml with a ``model`` key (``identifier``, else ``model``)."""
    ids = []
    for path in sorted((REPO / "configs").glob("*.toml")):
        cfg = tomllib.loads(path.read_text())
        if "model" in cfg:
            ids.append(cfg.get("identifier", cfg["model"]))
    return ids


def run_packager(*args: str) -> None:
    """Runs the packager (builds the cdylib in release mode first); raises on failure."""
    cmd = ["cargo", "run", "--quiet", "--release", "--bin", "fmu-package", "--", *args]
    result = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{result.stdout}\n{result.stderr}")


def package_config(config: Path, out_dir: Path, resources_root: Path) -> None:
    """Packages one configuration into out_dir (no copy into modelDescription/)."""
    run_packager("--no-md", "--out", str(out_dir), "--resources-root", str(resources_root), str(config))


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO


@pytest.fixture(scope="session")
def fmu_dir() -> Path:
    """build/fmus/, with every configured FMU present (built if one is missing)."""
    if any(not (FMU_DIR / f"{i}.fmu").is_file() for i in configured_identifiers()):
        # the committed copies in modelDescription/ are left alone (test_model_description_copies)
        run_packager("--all", "--out", str(FMU_DIR), "--md-dir", str(REPO / "build" / "modelDescription"))
    return FMU_DIR


def pytest_generate_tests(metafunc):
    # a test taking `fmu_name` runs once per configured FMU
    if "fmu_name" in metafunc.fixturenames:
        metafunc.parametrize("fmu_name", configured_identifiers())
