"""summary.json's plate travel and rate reversals against the path the script commands."""
import functools
import math
import os
import statistics
import sys

import numpy as np

import aeroform

SOURCE = os.environ["AEROFORM_SOURCE_DIR"]
sys.path.insert(0, os.path.join(SOURCE, "examples", "python"))

import chaotic_spread  # noqa: E402
DEMO = os.path.join(SOURCE, "scenes", "demo.toml")


def normal(theta_deg, phi_deg):
    t, p = math.radians(theta_deg), math.radians(phi_deg)
    return np.array([math.sin(t), math.cos(t) * math.cos(p), math.cos(t) * math.sin(p)])


def scripted_path(keyframes, samples=20000):
    """The length on the unit sphere of the normals the script interpolates, and how often the
    path turns back (the axis of its turn against the one before)."""
    total, turns_back, last_axis = 0.0, 0, None
    for (t0, th0, ph0), (t1, th1, ph1) in zip(keyframes, keyframes[1:]):
        s = np.linspace(0.0, 1.0, samples)
        n = np.array([normal(th0 + (th1 - th0) * x, ph0 + (ph1 - ph0) * x) for x in s])
        dots = np.abs(np.sum(n[1:] * n[:-1], axis=1)).clip(max=1.0)
        total += np.degrees(np.arccos(dots)).sum()
        if th0 == th1 and ph0 == ph1:
            continue
        axis = np.cross(n[0], n[1])
        if last_axis is not None and np.dot(axis, last_axis) < 0.0:
            turns_back += 1
        last_axis = np.cross(n[-2], n[-1])
    return total, turns_back


def test_the_plates_travel_the_scripted_path():
    scene = aeroform.load_scene(DEMO)
    script = scene.to_dict()["controller"]["scripted"]
    result = aeroform.run(scene)
    travel = result.summary["results"]["plate_travel_deg"]
    reversals = result.summary["results"]["plate_rate_reversals"]
    # satellite 1: 0° → 90° → held → back to 20°, along one meridian: 160°, turning back once
    assert abs(travel[0] - 160.0) < 1e-6 and reversals[0] == 1
    # satellite 2: θ and φ swept together; the slew-limited plate lags but follows the same path
    length, turns_back = scripted_path(script["sat2"])
    assert abs(travel[1] - length) < 0.5 and reversals[1] == turns_back


def test_each_turnaround_is_one_rate_reversal_and_travel_after_counts_from_its_time():
    script = [[0.0, 0.0, 90.0], [300.0, 30.0, 90.0], [600.0, 0.0, 90.0], [900.0, 30.0, 90.0], [1200.0, 0.0, 90.0]]
    scene = aeroform.load_scene(DEMO, {"controller.scripted.sat1": script, "controller.scripted.sat2": [],
                                       "time.duration_s": 1500, "run.plate_travel_after_s": 650})
    r = aeroform.run(scene).summary["results"]
    assert r["plate_rate_reversals"][0] == 3  # at 300, 600 and 900 s
    assert abs(r["plate_travel_deg"][0] - 120.0) < 1e-6
    assert r["plate_travel_deg"][1] == 0.0 and r["plate_rate_reversals"][1] == 0
    assert r["plate_travel_after_s"] == 650
    assert r["plate_rate_reversals_after"][0] == 1  # at 900 s
    assert abs(r["plate_travel_after_deg"][0] - 55.0) < 0.2  # from 5° at 650 s: up to 30°, down to 0°


@functools.lru_cache(maxsize=None)
def thesis_spread():
    """The thesis scene's results over nine starts a nanometre apart: its chatter in the gap is
    chaotic, so one run is one draw (examples/python/chaotic_spread.py). Each key's median and its
    smallest value over the nine."""
    runs = chaotic_spread.spread(overrides={"run.plate_travel_after_s": 13000})
    for r in runs:
        r["plate_travel_after_max_deg"] = max(r["plate_travel_after_deg"])
    keys = ("final_error_amplitude_inplane_m", "final_error_amplitude_outofplane_m", "plate_travel_max_deg",
            "plate_travel_after_max_deg", "plate_rate_reversals_max")
    return ({key: statistics.median(r[key] for r in runs) for key in keys},
            {key: min(r[key] for r in runs) for key in keys})


