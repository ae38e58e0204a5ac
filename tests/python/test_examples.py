"""The examples in examples/python/ run, and do what they say (so that they cannot rot)."""
import json
import os
import subprocess
import sys

import numpy as np
from PIL import Image

SOURCE = os.environ["AEROFORM_SOURCE_DIR"]
EXAMPLES = os.path.join(SOURCE, "examples", "python")
sys.path.insert(0, EXAMPLES)

import pd_along_track  # noqa: E402


def test_the_pd_law_brings_the_along_track_centre_back_through_the_slew_limited_plates():
    result, _, error = pd_along_track.fly(orbits=6)
    assert result.status == "complete"
    assert abs(error[0]) == 150.0
    # critically damped at a quarter of the orbital rate: e(t) = (e0 + w e0 t) exp(−w t) falls
    # below 1 % of e0 in about 5.5 orbits; the plates' drag is not linear in θ, so allow 2 %
    assert abs(error[-1]) < 0.02 * 150.0
    assert np.all(np.abs(error[len(error) // 2:]) < np.abs(error[0]))
    t = result.telemetry
    assert t["rate2_deg_s"].max() > 0.0  # the plates turned, slew-limited
    assert np.isfinite(t["du_x_dem_mps2"]).all()  # the law's demand is in the telemetry


def test_the_example_runs_as_a_program_and_writes_frames(tmp_path):
    out = tmp_path / "pd"
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, "pd_along_track.py"), "--orbits", "0.2",
                           "-o", str(out)], capture_output=True, text=True, check=True)
    assert "complete" in done.stdout
    summary = json.load(open(out / "summary.json"))
    assert summary["status"] == "complete" and summary["valid_frames"] > 100
    assert len(os.listdir(out / "frames")) == summary["valid_frames"]
    assert (out / "contact_sheet.png").stat().st_size > 0


def run_example(name, *args, cwd):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], capture_output=True, text=True,
                          check=True, cwd=cwd).stdout


def test_the_study_script_plots_the_start_time_study(tmp_path):
    out = run_example("study_chart.py", "-o", "chart.png", cwd=tmp_path)
    assert "50 leads" in out and "realisable" in out
    chart = np.asarray(Image.open(tmp_path / "chart.png").convert("RGB"))
    assert chart.shape == (600, 800, 3) and chart.std() > 10


def test_the_imshow_script_shows_the_frame_at_the_closest_approach(tmp_path):
    out = run_example("show_frame.py", "-o", "closest.png", cwd=tmp_path)
    assert "closest approach at t = " in out
    figure = np.asarray(Image.open(tmp_path / "closest.png").convert("RGB"))
    assert figure.shape[0] == 440 and figure.std() > 10


def test_the_spread_script_shows_the_thesis_scene_is_chaotic_and_the_cross_track_scene_is_not(tmp_path):
    # a nanometre apart, the thesis scene's final out-of-plane error varies by more than 2x; the
    # cross-track scene's by less than 1e-6 of itself
    out = run_example("chaotic_spread.py", "--starts", "4", cwd=tmp_path)
    row = next(line.split() for line in out.splitlines() if line.startswith("final_error_amplitude_outofplane_m"))
    assert float(row[3]) > 2 * float(row[2])
    cross = os.path.join(SOURCE, "scenes", "k2_lqr_cross_track.toml")
    row = next(line.split() for line in run_example("chaotic_spread.py", cross, "--starts", "4", cwd=tmp_path).splitlines()
               if line.startswith("final_error_amplitude_outofplane_m"))
    assert float(row[3]) - float(row[2]) < 1e-6 * float(row[1])
