#include "engine/atmosphere/sun.h"

#include <cmath>
#include <cstdio>

#include "engine/core/units.h"

namespace aeroform {
namespace {

double Wrap2Pi(double a) {
  a = std::fmod(a, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

bool LeapYear(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

}  // namespace

std::optional<Epoch> ParseEpoch(const std::string& s) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, consumed = 0;
  double sec = 0.0;
  if (std::sscanf(s.c_str(), "%4d-%2d-%2d%n", &y, &mo, &d, &consumed) != 3 || consumed != 10) {
    return std::nullopt;
  }
  if (s.size() > 10) {
    int more = 0;
    const char sep = s[10];
    if ((sep != 'T' && sep != ' ') ||
        std::sscanf(s.c_str() + 11, "%2d:%2d:%lf%n", &h, &mi, &sec, &more) != 3) {
      return std::nullopt;
    }
    const std::string rest = s.substr(11 + static_cast<size_t>(more));
    if (!rest.empty() && rest != "Z") return std::nullopt;
  }
  const int days_in[] = {31, LeapYear(y) ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (y < 1900 || y > 2100 || mo < 1 || mo > 12 || d < 1 || d > days_in[mo - 1] || h < 0 || h > 23 ||
      mi < 0 || mi > 59 || !(sec >= 0.0 && sec < 60.0)) {
    return std::nullopt;
  }
  Epoch e;
  // Julian date at 0 h UT (Fliegel–Van Flandern, Gregorian calendar)
  const int a = (14 - mo) / 12, yy = y + 4800 - a, mm = mo + 12 * a - 3;
  const long jdn = d + (153 * mm + 2) / 5 + 365L * yy + yy / 4 - yy / 100 + yy / 400 - 32045;
  e.jd0 = static_cast<double>(jdn) - 0.5;
  e.ut_s = 3600.0 * h + 60.0 * mi + sec;
  e.day_of_year = d;
  e.year = y;
  for (int m = 1; m < mo; ++m) e.day_of_year += days_in[m - 1];
  return e;
}

Epoch EpochAfter(const Epoch& epoch, double dt_s) {
  Epoch e = epoch;
  e.ut_s += dt_s;
  const double days = std::floor(e.ut_s / 86400.0);
  e.ut_s -= days * 86400.0;
  e.jd0 += days;
  e.day_of_year += static_cast<int>(days);
  while (e.day_of_year > (LeapYear(e.year) ? 366 : 365)) e.day_of_year -= LeapYear(e.year++) ? 366 : 365;
  return e;
}

SunDirection SunPosition(double jd) {
  const double n = jd - 2451545.0;
  const double mean_longitude = DegToRad(280.460 + 0.9856474 * n);
  const double anomaly = DegToRad(357.528 + 0.9856003 * n);
  const double ecliptic_longitude =
      mean_longitude + DegToRad(1.915) * std::sin(anomaly) + DegToRad(0.020) * std::sin(2 * anomaly);
  const double obliquity = DegToRad(23.439 - 0.0000004 * n);
  SunDirection s;
  s.ra_rad = Wrap2Pi(std::atan2(std::cos(obliquity) * std::sin(ecliptic_longitude),
                                std::cos(ecliptic_longitude)));
  s.dec_rad = std::asin(std::sin(obliquity) * std::sin(ecliptic_longitude));
  return s;
}

double GmstRad(double jd) {
  const double d = jd - 2451545.0, t = d / 36525.0;
  return Wrap2Pi(DegToRad(280.46061837 + 360.98564736629 * d + 0.000387933 * t * t));
}

InstantAngles InstantAnglesOf(const Epoch& epoch) {
  InstantAngles a;
  a.epoch = epoch;
  a.sun = SunPosition(epoch.JulianDate());
  const double gmst_rad = GmstRad(epoch.JulianDate());
  a.gmst_0h_rad = GmstRad(epoch.jd0);
  a.cos_gmst = std::cos(gmst_rad), a.sin_gmst = std::sin(gmst_rad);
  a.cos_dec = std::cos(a.sun.dec_rad), a.sin_dec = std::sin(a.sun.dec_rad);
  return a;
}

}  // namespace aeroform
