#pragma once
// Time and the Sun for the density model: Julian dates, the Sun's apparent right ascension and
// declination (the Astronomical Almanac's low-precision formulae, ~0.01° for 1950–2050) and
// Greenwich mean sidereal time.
#include <optional>
#include <string>

namespace aeroform {

/// A UTC instant as a Julian date split into the day at 0 h UT and the seconds since.
struct Epoch {
  double jd0 = 2451544.5;  // Julian date at 0 h UT of the day
  double ut_s = 0.0;       // seconds of the day, [0, 86400)
  int day_of_year = 1;     // 1 on 1 January
  int year = 2000;
  double JulianDate() const { return jd0 + ut_s / 86400.0; }
};

/// The instant dt_s seconds after `epoch` (dt_s ≥ 0; UTC without leap seconds).
Epoch EpochAfter(const Epoch& epoch, double dt_s);

/// Parses "YYYY-MM-DDTHH:MM:SS[.fff][Z]" (or a space for T, or the date alone) as UTC, years
/// 1900–2100; nothing when it is not such a date.
std::optional<Epoch> ParseEpoch(const std::string& iso8601);

/// Sun's right ascension and declination in radians (equator and equinox of date).
struct SunDirection {
  double ra_rad = 0.0;
  double dec_rad = 0.0;
};
SunDirection SunPosition(double julian_date);

/// Greenwich mean sidereal time in radians at the Julian date, in [0, 2π).
double GmstRad(double julian_date);

/// What the density needs of an instant, the same for every point at it: both satellites of a
/// right-hand-side evaluation share one.
struct InstantAngles {
  Epoch epoch;
  SunDirection sun;
  double gmst_0h_rad = 0.0;            // at 0 h UT of its day
  double cos_gmst = 1.0, sin_gmst = 0.0;  // of the sidereal angle at the instant
  double cos_dec = 1.0, sin_dec = 0.0;    // of the Sun's declination
};
InstantAngles InstantAnglesOf(const Epoch& epoch);

}  // namespace aeroform
