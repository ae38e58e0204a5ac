#pragma once
// GOST R 25645.166-2004 upper-atmosphere density (models.md §7), and the simpler models.
#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "engine/atmosphere/sun.h"

namespace aeroform {

/// The coefficients of the standard, as shipped in assets/gost2004/.
struct Gost2004Tables {
  static constexpr std::array<double, 7> kF0 = {75, 100, 125, 150, 175, 200, 250};
  /// coefficient name ("a0", "phi1_rad", "et5", …) → value per F0 level, for each band
  std::map<std::string, std::array<double, 7>> lower, upper;
  /// coefficient group ("a", "b", "c", "d", "e", "l") → height (km) above which the upper band holds
  std::map<char, std::array<double, 7>> switch_km;
  /// The same coefficients by position, resolved from their names once at load, so that an
  /// evaluation never looks a name up: [band: 0 lower, 1 upper][slot][F0 level], slots in the
  /// order a0..a6, b0..b4, c0..c4, d0..d4, e0..e8, et5..et8, l0..l4, n0..n2, phi1_rad.
  static constexpr int kSlots = 44;
  std::array<std::array<std::array<double, 7>, kSlots>, 2> bands{};
  /// switch_km by group, in the order a, b, c, d, e, l
  std::array<std::array<double, 7>, 6> switch_by_group{};
  std::array<double, 9> semiannual{};  // A_0..A_8 of A(d)
  struct StaticLayer {
    double h0_km, h_top_km, a_kg_m3, k1_per_km, k2_per_km2;
  };
  std::vector<StaticLayer> below_120km;
};

/// Reads the tables from `dir` (assets/gost2004); throws std::runtime_error naming the file and
/// line when a table is missing or malformed.
Gost2004Tables LoadGost2004(const std::string& dir);

/// Solar and geomagnetic activity, constant over a run.
struct SpaceWeather {
  double f107 = 125.0;   // F10.7 of the previous day, sfu
  double f81 = 125.0;    // 81-day mean F10.7, sfu
  double kp = 2.0;       // daily Kp (0..9), or the 3-hour kpp when three_hour is set
  bool three_hour = false;
};

/// One evaluation with its factors.
struct DensityResult {
  double rho_kg_m3 = 0.0;
  double rho_night_kg_m3 = 0.0;
  double k0 = 1.0, k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0;
  double f0 = 0.0;
  double height_km = 0.0;
  double sun_ra_rad = 0.0, sun_dec_rad = 0.0;
};

/// The standard's height polynomials at one F0 level, for tests against its reference tables.
struct Gost2004Polynomials {
  double rho_night_kg_m3, k0_prime, k1_prime, k2_prime, k3_prime, k4_prime;
};
Gost2004Polynomials Gost2004HeightPolynomials(const Gost2004Tables& t, int f0_index, double h_km);
/// K4″ = e5 + e6 Kp + e7 Kp² + e8 Kp³ (or the et coefficients for the 3-hour kpp).
double Gost2004K4Second(const Gost2004Tables& t, int f0_index, double h_km, double kp, bool three_hour);
/// Index of the F0 level nearest F81 (ties to the lower level).
int Gost2004F0Index(double f81);

/// The density at geodetic height h_km (valid below 1500 km; the caller checks) at the Earth-fixed
/// position r_E_m (for the diurnal bulge) and `epoch`.
DensityResult Gost2004Density(const Gost2004Tables& t, const SpaceWeather& w, double h_km,
                              const Eigen::Vector3d& r_E_m, const Epoch& epoch);
/// The same with the instant's angles computed once by the caller.
DensityResult Gost2004Density(const Gost2004Tables& t, const SpaceWeather& w, double h_km,
                              const Eigen::Vector3d& r_E_m, const InstantAngles& at);

/// Highest height the standard covers.
inline constexpr double kGost2004MaxHeightKm = 1500.0;

}  // namespace aeroform
