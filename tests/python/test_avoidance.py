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
