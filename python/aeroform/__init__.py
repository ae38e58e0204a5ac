"""aeroform: formation flying by aerodynamic forces, in Python.

Load a scene, fly it (with aeroform's controllers or your own), and get numpy telemetry, the
summary and the dashboard's frames as arrays::

    import aeroform
    scene = aeroform.load_scene("scenes/demo.toml", overrides={"time.duration_orbits": 1})
    result = aeroform.run(scene)
    result.telemetry["rel_x_m"]          # numpy float64, one value per step

See docs/python.md for the whole API and examples/python/ for worked examples.
"""
from __future__ import annotations

import csv
import json
import os
import tempfile
import tomllib
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Optional

import numpy as np

from . import _aeroform
from ._errors import Diagnostic, RunError, SceneError

__version__: str = _aeroform.__version__

# installed as <prefix>/lib/python3/dist-packages/aeroform: the fonts and tables are in
# <prefix>/share/aeroform (in the build tree the native module knows the source's assets/)
_aeroform.set_installed_assets_dir(
    os.path.normpath(os.path.join(os.path.dirname(__file__), *[os.pardir] * 4, "share", "aeroform")))
__all__ = ["Diagnostic", "Result", "RunError", "Scene", "SceneError", "Simulation", "StudyResult", "compare", "density", "review",
           "load_scene", "run", "run_study", "telemetry_columns", "__version__"]

#: f(t_s, state) -> the plates' commands; see Simulation.
Controller = Callable[[float, dict], Any]


def _toml_value(value: Any) -> str:
    # a --set override's VALUE in TOML syntax: strings quoted, booleans lower case, lists bracketed
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    return repr(float(value))


def _override_text(key: str, value: Any) -> str:
    return f"{key}={_toml_value(value)}"


class Scene:
    """A parsed scene file with its overrides. Make one with load_scene."""

    def __init__(self, native: "_aeroform.Scene"):
        self._native = native

    @property
    def path(self) -> str:
        """The scene file, as given."""
        return self._native.path

    @property
    def name(self) -> str:
        return self._native.name

    @property
    def kind(self) -> str:
        """"run" or "study"."""
        return self._native.kind

    @property
    def controller_type(self) -> str:
        return self._native.controller_type

    def resolved_toml(self) -> str:
        """The scene with every default filled in, as `aeroform run` writes scene.resolved.toml."""
        return self._native.resolved_toml()

    def to_dict(self) -> dict:
        """The resolved scene as nested dicts (the TOML of resolved_toml, parsed)."""
        return tomllib.loads(self.resolved_toml())

    def __repr__(self) -> str:
        return f"aeroform.Scene({self.path!r}, name={self.name!r}, controller={self.controller_type!r})"


def load_scene(path: str | os.PathLike, overrides: Optional[Mapping[str, Any]] = None) -> Scene:
    """Reads and checks a scene file.

    overrides maps dotted keys to values, as `--set KEY=VALUE` on the command line, e.g.
    {"physics.altitude_km": 355, "controller.type": "external"}.

    Raises SceneError with every diagnostic (file:line:column: key: message) when the scene is bad.
    """
    texts = [_override_text(k, v) for k, v in (overrides or {}).items()]
    return Scene(_aeroform.load_scene(os.fspath(path), texts))


def telemetry_columns() -> list[str]:
    """The telemetry's column names every run has, in telemetry.csv's order (a controller family
    may add its own after them); each name carries its unit."""
    return list(_aeroform.telemetry_columns())


def _columns(columns: tuple) -> dict[str, np.ndarray]:
    # one contiguous array per column (every run's, then the controller family's own): float64,
    # or bool for the flags
    names, flags, table = columns
    return {name: (table[:, i] != 0.0) if flag else np.ascontiguousarray(table[:, i])
            for i, (name, flag) in enumerate(zip(names, flags))}


@dataclass
class Result:
    """What a run gives: its summary (summary.json as a dict), its telemetry (column name ->
    numpy array) and, when it wrote them, the folder of its files."""

    summary: dict
    telemetry: dict[str, np.ndarray]
    out: Optional[str] = None

    @property
    def status(self) -> str:
        return self.summary["status"]


