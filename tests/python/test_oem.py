"""sat1.oem and sat2.oem read by a parser written from CCSDS 502.0-B-2 (OEM 2.0, KVN), and checked
against the telemetry, the invariance of distances under rotation and finite differences."""
import datetime
import os
import re
import subprocess

import numpy as np

import aeroform

SOURCE = os.environ["AEROFORM_SOURCE_DIR"]
BINARY = os.environ["AEROFORM_BINARY"]
SCENES = os.path.join(SOURCE, "scenes")

HEADER = ["CCSDS_OEM_VERS", "CREATION_DATE", "ORIGINATOR"]
# metadata keywords in the standard's order; the optional ones may be left out
METADATA = [("OBJECT_NAME", True), ("OBJECT_ID", True), ("CENTER_NAME", True), ("REF_FRAME", True),
            ("REF_FRAME_EPOCH", False), ("TIME_SYSTEM", True), ("START_TIME", True),
            ("USEABLE_START_TIME", False), ("USEABLE_STOP_TIME", False), ("STOP_TIME", True),
            ("INTERPOLATION", False), ("INTERPOLATION_DEGREE", False)]
TIME = re.compile(r"^\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}(\.\d+)?$")


def parse_oem(text):
    """Header, one metadata block and its ephemeris lines; asserts the KVN rules on the way."""
    assert "\t" not in text, "KVN allows no tabs"
    lines = [line.strip() for line in text.splitlines()]
    lines = [line for line in lines if line]
    k = 0

    def keyword_value(line):
        key, _, value = line.partition("=")
        assert _, f"not KEY = VALUE: {line!r}"
        return key.strip(), value.strip()

    header = {}
    for expected in HEADER:
        while expected != "CCSDS_OEM_VERS" and lines[k].startswith("COMMENT"):
            k += 1
        key, value = keyword_value(lines[k])
        assert key == expected, f"header: {key} where {expected} must come"
        header[key] = value
        k += 1
    assert header["CCSDS_OEM_VERS"] == "2.0"
    assert lines[k] == "META_START"
    k += 1
    while lines[k].startswith("COMMENT"):
        k += 1
    meta = {}
    order = iter(METADATA)
    while lines[k] != "META_STOP":
        key, value = keyword_value(lines[k])
        for name, mandatory in order:
            if name == key:
                break
            assert not mandatory, f"metadata: {name} is missing or out of order before {key}"
        else:
            raise AssertionError(f"metadata: unknown or misplaced {key}")
        meta[key] = value
        k += 1
    assert all(name in meta for name, mandatory in METADATA if mandatory)
    k += 1
    while lines[k].startswith("COMMENT"):  # comments only at the start of the data
        k += 1
    epochs, states = [], []
    for line in lines[k:]:
        fields = line.split()
        assert not line.startswith("COMMENT") and len(fields) in (7, 10), line
        assert TIME.match(fields[0]), fields[0]
        epochs.append(fields[0])
        states.append([float(f) for f in fields[1:7]])
    assert epochs[0] == meta["START_TIME"] and epochs[-1] == meta["STOP_TIME"]
    return header, meta, epochs, np.array(states) * 1000.0  # km, km/s → m, m/s


def times_s(epochs, epoch):
    t0 = datetime.datetime.fromisoformat(epoch.replace("Z", "+00:00")).replace(tzinfo=None)
    return np.array([(datetime.datetime.fromisoformat(e) - t0).total_seconds() for e in epochs])


def test_perturbed_runs_write_inertial_trajectories_that_agree_with_the_telemetry(tmp_path):
    epoch = "2015-12-31T23:55:00Z"  # the run crosses midnight and the new year
    scene = aeroform.load_scene(os.path.join(SCENES, "k2_perturbed_reconfiguration.toml"),
                                {"time.duration_s": 600, "run.write_oem": True, "atmosphere.epoch": epoch})
    result = aeroform.run(scene, out=tmp_path)
    t = result.telemetry
    _, meta1, epochs, x1 = parse_oem((tmp_path / "sat1.oem").read_text())
    _, meta2, epochs2, x2 = parse_oem((tmp_path / "sat2.oem").read_text())
    assert (meta1["CENTER_NAME"], meta1["REF_FRAME"], meta1["TIME_SYSTEM"]) == ("EARTH", "TOD", "UTC")
    assert meta1["REF_FRAME_EPOCH"] == "2015-12-31T23:55:00.000000" and epochs == epochs2
    assert meta1["STOP_TIME"] == "2016-01-01T00:05:00.000000"
    # one line per step and the final state, one second apart (datetime, not aeroform, counts)
    np.testing.assert_array_equal(times_s(epochs, epoch), np.arange(601.0))
    np.testing.assert_array_equal(times_s(epochs[:-1], epoch), t["t_s"])
    # a distance is the same in every frame: |r2 − r1| inertial against the telemetry's rel_O
    d_oem = np.linalg.norm(x2[:-1, :3] - x1[:-1, :3], axis=1)
    d_tel = np.sqrt(t["rel_x_m"] ** 2 + t["rel_y_m"] ** 2 + t["rel_z_m"] ** 2)
    np.testing.assert_allclose(d_oem, d_tel, rtol=0, atol=2e-5)
    # velocities are the positions' derivative: central differences err by ~ω³r·Δt²/6 ≈ 2 mm/s
    for x in (x1, x2):
        central = (x[2:, :3] - x[:-2, :3]) / 2.0
        assert np.abs(central - x[1:-1, 3:]).max() < 5e-3
        assert 6.6e6 < np.linalg.norm(x[0, :3]) < 6.8e6  # a low Earth orbit, in m


def test_linear_runs_write_the_states_about_o_in_rtn_axes(tmp_path):
    # the command line's --oem, on the demo
    subprocess.run([BINARY, "run", os.path.join(SCENES, "demo.toml"), "--no-render", "-q", "--oem", "-o",
                    str(tmp_path), "--set", "time.duration_s=120"], check=True)
    columns, rows = None, []
    with open(tmp_path / "telemetry.csv") as f:
        columns = f.readline().strip().split(",")
        rows = [[float(c) if c else np.nan for c in line.strip().split(",")] for line in f]
    tel = dict(zip(columns, np.array(rows).T))
    for index in (1, 2):
        _, meta, epochs, x = parse_oem((tmp_path / f"sat{index}.oem").read_text())
        assert (meta["CENTER_NAME"], meta["REF_FRAME"]) == ("O", "RTN")
        assert len(epochs) == 121 and epochs[0] == "2012-01-01T00:00:00.000000"
        s = f"sat{index}_"
        # RTN = (radial z, along-track x, normal y) of frame O, printed to 1e-9 km and 1e-12 km/s
        expected = np.stack([tel[s + "z_m"], tel[s + "x_m"], tel[s + "y_m"],
                             tel[s + "vz_mps"], tel[s + "vx_mps"], tel[s + "vy_mps"]], axis=1)
        np.testing.assert_allclose(x[:-1, :3], expected[:, :3], rtol=0, atol=1e-6)
        np.testing.assert_allclose(x[:-1, 3:], expected[:, 3:], rtol=0, atol=1e-9)
    assert not (tmp_path / "frames").exists()


def test_without_the_option_no_oem_is_written(tmp_path):
    aeroform.run(aeroform.load_scene(os.path.join(SCENES, "demo.toml"), {"time.duration_s": 10}), out=tmp_path)
    assert not list(tmp_path.glob("*.oem"))
