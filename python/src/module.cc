// aeroform._aeroform: the native half of the Python module, thin glue over the engine, the
// offscreen dashboard and the run library (render/run/; docs/python.md). The public API, its
// docstrings and SceneError live in python/aeroform/__init__.py.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/core/sim.h"
#include "engine/core/units.h"
#include "engine/core/version.h"
#include "engine/external/external_controller.h"
#include "engine/io/assets.h"
#include "engine/io/files.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"
#include "render/image/compare.h"
#include "render/offscreen/offscreen.h"
#include "render/review/page.h"
#include "render/run/density.h"
#include "render/run/run.h"

namespace py = pybind11;

namespace aeroform::python {
namespace {

// Raises aeroform.SceneError with every diagnostic, as the command line prints them.
[[noreturn]] void RaiseSceneError(const Diagnostics& diagnostics) {
  py::list items;
  for (const Diagnostic& d : diagnostics) {
    items.append(py::make_tuple(d.file, d.line, d.column, d.key, d.message, d.Format()));
  }
  const py::object type = py::module_::import("aeroform._errors").attr("SceneError");
  const py::object error = type(FormatAll(diagnostics), items);
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

[[noreturn]] void RaiseOsError(const std::string& message) {
  PyErr_SetString(PyExc_OSError, message.c_str());
  throw py::error_already_set();
}

// Raises aeroform.RunError (a RuntimeError) with the program's message and the summary, if any.
[[noreturn]] void RaiseRunError(const std::string& message, const std::string& summary_json) {
  const py::object type = py::module_::import("aeroform._errors").attr("RunError");
  const py::object error = type(message, summary_json);
  PyErr_SetObject(type.ptr(), error.ptr());
  throw py::error_already_set();
}

// Raises what a report of the run library says went wrong, with the message the program prints:
// SceneError for bad input, OSError for an output not written, RunError for a run that failed or
// could not go on. A run stopped by the caller returns (its summary says "interrupted").
void RaiseUnlessComplete(const run::Report& report) {
  switch (report.outcome) {
    case run::Outcome::kBadInput: RaiseSceneError(report.diagnostics);
    case run::Outcome::kIo: RaiseOsError(report.Message());
    case run::Outcome::kFailed: RaiseRunError(report.Message(), report.summary_json);
    case run::Outcome::kInterrupted:
    case run::Outcome::kComplete: return;
  }
}

// A parsed scene and how it was given (the path and overrides, as Scene.path and Scene.overrides).
struct Scene {
  ParsedScene parsed;
  std::string path;
  std::vector<std::string> overrides;
};

Scene LoadSceneOrRaise(const std::string& path, const std::vector<std::string>& overrides) {
  Result<ParsedScene> loaded = LoadScene(path, overrides);
  if (!loaded.ok()) RaiseSceneError(loaded.diagnostics);
  return Scene{std::move(*loaded.value), path, overrides};
}

// Telemetry rows kept as numbers, a flat row-major table of the model's TelemetryColumnsOf.
class TelemetryTable final : public RunObserver {
 public:
  explicit TelemetryTable(const Model& model) : model_(model), columns_(TelemetryColumnsOf(model)) {}
  bool OnStep(const StepRecord& record) override {
    Add(record);
    return true;
  }
  void Add(const StepRecord& record) {
    AppendTelemetryValues(record, ZoneOf(model_, record.x_O[1] - record.x_O[0], record.t_s), values_);
    AppendFamilyTelemetry(model_, record, values_);
  }
  // (column names, whether each is a flag, the (rows × columns) float64 table: one copy)
  py::tuple Columns() const {
    const auto columns = static_cast<py::ssize_t>(columns_.size());
    const auto rows = static_cast<py::ssize_t>(values_.size()) / columns;
    py::array_t<double> a({rows, columns});
    std::copy(values_.begin(), values_.end(), a.mutable_data());
    std::vector<bool> flags;
    for (size_t i = 0; i < columns_.size(); ++i) flags.push_back(i < TelemetryColumns().size() && TelemetryColumnIsFlag(i));
    return py::make_tuple(columns_, flags, a);
  }

 private:
  const Model& model_;
  std::vector<std::string> columns_;
  std::vector<double> values_;
};

// One satellite's or the formation's state as numpy-friendly values for a Python controller.
py::dict StateDict(const Model& model, const State& state) {
  py::dict d;
  d["t_s"] = model.TimeOf(state.tick);
  d["tick"] = state.tick;
  d["omega_rad_s"] = model.orbit.omega_rad_s;  // the orbit's rate λ
  d["k_mps2"] = model.sat[0].k_mps2;            // ρV²S/m of satellite 1's plate: the force scale
  const Vector6d rel = state.sat[1].x_O - state.sat[0].x_O;
  d["rel_O"] = py::array_t<double>(6, rel.data());
  py::list sats;
  for (const SatelliteState& s : state.sat) {
    py::dict one;
    one["x_O"] = py::array_t<double>(6, s.x_O.data());
    one["n_O"] = py::array_t<double>(3, s.plate.n_O.data());
    one["n_cmd_O"] = py::array_t<double>(3, s.n_cmd_O.data());
    const PlateAngles a = AnglesOfNormal(s.plate.n_O);
    one["theta_deg"] = RadToDeg(a.theta_rad);
    one["phi_deg"] = RadToDeg(a.phi_rad);
    one["rate_deg_s"] = RadToDeg(s.plate.w_rad_s_O.norm());
    one["f_O_mps2"] = py::array_t<double>(3, s.f_O.data());
    sats.append(one);
  }
  d["sat"] = sats;
  d["u"] = py::array_t<double>(3, state.u.data());
  d["du_mps2"] = py::array_t<double>(3, state.ForceDifference().data());
  return d;
}

// The command of what a Python controller returned: 2×2 angles in degrees (θ, φ per plate), 2×3
// plate normals in frame O, or a dict with "angles_deg" or "normals_O" and optionally "u_dem" and
// "du_dem_mps2".
ControlCommand CommandOf(const py::object& returned) {
  ControlCommand c;
  py::object plates = returned;
  if (py::isinstance<py::dict>(returned)) {
    const py::dict d = returned.cast<py::dict>();
    const bool angles = d.contains("angles_deg"), normals = d.contains("normals_O");
    if (angles == normals) {
      throw py::value_error("the controller's dict must hold one of 'angles_deg' (2x2) or 'normals_O' (2x3)");
    }
    plates = d[angles ? "angles_deg" : "normals_O"];
    for (const auto& [key, target] : {std::pair{"u_dem", &c.u_dem}, std::pair{"du_dem_mps2", &c.du_dem_mps2}}) {
      if (!d.contains(key)) continue;
      const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d[key]);
      if (!v || v.size() != 3) throw py::value_error(std::string("the controller's '") + key + "' must have 3 numbers");
      *target = Eigen::Vector3d(v.data()[0], v.data()[1], v.data()[2]);
    }
  }
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(plates);
  if (!a || a.ndim() != 2 || a.shape(0) != 2 || (a.shape(1) != 2 && a.shape(1) != 3)) {
    throw py::value_error("the controller must return each plate's (theta_deg, phi_deg) as a 2x2 array, "
                          "or its normal in frame O as a 2x3 array (or a dict with 'angles_deg' or 'normals_O')");
  }
  const double* v = a.data();
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector3d n;
    if (a.shape(1) == 2) {
      n = PlateNormal({DegToRad(v[2 * i]), DegToRad(v[2 * i + 1])});
    } else {
      n = Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      if (!(n.norm() > 0.0) || !n.allFinite()) throw py::value_error("a plate normal must be finite and non-zero");
      n.normalize();
    }
    if (!n.allFinite()) throw py::value_error("the controller returned angles that are not finite");
    c.n_cmd_O[static_cast<size_t>(i)] = n;
  }
  return c;
}

// Where a run that catches a controller's exception (Run) keeps the Python one, to raise it
// again, traceback and all, once the run's outputs are complete.
using RaisedSlot = std::shared_ptr<std::optional<py::error_already_set>>;

// The law of controller.type = "external": calls f(t_s, state) in Python. With a slot, a Python
// exception is kept there and the engine sees a std::runtime_error with its text.
// A perturbed scene's linear twin calls the law too, with its own state: the dict says which.
ExternalLaw LawOf(py::object controller, bool perturbed, RaisedSlot raised = nullptr) {
  return [controller = std::move(controller), perturbed, raised](const Model& model, const State& state) {
    auto call = [&] {
      py::dict d = StateDict(model, state);
      d["linear_twin"] = perturbed && !model.dynamics;
      return CommandOf(controller(model.TimeOf(state.tick), d));
    };
    if (!raised) return call();
    try {
      return call();
    } catch (py::error_already_set& e) {
      const std::string what = e.what();
      const bool interrupt = e.matches(PyExc_KeyboardInterrupt);
      raised->emplace(std::move(e));
      if (interrupt) throw StopRun("interrupted by KeyboardInterrupt");  // as a signal: the outputs stay valid
      throw std::runtime_error(what);
    } catch (const py::builtin_exception& e) {  // what CommandOf found wrong with the return
      e.set_error();
      raised->emplace();
      throw std::runtime_error(e.what());
    }
  };
}

// Ctrl-C in Python during a run: checked every 1024 steps, it stops the run (its outputs stay
// valid) and KeyboardInterrupt is raised after them.
class SignalCheck final : public RunObserver {
 public:
  explicit SignalCheck(RaisedSlot raised) : raised_(std::move(raised)) {}
  bool OnStep(const StepRecord& record) override {
    if (record.tick % 1024 != 1023 || PyErr_CheckSignals() == 0) return true;
    raised_->emplace();  // takes the KeyboardInterrupt set by the check
    return false;  // (the summary says "interrupted")
  }