def run(scene: Scene, out: Optional[str | os.PathLike] = None, render: bool = False,
        controller: Optional[Controller] = None) -> Result:
    """Flies a run scene from start to end.

    Without out, nothing is written and the run is not rendered. With out, the run writes the same
    files as `aeroform run SCENE -o OUT` (telemetry.csv, summary.json, scene.resolved.toml and, with
    render=True, frames/ and contact_sheet.png).

    controller flies a scene with controller.type = "external" (see Simulation). An exception in it
    stops the run and is raised again; the files written up to then stay valid.

    What the program reports as an error is raised with its message (the text after
    "aeroform: "): SceneError for bad input, OSError for an output that cannot be written, RunError
    (a RuntimeError) for a run that failed on valid input (a solver, a state that stops being
    finite; its summary in .summary, and with out the files stay valid) or cannot go on (no GL
    context to render with).
    """
    if out is None:
        if render:
            raise ValueError("render=True writes frames: give out=FOLDER")
        summary_text, table = _aeroform.run_in_memory(scene._native, controller)
        return Result(json.loads(summary_text), _columns(table))
    folder = os.fspath(out)
    summary_text, table = _aeroform.run_to_folder(scene._native, folder, render, controller)
    return Result(json.loads(summary_text), _columns(table), folder)


class Simulation:
    """A run stepped from Python.

    sim = aeroform.Simulation(scene)           # aeroform's own controller
    sim = aeroform.Simulation(scene, controller=f, render=True)

    With controller.type = "external", f(t_s, state) commands the plates each step. It returns
    either each plate's (theta_deg, phi_deg) as a 2x2 array, or each plate's normal in frame O as
    a 2x3 array, or a dict {"angles_deg" or "normals_O": ..., "u_dem": [3 numbers],
    "du_dem_mps2": [3 numbers]} whose demands go to the telemetry and the plots. The engine applies
    the slew limits, the forces and the truth model as for its own controllers. state is the dict
    of Simulation.state.

    An exception in f propagates out of step(); the simulation stays at the step before.
    render=True keeps the dashboard's history so that frame() draws what the PNG frames show.
    """

    def __init__(self, scene: Scene, controller: Optional[Controller] = None, render: bool = False):
        self._native = _aeroform.Simulation(scene._native, controller, render)
        self.scene = scene

    def step(self, n: int = 1) -> None:
        """Advances n control steps (time.step_s each)."""
        self._native.step(n)

    @property
    def t_s(self) -> float:
        """Simulated time, s."""
        return self._native.t_s

    @property
    def tick(self) -> int:
        """Steps taken."""
        return self._native.tick

    @property
    def step_s(self) -> float:
        """The control and physics step (time.step_s), s."""
        return self._native.step_s

    @property
    def n_ticks(self) -> int:
        """Steps in the scene's run (step() may go on beyond them)."""
        return self._native.n_ticks

    @property
    def done(self) -> bool:
        """Whether the scene's duration has been flown."""
        return self._native.tick >= self._native.n_ticks

    @property
    def state(self) -> dict:
        """The state now: t_s, tick, omega_rad_s (the orbit's rate), k_mps2 (satellite 1's plate
        force scale rho V^2 S / m), rel_O (r2 - r1 and v2 - v1 in frame O, m and m/s), sat (two
        dicts: x_O about O, n_O and n_cmd_O plate normals, theta_deg, phi_deg, rate_deg_s,
        f_O_mps2), u (the realised control, model units) and du_mps2 (f2 - f1)."""
        return self._native.state

    @property
    def zone(self) -> dict:
        """The forbidden zone now: radius_m, radius_t_m, distance_m, clearance_m, violated."""
        return self._native.zone

    def telemetry(self) -> dict[str, np.ndarray]:
        """The telemetry rows of the steps so far, as telemetry.csv would hold them."""
        return _columns(self._native.telemetry_table())

    def frame(self) -> np.ndarray:
        """The dashboard now as an H x W x 3 uint8 array (the PNG frame's pixels at frame ticks)."""
        return self._native.frame()


