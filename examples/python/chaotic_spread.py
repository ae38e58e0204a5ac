"""One run of a chattering scene is one draw: fly it from starts a nanometre apart and report the spread.

The thesis' LQR example (k2_lqr_reconfiguration) sits in the gap of the admissible region from its
third orbit on, where the thesis rule bangs the lateral force between its extremes. That phase is
chaotic: a nanometre in the initial radial offset, or an ulp in an allocated angle, gives another
trajectory with another final error and plate travel (docs/methods.md, "Plate motion"). The median
and the range over a few nearby starts are what such a scene's numbers mean.

    /usr/bin/python3 examples/python/chaotic_spread.py                     # the thesis scene, 9 starts
    /usr/bin/python3 examples/python/chaotic_spread.py --starts 5 --set controller.lqr.allocation=nearest
"""
import argparse
import os
import statistics
import tomllib

import aeroform

HERE = os.path.dirname(os.path.abspath(__file__))
THESIS = os.path.join(HERE, os.pardir, os.pardir, "scenes", "k2_lqr_reconfiguration.toml")
KEYS = ("final_error_amplitude_inplane_m", "final_error_amplitude_outofplane_m", "plate_travel_max_deg",
        "plate_rate_reversals_max", "unrealised_fraction")


def spread(scene_path=THESIS, starts=9, step_m=1e-9, overrides=None):
    """The run's results from `starts` initial states whose radial HCW constant moves by k·step_m."""
    base = aeroform.load_scene(scene_path, overrides or {}).to_dict()["initial"]["relative_hcw_constants_m"]
    results = []
    for k in range(starts):
        start = list(base)
        start[2] += k * step_m
        scene = aeroform.load_scene(scene_path, {**(overrides or {}), "initial.relative_hcw_constants_m": start})
        results.append(aeroform.run(scene).summary["results"])
    return results


def summarise(results, key):
    values = [r[key] for r in results]
    return statistics.median(values), min(values), max(values)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default=THESIS)
    parser.add_argument("--starts", type=int, default=9)
    parser.add_argument("--step-m", type=float, default=1e-9, help="the radial offset between starts")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    args = parser.parse_args()
    overrides = {}
    for item in args.set:
        key, _, value = item.partition("=")
        try:  # a TOML value (a number, a list, a quoted string), else the bare word as a string
            overrides[key] = tomllib.loads(f"v = {value}")["v"]
        except tomllib.TOMLDecodeError:
            overrides[key] = value
    results = spread(args.scene, args.starts, args.step_m, overrides)
    print(f"{os.path.basename(args.scene)}: {args.starts} starts {args.step_m:g} m apart")
    print(f"{'key':40} {'median':>10} {'min':>10} {'max':>10}")
    for key in KEYS:
        median, least, most = summarise(results, key)
        print(f"{key:40} {median:10.4g} {least:10.4g} {most:10.4g}")


if __name__ == "__main__":
    main()