def test_k2_lqr_smooth_converges_better_than_the_thesis_scene_with_far_less_plate_travel():
    median, least = thesis_spread()
    smooth = aeroform.run(aeroform.load_scene(os.path.join(SOURCE, "scenes", "k2_lqr_smooth.toml"),
                                              {"run.plate_travel_after_s": 13000})).summary["results"]
    smooth["plate_travel_after_max_deg"] = max(smooth["plate_travel_after_deg"])
    # in-plane far better than the thesis' typical draw; out-of-plane about as good (0.072 m against
    # a median of 0.085 m over the nine, which range from 0.040 to 0.27 m)
    assert smooth["final_error_amplitude_inplane_m"] * 5 < median["final_error_amplitude_inplane_m"]
    assert smooth["final_error_amplitude_outofplane_m"] < 1.25 * median["final_error_amplitude_outofplane_m"]
    # and far less plate motion than any of the nine
    assert smooth["plate_travel_max_deg"] * 6 < least["plate_travel_max_deg"]
    assert smooth["plate_travel_after_max_deg"] * 8 < least["plate_travel_after_max_deg"]
    assert smooth["plate_rate_reversals_max"] * 10 < least["plate_rate_reversals_max"]


def test_k2_lqr_cross_track_meets_issue_23s_targets_against_the_thesis_scene():
    # errors after 8 orbits no worse than the thesis rule's (the issue's 0.020 m and 0.092 m, and
    # the thesis scene's typical draw), with at least 10 times less plate travel than any draw
    scenes = os.path.join(SOURCE, "scenes")
    median, least = thesis_spread()
    scene = aeroform.load_scene(os.path.join(scenes, "k2_lqr_cross_track.toml"))
    flown = aeroform.run(scene)
    cross = flown.summary["results"]
    assert cross["final_error_amplitude_inplane_m"] <= min(0.020, median["final_error_amplitude_inplane_m"])
    assert cross["final_error_amplitude_outofplane_m"] <= min(0.092, median["final_error_amplitude_outofplane_m"])
    assert cross["plate_travel_max_deg"] * 10 <= least["plate_travel_max_deg"]
    # the lift stays across the track: no radial force is ever commanded
    t = flown.telemetry
    assert np.max(np.abs(t["u3_cmd"])) < 1e-12 and np.max(np.abs(t["u2_cmd"])) > 0.01
    # and the radial control is what the weight r_z takes away: with r_z = r_yz the in-plane error stays
    alike = aeroform.run(aeroform.load_scene(os.path.join(scenes, "k2_lqr_cross_track.toml"),
                                             {"controller.lqr.r_z": 1e13})).summary["results"]
    assert alike["final_error_amplitude_inplane_m"] > 10 * cross["final_error_amplitude_inplane_m"]


def test_cross_track_commands_no_radial_lift_in_a_manoeuvre_without_out_of_plane_motion():
    # the demand's ũ2 is then exactly 0 wherever the LQR asks for no lateral force; the lift must
    # still go along ±y (it went radial, up to 0.094, before the rule took the last side there)
    flown = aeroform.run(aeroform.load_scene(os.path.join(SOURCE, "scenes", "k2_lqr_cross_track.toml"),
                                             {"initial.relative_hcw_constants_m": [0, 0, 200, 0, 0, 0],
                                              "reference.hcw_constants_m": [0, 0, 100, 0, 0, 0]}))
    t = flown.telemetry
    assert np.max(np.abs(t["u3_cmd"])) < 1e-12 and np.max(np.abs(t["u2_cmd"])) > 0.01
    assert flown.summary["results"]["final_error_amplitude_inplane_m"] < 0.01


def test_k2_lqr_cross_track_keeps_the_lifts_side_inside_the_gap():
    # sample 95 of k2_lqr_smooth_monte_carlo with the cross-track base: its demand sits in the gap
    # with a lateral part that changes sign from step to step; following the sign turned the plates
    # 18,028 deg with 7,085 reversals and left 0.030 m in-plane (docs/methods.md, "Plate motion")
    start = [42.0498380647673, -0.7820124719992076, 146.80636359279183, -0.3371808542305849,
             0.010334243813323835, 0.005858703944650354]
    flown = aeroform.run(aeroform.load_scene(os.path.join(SOURCE, "scenes", "k2_lqr_cross_track.toml"),
                                             {"initial.relative_state": start}))
    r = flown.summary["results"]
    assert r["plate_travel_max_deg"] < 1000 and r["plate_rate_reversals_max"] < 100
    assert r["final_error_amplitude_inplane_m"] < 0.01 and r["final_error_amplitude_outofplane_m"] < 0.05
    # inside the gap the lift does not flip: the commanded ũ2 keeps its sign between steps there
    t = flown.telemetry
    gap = t["unrealisable"][1:].astype(bool)
    flips = np.sign(t["u2_cmd"][1:]) != np.sign(t["u2_cmd"][:-1])
    assert gap.sum() > 1000 and not np.any(flips & gap)


