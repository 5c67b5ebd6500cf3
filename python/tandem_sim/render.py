"""Pictures of a scene: MuJoCo's offscreen renderer (EGL or OSMesa, headless) to PNG frames and an
animated GIF, with a matplotlib drawing of links and boxes where no OpenGL backend works."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Iterable

import mujoco
import numpy as np

HEADLESS_BACKENDS = ("egl", "osmesa")

_PROBE = """
import mujoco
m = mujoco.MjModel.from_xml_string('<mujoco><worldbody><light pos="0 0 2"/><geom type="box" size=".1 .1 .1"/></worldbody></mujoco>')
d = mujoco.MjData(m); mujoco.mj_forward(m, d)
r = mujoco.Renderer(m, 32, 32); r.update_scene(d); img = r.render(); r.close()
assert img.shape == (32, 32, 3) and img.max() > 0
print("ok")
"""


def probe_gl_backends(backends: Iterable[str] = HEADLESS_BACKENDS, timeout: float = 60.0) -> dict[str, str]:
    """Try each MUJOCO_GL backend in a fresh interpreter: {"egl": "ok", "osmesa": "<error>"}."""
    out = {}
    for name in backends:
        env = dict(os.environ, MUJOCO_GL=name)
        env.pop("PYOPENGL_PLATFORM", None)
        try:
            res = subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True, text=True, timeout=timeout)
            lines = (res.stderr.strip() or res.stdout.strip()).splitlines()
            out[name] = "ok" if res.returncode == 0 and "ok" in res.stdout else (lines[-1] if lines else "failed")
        except subprocess.TimeoutExpired:
            out[name] = f"timed out after {timeout} s"
    return out


# set once MuJoCo failed to make a rendering context in this process: a second attempt aborts the
# interpreter (a C++ static initialisation left half done), so never retry
_MJR_FAILED: str | None = None


def _backend_module(name: str):
    if name == "egl":
        from mujoco.egl import GLContext
    elif name == "osmesa":
        from mujoco.osmesa import GLContext
    else:
        from mujoco.glfw import GLContext
    return GLContext


def _working_context_class():
    """The GL context class mujoco.Renderer will use, switched to a headless backend when the one
    chosen at import (MUJOCO_GL) cannot open a context; returns (class, name) or (None, errors)."""
    from mujoco.rendering.classic import gl_context

    chosen = (getattr(gl_context, "_MUJOCO_GL", "") or "glfw").lower()
    if chosen in ("disable", "disabled", "off", "false", "0"):
        return None, f"MUJOCO_GL={chosen}: rendering disabled"
    if chosen in ("enable", "enabled", "on", "true", "1"):
        chosen = "glfw"
    order = [chosen] + [b for b in HEADLESS_BACKENDS if b != chosen]
    if chosen == "glfw" and not os.environ.get("DISPLAY"):
        order.remove("glfw")  # no X server: GLFW cannot open a window
    errors = []
    for name in order:
        try:
            cls = getattr(gl_context, "GLContext", None) if name == chosen else _backend_module(name)
            if cls is None:
                raise RuntimeError("rendering disabled (MUJOCO_GL)")
            ctx = cls(16, 16)
            ctx.make_current()
            ctx.free()
            gl_context.GLContext = cls
            return cls, name
        except Exception as exc:  # try the next backend
            errors.append(f"{name}: {exc}")
    return None, "; ".join(errors)


class SceneRenderer:
    """Offscreen frames of a model: MuJoCo's renderer if any GL backend works, else matplotlib.

    `backend` is then "egl", "osmesa", "glfw" (MuJoCo with that context) or "matplotlib"; `error`
    says why MuJoCo's renderer was not used.
    """

    def __init__(self, model: mujoco.MjModel, width: int = 640, height: int = 480, allow_fallback: bool = True):
        global _MJR_FAILED
        self.model = model
        self.width, self.height = width, height
        self._renderer = None
        self.backend = "matplotlib"
        self.error = _MJR_FAILED
        if _MJR_FAILED is None:
            cls, name = _working_context_class()
            if cls is None:
                self.error = name
            else:
                try:
                    self._renderer = mujoco.Renderer(model, height, width)
                    self.backend = name
                except Exception as exc:
                    self.error = _MJR_FAILED = f"{name}: {exc}"
        if self._renderer is None and not allow_fallback:
            raise RuntimeError(f"no OpenGL backend works here ({self.error})")

    def render(self, data: mujoco.MjData, camera: str | int = "overview") -> np.ndarray:
        """One RGB frame (height x width x 3, uint8) of `data` (kinematics must be current)."""
        if self._renderer is not None:
            cam = camera
            if isinstance(camera, str) and mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_CAMERA, camera) < 0:
                cam = -1
            self._renderer.update_scene(data, camera=cam)
            return self._renderer.render().copy()
        return draw_matplotlib(self.model, data, self.width, self.height)

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def render_trajectory(model: mujoco.MjModel, qpos: np.ndarray, out_dir: str | Path | None = None, *,
                      width: int = 640, height: int = 480, camera: str = "overview", every: int = 1,
                      prefix: str = "frame") -> tuple[list[np.ndarray], str]:
    """Frames of a recorded qpos sequence (rows x nq), every `every`-th row; PNGs into `out_dir` if
    given. Returns the frames and the backend that drew them."""
    from PIL import Image

    data = mujoco.MjData(model)
    frames = []
    if out_dir is not None:
        Path(out_dir).mkdir(parents=True, exist_ok=True)
    with SceneRenderer(model, width, height) as renderer:
        for i, row in enumerate(np.atleast_2d(qpos)[::every]):
            data.qpos[:] = row
            mujoco.mj_forward(model, data)
            img = renderer.render(data, camera)
            frames.append(img)
            if out_dir is not None:
                Image.fromarray(img).save(Path(out_dir) / f"{prefix}_{i:04d}.png")
        backend = renderer.backend
    return frames, backend


def save_png(frame: np.ndarray, path: str | Path) -> Path:
    from PIL import Image

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(frame).save(path)
    return Path(path)


def save_gif(frames: list[np.ndarray], path: str | Path, fps: float = 20.0) -> Path:
    """Animated GIF of the frames (Pillow)."""
    from PIL import Image

    if not frames:
        raise ValueError("save_gif: no frames")
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    images = [Image.fromarray(f).convert("P", palette=Image.Palette.ADAPTIVE, colors=192) for f in frames]
    images[0].save(path, save_all=True, append_images=images[1:], duration=int(round(1000.0 / fps)), loop=0,
                   optimize=False)
    return Path(path)


def _box_edges(center, rot, half) -> list[np.ndarray]:
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    world = corners @ rot.T + center
    edges = []
    for i in range(8):
        for j in range(i + 1, 8):
            if np.sum(np.abs(corners[i] - corners[j]) > 1e-12) == 1:
                edges.append(world[[i, j]])
    return edges


def draw_matplotlib(model: mujoco.MjModel, data: mujoco.MjData, width: int = 640, height: int = 480,
                    elev: float = 22.0, azim: float = -62.0) -> np.ndarray:
    """A line drawing without OpenGL: every body linked to its parent body, box geoms as wire boxes."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    dpi = 100
    fig = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_subplot(111, projection="3d")
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=1.0)
    for b in range(1, model.nbody):
        parent = model.body_parentid[b]
        if parent == 0:
            continue
        seg = np.array([data.xpos[parent], data.xpos[b]])
        ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color="tab:orange", lw=4, solid_capstyle="round")
        ax.scatter(*data.xpos[b], color="0.3", s=12)
    for g in range(model.ngeom):
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX and model.geom_bodyid[g] != 0:
            color = np.clip(model.geom_rgba[g][:3], 0.0, 1.0) * 0.85
            for e in _box_edges(data.geom_xpos[g], data.geom_xmat[g].reshape(3, 3), model.geom_size[g]):
                ax.plot(e[:, 0], e[:, 1], e[:, 2], color=color, lw=1.5)
    pts = data.xpos[1:]
    center = pts.mean(axis=0)
    span = max(np.ptp(pts, axis=0).max(), 0.5) / 2 + 0.1
    ax.set_xlim(center[0] - span, center[0] + span)
    ax.set_ylim(center[1] - span, center[1] + span)
    z0 = 0.0 if center[2] - span < 0.0 < center[2] else center[2] - span
    ax.set_zlim(z0, z0 + 2 * span)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    canvas.draw()
    img = np.asarray(canvas.buffer_rgba())[..., :3].copy()
    return img
