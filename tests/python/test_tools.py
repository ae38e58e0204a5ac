"""density(), compare() and run_study() against the command line and a run of the same point."""
import json
import os
import subprocess

import numpy as np
import pytest
from PIL import Image

import aeroform

SOURCE = os.environ["AEROFORM_SOURCE_DIR"]
BINARY = os.environ["AEROFORM_BINARY"]
FRAME = os.path.join(SOURCE, "docs", "images", "demo_frame_300.png")


@pytest.mark.parametrize("python_args, cli_args", [
    ({"altitude_km": 340}, ["--altitude-km", "340"]),
    ({"altitude_km": 150, "lat_deg": 55.7, "lon_deg": 37.6, "epoch": "2015-06-01T12:00:00Z", "f107": 180,
      "f81": 150, "kpp": 5}, ["--altitude-km", "150", "--lat-deg", "55.7", "--lon-deg", "37.6", "--epoch",
                              "2015-06-01T12:00:00Z", "--f107", "180", "--f81", "150", "--kpp", "5"]),
    ({"eci_m": [6718137.0, 0.0, 0.0], "model": "exponential"}, ["--eci-m", "6718137,0,0", "--model", "exponential"]),
])
def test_density_gives_what_the_command_line_prints(python_args, cli_args):
    printed = subprocess.run([BINARY, "density", *cli_args], capture_output=True, text=True, check=True).stdout
    assert aeroform.density(**python_args) == json.loads(printed)


def test_density_says_what_is_wrong():
    with pytest.raises(ValueError, match="give the point"):
        aeroform.density()
    with pytest.raises(ValueError, match="epoch"):
        aeroform.density(altitude_km=340, epoch="yesterday")
    with pytest.raises(ValueError, match="model"):
        aeroform.density(altitude_km=340, model="jacchia")


def test_compare_tells_rounding_from_a_change():
    image = np.asarray(Image.open(FRAME).convert("RGB"))
    assert aeroform.compare(FRAME, image)["agree"]
    changed = image.copy()
    changed[100:110, 200:220] = 255 - changed[100:110, 200:220]  # a 10 × 20 block a person sees
    d = aeroform.compare(image, changed)
    assert not d["agree"] and d["largest_cluster_px"] >= 150 and d["max_channel"] > 100
    x, y, w, h = d["largest_cluster_box"]
    assert 195 <= x <= 200 and 95 <= y <= 100 and w <= 25 and h <= 15
    assert aeroform.compare(image, changed, max_cluster_px=1000, max_fraction=1.0)["agree"]
    with pytest.raises(ValueError):
        aeroform.compare(image, image[:, :, :2])


def test_a_study_point_is_the_run_of_that_point(tmp_path):
    study = aeroform.run_study(aeroform.load_scene(os.path.join(SOURCE, "scenes", "k1_start_time_study.toml")),
                               out=tmp_path)
    c = study.columns
    assert study.summary["status"] == "complete" and (tmp_path / "study.csv").exists()
    assert len(c["controller.avoid.lead_orbits"]) == 50
    assert c["realisable"].dtype == bool and c["solver"].dtype.kind == "U"
    for i in (5, 30):
        lead = float(c["controller.avoid.lead_orbits"][i])
        run = aeroform.run(aeroform.load_scene(os.path.join(SOURCE, "scenes", "k1_avoid_linear.toml"),
                                               {"controller.avoid.lead_orbits": lead}))
        results = run.summary["results"]
        assert results["min_distance_m"] == c["min_distance_m"][i]
        assert results["realisable"] == c["realisable"][i]
        assert results["zone_violated"] == c["zone_violated"][i]
    with pytest.raises(ValueError, match="run"):
        aeroform.run_study(aeroform.load_scene(os.path.join(SOURCE, "scenes", "demo.toml")))


def test_review_writes_the_page_of_a_run_and_refuses_a_folder_of_another(tmp_path):
    scene = aeroform.load_scene(os.path.join(SOURCE, "scenes", "k1_avoid_linear.toml"),
                                {"view.width_px": 256, "view.height_px": 144, "time.frame_interval_steps": 500})
    a = tmp_path / "a"
    aeroform.run(scene, out=a, render=True)
    os.remove(a / "review.html")  # the run writes one; write it again from Python
    page = aeroform.review(a)
    assert page == os.path.join(str(a), "review.html")
    html = open(page, encoding="utf-8").read()
    assert '"name":"k1_avoid_linear"' in html and "uPlot" in html
    both = aeroform.review(a, a, out=tmp_path / "both.html")
    assert '"dir":"a"' in open(both, encoding="utf-8").read()
    with pytest.raises(ValueError, match="needs out="):
        aeroform.review(a, a)
    os.remove(a / "telemetry.csv")
    with pytest.raises(ValueError, match="no telemetry.csv"):
        aeroform.review(a)


def test_the_perturbed_monte_carlo_flies_the_perturbed_lqr_from_spread_initial_errors():
    # three samples over 1.25 orbits (the error amplitudes need an orbit) instead of the scene's
    # 1000 over 4, which take about 5 minutes on two cores (docs/performance.md)
    scene = aeroform.load_scene(os.path.join(SOURCE, "scenes", "k2_perturbed_monte_carlo.toml"),
                                {"study.samples": 3, "study.set": ["time.duration_orbits=1.25", "run.linear_twin=false"]})
    c = aeroform.run_study(scene).columns
    assert len(c["sample"]) == 3
    # J2 from a circular start at 339.86 km over the equator: the chief dips about 12 km (the linear
    # model has no height at all)
    assert np.all((c["sat1_height_min_m"] > 320e3) & (c["sat1_height_min_m"] < 335e3))
    # the initial errors are drawn (σ = 100 m in-plane), so the samples end apart
    amplitudes = c["final_error_amplitude_inplane_m"]
    assert np.std(c["delta_x_m"]) > 10.0
    assert np.all(np.isfinite(amplitudes) & (amplitudes > 0.0)) and len(set(amplitudes)) == 3
    assert np.all((c["unrealised_fraction"] >= 0.0) & (c["unrealised_fraction"] <= 1.0))
