#include "engine/output/telemetry.h"

#include <algorithm>
#include <cmath>

#include "engine/core/number_text.h"
#include "engine/core/units.h"
#include "engine/formation/lqr_controller.h"

namespace aeroform {
namespace {

std::vector<std::string> MakeColumns() {
  std::vector<std::string> c = {"t_s"};
  const char* state[] = {"x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps"};
  for (const char* prefix : {"sat1_", "sat2_", "rel_"}) {
    for (const char* s : state) c.push_back(std::string(prefix) + s);
  }
  for (const char* suffix : {"_deg", "_cmd_deg"}) {
    for (const char* angle : {"theta1", "phi1", "theta2", "phi2"}) c.push_back(angle + std::string(suffix));
  }
  c.insert(c.end(), {"rate1_deg_s", "rate2_deg_s"});
  for (const char* suffix : {"", "_cmd", "_dem"}) {
    for (const char* u : {"u1", "u2", "u3"}) c.push_back(u + std::string(suffix));
  }
  for (const char* suffix : {"_mps2", "_cmd_mps2", "_dem_mps2"}) {
    for (const char* du : {"du_x", "du_y", "du_z"}) c.push_back(du + std::string(suffix));
  }
  c.insert(c.end(), {"zone_radius_m", "zone_radius_t_m", "distance_m", "clearance_m", "saturated",
                     "unrealisable", "zone_violated"});
  // the perturbed model: density at and geodetic height of each satellite, the linear twin
  c.insert(c.end(), {"rho1_kg_m3", "rho2_kg_m3", "height1_m", "height2_m", "linear_rel_x_m",
                     "linear_rel_y_m", "linear_rel_z_m"});
  return c;
}

void Cell(std::string& row, double v) {
  row += ',';
  if (!std::isnan(v)) row += FormatNumber(v);
}

void Cells(std::string& row, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) Cell(row, v(i));
}

}  // namespace

const std::vector<std::string>& TelemetryColumns() {
  static const std::vector<std::string> columns = MakeColumns();
  return columns;
}

std::string TelemetryHeader() {
  std::string s;
  for (const std::string& c : TelemetryColumns()) s += (s.empty() ? "" : ",") + c;
  return s + "\n";
}

std::string TelemetryRow(const StepRecord& r, const ZoneStatus& z) {
  std::string row = FormatNumber(r.t_s);
  for (const Vector6d& x : r.x_O) {
    for (int i = 0; i < 6; ++i) Cell(row, x(i));
  }
  const Vector6d rel = r.x_O[1] - r.x_O[0];
  for (int i = 0; i < 6; ++i) Cell(row, rel(i));
  for (const auto* normals : {&r.n_O, &r.n_cmd_O}) {
    for (const Eigen::Vector3d& n : *normals) {
      const PlateAngles a = AnglesOfNormal(n);
      Cell(row, RadToDeg(a.theta_rad));
      Cell(row, RadToDeg(a.phi_rad));
    }
  }
  Cell(row, RadToDeg(r.slew_rate_rad_s[0]));
  Cell(row, RadToDeg(r.slew_rate_rad_s[1]));
  Cells(row, r.u);
  Cells(row, r.u_cmd);
  Cells(row, r.u_dem);
  Cells(row, r.du_mps2);
  Cells(row, r.du_cmd_mps2);
  Cells(row, r.du_dem_mps2);
  // without a zone only the distance exists (3-D); with one, the Oxz distance against it
  const bool zone = z.radius_m > 0.0;
  Cell(row, zone ? z.radius_m : kNaN);
  Cell(row, zone ? z.radius_t_m : kNaN);
  Cell(row, z.distance_m);
  Cell(row, zone ? z.clearance_m : kNaN);
  row += r.saturated ? ",1" : ",0";
  row += r.unrealisable ? ",1" : ",0";
  row += z.violated ? ",1" : ",0";
  for (const double v : r.density_kg_m3) Cell(row, v);
  for (const double v : r.height_m) Cell(row, v);
  for (int i = 0; i < 3; ++i) Cell(row, r.linear_rel_O(i));
  return row + "\n";
}

}  // namespace aeroform

