"""controller.avoid.root = "outside": a plan whose coast after the tangency stays out of the zone."""
import os

import aeroform

SCENE = os.path.join(os.environ["AEROFORM_SOURCE_DIR"], "scenes", "k1_avoid_linear.toml")


def results(root):
    return aeroform.run(aeroform.load_scene(SCENE, {"controller.avoid.root": root})).summary["results"]


def test_the_outside_root_plans_no_reentry_where_newtons_does():
    newton, outside = results("newton"), results("outside")
    radius = newton["zone_radius_m"]
    # the thesis' Newton root touches the zone, then its coast goes back in (the issue's finding)
    assert newton["solver"] == "newton" and newton["planned_reenters_zone"]
    assert newton["planned_min_distance_m"] < radius * (1 - 1e-6)
    # the plan's own path, sampled by the report over an orbit, agrees with the choice's check
    assert outside["realisable"] and not outside["planned_reenters_zone"]
    assert outside["planned_min_distance_m"] >= radius * (1 - 1e-6)
    assert abs(outside["u0"]) <= 1.0


REPLAN = os.path.join(os.environ["AEROFORM_SOURCE_DIR"], "scenes", "k1_avoid_replan.toml")
REPLAN_MC = os.path.join(os.environ["AEROFORM_SOURCE_DIR"], "scenes", "k1_avoid_replan_monte_carlo.toml")
THESIS_MC = os.path.join(os.environ["AEROFORM_SOURCE_DIR"], "scenes", "k1_avoid_monte_carlo.toml")


def test_replanning_in_flight_keeps_out_of_the_zone_and_reports_itself():
    closed = aeroform.run(aeroform.load_scene(REPLAN)).summary["results"]
    opened = aeroform.run(aeroform.load_scene(REPLAN, {"controller.avoid.replan_interval_s": 0})).summary["results"]
    # the same plan (u0 = 0.548, the "outside" root) flown open loop enters; re-planned it does not
    assert opened["u0"] == closed["u0"] and opened["zone_violated"] and "replans" not in opened
    assert not closed["zone_violated"]
    assert closed["min_distance_m"] >= closed["zone_radius_m"] - 1e-3
    assert closed["replans"] > 20 and closed["replan_failures"] == 0
    assert 0 < closed["replan_max_correction_u"] < 0.1
    # one time per re-plan, on the re-planning interval's ticks, after the start and before the end
    times = closed["replan_times_s"]
    assert len(times) == closed["replans"]
    assert times[0] > closed["start_time_s"] and times[-1] < closed["replanned_end_time_s"]
    interval = aeroform.load_scene(REPLAN).to_dict()["controller"]["avoid"]["replan_interval_s"]
    assert all(b - a == interval for a, b in zip(times, times[1:]))
    # within 10 % of the plan's effort (issue 23), and the law ends near the planned tangency
    assert -closed["Q_simulated"] <= 1.1 * -closed["Q_linear"]
    assert abs(closed["replanned_end_time_s"] - closed["tangency_time_s"]) < 60.0


def test_replanning_monte_carlo_never_enters_where_the_thesis_plan_mostly_does():
    # 100 samples instead of the scene's 1000, which take about 12 s on two cores (docs/methods.md)
    few = {"study.samples": 100}
    closed = aeroform.run_study(aeroform.load_scene(REPLAN_MC, few)).summary["results"]
    opened = aeroform.run_study(aeroform.load_scene(THESIS_MC, few)).summary["results"]
    assert closed["samples"] == 100 and closed["realisable_rate"] == 1.0
    assert closed["zone_violated_rate"] == 0.0
    assert opened["zone_violated_rate"] > 0.9
    assert closed["replans_min"] > 0  # every sample re-planned
