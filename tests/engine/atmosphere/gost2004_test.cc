// GOST R 25645.166-2004 against the standard's own reference tables, physical sanity, the Sun.
#include "engine/atmosphere/gost2004.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "engine/atmosphere/density.h"
#include "engine/atmosphere/geodesy.h"
#include "engine/io/assets.h"
#include "engine/core/units.h"

namespace aeroform {
namespace {

const std::string kReference = AEROFORM_SOURCE_DIR "/tests/engine/atmosphere/reference/";

const Gost2004Tables& Tables() {
  static const Gost2004Tables t = LoadGost2004(AssetsDir() + "/gost2004");
  return t;
}

// A reference table: first column (height or Kp) → one value per F0 level.
std::vector<std::pair<double, std::array<double, 7>>> Reference(const std::string& file) {
  std::ifstream in(kReference + file);
  std::vector<std::pair<double, std::array<double, 7>>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    std::pair<double, std::array<double, 7>> row{std::stod(cell), {}};
    for (double& v : row.second) {
      std::getline(ss, cell, ',');
      v = std::stod(cell);
    }
    rows.push_back(row);
  }
  return rows;
}

TEST(Gost2004, NightDensityMatchesTable4Within05Percent) {
  const auto rows = Reference("gost2004_table4_rho_night_kg_m3.csv");
  ASSERT_EQ(rows.size(), 70u);  // 120 … 1500 km every 20 km
  double worst = 0.0;
  for (const auto& [h, values] : rows) {
    for (int f = 0; f < 7; ++f) {
      const double rho = Gost2004HeightPolynomials(Tables(), f, h).rho_night_kg_m3;
      const double rel = std::abs(rho / values[static_cast<size_t>(f)] - 1.0);
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 0.005) << "h = " << h << " km, F0 = " << Gost2004Tables::kF0[static_cast<size_t>(f)];
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// K0′ … K4′ against Tables 5–9 within 0.001; `skip` names the standard's known misprints.
void CheckPrimeTable(const std::string& file, double Gost2004Polynomials::*member,
                     bool (*skip)(double h, int f0_index) = nullptr) {
  const auto rows = Reference(file);
  ASSERT_EQ(rows.size(), 70u) << file;
  int skipped = 0;
  for (const auto& [h, values] : rows) {
    for (int f = 0; f < 7; ++f) {
      if (skip && skip(h, f)) { ++skipped; continue; }
      const double v = Gost2004HeightPolynomials(Tables(), f, h).*member;
      EXPECT_NEAR(v, values[static_cast<size_t>(f)], 0.001)
          << file << ": h = " << h << " km, F0 = " << Gost2004Tables::kF0[static_cast<size_t>(f)];
    }
  }
  if (skip) {
    EXPECT_GT(skipped, 0);
  }
}

TEST(Gost2004, K0PrimeMatchesTable5) { CheckPrimeTable("gost2004_table5_K0prime.csv", &Gost2004Polynomials::k0_prime); }
// with the corrected upper-band c0 (F0 = 175, 250) and c2 (F0 = 250)
TEST(Gost2004, K1PrimeMatchesTable6) { CheckPrimeTable("gost2004_table6_K1prime.csv", &Gost2004Polynomials::k1_prime); }
TEST(Gost2004, K2PrimeMatchesTable7ExceptItsMisprints) {
  // Table 7 prints 4.466 at 780 km, F0 = 125 (a misprint for 2.466), and its F0 = 200 column
  // drifts above the coefficients. models.md §7 puts the drift above 840 km; measured, it passes
  // 0.001 from 740 km (0.00102) and grows to 0.014 at 1480 km
  CheckPrimeTable("gost2004_table7_K2prime.csv", &Gost2004Polynomials::k2_prime,
                  [](double h, int f) { return (h == 780 && f == 2) || (f == 5 && h >= 740); });
  EXPECT_NEAR(Gost2004HeightPolynomials(Tables(), 2, 780).k2_prime, 2.466, 0.001);
  for (const auto& [h, values] : Reference("gost2004_table7_K2prime.csv")) {
    if (h < 740) continue;
    const double drift = values[5] - Gost2004HeightPolynomials(Tables(), 5, h).k2_prime;
    EXPECT_GE(drift, 0.0) << h;  // one-sided: the table lies above the coefficients
    EXPECT_LE(drift, 0.016) << h;
  }
}
TEST(Gost2004, K3PrimeMatchesTable8) { CheckPrimeTable("gost2004_table8_K3prime.csv", &Gost2004Polynomials::k3_prime); }
TEST(Gost2004, K4PrimeMatchesTable9) { CheckPrimeTable("gost2004_table9_K4prime.csv", &Gost2004Polynomials::k4_prime); }

TEST(Gost2004, K4SecondMatchesTables10And11) {
  for (const bool three_hour : {false, true}) {
    const auto rows = Reference(three_hour ? "gost2004_table11_K4dprime_3h_kpp.csv"
                                           : "gost2004_table10_K4dprime_daily_Kp.csv");
    ASSERT_GT(rows.size(), 20u);
    for (const auto& [kp, values] : rows) {
      for (int f = 0; f < 7; ++f) {
        EXPECT_NEAR(Gost2004K4Second(Tables(), f, 400.0, kp, three_hour), values[static_cast<size_t>(f)], 0.001)
            << (three_hour ? "kpp = " : "Kp = ") << kp << ", F0 = " << Gost2004Tables::kF0[static_cast<size_t>(f)];
      }
    }
  }
}

TEST(Gost2004, BandsMeetAtTheSwitchHeights) {
  // The standard's two bands meet exactly only for ρ_n and K4′ at F0 = 75; elsewhere its own
  // coefficients step (measured: ρ_n up to 2.2 %, K0′…K4′ up to 0.083). aeroform reproduces the
  // standard, so it asserts continuity where the standard has it and bounds the steps elsewhere.
  auto poly_at = [](const std::map<std::string, std::array<double, 7>>& band, const char* g, int deg,
                    int f, double h) {
    double s = 0.0, p = 1.0;
    for (int i = 0; i <= deg; ++i, p *= h) s += band.at(g + std::to_string(i))[static_cast<size_t>(f)] * p;
    return s;
  };
  const Gost2004Tables& t = Tables();
  for (int f = 0; f < 7; ++f) {
    const double ha = t.switch_km.at('a')[static_cast<size_t>(f)];
    const double rho_step = std::exp(poly_at(t.upper, "a", 6, f, ha) - poly_at(t.lower, "a", 6, f, ha)) - 1.0;
    EXPECT_LT(std::abs(rho_step), f == 0 ? 0.001 : 0.025) << "F0 index " << f;
    for (const char* g : {"b", "c", "e", "l"}) {
      const double hs = t.switch_km.at(g[0])[static_cast<size_t>(f)];
      const double step = poly_at(t.upper, g, 4, f, hs) - poly_at(t.lower, g, 4, f, hs);
      EXPECT_LT(std::abs(step), (f == 0 && g[0] == 'e') ? 0.001 : 0.1) << g << " F0 index " << f;
    }
  }
}

// The density at a point on the equator at 0° E, night side, on 2012-01-01.
DensityResult At(double h_km, double lon_deg = 0.0, SpaceWeather w = {}, const char* epoch = "2012-03-20T12:00:00Z") {
  const Geodetic g{0.0, DegToRad(lon_deg), h_km * 1000.0};
  return Gost2004Density(Tables(), w, h_km, EcefOfGeodetic(g), *ParseEpoch(epoch));
}

TEST(Gost2004, DiurnalBulgePeaksNearFourteenHoursLocalSolarTime) {
  const Epoch e = *ParseEpoch("2012-03-20T12:00:00Z");  // near the equinox: the Sun on the equator
  const SunDirection sun = SunPosition(e.JulianDate());
  const double gmst = GmstRad(e.JulianDate());
  double best_lst_h = 0.0, best = 0.0;
  for (double lon = -180.0; lon < 180.0; lon += 0.25) {
    const double rho = At(400.0, lon).rho_kg_m3;
    if (rho > best) {
      best = rho;
      // local solar time: 12 h plus the hour angle of the Sun's meridian
      const double hour_angle = std::remainder(DegToRad(lon) + gmst - sun.ra_rad, 2 * kPi);
      best_lst_h = 12.0 + RadToDeg(hour_angle) / 15.0;
    }
  }
  EXPECT_NEAR(best_lst_h, 14.1, 0.3);  // φ1 ≈ 32° east of the sub-solar point ≈ 2.1 h
}

TEST(Gost2004, DensityFallsWithHeightAndRisesWithActivity) {
  double previous = 1.0;
  for (double h = 120.0; h <= 1500.0; h += 5.0) {
    const double rho = At(h).rho_kg_m3;
    EXPECT_LT(rho, previous) << h;
    previous = rho;
  }
  for (double h : {200.0, 340.0, 600.0, 1000.0}) {
    SpaceWeather quiet, active;
    active.f107 = active.f81 = 200.0;
    EXPECT_GT(At(h, 0.0, active).rho_kg_m3, At(h, 0.0, quiet).rho_kg_m3) << h;
    SpaceWeather storm;
    storm.kp = 6.0;
    EXPECT_GT(At(h, 0.0, storm).rho_kg_m3, At(h, 0.0, quiet).rho_kg_m3) << h;
    SpaceWeather flare;  // F10.7 above its mean
    flare.f107 = 180.0;
    EXPECT_GT(At(h, 0.0, flare).rho_kg_m3, At(h, 0.0, quiet).rho_kg_m3) << h;
  }
}

TEST(Gost2004, F0IsTheLevelNearestF81) {
  EXPECT_EQ(Gost2004Tables::kF0[static_cast<size_t>(Gost2004F0Index(60))], 75);
  EXPECT_EQ(Gost2004Tables::kF0[static_cast<size_t>(Gost2004F0Index(112))], 100);
  EXPECT_EQ(Gost2004Tables::kF0[static_cast<size_t>(Gost2004F0Index(113))], 125);
  EXPECT_EQ(Gost2004Tables::kF0[static_cast<size_t>(Gost2004F0Index(230))], 250);
  EXPECT_EQ(At(400, 0, SpaceWeather{150, 160, 2, false}).f0, 150);
}

TEST(Gost2004, StaticLayersBelow120KmAndTheUpperLimit) {
  EXPECT_NEAR(At(0.0).rho_kg_m3, 1.228, 1e-12);       // sea level of the static model
  EXPECT_NEAR(At(110.0).rho_kg_m3, 3.66e-7 * std::exp(-0.18553 * 10 + 1.5397e-3 * 100), 1e-18);
  // the static layers and the standard meet within a few per cent at 120 km
  EXPECT_NEAR(At(119.999).rho_kg_m3 / At(120.0).rho_night_kg_m3, 1.0, 0.05);
  DensitySettings s;
  const Epoch e = *ParseEpoch("2012-01-01T00:00:00Z");
  DensityPoint p;
  p.geodetic.height_m = 1600e3;
  const DensityAnswer a = EvaluateDensity(s, &Tables(), p, e);
  EXPECT_FALSE(a.result.ok());
  EXPECT_EQ(a.result.Message(), "the GOST model is defined up to 1500 km; the point is at 1600.000 km");
}

TEST(Sun, MatchesTheAlmanacAtEquinoxAndSolstices) {
  // instants of the 2012 equinoxes and solstices (UTC): the Sun at RA 0°, 90°, 180°, 270°
  struct Case { const char* utc; double ra_deg, dec_deg; };
  for (const Case c : {Case{"2012-03-20T05:14:00Z", 0.0, 0.0}, Case{"2012-06-20T23:09:00Z", 90.0, 23.437},
                       Case{"2012-09-22T14:49:00Z", 180.0, 0.0}, Case{"2012-12-21T11:12:00Z", 270.0, -23.437}}) {
    const SunDirection s = SunPosition(ParseEpoch(c.utc)->JulianDate());
    EXPECT_NEAR(std::remainder(RadToDeg(s.ra_rad) - c.ra_deg, 360.0), 0.0, 0.03) << c.utc;
    EXPECT_NEAR(RadToDeg(s.dec_rad), c.dec_deg, 0.02) << c.utc;
  }
}

TEST(Sun, SiderealTimeAtJ2000AndItsRate) {
  EXPECT_NEAR(RadToDeg(GmstRad(2451545.0)), 280.46061837, 1e-9);
  const double day = RadToDeg(std::remainder(GmstRad(2451546.0) - GmstRad(2451545.0), 2 * kPi));
  EXPECT_NEAR(day, 0.98564736629, 1e-8);  // a solar day turns the Earth 360.9856°
}

TEST(Epochs, ParseAndReject) {
  const Epoch e = *ParseEpoch("2012-03-01T06:00:00Z");
  EXPECT_EQ(e.day_of_year, 61);  // 2012 is a leap year
  EXPECT_DOUBLE_EQ(e.ut_s, 21600.0);
  EXPECT_DOUBLE_EQ(e.jd0, 2455987.5);
  EXPECT_EQ(ParseEpoch("2000-01-01")->jd0, 2451544.5);
  for (const char* bad : {"2012-02-30T00:00:00Z", "2012-13-01", "12-01-01", "2012-01-01T25:00:00Z",
                          "2012-01-01T00:00:00+03", "1800-01-01"}) {
    EXPECT_FALSE(ParseEpoch(bad)) << bad;
  }
}

TEST(Epochs, AdvanceAgreesWithParsingTheLaterDate) {
  // across a day, the end of a leap year and the end of an ordinary one
  const struct { const char *from, *to; double dt_s; } cases[] = {
      {"2012-01-01T00:00:00Z", "2012-01-02T01:00:00Z", 90000.0},
      {"2012-12-31T23:00:00Z", "2013-01-01T01:00:00Z", 7200.0},
      {"2013-12-31T12:00:00Z", "2014-01-02T12:00:00Z", 2 * 86400.0},
  };
  for (const auto& c : cases) {
    const Epoch got = EpochAfter(*ParseEpoch(c.from), c.dt_s), want = *ParseEpoch(c.to);
    EXPECT_EQ(got.jd0, want.jd0) << c.to;
    EXPECT_NEAR(got.ut_s, want.ut_s, 1e-9) << c.to;
    EXPECT_EQ(got.day_of_year, want.day_of_year) << c.to;
    EXPECT_EQ(got.year, want.year) << c.to;
  }
}

TEST(Geodesy, RoundTripsAndKnowsThePoles) {
  for (double lat : {-89.9, -45.0, 0.0, 30.0, 51.7, 89.99}) {
    for (double h_m : {0.0, 340e3, 1500e3}) {
      const Geodetic g{DegToRad(lat), DegToRad(37.6), h_m};
      const Geodetic back = GeodeticOfEcef(EcefOfGeodetic(g));
      EXPECT_NEAR(back.lat_rad, g.lat_rad, 1e-12);
      EXPECT_NEAR(back.height_m, h_m, 1e-6);
    }
  }
  EXPECT_NEAR(GeodeticOfEcef({0, 0, 6356752.314245 + 1000}).height_m, 1000, 1e-6);  // the pole
  EXPECT_NEAR(GeodeticOfEcef({6378137.0 + 340e3, 0, 0}).height_m, 340e3, 1e-6);
}

TEST(Geodesy, TheInverseIsExactToRoundingOnADenseGrid) {
  // against the forward map, which is closed-form: from the ground to the GOST model's top, at
  // every latitude (the poles and the equator included), to a few ulps of the 7e6 m coordinates
  double worst_lat = 0.0, worst_h = 0.0;
  for (int i = 0; i <= 360; ++i) {
    for (const double h_m : {-10e3, 0.0, 120e3, 340e3, 1500e3}) {
      const Geodetic g{DegToRad(-90.0 + 0.5 * i), DegToRad(-179.0 + 0.99 * i), h_m};
      const Geodetic back = GeodeticOfEcef(EcefOfGeodetic(g));
      worst_lat = std::max(worst_lat, std::abs(back.lat_rad - g.lat_rad));
      worst_h = std::max(worst_h, std::abs(back.height_m - h_m));
    }
  }
  EXPECT_LT(worst_lat, 4e-16);
  EXPECT_LT(worst_h, 1e-8);
}

}  // namespace
}  // namespace aeroform