def test_a_new_lqr_scene_gets_the_cross_track_allocation_and_the_reproduction_scenes_the_thesis(tmp_path):
    scenes = os.path.join(SOURCE, "scenes")
    lqr = lambda path: aeroform.load_scene(path).to_dict()["controller"]["lqr"]
    new = tmp_path / "new_lqr.toml"
    new.write_text('[aero]\nforce_model = "plate"\n[reference]\nhcw_constants_m = [0, 0, 100, 0, 10, 0]\n'
                   '[controller]\ntype = "lqr"\n')
    assert (lqr(new)["allocation"], lqr(new)["r_yz"]) == ("auto", 1e13)
    for name in ("k2_lqr_reconfiguration.toml", "k2_perturbed_reconfiguration.toml", "k2_admissible_region.toml"):
        assert (lqr(os.path.join(scenes, name))["allocation"], lqr(os.path.join(scenes, name))["r_yz"]) == ("thesis", 4e14), name


def without_lines(path, lines, out):
    """The scene at path with the given lines removed (the keys left to their defaults)."""
    text = open(path).read()
    for line in lines:
        assert line + "\n" in text, line
        text = text.replace(line + "\n", "")
    out.write_text(text)
    return str(out)


def test_auto_allocation_is_cross_track_on_the_linear_model_and_nearest_under_j2(tmp_path):
    # the defaults fly k2_lqr_cross_track (r_z = 100 r_yz) and, under J2, k2_perturbed_smooth, step for step
    scenes = os.path.join(SOURCE, "scenes")
    cases = [("k2_lqr_cross_track.toml", ['r_z = 1e15', 'allocation = "cross_track"'], {"time.duration_orbits": 2},
              ("cross_track", 1e15)),
             ("k2_perturbed_smooth.toml", ['allocation = "nearest"'],
              {"time.duration_orbits": 0.5, "run.linear_twin": False}, ("nearest", 1e13))]
    for name, lines, overrides, resolved in cases:
        explicit = aeroform.run(aeroform.load_scene(os.path.join(scenes, name), overrides))
        default = aeroform.run(aeroform.load_scene(without_lines(os.path.join(scenes, name), lines, tmp_path / name),
                                                   overrides))
        r = default.summary["results"]
        assert (r["allocation"], r["r_z"]) == resolved, name
        assert explicit.summary["results"]["allocation"] == resolved[0]
        for column in ("theta1_deg", "theta2_deg", "phi2_deg", "rel_x_m", "rel_z_m", "u2_cmd"):
            assert np.array_equal(default.telemetry[column], explicit.telemetry[column]), (name, column)
    # without J2 the perturbed model keeps the cross-track lift
    r = aeroform.run(aeroform.load_scene(without_lines(os.path.join(scenes, "k2_perturbed_smooth.toml"), cases[1][1],
                                                       tmp_path / "no_j2.toml"),
                                         {"time.duration_s": 10, "run.linear_twin": False, "physics.j2": 0})).summary
    assert (r["results"]["allocation"], r["results"]["r_z"]) == ("cross_track", 1e15)


def test_under_j2_and_gost_the_smooth_lqr_lowers_the_floor_of_the_thesis_settings():
    scenes = os.path.join(SOURCE, "scenes")
    thesis = aeroform.run(aeroform.load_scene(os.path.join(scenes, "k2_perturbed_reconfiguration.toml"),
                                              {"run.linear_twin": False})).summary["results"]
    # the allocation's part alone: with the HCW design both (the J2 design model lowers it further,
    # tests/engine/perturbed/perturbed_test.cc)
    smooth = aeroform.run(aeroform.load_scene(os.path.join(scenes, "k2_perturbed_smooth.toml"),
                                              {"run.linear_twin": False,
                                               "controller.lqr.design_model": "hcw"})).summary["results"]
    # docs/methods.md: 1.16 m and 0.55 m against 0.33 m and 0.067 m after orbit 8
    assert smooth["final_error_amplitude_inplane_m"] * 3 < thesis["final_error_amplitude_inplane_m"]
    assert smooth["final_error_amplitude_outofplane_m"] * 5 < thesis["final_error_amplitude_outofplane_m"]
    assert smooth["plate_travel_max_deg"] * 10 < thesis["plate_travel_max_deg"]
    # a floor, not a slow convergence: the last two orbits' amplitudes agree to a few per cent
    last = smooth["error_amplitude_inplane_m"][-2:]
    assert abs(last[1] - last[0]) < 0.05 * last[1]
