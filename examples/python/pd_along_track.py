"""A proportional-derivative along-track controller written in Python, flown in aeroform's loop.

Satellite 2 starts 150 m ahead of the demo's reference orbit and drifting. The law steers the
along-track centre of the relative orbit, ΔL_cp = x − 2 v_z/λ, back to the reference's, with the
plates' differential drag alone: of the two satellites, the one that should fall back turns its
plate into the flow, the other turns edge-on. aeroform applies the 1 °/s² slew limits, the forces
and the HCW motion, records the telemetry and draws the frames.

Why a PD on ΔL_cp works (docs/methods.md, the variables of [C]): with Δr_cp = 2(2z + v_x/λ),
  dΔL_cp/dt = −(3/2) λ Δr_cp  and  dΔr_cp/dt = (4/λ) a_x,  so  d²ΔL_cp/dt² = −6 a_x
for a specific force difference a_x = f2x − f1x along-track: a double integrator with gain −6.

    /usr/bin/python3 examples/python/pd_along_track.py --orbits 6 -o out/pd_along_track
"""
import argparse
import math
import os

import numpy as np

import aeroform

HERE = os.path.dirname(os.path.abspath(__file__))
DEMO = os.path.join(HERE, os.pardir, os.pardir, "scenes", "demo.toml")


def along_track_centre(rel_O, omega):
    """ΔL_cp and Δr_cp of a relative state (x along-track, y cross-track, z radial), m."""
    x, _, z, vx, _, vz = rel_O
    return x - 2.0 * vz / omega, 2.0 * (2.0 * z + vx / omega)


def make_pd(target_l_cp_m, bandwidth_per_orbit=0.25):
    """The law f(t_s, state): closed-loop poles at a quarter of the orbital rate, critically damped."""

    def pd(t_s, state):
        omega = state["omega_rad_s"]
        w = bandwidth_per_orbit * omega
        l_cp, r_cp = along_track_centre(state["rel_O"], omega)
        error, rate = l_cp - target_l_cp_m, -1.5 * omega * r_cp
        a_x = (w * w * error + 2.0 * w * rate) / 6.0  # d²e/dt² = −6 a_x = −w² e − 2 w de/dt
        share = min(1.0, abs(a_x) / (0.5 * state["k_mps2"]))
        theta = 90.0 * share  # face-on at 90°, edge-on at 0°
        # a_x > 0: satellite 2 forward of satellite 1, i.e. satellite 1 takes the drag
        plates = [[theta, 0.0], [0.0, 0.0]] if a_x > 0 else [[0.0, 0.0], [theta, 0.0]]
        return {"angles_deg": plates, "du_dem_mps2": [a_x, 0.0, 0.0]}

    return pd


def fly(orbits, out=None, render=False):
    """Flies the law; returns the result, the target ΔL_cp and the ΔL_cp error over time, m."""
    # the demo's reference, with satellite 2 put 150 m ahead of it and drifting; no script
    scene = aeroform.load_scene(DEMO, {
        "controller.type": "external",
        "initial.relative_hcw_constants_m": [0.5, 0.0, 100.0, 150.0, 10.0, 0.0],
        "time.duration_orbits": orbits,
        "view.plots": ["control", "angles", "distance"],
    })
    # the reference's own ΔL_cp: the demo starts on it
    state = aeroform.Simulation(aeroform.load_scene(DEMO)).state
    omega = state["omega_rad_s"]
    target, _ = along_track_centre(state["rel_O"], omega)
    result = aeroform.run(scene, out=out, render=render, controller=make_pd(target))
    t = result.telemetry
    rel = [t[c] for c in ("rel_x_m", "rel_y_m", "rel_z_m", "rel_vx_mps", "rel_vy_mps", "rel_vz_mps")]
    error = along_track_centre(rel, omega)[0] - target
    return result, target, error


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--orbits", type=float, default=6.0)
    parser.add_argument("-o", "--out", default=None, help="write telemetry, summary and frames there")
    args = parser.parse_args()
    result, _, error = fly(args.orbits, args.out, render=args.out is not None)
    t = result.telemetry
    print(f"flew {len(t['t_s'])} steps: {result.status}")
    for k in np.linspace(0, len(t["t_s"]) - 1, 7).astype(int):
        print(f"  t = {t['t_s'][k]:6.0f} s   ΔL_cp error = {error[k]:8.2f} m   "
              f"f2x - f1x = {t['du_x_mps2'][k]: .2e} m/s²   "
              f"θ1 = {t['theta1_deg'][k]:4.1f}°   θ2 = {t['theta2_deg'][k]:4.1f}°")
    if args.out:
        print(f"frames in {args.out}/frames/")


if __name__ == "__main__":
    main()