@dataclass
class StudyResult:
    """What a study gives: study.csv as columns (numpy float64 where every cell is a number or
    empty, bool where every cell is true or false, else str), its summary (summary.json as a dict) and the folder of its files."""

    columns: dict[str, np.ndarray]
    summary: dict
    out: Optional[str] = None


def _read_study_csv(path: str) -> dict[str, np.ndarray]:
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns = {}
    for j, name in enumerate(header):
        cells = [r[j] for r in body]
        if cells and all(c in ("true", "false") for c in cells):
            columns[name] = np.array([c == "true" for c in cells])
            continue
        try:
            columns[name] = np.array([float(c) if c else np.nan for c in cells], dtype=np.float64)
        except ValueError:
            columns[name] = np.array(cells, dtype=str)
    return columns


def run_study(scene: Scene, out: Optional[str | os.PathLike] = None, jobs: int = 0,
              render: bool = False) -> StudyResult:
    """Runs a study scene (kind = "study") as `aeroform run` does, its points on `jobs` threads
    (0: one per core). With out, its files stay there (study.csv, summary.json,
    scene.resolved.toml, and chart.png with render=True); without, they go to a temporary folder
    that is removed."""

    def into(folder: str) -> StudyResult:
        summary = json.loads(_aeroform.run_study_to_folder(scene._native, folder, jobs, render))
        return StudyResult(_read_study_csv(os.path.join(folder, "study.csv")), summary, folder)

    if out is not None:
        return into(os.fspath(out))
    with tempfile.TemporaryDirectory(prefix="aeroform_study_") as folder:
        result = into(folder)
    result.out = None
    return result


def density(*, altitude_km: Optional[float] = None, lat_deg: Optional[float] = None,
            lon_deg: Optional[float] = None, ecef_m=None, eci_m=None, epoch: Optional[str] = None,
            model: Optional[str] = None, f107: Optional[float] = None, f81: Optional[float] = None,
            kp: Optional[float] = None, kpp: Optional[float] = None, density_kg_m3: Optional[float] = None,
            reference_height_km: Optional[float] = None, scale_height_km: Optional[float] = None) -> dict:
    """The atmosphere model at a point and epoch, as `aeroform density` prints it (the same keys:
    rho_kg_m3, rho_night_kg_m3, K0..K4, F0, the geodetic point, the Sun, the space weather).

    Give the point as altitude_km (with lat_deg, lon_deg), ecef_m or eci_m ([x, y, z] in m).
    Keywords left out take the command line's defaults. ValueError for bad input."""
    given = {k: v for k, v in locals().items() if v is not None}
    for key in ("ecef_m", "eci_m"):
        if key in given:
            given[key] = [float(x) for x in given[key]]
    return json.loads(_aeroform.density_json(**given))


def review(*runs: str | os.PathLike, out: Optional[str | os.PathLike] = None) -> str:
    """Writes the review page of run folders, as `aeroform review` does (docs/manual.md, "Review
    pages"): one folder's page is DIR/review.html unless `out` names it; several folders, side by
    side on one cursor, need `out`. Returns the page's path. Raises ValueError, with nothing
    written, for a folder that is not one run's."""
    if not runs:
        raise ValueError("review needs at least one run folder")
    if len(runs) > 1 and out is None:
        raise ValueError(f"review of {len(runs)} folders needs out= (the page's file name)")
    page = os.fspath(out) if out is not None else os.path.join(os.fspath(runs[0]), "review.html")
    _aeroform.write_review([os.fspath(r) for r in runs], page)
    return page


def compare(expected, actual, **options) -> dict:
    """Compares two images (PNG paths or H x W x 3 uint8 arrays) as `aeroform compare` does: agree,
    counted_px, edge_px, largest_cluster_px and its box, max_channel, mean_channel. options are
    tolerance, edge_slack, edge_contrast, max_cluster_px and max_fraction (docs/snapshots.md); the
    defaults are the snapshot tests'."""
    return _aeroform.compare(expected, actual, **options)