 private:
  RaisedSlot raised_;
};

// Raises again what the controller raised during a run, if it did.
void RaiseKept(const RaisedSlot& raised) {
  if (raised && raised->has_value()) throw py::error_already_set(**raised);
}

// Compiles a scene, binding `controller` when given; SceneError on bad input.
std::shared_ptr<const Model> CompileOrRaise(const Scene& scene, const py::object& controller,
                                            const RaisedSlot& raised = nullptr) {
  const bool external = !controller.is_none();
  if (external && scene.parsed.spec.controller.type != "external") {
    throw py::value_error("a controller was given, but the scene has controller.type = \"" +
                          scene.parsed.spec.controller.type +
                          "\"; set controller.type = \"external\" (e.g. overrides={\"controller.type\": \"external\"})");
  }
  if (scene.parsed.spec.kind != "run") {
    throw py::value_error("scene '" + scene.path + "' is a study (kind = \"" + scene.parsed.spec.kind + "\"), not a run");
  }
  auto compiled = CompileScene(scene.parsed, {.external_law = external});
  if (!compiled.ok()) RaiseSceneError(compiled.diagnostics);
  const bool perturbed = scene.parsed.spec.physics.model == "perturbed";
  return external ? BindExternalLaw(**compiled.value, LawOf(controller, perturbed, raised)) : *compiled.value;
}

// Stepping a run from Python: the engine's State, its telemetry and (optionally) its frames.
class Simulation {
 public:
  Simulation(const Scene& scene, const py::object& controller, bool render)
      : model_(CompileOrRaise(scene, controller)), view_(scene.parsed.spec.view), state_(InitialState(*model_)),
        table_(*model_) {
    if (render) {
      try {
        renderer_ = std::make_unique<offscreen::DashboardRenderer>(view_);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("cannot render: ") + e.what());
      }
      ObserveIfFrame();
    }
  }

