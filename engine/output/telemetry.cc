#include "engine/output/telemetry.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <Eigen/Geometry>

#include "engine/core/units.h"
#include "engine/core/feature.h"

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

// Appends the three components of v.
void Append3(std::vector<double>& out, const Eigen::Vector3d& v) { out.insert(out.end(), {v(0), v(1), v(2)}); }

}  // namespace

const std::vector<std::string>& TelemetryColumns() {
  static const std::vector<std::string> columns = MakeColumns();
  return columns;
}

std::vector<std::string> TelemetryColumnsOf(const Model& model) {
  std::vector<std::string> columns = TelemetryColumns();
  if (model.feature) {
    for (const std::string_view c : model.feature->TelemetryColumns()) columns.emplace_back(c);
  }
  return columns;
}

std::string TelemetryHeader(const Model& model) {
  std::string s;
  for (const std::string& c : TelemetryColumnsOf(model)) s += (s.empty() ? "" : ",") + c;
  return s + "\n";
}

void AppendFamilyTelemetry(const Model& model, const StepRecord& record, std::vector<double>& out) {
  if (model.feature) model.feature->AppendTelemetry(model, record, out);
}

bool TelemetryColumnIsFlag(size_t index) {
  static const size_t first = [] {
    const auto& c = TelemetryColumns();
    return static_cast<size_t>(std::find(c.begin(), c.end(), "saturated") - c.begin());
  }();
  return index >= first && index < first + 3;  // saturated, unrealisable, zone_violated
}

void AppendTelemetryValues(const StepRecord& r, const ZoneStatus& z, std::vector<double>& out) {
  out.push_back(r.t_s);
  for (const Vector6d& x : r.x_O) out.insert(out.end(), x.data(), x.data() + 6);
  const Vector6d rel = r.x_O[1] - r.x_O[0];
  out.insert(out.end(), rel.data(), rel.data() + 6);
  for (const auto* normals : {&r.n_O, &r.n_cmd_O}) {
    for (const Eigen::Vector3d& n : *normals) {
      const PlateAngles a = AnglesOfNormal(n);
      out.insert(out.end(), {RadToDeg(a.theta_rad), RadToDeg(a.phi_rad)});
    }
  }
  out.insert(out.end(), {RadToDeg(r.slew_rate_rad_s[0]), RadToDeg(r.slew_rate_rad_s[1])});
  for (const Eigen::Vector3d* v : {&r.u, &r.u_cmd, &r.u_dem, &r.du_mps2, &r.du_cmd_mps2, &r.du_dem_mps2}) Append3(out, *v);
  // without a zone only the distance exists (3-D); with one, the Oxz distance against it
  const bool zone = z.radius_m > 0.0;
  out.insert(out.end(), {zone ? z.radius_m : kNaN, zone ? z.radius_t_m : kNaN, z.distance_m,
                         zone ? z.clearance_m : kNaN, r.saturated ? 1.0 : 0.0, r.unrealisable ? 1.0 : 0.0,
                         z.violated ? 1.0 : 0.0});
  out.insert(out.end(), r.density_kg_m3.begin(), r.density_kg_m3.end());
  out.insert(out.end(), r.height_m.begin(), r.height_m.end());
  out.insert(out.end(), r.linear_rel_O.data(), r.linear_rel_O.data() + 3);
}

std::string TelemetryRow(const StepRecord& r, const ZoneStatus& z) {
  std::vector<double> values;
  AppendTelemetryValues(r, z, values);
  TelemetryText text;
  std::string row(text.RowChars(), '\0');
  row.resize(text.Write(values.data(), row.data()) - row.data());
  return row;
}

