#include "engine/output/oem.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace aeroform {

OemRecorder::OemRecorder(const Model& model) : model_(model), inertial_(static_cast<bool>(model.dynamics)) {}

bool OemRecorder::OnStep(const StepRecord& record) {
  if (inertial_ && !record.x_I[0].allFinite()) return true;
  t_s_.push_back(record.t_s);
  for (size_t i = 0; i < 2; ++i) x_[i].push_back(inertial_ ? record.x_I[i] : record.x_O[i]);
  return true;
}

void OemRecorder::OnEnd(const State& state) {
  // the state the run ended in, when it is one (a non-finite step is not)
  std::array<Vector6d, 2> x;
  for (size_t i = 0; i < 2; ++i) x[i] = inertial_ ? (state.truth ? state.truth->x_I[i] : Vector6d::Constant(kNaN))
                                                  : state.sat[i].x_O;
  const double t_s = model_.TimeOf(state.tick);
  if (!x[0].allFinite() || !x[1].allFinite() || (!t_s_.empty() && !(t_s > t_s_.back()))) return;
  t_s_.push_back(t_s);
  for (size_t i = 0; i < 2; ++i) x_[i].push_back(x[i]);
}

namespace {

std::string Calendar(std::chrono::sys_days day, int64_t us_of_day) {
  const std::chrono::year_month_day ymd(day);
  const int64_t s = us_of_day / 1000000;
  char text[64];
  std::snprintf(text, sizeof text, "%04d-%02u-%02uT%02lld:%02lld:%02lld.%06lld", static_cast<int>(ymd.year()),
                static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day()), static_cast<long long>(s / 3600),
                static_cast<long long>(s / 60 % 60), static_cast<long long>(s % 60),
                static_cast<long long>(us_of_day % 1000000));
  return text;
}

}  // namespace

std::string OemTime(const Epoch& epoch, double dt_s) {
  const Epoch e = EpochAfter(epoch, dt_s);
  using namespace std::chrono;
  sys_days day = sys_days(year(e.year) / January / 1) + days(e.day_of_year - 1);
  int64_t us = std::llround(e.ut_s * 1e6);
  if (us >= 86400LL * 1000000) {  // rounded up into the next day
    us -= 86400LL * 1000000;
    day += days(1);
  }
  return Calendar(day, us);
}

std::string OemNow() {
  using namespace std::chrono;
  const auto now = time_point_cast<microseconds>(system_clock::now());
  const sys_days day = floor<days>(now);
  return Calendar(day, (now - day).count());
}

std::string OemRecorder::Message(int index, const Epoch& epoch, const std::string& created) const {
  const size_t i = static_cast<size_t>(index);
  const std::string sat = "sat" + std::to_string(index + 1);
  std::string m;
  auto line = [&m](const std::string& text) { m += text + "\n"; };
  auto key = [&line](const char* name, const std::string& value) {
    char text[96];
    std::snprintf(text, sizeof text, "%-20s = ", name);
    line(text + value);
  };
  key("CCSDS_OEM_VERS", "2.0");
  line("COMMENT aeroform scene " + model_.name + ", satellite " + std::to_string(index + 1) + " of 2");
  key("CREATION_DATE", created);
  key("ORIGINATOR", "aeroform");
  line("");
  line("META_START");
  if (!inertial_) {
    line("COMMENT Linear model: the state about O, the point on the circular reference orbit of radius");
    char r0[96];
    std::snprintf(r0, sizeof r0, "COMMENT r0 = %.3f km, in O's orbital axes RTN = (radial, along-track, normal)", model_.orbit.r0_m / 1000.0);
    line(r0);
    line("COMMENT = (z, x, y) of aeroform's frame O; O has no ephemeris of its own.");
  } else {
    line("COMMENT Perturbed model: inertial axes of the true equator and equinox at the epoch.");
  }
  key("OBJECT_NAME", model_.name + " " + sat);
  key("OBJECT_ID", "AEROFORM-" + std::string(index == 0 ? "SAT1" : "SAT2"));
  key("CENTER_NAME", inertial_ ? "EARTH" : "O");
  key("REF_FRAME", inertial_ ? "TOD" : "RTN");
  if (inertial_) key("REF_FRAME_EPOCH", OemTime(epoch, 0.0));
  key("TIME_SYSTEM", "UTC");
  key("START_TIME", OemTime(epoch, t_s_.empty() ? 0.0 : t_s_.front()));
  key("STOP_TIME", OemTime(epoch, t_s_.empty() ? 0.0 : t_s_.back()));
  line("META_STOP");
  line("");
  line("COMMENT epoch, position X Y Z [km], velocity X_DOT Y_DOT Z_DOT [km/s]");
  for (size_t k = 0; k < t_s_.size(); ++k) {
    const Vector6d& x = x_[i][k];
    // RTN of frame O: radial z, along-track x, normal y
    const Vector6d v = inertial_ ? x : (Vector6d() << x(2), x(0), x(1), x(5), x(3), x(4)).finished();
    char text[256];
    std::snprintf(text, sizeof text, "%s %.9f %.9f %.9f %.12f %.12f %.12f", OemTime(epoch, t_s_[k]).c_str(),
                  v(0) / 1000.0, v(1) / 1000.0, v(2) / 1000.0, v(3) / 1000.0, v(4) / 1000.0, v(5) / 1000.0);
    line(text);
  }
  return m;
}

}  // namespace aeroform
