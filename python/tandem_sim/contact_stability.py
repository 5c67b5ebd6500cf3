"""Why the box chatters against the plate with a fast wrist-sensor filter: a linear model of the
loop "measured-wrench compensation Jᵀh through a first-order filter, sampled at Ts" against a
stiff contact, and its stability bound on the filter cutoff.

Model (one axis, the push direction y; the arms and the rigidly held box move together):
  arms' task-space inertia Λ (Σ_k Λ_k,yy, both arms), box m_o, plate m_p on its spring K_p, D_p,
  contact k_c, d_c between box and plate (kept closed: the linearisation of a pressed contact).
  Inner loop (eq. 8, task space): Λ (ẍ − a) = h_f − h, a = −k_V ẋ − k_P x (reference fixed),
  box m_o ẍ = h − F_c, so (Λ + m_o) ẍ = u − F_c with u = Λ a + h_f the force commanded at t_k and
  held over [t_k, t_k + Ts]; the sensor reads h = m_o ẍ + F_c = (m_o u⁻ + Λ F_c)/(Λ + m_o), u⁻
  the force held over the previous period (what MuJoCo's and MultiArmPlant's sensors report at t_k).
  Filter: h_f,k = h_f,k−1 + g (h_k − h_f,k−1), g = 1 − exp(−2π f_c Ts).
With ideal compensation (h_f = h) the contact force cancels out of the arms' motion; the filter lag
and the sample of delay turn that cancellation into positive feedback of the contact force near
the contact resonance. The exact one-period map of this linear system (matrix exponential with a
zero-order hold) has spectral radius < 1 iff the loop is stable; `bound()` finds the largest
stable cutoff by bisection.

    python -m tandem_sim.contact_stability          (from python/)
"""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
from scipy.linalg import expm

TS = 1e-3
# MuJoCo scene scenes/dual_iiwa14.xml: Λ_yy = 4.97 kg per arm at the home pose (6x6 operational-space
# inertia of the flange), box 3 kg, plate 0.5 kg on 5000 N/m, 50 N s/m; box-plate contact solref
# (0.002 s, 1): reference acceleration −b v − k r with k = 1/0.002², b = 2/0.002 acting on the
# contact's effective mass m_p (m_o + Λ)/(m_p + m_o + Λ)
MUJOCO = dict(lam=2 * 4.97, m_o=3.0, m_p=0.5, k_p=5000.0, d_p=50.0, kp=900.0, kv=60.0)
# configs/MultiArmImpedance.toml object impedance along y: α_p = 1.5, D_pe = 150 N s/m, K_pe = 1500 N/m
OBJECT_IMPEDANCE = dict(alpha=1.5, damping=150.0, stiffness=1500.0)
PLANT = dict(MUJOCO)  # MultiArmPlant: same masses and gains, penalty contact 4 corners x (1e6 N/m, 500 N s/m)


def mujoco_contact(lam=MUJOCO["lam"], m_o=MUJOCO["m_o"], m_p=MUJOCO["m_p"], timeconst=0.002, dampratio=1.0):
    """Equivalent spring and damper of MuJoCo's soft contact (solref) on its effective mass (N/m, N s/m)."""
    m_eff = m_p * (m_o + lam) / (m_p + m_o + lam)
    return m_eff / (timeconst**2 * dampratio**2), m_eff * 2.0 / timeconst


def period_map(cutoff_hz: float, k_c: float, d_c: float, lam: float, m_o: float, m_p: float, k_p: float, d_p: float,
               kp: float, kv: float, ts: float = TS, compensation: bool = True, impedance: dict | None = OBJECT_IMPEDANCE
               ) -> np.ndarray:
    """One-period map of z = [x, ẋ, x_p, ẋ_p, h_f, u⁻, Δ, Δ̇, a_r⁻] at the ticks (SI units): box
    and plate positions and velocities, filtered wrench, force held over the last period, object
    impedance offset Δ = p_d − p_r and its rate (eq. 20, desired at rest), the last reference
    acceleration. `impedance=None`: positional (p_r = p_d)."""
    g = -math.expm1(-2 * math.pi * cutoff_hz * ts) if cutoff_hz > 0 else 1.0
    n = 9
    e = np.eye(n)
    m = lam + m_o
    # continuous part with u held: s = [x, v, xp, vp, u]
    a = np.zeros((5, 5))
    a[0, 1] = 1.0
    a[1] = [-k_c / m, -d_c / m, k_c / m, d_c / m, 1.0 / m]
    a[2, 3] = 1.0
    a[3] = [k_c / m_p, d_c / m_p, -(k_c + k_p) / m_p, -(d_c + d_p) / m_p, 0.0]
    phi = expm(a * ts)
    # tick: the sensor reads h = (m_o u⁻ + Λ F_c)/(Λ + m_o), F_c = k_c (x − x_p) + d_c (ẋ − ẋ_p)
    fc = k_c * (e[0] - e[2]) + d_c * (e[1] - e[3])
    h = (m_o * e[5] + lam * fc) / m
    hf = (1 - g) * e[4] + g * h
    if impedance is not None:
        # exact ZOH step of α m Δ̈ + D Δ̇ + K Δ = u_p, u_p = h_f − m_o a_r⁻ (impedance.rs, g = 0 on y)
        mi, di, ki = impedance["alpha"] * m_o, impedance["damping"], impedance["stiffness"]
        ai = np.array([[0.0, 1.0, 0.0], [-ki / mi, -di / mi, 1.0 / mi], [0.0, 0.0, 0.0]])
        pi = expm(ai * ts)
        up = hf - m_o * e[8]
        d_new = pi[0, 0] * e[6] + pi[0, 1] * e[7] + pi[0, 2] * up
        dd_new = pi[1, 0] * e[6] + pi[1, 1] * e[7] + pi[1, 2] * up
        ar = -(up - di * dd_new - ki * d_new) / mi
        pr, vr = -d_new, -dd_new
    else:
        d_new, dd_new, ar, pr, vr = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    acc = ar + kv * (vr - e[1]) + kp * (pr - e[0])
    u = lam * acc + (hf if compensation else 0.0)
    tick = np.vstack([e[:4], u])          # z -> [x, v, xp, vp, u] at the start of the period
    out = np.zeros((n, n))
    out[:4] = (phi @ tick)[:4]
    out[4] = hf
    out[5] = u
    out[6] = d_new
    out[7] = dd_new
    out[8] = ar
    return out