  // n steps; a controller's exception leaves the state of the step before
  void StepN(int64_t n) {
    for (int64_t i = 0; i < n; ++i) {
      const StepRecord record = Step(*model_, state_);
      if (record.status != StepStatus::kOk) {
        throw std::runtime_error(record.status == StepStatus::kNonFinite
                                     ? "the state stopped being finite at t = " + std::to_string(record.t_s) + " s"
                                     : "the truth model failed at t = " + std::to_string(record.t_s) + " s: " + record.error);
      }
      table_.Add(record);
      ObserveIfFrame();
      if (i % 1024 == 1023 && PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C
    }
  }

  double t_s() const { return model_->TimeOf(state_.tick); }
  int64_t tick() const { return state_.tick; }
  int64_t n_ticks() const { return model_->n_ticks; }
  double step_s() const { return model_->step_s; }
  py::dict StatePy() const { return StateDict(*model_, state_); }
  py::dict Zone() const {
    const ZoneStatus z = ZoneOf(*model_, state_.sat[1].x_O - state_.sat[0].x_O, t_s());
    py::dict d;
    d["radius_m"] = z.radius_m;
    d["radius_t_m"] = z.radius_t_m;
    d["distance_m"] = z.distance_m;
    d["clearance_m"] = z.clearance_m;
    d["violated"] = z.violated;
    return d;
  }
  py::tuple Telemetry() const { return table_.Columns(); }

  // H×W×3 uint8, the dashboard of the current state with the history of the frames so far
  py::array_t<uint8_t> Frame() {
    if (!renderer_) throw std::runtime_error("frames need aeroform.Simulation(scene, render=True)");
    const int64_t interval = model_->frame_interval_steps;
    const int64_t index = state_.tick % interval == 0 ? state_.tick / interval : frames_observed_;
    renderer_->Draw(MakeSnapshot(*model_, state_, index), frame_);
    py::array_t<uint8_t> a({static_cast<py::ssize_t>(frame_.height), static_cast<py::ssize_t>(frame_.width),
                            py::ssize_t{3}});
    std::copy(frame_.pixels.begin(), frame_.pixels.end(), a.mutable_data());
    return a;
  }

 private:
  // the dashboard's history holds the frames a run renders: every frame_interval_steps ticks
  void ObserveIfFrame() {
    if (!renderer_ || state_.tick % model_->frame_interval_steps != 0) return;
    renderer_->Observe(MakeSnapshot(*model_, state_, frames_observed_++));
  }

  std::shared_ptr<const Model> model_;
  ViewSpec view_;
  State state_;
  TelemetryTable table_;
  std::unique_ptr<offscreen::DashboardRenderer> renderer_;
  int64_t frames_observed_ = 0;
  image::Rgb8 frame_;
};

// What a whole run gives Python: the summary (JSON text) and the telemetry table.
py::tuple RunInMemory(const Scene& scene, const py::object& controller) {
  const auto raised = std::make_shared<std::optional<py::error_already_set>>();
  const std::shared_ptr<const Model> model = CompileOrRaise(scene, controller, raised);
  TelemetryTable table(*model);
  SignalCheck signals(raised);
  ObserverList also({&table, &signals});
  const run::Report report = run::RunInMemory(scene.parsed, *model, scene.path, &also);
  RaiseKept(raised);
  RaiseUnlessComplete(report);
  return py::make_tuple(report.summary_json, table.Columns());
}

// A run with the program's outputs in `out` (the same files as `aeroform run`): summary.json's text
// and the telemetry table.
py::tuple RunToFolder(const Scene& scene, const std::string& out, bool render, const py::object& controller) {
  const auto raised = std::make_shared<std::optional<py::error_already_set>>();
  // compiled once, here: the same checks and errors as the other calls, and the run flies it
  const std::shared_ptr<const Model> model = CompileOrRaise(scene, controller, raised);
  TelemetryTable table(*model);
  SignalCheck signals(raised);
  ObserverList also({&table, &signals});
  run::RunRequest request;  // no signal handlers: Python keeps its own SIGINT handler
  request.out_dir = out;
  request.render = render;
  request.tee = &also;
  const run::Report report = run::RunCompiled(scene.parsed, *model, scene.path, request);
  RaiseKept(raised);  // after the outputs: what was written stays valid
  RaiseUnlessComplete(report);
  return py::make_tuple(report.summary_json, table.Columns());
}

// `aeroform density` with the keywords given (the others at the command line's defaults): its
// JSON text; ValueError for bad input, OSError when the tables cannot be read.
std::string DensityJson(const py::kwargs& given) {
  run::DensityQuery o;
  for (const auto& [key_object, value] : given) {
    const std::string key = py::str(key_object);
    if (key == "altitude_km") o.altitude_km = value.cast<double>();
    else if (key == "lat_deg") o.lat_deg = value.cast<double>();
    else if (key == "lon_deg") o.lon_deg = value.cast<double>();
    else if (key == "ecef_m") o.ecef_m = value.cast<std::vector<double>>();
    else if (key == "eci_m") o.eci_m = value.cast<std::vector<double>>();
    else if (key == "epoch") o.epoch = value.cast<std::string>();
    else if (key == "model") o.model = value.cast<std::string>();
    else if (key == "f107") o.settings.weather.f107 = value.cast<double>();
    else if (key == "f81") o.settings.weather.f81 = value.cast<double>();
    else if (key == "kp") o.settings.weather.kp = value.cast<double>();
    else if (key == "kpp") o.kpp = value.cast<double>();
    else if (key == "density_kg_m3") o.settings.constant_kg_m3 = value.cast<double>();
    else if (key == "reference_height_km") o.settings.reference_height_km = value.cast<double>();
    else if (key == "scale_height_km") o.settings.scale_height_km = value.cast<double>();
    else throw py::type_error("density() got an unexpected keyword '" + key + "'");
  }
  for (const auto* v : {&o.ecef_m, &o.eci_m}) {
    if (!v->empty() && v->size() != 3) throw py::value_error("a position needs 3 numbers (x, y, z in m)");
  }
  if (o.model != "gost2004" && o.model != "exponential" && o.model != "constant") {
    throw py::value_error("model must be \"gost2004\", \"exponential\" or \"constant\", got \"" + o.model + "\"");
  }
  try {
    const auto answer = run::DensityJson(o);
    if (!answer.ok()) throw py::value_error(answer.diagnostics.front().message);
    return answer.value->dump(2);
  } catch (const IoError& e) {
    RaiseOsError(e.what());
  }
}

// An H×W×3 uint8 array, or a PNG file's pixels.
image::Rgb8 ImageOf(const py::object& given) {
  if (py::isinstance<py::str>(given) || py::hasattr(given, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(given));
    try {
      return image::ReadPng(path);
    } catch (const std::runtime_error& e) {
      throw py::value_error(e.what());
    }
  }
  const auto a = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(given);
  if (!a || a.ndim() != 3 || a.shape(2) != 3) throw py::value_error("an image is a PNG path or an HxWx3 uint8 array");
  image::Rgb8 out;
  out.height = static_cast<int>(a.shape(0));
  out.width = static_cast<int>(a.shape(1));
  out.pixels.assign(a.data(), a.data() + a.size());
  return out;
}

// `aeroform compare` of two images, with its settings (the snapshot tests' by default).
py::dict CompareImagesPy(const py::object& expected, const py::object& actual, int tolerance, int edge_slack,
                         int edge_contrast, int64_t max_cluster_px, double max_fraction) {
  const image::Comparison c = image::CompareImages(
      ImageOf(expected), ImageOf(actual), {tolerance, edge_slack, edge_contrast, max_cluster_px, max_fraction});
  py::dict d;
  d["agree"] = c.agree;
  d["same_size"] = c.same_size;
  d["max_channel"] = c.max_channel;
  d["mean_channel"] = c.mean_channel;
  d["counted_px"] = c.counted_px;
  d["edge_px"] = c.edge_px;
  d["largest_cluster_px"] = c.largest_cluster_px;
  d["largest_cluster_box"] = py::make_tuple(c.cluster_x, c.cluster_y, c.cluster_w, c.cluster_h);
  return d;
}

// A study with the program's outputs in `out`: summary.json's text.
std::string RunStudyToFolder(const Scene& scene, const std::string& out, int jobs, bool render) {
  if (scene.parsed.spec.kind != "study") {
    throw py::value_error("scene '" + scene.path + "' is a run (kind = \"" + scene.parsed.spec.kind +
                          "\"); aeroform.run flies it");
  }
  run::RunRequest request;
  request.out_dir = out;
  request.render = render;
  request.jobs = jobs;
  run::Report report;
  {
    py::gil_scoped_release release;  // the points run on threads in C++ alone
    report = run::RunParsed(scene.parsed, scene.path, request);
  }
  RaiseUnlessComplete(report);
  return report.summary_json;
}

// `aeroform review`: the page of run folders, written to `page`; ValueError for a folder that is
// not one run's (nothing written), OSError when the page cannot be written.
void WriteReviewPy(const std::vector<std::string>& dirs, const std::string& page) {
  const std::vector<std::filesystem::path> folders(dirs.begin(), dirs.end());
  try {
    review::WriteReviewPage(folders, page);
  } catch (const review::ReviewError& e) {
    throw py::value_error(e.what());
  } catch (const IoError& e) {
    RaiseOsError(e.what());
  }
}

}  // namespace
}  // namespace aeroform::python

