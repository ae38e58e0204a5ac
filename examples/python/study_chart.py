# %% [markdown]
# # The start-time study of the thesis, from Python
#
# A Jupyter-style script (cells marked `# %%`; open it in Jupyter or VS Code, or run it as it is).
# It runs `scenes/k1_start_time_study.toml` — the linear-law avoidance with its lead swept from
# 0.01 to 0.5 orbits — and plots the plate angle it needs and its control cost with matplotlib.
#
#     PYTHONPATH=build/python /usr/bin/python3 examples/python/study_chart.py -o start_time.png

# %%
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files, no display; drop this line in a notebook
import matplotlib.pyplot as plt
import numpy as np

import aeroform

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, os.pardir, os.pardir, "scenes", "k1_start_time_study.toml")

parser = argparse.ArgumentParser(description="the start-time study, plotted with matplotlib")
parser.add_argument("-o", "--out", default="start_time_study.png")
args, _ = parser.parse_known_args()  # a notebook passes arguments of its own

# %% run the study: one avoidance run per lead, on both cores
study = aeroform.run_study(aeroform.load_scene(SCENE))
c = study.columns
lead = c["controller.avoid.lead_orbits"]
feasible = c["realisable"]
print(f"{len(lead)} leads, {feasible.sum()} realisable; the latest realisable start: "
      f"{lead[feasible].min():.2f} orbits before the entry")

# %% plot: the plate angle Δα and the cost Q of each realisable law, late starts shaded
fig, (angle, cost) = plt.subplots(2, 1, sharex=True, figsize=(8, 6), constrained_layout=True)
angle.plot(lead[feasible], c["delta_alpha_deg"][feasible], "o-", ms=3, label="Δα = arcsin|u0|")
angle.axhline(90.0, color="grey", ls="--", lw=1, label="90°: the plate's limit")
angle.set_ylabel("Δα [deg]")
cost.plot(lead[feasible], -c["Q_linear"][feasible], "o-", ms=3, color="tab:orange")  # the thesis' Q = −∫u² dt
cost.set_ylabel("−Q = ∫u² dt [s]")
cost.set_xlabel("lead before the predicted entry [orbits]")
for ax in (angle, cost):
    ax.axvspan(lead.min(), lead[feasible].min(), color="tab:red", alpha=0.12, lw=0)
    ax.grid(alpha=0.3)
angle.text(lead.min() + 0.005, 45, "no realisable law", color="tab:red", fontsize=9)
angle.legend(loc="upper right")
fig.suptitle("k1_start_time_study: the linear-law avoidance against its start time")
fig.savefig(args.out, dpi=100)
print(f"chart: {args.out}")