namespace aeroform {

TelemetryRecorder::TelemetryRecorder(const Model& model, std::ostream* out)
    : model_(model), out_(out), min_distance_m_(std::numeric_limits<double>::infinity()) {
  if (out_ != nullptr) *out_ << TelemetryHeader();
}

bool TelemetryRecorder::OnStep(const StepRecord& record) {
  // the distance of the telemetry's distance_m column: in Oxz against a chapter-1 zone
  const ZoneStatus z = ZoneOf(model_, record.x_O[1] - record.x_O[0], record.t_s);
  if (z.distance_m < min_distance_m_) min_distance_m_ = z.distance_m, min_distance_time_s_ = record.t_s;
  zone_violated_ = zone_violated_ || z.violated;
  unrealised_ += record.saturated || record.unrealisable;
  j_mps2_ += record.du_mps2.squaredNorm() * model_.step_s;
  const Vector6d rel = record.x_O[1] - record.x_O[0];
  SampleOrbitError(record.t_s, rel);
  if (model_.lqr) {
    // the LQR's own cost ∫(eᵀQe + uᵀRu) dt, of the truth and of the linear twin
    const Vector6d ref = HcwFreeMotion(model_.reference_c_m, model_.orbit.omega_rad_s, record.t_s);
    auto cost = [&](const Vector6d& x, const Eigen::Vector3d& u) {
      const Eigen::Vector3d r(model_.lqr->r_x, model_.lqr->r_yz, model_.lqr->r_yz);
      return (model_.lqr->q * (x - ref).squaredNorm() + u.cwiseAbs2().dot(r)) * model_.step_s;
    };
    lqr_cost_ += cost(rel, record.du_mps2);
    if (model_.linear_twin) lqr_cost_linear_ += cost(record.linear_rel_O, record.linear_du_mps2);
  }
  if (model_.dynamics) {
    truth_.height1_min_m = std::min(truth_.height1_min_m, record.height_m[0]);
    truth_.height1_max_m = std::max(truth_.height1_max_m, record.height_m[0]);
    truth_.density1_min_kg_m3 = std::min(truth_.density1_min_kg_m3, record.density_kg_m3[0]);
    truth_.density1_max_kg_m3 = std::max(truth_.density1_max_kg_m3, record.density_kg_m3[0]);
    truth_.density1_mean_kg_m3 += (record.density_kg_m3[0] - truth_.density1_mean_kg_m3) / double(rows_ + 1);
    const double d = (rel - record.linear_rel_O).head<3>().norm();
    if (d > truth_.linear_difference_max_m) truth_.linear_difference_max_m = d, truth_.linear_difference_max_time_s = record.t_s;
  }
  ++rows_;
  if (out_ == nullptr) return true;
  *out_ << TelemetryRow(record, z);
  return static_cast<bool>(*out_);
}

void TelemetryRecorder::OnEnd(const State& state) {
  SampleOrbitError(model_.TimeOf(state.tick), state.sat[1].x_O - state.sat[0].x_O);
  if (!state.linear_twin.empty()) {
    const State& twin = state.linear_twin.front();
    truth_.linear_difference_final_m =
        (state.sat[1].x_O - state.sat[0].x_O - (twin.sat[1].x_O - twin.sat[0].x_O)).head<3>().norm();
  }
}

void TelemetryRecorder::SampleOrbitError(double t_s, const Vector6d& rel) {
  if (!model_.has_reference) return;
  const double next_s = static_cast<double>(orbit_error_constants_.size() + 1) * model_.orbit.period_s;
  if (t_s + 1e-9 < next_s) return;
  // the error is itself a free HCW motion (both are); its constants, referred back to t = 0 of
  // the error's own clock, give the amplitudes c2, c3 (in-plane), c5, c6 and the drift c1
  const double w = model_.orbit.omega_rad_s;
  const Vector6d error = rel - HcwFreeMotion(model_.reference_c_m, w, t_s);
  orbit_error_constants_.push_back(HcwConstantsFromState(error, w));
}

}  // namespace aeroform
