"""The Python module against the command line and the engine's own controllers (docs/python.md)."""
import csv
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import aeroform

SOURCE = os.environ["AEROFORM_SOURCE_DIR"]
BINARY = os.environ["AEROFORM_BINARY"]
DEMO = os.path.join(SOURCE, "scenes", "demo.toml")
SHORT = {"time.duration_s": 300}
FIXED_DEG = {"theta1_deg": 30.0, "phi1_deg": 90.0, "theta2_deg": 60.0, "phi2_deg": 45.0}


def fixed_scene(controller_type):
    overrides = dict(SHORT, **{"controller.type": controller_type})
    overrides.update({f"controller.fixed.{k}": v for k, v in FIXED_DEG.items()})
    return aeroform.load_scene(DEMO, overrides)


def hold_fixed_angles(t_s, state):
    return [[FIXED_DEG["theta1_deg"], FIXED_DEG["phi1_deg"]], [FIXED_DEG["theta2_deg"], FIXED_DEG["phi2_deg"]]]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def assert_same_telemetry(a, b):
    assert a.keys() == b.keys()
    for name in a:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


def test_an_external_controller_holding_the_fixed_angles_flies_the_fixed_controllers_telemetry():
    fixed = aeroform.run(fixed_scene("fixed"))
    external = aeroform.run(fixed_scene("external"), controller=hold_fixed_angles)
    assert fixed.summary["status"] == external.summary["status"] == "complete"
    assert len(fixed.telemetry["t_s"]) == 300
    # the plates slew from their initial attitude: the law's commands went through the slew limit
    assert fixed.telemetry["rate1_deg_s"].max() > 0.5
    assert_same_telemetry(fixed.telemetry, external.telemetry)

    # stepped from Python, the same again; normals instead of angles too
    sim = aeroform.Simulation(fixed_scene("external"), controller=hold_fixed_angles)
    sim.step(150)
    sim.step(150)
    assert sim.t_s == 300.0 and sim.done
    assert_same_telemetry(fixed.telemetry, sim.telemetry())
    held = aeroform.Simulation(fixed_scene("fixed"))
    held.step()
    normals = np.array([sat["n_cmd_O"] for sat in held.state["sat"]])
    by_normal = aeroform.run(fixed_scene("external"), controller=lambda t, s: {"normals_O": normals})
    np.testing.assert_allclose(by_normal.telemetry["rel_x_m"], fixed.telemetry["rel_x_m"], rtol=0, atol=1e-9)


def test_every_telemetry_column_matches_telemetry_csv(tmp_path):
    scene = aeroform.load_scene(DEMO, SHORT)
    result = aeroform.run(scene, out=tmp_path)
    header, rows = read_csv(tmp_path / "telemetry.csv")
    assert header == list(result.telemetry) == aeroform.telemetry_columns()
    assert len(rows) == len(result.telemetry["t_s"]) == 300
    for j, name in enumerate(header):
        column = result.telemetry[name]
        if column.dtype == bool:
            assert [c == "1" for c in (r[j] for r in rows)] == column.tolist(), name
        else:
            assert column.dtype == np.float64
            from_csv = np.array([float(r[j]) if r[j] else np.nan for r in rows])
            np.testing.assert_array_equal(from_csv, column, err_msg=name)  # the CSV's numbers round-trip
    assert result.summary == __import__("json").load(open(tmp_path / "summary.json"))
    assert result.summary["results"] == aeroform.run(scene).summary["results"]


def test_a_frame_from_python_is_the_png_frames_pixels(tmp_path):
    scene = aeroform.load_scene(DEMO, {"time.duration_s": 60, "view.width_px": 640, "view.height_px": 360})
    aeroform.run(scene, out=tmp_path, render=True)
    sim = aeroform.Simulation(scene, render=True)
    for frame in range(7):
        image = sim.frame()
        assert image.shape == (360, 640, 3) and image.dtype == np.uint8
        png = np.asarray(Image.open(tmp_path / "frames" / f"frame_{frame:06d}.png").convert("RGB"))
        np.testing.assert_array_equal(image, png, err_msg=f"frame {frame}")
        sim.step(10)
    with pytest.raises(RuntimeError, match="render=True"):
        aeroform.Simulation(scene).frame()


def cli_messages(scene_path, *sets):
    args = [BINARY, "run", scene_path, "--no-render", "-o", os.devnull]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True)
    return done.returncode, done.stderr.splitlines()


