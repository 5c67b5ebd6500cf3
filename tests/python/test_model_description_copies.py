"""The copies in modelDescription/ are what the packager generates today.

scripts/test and the fmu_dir fixture package with ``--md-dir build/modelDescription``, so a test run
never refreshes the committed copies; this test then compares each packaged FMU's description with
its committed copy. A stale copy (the variable table or a configuration changed, the copy was not
regenerated) fails here with the command that refreshes it.
"""

from __future__ import annotations

import difflib
import re
import zipfile

from conftest import REPO

# the packaging time is the only field that may differ between two packagings of the same model
DATE = re.compile(r'generationDateAndTime="[^"]*"')


def normalised(xml: str) -> str:
    return DATE.sub('generationDateAndTime=""', xml)


def test_committed_model_description_matches_the_packaged_fmu(fmu_dir, fmu_name):
    with zipfile.ZipFile(fmu_dir / f"{fmu_name}.fmu") as z:
        packaged = z.read("modelDescription.xml").decode("utf-8")
    copy = REPO / "modelDescription" / f"{fmu_name}.xml"
    assert copy.is_file(), f"{copy} is missing: run `cargo run --release --bin fmu-package -- --all` and commit it"
    committed = copy.read_text(encoding="utf-8")
    if normalised(committed) != normalised(packaged):
        diff = "".join(
            difflib.unified_diff(
                normalised(committed).splitlines(keepends=True),
                normalised(packaged).splitlines(keepends=True),
                fromfile=f"modelDescription/{fmu_name}.xml (committed)",
                tofile=f"{fmu_name}.fmu (packaged now)",
                n=1,
            )
        )
        raise AssertionError(
            f"modelDescription/{fmu_name}.xml is stale: run `cargo run --release --bin fmu-package -- --all` "
            f"and commit modelDescription/\n{diff[:4000]}"
        )