def spectral_radius(cutoff_hz: float, k_c: float, d_c: float, **model) -> tuple[float, float]:
    """Largest |eigenvalue| of the period map and the frequency of that mode (Hz)."""
    ev = np.linalg.eigvals(period_map(cutoff_hz, k_c, d_c, **model))
    i = int(np.argmax(np.abs(ev)))
    return float(abs(ev[i])), float(abs(np.angle(ev[i])) / (2 * math.pi * TS))


def bound(k_c: float, d_c: float, lo: float = 0.1, hi: float = 1000.0, **model) -> float:
    """Largest cutoff (Hz) below which the loop is stable (bisection on a log scale)."""
    if spectral_radius(hi, k_c, d_c, **model)[0] < 1.0:
        return math.inf
    if spectral_radius(lo, k_c, d_c, **model)[0] >= 1.0:
        return 0.0
    for _ in range(50):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if spectral_radius(mid, k_c, d_c, **model)[0] < 1.0 else (lo, mid)
    return lo


# the same loop about the box's z axis (yaw), the axis the plate contact excites: the rotational
# operational-space inertia of both arms at the object origin (0.83 kg m^2 at the home pose, from
# the 6x6 flange inertias moved to the object origin), J_e,zz = 0.028125 kg m^2, inner-loop gains
# on the angle (k_P,ε acts on ε ≈ θ/2: 2·900/2), the orientation impedance D_εe, K_εe (K' ≈ K for
# small angles) and a contact that is a rotational spring to ground (the plate cannot yaw):
# MuJoCo's solref on the yaw inertia, MultiArmPlant's corners at x = ±0.15 m: 4·1e6·0.15² N m/rad
# (the "plate" of the model is then ground: 1e6 kg on a critically damped 1e10 N/m mount)
ROTATION = dict(lam=0.827, m_o=0.028125, m_p=1e6, k_p=1e10, d_p=2e8, kp=900.0, kv=60.0)
ROTATION_IMPEDANCE = dict(alpha=30.0, damping=7.0, stiffness=30.0)   # configs/MultiArmImpedance.toml


def rotational_contacts() -> dict:
    j = ROTATION["lam"] + ROTATION["m_o"]
    return {"mujoco": (j / 0.002**2, j * 2.0 / 0.002), "multiarm_plant": (4 * 1e6 * 0.15**2, 4 * 500.0 * 0.15**2)}


def min_alpha(cutoff_hz: float, k_c: float, d_c: float, impedance: dict, lo: float = 1.0, hi: float = 200.0,
              **model) -> float:
    """Smallest α_ε (target inertia α_ε J_e) for which the loop is stable at `cutoff_hz`."""
    def stable(a):
        return spectral_radius(cutoff_hz, k_c, d_c, impedance=dict(impedance, alpha=a), **model)[0] < 1.0
    if stable(lo):
        return lo
    if not stable(hi):
        return math.inf
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if stable(mid) else (mid, hi)
    return hi


def report() -> dict:
    k_m, d_m = mujoco_contact()
    k_r, d_r = 4 * 1e6, 4 * 500.0
    out = {"translation_y": {}, "rotation_z": {}}
    for name, (k, d, model) in {"mujoco": (k_m, d_m, MUJOCO), "multiarm_plant": (k_r, d_r, PLANT)}.items():
        out["translation_y"][name] = {
            "contact": [k, d], "bound_hz": bound(k, d, **model),
            "bound_positional_hz": bound(k, d, impedance=None, **model),
            "radius_by_cutoff": {f: spectral_radius(f, k, d, **model)[0] for f in (20, 50, 200)}}
    old = dict(ROTATION_IMPEDANCE, alpha=1.5, damping=1.5)
    for name, (k, d) in rotational_contacts().items():
        out["rotation_z"][name] = {
            "contact": [k, d],
            "bound_hz_alpha_1.5": bound(k, d, impedance=old, **ROTATION),
            "bound_hz_alpha_30": bound(k, d, impedance=ROTATION_IMPEDANCE, **ROTATION),
            "bound_hz_positional": bound(k, d, impedance=None, **ROTATION),
            "min_alpha_at_50Hz": min_alpha(50.0, k, d, ROTATION_IMPEDANCE, **ROTATION),
            "min_alpha_at_20Hz": min_alpha(20.0, k, d, ROTATION_IMPEDANCE, **ROTATION),
            "radius_alpha_1.5": {f: spectral_radius(f, k, d, impedance=old, **ROTATION) for f in (20, 50)},
            "radius_alpha_30": {f: spectral_radius(f, k, d, impedance=ROTATION_IMPEDANCE, **ROTATION) for f in (20, 50)}}
    return out


def main(argv=None) -> int:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args(argv)
    print(json.dumps(report(), indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
