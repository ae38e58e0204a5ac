"""A dashboard frame as a numpy array, shown with matplotlib's imshow beside the telemetry.

Flies k1_avoid_linear to the closest approach, takes the frame there as an H×W×3 array (the PNG
frame's pixels) and draws it next to the clearance so far.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/show_frame.py -o closest.png
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import aeroform

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, os.pardir, os.pardir, "scenes", "k1_avoid_linear.toml")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--out", default="closest_approach.png")
    args = parser.parse_args()

    scene = aeroform.load_scene(SCENE)
    closest_s = aeroform.run(scene).summary["results"]["min_distance_time_s"]
    sim = aeroform.Simulation(scene, render=True)
    sim.step(round(closest_s / sim.step_s))
    frame = sim.frame()  # H×W×3 uint8
    t = sim.telemetry()

    fig, (image, plot) = plt.subplots(1, 2, figsize=(13, 4.4), gridspec_kw={"width_ratios": [16, 6]},
                                      constrained_layout=True)
    image.imshow(frame)
    image.set_axis_off()
    image.set_title(f"frame at t = {sim.t_s:.0f} s ({frame.shape[1]}×{frame.shape[0]})")
    plot.plot(t["t_s"], t["clearance_m"], label="clearance to the zone")
    plot.axhline(0.0, color="tab:red", lw=1, label="zone boundary")
    plot.set_xlabel("t [s]")
    plot.set_ylabel("m")
    plot.legend()
    plot.grid(alpha=0.3)
    fig.savefig(args.out, dpi=100)
    print(f"closest approach at t = {closest_s:.0f} s, clearance {np.nanmin(t['clearance_m']):.2f} m; figure: {args.out}")


if __name__ == "__main__":
    main()
