"""Python module overheads (docs/python.md, "Speed"): a step with a trivial Python controller
against the engine's own fixed controller, and handing a day of telemetry (86,400 rows) to numpy.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_bench.py
"""
import os
import time

import aeroform

DEMO = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, os.pardir, "scenes", "demo.toml")
DAY = {"time.duration_s": 86400, "controller.type": "fixed"}
HOLD = [[0.0, 90.0], [0.0, 90.0]]


def best(f, repeat=5):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        f()
        times.append(time.perf_counter() - start)
    return min(times)


def steps(controller_type, controller, n=86400):
    sim = aeroform.Simulation(aeroform.load_scene(DEMO, dict(DAY, **{"controller.type": controller_type})),
                              controller=controller)
    return lambda: sim.step(n)


fixed = best(steps("fixed", None), 3)
external = best(steps("external", lambda t, s: HOLD), 3)
print(f"step, engine's fixed controller:   {fixed / 86400 * 1e6:6.2f} us")
print(f"step, trivial Python controller:   {external / 86400 * 1e6:6.2f} us "
      f"({(external - fixed) / 86400 * 1e6:.2f} us more)")
scene = aeroform.load_scene(DEMO, DAY)
run = best(lambda: aeroform.run(scene), 3)
sim_only = best(lambda: aeroform._aeroform.run_in_memory(scene._native, None), 3)
print(f"run() of a day (86,400 rows):      {run:6.3f} s, of which the engine's run {sim_only:.3f} s")
sim = aeroform.Simulation(scene)
sim.step(86400)
print(f"telemetry() of 86,400 rows:        {best(sim.telemetry) * 1e3:6.1f} ms")
