"""tandem_sim: the Python harness of tandem (MuJoCo plants, closed loops, plots, rendering).

Import with `sys.path.insert(0, "<repo>/python")`. Importing the package selects MuJoCo's headless
EGL renderer unless MUJOCO_GL is already set (it must be chosen before mujoco is imported).
"""

import os as _os

_os.environ.setdefault("MUJOCO_GL", "egl")

from . import paths  # noqa: E402
from .loop import Recorder, run_loop  # noqa: E402
from .plant import ArmPlant, DualArmPlant, PlanarArmPlant, Plant  # noqa: E402

__all__ = ["paths", "Plant", "ArmPlant", "PlanarArmPlant", "DualArmPlant", "run_loop", "Recorder"]