TelemetryText::TelemetryText(size_t columns) {
  std::vector<std::string> names = TelemetryColumns();
  names.resize(std::max(columns, names.size()));  // a family's own columns: plain numbers
  const auto index_of = [&](const std::string& name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  cells_.resize(columns);
  start_.resize(columns);
  for (size_t i = 0; i < columns; ++i) {
    cells_[i].flag = TelemetryColumnIsFlag(i);
    // "u1_cmd" is often "u1"; "u1_dem" is often "u1" or, saturated, "u1_cmd"
    for (const auto& [suffix, earlier] : {std::pair<std::string, std::vector<std::string>>{"_cmd", {""}},
                                          {"_dem", {"", "_cmd"}}}) {
      const size_t at = names[i].find(suffix);
      if (at == std::string::npos) continue;
      for (size_t k = 0; k < earlier.size(); ++k) {
        const int j = index_of(std::string(names[i]).replace(at, suffix.size(), earlier[k]));
        if (j < static_cast<int>(i)) cells_[i].same_as[k] = j;
      }
    }
  }
}

char* TelemetryText::Write(const double* values, char* out) {
  // straight into the caller's characters: appending to a string cost a third of the text's time
  for (size_t i = 0; i < cells_.size(); ++i) {
    if (i > 0) *out++ = ',';
    start_[i] = out;
    const double v = values[i];
    const Cell& c = cells_[i];
    if (c.flag) {
      *out++ = v != 0.0 ? '1' : '0';
      continue;
    }
    if (std::isnan(v)) continue;
    const int same = c.same_as[0] >= 0 && values[c.same_as[0]] == v   ? c.same_as[0]
                     : c.same_as[1] >= 0 && values[c.same_as[1]] == v ? c.same_as[1]
                                                                       : -1;
    if (same >= 0 && std::signbit(values[same]) == std::signbit(v)) {  // 0 and -0 are equal, not the same text
      const char* from = start_[same];
      const char* to = start_[same + 1] - 1;  // before the comma that follows
      out = std::copy(from, to, out);
    } else {
      out = std::to_chars(out, out + kCellChars - 1, v).ptr;
    }
  }
  *out++ = '\n';
  return out;
}

}  // namespace aeroform

namespace aeroform {

TelemetryRecorder::TelemetryRecorder(const Model& model, std::ostream* out)
    : model_(model), min_distance_m_(std::numeric_limits<double>::infinity()) {
  if (out == nullptr) return;
  *out << TelemetryHeader(model);  // before the writer's thread owns the stream
  writer_ = std::make_unique<RowWriter>(*out, TelemetryColumnsOf(model).size());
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
  if (model_.feature) {
    // the controller's own cost (the LQR's), of the truth and of the linear twin
    controller_cost_ += model_.feature->StepCost(model_, record.t_s, rel, record.du_mps2);
    if (model_.linear_twin) {
      controller_cost_linear_ += model_.feature->StepCost(model_, record.t_s, record.linear_rel_O, record.linear_du_mps2);
    }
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
  for (size_t i = 0; i < 2; ++i) {
    const bool after = model_.plate_travel_after_s > 0.0 && record.t_s >= model_.plate_travel_after_s;
    if (rows_ > 0) {
      // the turn's axis, with the plate two-sided (a normal and its opposite are one attitude)
      const Eigen::Vector3d& n = record.n_O[i];
      const Eigen::Vector3d before = n.dot(last_n_O_[i]) < 0.0 ? Eigen::Vector3d(-last_n_O_[i]) : last_n_O_[i];
      const Eigen::Vector3d axis = before.cross(n);
      const double turn = std::atan2(axis.norm(), n.dot(before));
      // a reversal: the turn's axis against the last turn's (steps at rest do not count)
      const bool moved = turn > 1e-12;
      const bool reversed = moved && axis.dot(last_axis_O_[i]) < 0.0;
      if (moved) last_axis_O_[i] = axis;
      plates_.travel_rad[i] += turn;
      plates_.reversals[i] += reversed;
      if (after) {
        plates_.travel_after_rad[i] += turn;
        plates_.reversals_after[i] += reversed;
      }
    }
    last_n_O_[i] = record.n_O[i];
  }
  ++rows_;
  if (!writer_) return true;
  row_values_.clear();
  AppendTelemetryValues(record, z, row_values_);
  AppendFamilyTelemetry(model_, record, row_values_);
  return writer_->Add(row_values_);
}

void TelemetryRecorder::OnEnd(const State& state) {
  if (writer_) writer_->Finish();
  SampleOrbitError(model_.TimeOf(state.tick), state.sat[1].x_O - state.sat[0].x_O);
  if (state.linear_twin) {
    const State& twin = *state.linear_twin;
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
  const Vector6d error = rel - model_.ReferenceAt(t_s);
  orbit_error_constants_.push_back(HcwConstantsFromState(error, w));
}

}  // namespace aeroform
