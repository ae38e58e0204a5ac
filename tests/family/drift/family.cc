// The toy family's engine part: its controller, its feature and its declaration.
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/core/controller.h"
#include "engine/core/feature.h"
#include "engine/core/sim.h"
#include "engine/core/units.h"
#include "tests/family/drift/family.h"

namespace aeroform::drift {
namespace {

class Controller final : public aeroform::Controller {
 public:
  explicit Controller(const Spec& spec) : spec_(spec) {}
  std::string_view Name() const override { return "drift"; }
  ControlCommand Command(const Model& model, const State& state) const override {
    const double t_s = model.TimeOf(state.tick);
    const bool burning = t_s >= spec_.start_s && t_s < spec_.start_s + spec_.burn_s;
    ControlCommand cmd;
    cmd.n_cmd_O[0] = PlateNormal({0.0, DegToRad(90.0)});
    cmd.n_cmd_O[1] = PlateNormal({DegToRad(burning ? 90.0 : 0.0), DegToRad(90.0)});
    return cmd;
  }

 private:
  Spec spec_;
};

constexpr std::string_view kColumns[] = {"drift_rate_mps"};

class Feature final : public aeroform::Feature {
 public:
  explicit Feature(const Spec& spec) : spec_(spec) {}
  std::string_view Name() const override { return "drift"; }
  std::span<const std::string_view> TelemetryColumns() const override { return kColumns; }
  void AppendTelemetry(const Model& model, const StepRecord& r, std::vector<double>& out) const override {
    out.push_back(DriftRate_mps(r.x_O[1] - r.x_O[0], model.orbit.omega_rad_s));
  }
  void AddToSnapshot(const Model&, Snapshot& snapshot) const override {
    snapshot.family_state = std::make_shared<const Shown>(spec_.start_s, spec_.burn_s);
  }
  void AddResults(const Model& model, const RunResult& run, const SummaryInfo&,
                  nlohmann::ordered_json& results) const override {
    const Vector6d rel = run.final_state.sat[1].x_O - run.final_state.sat[0].x_O;
    results["drift_rate_final_mps"] = DriftRate_mps(rel, model.orbit.omega_rad_s);
  }

 private:
  Spec spec_;
};

void Compile(const SceneSpec& s, Model& m, Checker& check) {
  const Spec& d = s.controller.Family<Spec>();
  const double end_s = m.TimeOf(m.n_ticks);
  if (d.start_s >= end_s) {
    check.Error("controller.drift.start_s", "starts after the run's end, " + std::to_string(end_s) + " s");
  }
  m.controller = std::make_shared<Controller>(d);
  m.feature = std::make_shared<Feature>(d);
}

std::vector<std::string> Plots(const SceneSpec&) { return {"drift", "distance"}; }

}  // namespace

const ControllerFamily kFamily{
    .name = "drift",
    .types = kTypes,
    .types_doc = "drift (a test's own family)",
    .new_section = [] { return FamilySection::Of<Spec>("drift"); },
    .compile = Compile,
    .default_plots = Plots,
    .plots = kPlots,
};

}  // namespace aeroform::drift