def test_a_bad_scene_raises_scene_error_with_the_command_lines_messages(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\n[physics]\naltitude_km = -5\nunknown_key = 1\n[time]\nstep_s = "one"\n')
    code, lines = cli_messages(str(bad), "zone.radius_m=-1")
    assert code == 2
    with pytest.raises(aeroform.SceneError) as caught:
        aeroform.load_scene(bad, {"zone.radius_m": -1})
    texts = [d.text for d in caught.value.diagnostics]
    assert len(texts) >= 3
    assert texts == lines
    first = caught.value.diagnostics[0]
    assert first.file == str(bad) and first.line > 0 and first.key


def test_external_without_a_controller_is_bad_input_with_a_clear_message():
    code, lines = cli_messages(DEMO, "controller.type=external")
    assert code == 2
    assert any("controller.type" in line and "Python" in line for line in lines), lines
    scene = aeroform.load_scene(DEMO, {"controller.type": "external"})
    with pytest.raises(aeroform.SceneError, match="Python"):
        aeroform.Simulation(scene)
    with pytest.raises(ValueError, match="external"):
        aeroform.Simulation(aeroform.load_scene(DEMO), controller=hold_fixed_angles)


class Boom(Exception):
    pass


def explode_at_100_s(t_s, state):
    if t_s >= 100.0:
        raise Boom(f"no command at t = {t_s}")
    return hold_fixed_angles(t_s, state)


def test_an_exception_in_the_controller_stops_the_run_cleanly(tmp_path):
    scene = fixed_scene("external")
    sim = aeroform.Simulation(scene, controller=explode_at_100_s)
    with pytest.raises(Boom, match="t = 100"):
        sim.step(1000)
    assert sim.t_s == 100.0 and len(sim.telemetry()["t_s"]) == 100  # the state of the step before

    with pytest.raises(Boom) as caught:
        aeroform.run(scene, out=tmp_path, controller=explode_at_100_s)
    assert caught.traceback[-1].name == "explode_at_100_s"  # the Python traceback is kept
    summary = __import__("json").load(open(tmp_path / "summary.json"))
    assert summary["status"] == "failed" and "Boom" in summary["message"]
    assert summary["valid_until_s"] == 100.0
    header, rows = read_csv(tmp_path / "telemetry.csv")
    assert len(rows) == 100 and rows[-1][0] == "99"
    assert not [f for f in os.listdir(tmp_path) if f.startswith(".")]  # no temporaries left

    with pytest.raises(Boom):
        aeroform.run(scene, controller=explode_at_100_s)
    with pytest.raises(ValueError, match="2x2"):
        aeroform.run(scene, controller=lambda t, s: [1, 2, 3])


def test_the_state_and_zone_describe_the_formation():
    sim = aeroform.Simulation(aeroform.load_scene(DEMO, SHORT))
    s = sim.state
    np.testing.assert_array_equal(s["rel_O"], s["sat"][1]["x_O"] - s["sat"][0]["x_O"])
    z = sim.zone
    assert z["radius_m"] == 40.0
    assert z["distance_m"] == pytest.approx(math.hypot(s["rel_O"][0], s["rel_O"][2]))
    assert z["clearance_m"] == pytest.approx(z["distance_m"] - 40.0)
    for sat in s["sat"]:
        assert np.linalg.norm(sat["n_O"]) == pytest.approx(1.0)


def test_a_scene_shows_its_resolved_form_and_overrides_take_toml_values():
    scene = aeroform.load_scene(DEMO, {"physics.altitude_km": 355, "view.plots": ["distance", "angles"],
                                       "run.linear_twin": False})
    d = scene.to_dict()
    assert d["physics"]["altitude_km"] == 355.0
    assert d["view"]["plots"] == ["distance", "angles"]
    assert d["name"] == "demo" and d["controller"]["type"] == "scripted"


def test_the_resolved_scene_loads_back_to_itself(tmp_path):
    scene = aeroform.load_scene(DEMO, {"physics.altitude_km": 355})
    (tmp_path / "resolved.toml").write_text(scene.resolved_toml())
    assert aeroform.load_scene(tmp_path / "resolved.toml").resolved_toml() == scene.resolved_toml()
    assert aeroform.__version__ == subprocess.run([BINARY, "--version"], capture_output=True,
                                                  text=True).stdout.split()[1]


def test_a_perturbed_scenes_linear_twin_calls_the_law_with_its_own_state():
    perturbed = os.path.join(SOURCE, "scenes", "k2_perturbed_reconfiguration.toml")
    calls = []

    def law(t_s, state):
        calls.append((t_s, state["linear_twin"]))
        return hold_fixed_angles(t_s, state)

    scene = aeroform.load_scene(perturbed, {"controller.type": "external", "time.duration_s": 20})
    result = aeroform.run(scene, controller=law)
    assert result.status == "complete"
    assert sorted(calls) == sorted([(float(t), twin) for t in range(20) for twin in (False, True)])
    calls.clear()
    aeroform.run(aeroform.load_scene(perturbed, {"controller.type": "external", "time.duration_s": 20,
                                                 "run.linear_twin": False}), controller=law)
    assert calls == [(float(t), False) for t in range(20)]


CTRL_C = """
import json, sys, aeroform
scene = aeroform.load_scene(sys.argv[1], {"time.duration_orbits": 40, "controller.type": "external"})
def law(t, s):
    if t == 0.0:  # the run is in its loop: a signal before this (GL, fonts) would find no outputs yet
        print("started", flush=True)
    return [[0.0, 90.0], [0.0, 90.0]]
try:
    aeroform.run(scene, out=sys.argv[2], controller=law)
except KeyboardInterrupt:
    print("KeyboardInterrupt", json.load(open(sys.argv[2] + "/summary.json"))["status"])
"""


def test_ctrl_c_stops_a_run_from_python_with_its_outputs_complete(tmp_path):
    import signal
    import time
    script = tmp_path / "ctrl_c.py"
    script.write_text(CTRL_C)
    out = tmp_path / "out"
    child = subprocess.Popen([sys.executable, str(script), DEMO, str(out)], stdout=subprocess.PIPE, text=True,
                             env=dict(os.environ))
    assert child.stdout.readline().strip() == "started"
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    printed, _ = child.communicate(timeout=60)
    assert printed.strip() == "KeyboardInterrupt interrupted"
    header, rows = read_csv(out / "telemetry.csv")
    assert 0 < len(rows) < 40 * 5400 and rows[-1][0] == str(len(rows) - 1)


def program_stderr(*args):
    done = subprocess.run([BINARY, *args], capture_output=True, text=True)
    return done.returncode, done.stderr


def test_a_run_into_a_folder_compiles_its_scene_once(tmp_path):
    scene = aeroform.load_scene(DEMO, SHORT)
    before = aeroform._aeroform.compile_count()
    result = aeroform.run(scene, out=tmp_path)
    assert aeroform._aeroform.compile_count() - before == 1
    assert result.status == "complete" and (tmp_path / "summary.json").exists()
    assert result.summary == __import__("json").load(open(tmp_path / "summary.json"))


def test_each_failure_raises_its_exception_with_the_programs_message(tmp_path):
    # a scene the program refuses: SceneError, its diagnostics the program's lines
    code, err = program_stderr("run", DEMO, "--no-render", "-o", str(tmp_path / "a"), "--set", 'controller.type="external"')
    assert code == 2
    with pytest.raises(aeroform.SceneError) as caught:
        aeroform.run(aeroform.load_scene(DEMO, {"controller.type": "external"}), out=tmp_path / "b")
    assert [d.text for d in caught.value.diagnostics] == err.splitlines()
    assert not (tmp_path / "b").exists()

    # a folder that cannot be made: OSError, the program's message after "aeroform: "
    (tmp_path / "file").write_text("")
    unwritable = tmp_path / "file" / "out"
    code, err = program_stderr("run", DEMO, "--no-render", "-q", "-o", str(unwritable), "--set", "time.duration_s=60")
    assert code == 3
    with pytest.raises(OSError) as caught:
        aeroform.run(aeroform.load_scene(DEMO, {"time.duration_s": 60}), out=unwritable)
    assert err == f"aeroform: {caught.value}\n"

    # a run that fails on valid input: RunError (a RuntimeError) with the summary, files kept
    strict = os.path.join(SOURCE, "scenes", "k1_avoid_linear.toml")
    code, err = program_stderr("run", strict, "--no-render", "-q", "-o", str(tmp_path / "c"),
                               "--set", "run.require_no_zone_violation=true")
    assert code == 1
    scene = aeroform.load_scene(strict, {"run.require_no_zone_violation": True})
    with pytest.raises(RuntimeError) as caught:
        aeroform.run(scene, out=tmp_path / "d")
    assert isinstance(caught.value, aeroform.RunError)
    assert err == f"aeroform: {caught.value}\n"
    assert caught.value.summary["results"]["zone_violated"] is True
    assert (tmp_path / "d" / "telemetry.csv").exists()
    with pytest.raises(aeroform.RunError) as in_memory:
        aeroform.run(scene)
    assert str(in_memory.value) == str(caught.value)


def defined_symbols(path):
    done = subprocess.run(["nm", "-C", "--defined-only", path], capture_output=True, text=True, check=True)
    return done.stdout


def test_the_module_links_the_run_library_and_nothing_of_the_program():
    module = defined_symbols(aeroform._aeroform.__file__)
    assert "aeroform::run::RunCompiled" in module
    for program_only in ("CLI::", "aeroform::cli::"):
        assert program_only in defined_symbols(BINARY)  # the check can see them where they are
        assert program_only not in module, program_only
