"""Every FMU the project builds passes fmpy's validation and fmutool's conformity check; so does
the layer's probe FMU, which uses all four variable types, a calculated parameter and an output
with initial="calculated" (an InitialUnknown)."""

from __future__ import annotations

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import package_config

PROBE_CONFIG = 'model = "Fmi2Probe"\nidentifier = "Fmi2Probe"\nn = 3\nnote_file = "note.txt"\n'


@pytest.fixture(scope="session")
def probe_fmu(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("probe")
    (d / "note.txt").write_text("a note")
    (d / "Fmi2Probe.toml").write_text(PROBE_CONFIG)
    package_config(d / "Fmi2Probe.toml", d / "out", d)
    return d / "out" / "Fmi2Probe.fmu"


def fmutool() -> str:
    exe = Path(sys.executable).parent / "fmutool"
    return str(exe) if exe.exists() else shutil.which("fmutool")


def check_with_fmutool(fmu: Path) -> None:
    out = subprocess.run([fmutool(), "-input", str(fmu), "-check"], capture_output=True, text=True)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert not [line for line in text.splitlines() if line.startswith("ERROR")], text
    assert "This FMU seems to be compliant with FMI-2.0." in text, text
    assert "No semantic error against the FMI-2 standard." in text, text


def test_fmpy_validate(fmu_dir, fmu_name):
    problems = validate_fmu(str(fmu_dir / f"{fmu_name}.fmu"))
    assert problems == []


def test_fmutool_check(fmu_dir, fmu_name):
    check_with_fmutool(fmu_dir / f"{fmu_name}.fmu")


def test_probe_validates(probe_fmu):
    assert validate_fmu(str(probe_fmu)) == []
    check_with_fmutool(probe_fmu)
    md = read_model_description(str(probe_fmu))
    types = {v.type for v in md.modelVariables}
    assert types == {"Real", "Integer", "Boolean", "String"}
    assert {u.variable.name for u in md.initialUnknowns} == {"gain2", "y0"}


def test_fmu_layout_and_capabilities(fmu_dir, fmu_name):
    path = fmu_dir / f"{fmu_name}.fmu"
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        assert all(i.compress_type == zipfile.ZIP_DEFLATED for i in z.infolist())
    for required in ["modelDescription.xml", f"binaries/linux64/{fmu_name}.so", "resources/config.toml", "documentation/index.html"]:
        assert required in names
    md = read_model_description(str(path))
    cs = md.coSimulation
    assert cs.modelIdentifier == fmu_name
    assert md.variableNamingConvention == "structured"
    assert md.generationTool.startswith("tandem ")
    assert md.generationDateAndTime
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canBeInstantiatedOnlyOncePerProcess
    assert not cs.canInterpolateInputs and not cs.providesDirectionalDerivative
    assert [c for c in md.logCategories] and all(v.description for v in md.modelVariables)
