"""Where the project's files are, relative to this package (<repo>/python/tandem_sim)."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
MODELS_DIR = REPO_ROOT / "models"
SCENES_DIR = REPO_ROOT / "scenes"
BUILD_DIR = REPO_ROOT / "build"

IIWA14_URDF = MODELS_DIR / "iiwa14.urdf"
PLANAR3_URDF = MODELS_DIR / "planar3.urdf"
PLANAR6_URDF = MODELS_DIR / "planar6.urdf"