PYBIND11_MODULE(_aeroform, m) {
  using namespace aeroform;
  using namespace aeroform::python;
  m.doc() = "aeroform's native module; use the package aeroform";
  m.attr("__version__") = Version();
  m.def("assets_dir", &AssetsDir);
  m.def("set_installed_assets_dir", &SetInstalledAssetsDir);
  m.def("telemetry_columns", &TelemetryColumns);
  py::class_<Scene>(m, "Scene")
      .def_property_readonly("path", [](const Scene& s) { return s.path; })
      .def_property_readonly("overrides", [](const Scene& s) { return s.overrides; })
      .def_property_readonly("name", [](const Scene& s) { return s.parsed.spec.name; })
      .def_property_readonly("kind", [](const Scene& s) { return s.parsed.spec.kind; })
      .def_property_readonly("controller_type", [](const Scene& s) { return s.parsed.spec.controller.type; })
      .def("resolved_toml", [](const Scene& s) { return ResolvedToml(s.parsed.spec); });
  m.def("load_scene", &LoadSceneOrRaise, py::arg("path"), py::arg("overrides"));
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const Scene&, const py::object&, bool>(), py::arg("scene"), py::arg("controller"),
           py::arg("render"))
      .def("step", &Simulation::StepN, py::arg("n") = 1)
      .def_property_readonly("t_s", &Simulation::t_s)
      .def_property_readonly("tick", &Simulation::tick)
      .def_property_readonly("n_ticks", &Simulation::n_ticks)
      .def_property_readonly("step_s", &Simulation::step_s)
      .def_property_readonly("state", &Simulation::StatePy)
      .def_property_readonly("zone", &Simulation::Zone)
      .def("telemetry_table", &Simulation::Telemetry)
      .def("frame", &Simulation::Frame);
  m.def("run_in_memory", &RunInMemory, py::arg("scene"), py::arg("controller"));
  m.def("density_json", &DensityJson);
  const image::CompareOptions d;
  m.def("compare", &CompareImagesPy, py::arg("expected"), py::arg("actual"), py::arg("tolerance") = d.tolerance,
        py::arg("edge_slack") = d.edge_slack, py::arg("edge_contrast") = d.edge_contrast,
        py::arg("max_cluster_px") = d.max_cluster_px, py::arg("max_fraction") = d.max_fraction);
  m.def("write_review", &WriteReviewPy, py::arg("dirs"), py::arg("page"));
  m.def("run_study_to_folder", &RunStudyToFolder, py::arg("scene"), py::arg("out"), py::arg("jobs"), py::arg("render"));
  m.def("compile_count", &ScenesCompiled);
  m.def("run_to_folder", &RunToFolder, py::arg("scene"), py::arg("out"), py::arg("render"), py::arg("controller"));
}
