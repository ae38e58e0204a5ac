#include "engine/atmosphere/gost2004.h"

#include <cmath>
#include <iterator>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/atmosphere/geodesy.h"
#include "engine/core/units.h"

namespace aeroform {
namespace {


// Rows of a CSV table: '#' lines are comments; the first other line is the header.
std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open the density table '" + path + "'");
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    rows.push_back(std::move(cells));
  }
  return rows;
}

double Number(const std::string& cell, const std::string& path, size_t row) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != cell.size()) {
    throw std::runtime_error(path + ": row " + std::to_string(row) + ": not a number: '" + cell + "'");
  }
  return v;
}

// A table of name, then one value per F0 level.
template <class Key>
std::map<Key, std::array<double, 7>> ReadByF0(const std::string& path, Key (*key)(const std::string&)) {
  const auto rows = ReadCsv(path);
  std::map<Key, std::array<double, 7>> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != 8) {
      throw std::runtime_error(path + ": row " + std::to_string(r) + ": expected 8 columns");
    }
    std::array<double, 7> v{};
    for (size_t i = 0; i < 7; ++i) v[i] = Number(rows[r][i + 1], path, r);
    out[key(rows[r][0])] = v;
  }
  return out;
}

std::string AsName(const std::string& s) { return s; }
char AsGroup(const std::string& s) { return s.empty() ? '?' : s[0]; }

// Where each coefficient series starts among Gost2004Tables::bands' slots.
enum Slot : int { kA = 0, kB = 7, kC = 12, kD = 17, kE = 22, kEt5 = 31, kL = 35, kN = 40, kPhi1 = 43 };
struct Series {
  const char* prefix;
  int first_index, count, slot;
};
constexpr Series kSeries[] = {{"a", 0, 7, kA},    {"b", 0, 5, kB},  {"c", 0, 5, kC},  {"d", 0, 5, kD},
                              {"e", 0, 9, kE},    {"et", 5, 4, kEt5}, {"l", 0, 5, kL}, {"n", 0, 3, kN}};
constexpr char kGroups[] = {'a', 'b', 'c', 'd', 'e', 'l'};
static_assert(kPhi1 + 1 == Gost2004Tables::kSlots);

using Band = std::array<std::array<double, 7>, Gost2004Tables::kSlots>;

double Poly(const Band& band, int slot, int degree, int f0, double h) {
  double sum = 0.0, power = 1.0;
  for (int i = 0; i <= degree; ++i, power *= h) sum += band[static_cast<size_t>(slot + i)][static_cast<size_t>(f0)] * power;
  return sum;
}

// The band holding coefficient group `g` (index into kGroups) at height h.
const Band& BandOf(const Gost2004Tables& t, int g, int f0, double h) {
  return t.bands[h > t.switch_by_group[static_cast<size_t>(g)][static_cast<size_t>(f0)] ? 1 : 0];
}
enum Group : int { kGroupA, kGroupB, kGroupC, kGroupD, kGroupE, kGroupL };

}  // namespace

Gost2004Tables LoadGost2004(const std::string& dir) {
  Gost2004Tables t;
  t.lower = ReadByF0<std::string>(dir + "/gost2004_table2_lower_band.csv", AsName);
  t.upper = ReadByF0<std::string>(dir + "/gost2004_table3_upper_band.csv", AsName);
  t.switch_km = ReadByF0<char>(dir + "/gost2004_switch_heights_km.csv", AsGroup);
  for (const char g : {'a', 'b', 'c', 'd', 'e', 'l'}) {
    if (!t.switch_km.count(g)) throw std::runtime_error(dir + ": no switch height for group " + g);
  }
  for (size_t g = 0; g < std::size(kGroups); ++g) t.switch_by_group[g] = t.switch_km.at(kGroups[g]);
  for (size_t b = 0; b < 2; ++b) {
    const auto& named = b == 0 ? t.lower : t.upper;
    auto take = [&](const std::string& name, int slot) {
      const auto it = named.find(name);
      if (it == named.end()) throw std::runtime_error(dir + ": coefficient " + name + " missing");
      t.bands[b][static_cast<size_t>(slot)] = it->second;
    };
    for (const Series& series : kSeries) {
      for (int i = 0; i < series.count; ++i) take(series.prefix + std::to_string(series.first_index + i), series.slot + i);
    }
    take("phi1_rad", kPhi1);
  }
  const std::string a_path = dir + "/gost2004_table1_A_semiannual.csv";
  const auto a_rows = ReadCsv(a_path);
  if (a_rows.size() != 10) throw std::runtime_error(a_path + ": expected A_0..A_8");
  for (size_t r = 1; r < a_rows.size(); ++r) t.semiannual[r - 1] = Number(a_rows[r].at(1), a_path, r);
  const std::string s_path = dir + "/gost2004_below120km_static.csv";
  const auto s_rows = ReadCsv(s_path);
  for (size_t r = 1; r < s_rows.size(); ++r) {
    if (s_rows[r].size() != 5) throw std::runtime_error(s_path + ": row " + std::to_string(r) + ": expected 5 columns");
    t.below_120km.push_back({Number(s_rows[r][0], s_path, r), Number(s_rows[r][1], s_path, r),
                             Number(s_rows[r][2], s_path, r), Number(s_rows[r][3], s_path, r),
                             Number(s_rows[r][4], s_path, r)});
  }
  return t;
}

int Gost2004F0Index(double f81) {
  int best = 0;
  for (int i = 1; i < 7; ++i) {
    if (std::abs(f81 - Gost2004Tables::kF0[static_cast<size_t>(i)]) <
        std::abs(f81 - Gost2004Tables::kF0[static_cast<size_t>(best)])) {
      best = i;
    }
  }
  return best;
}

Gost2004Polynomials Gost2004HeightPolynomials(const Gost2004Tables& t, int f0, double h) {
  Gost2004Polynomials p;
  p.rho_night_kg_m3 = 1.58868e-8 * std::exp(Poly(BandOf(t, kGroupA, f0, h), kA, 6, f0, h));
  p.k0_prime = Poly(BandOf(t, kGroupL, f0, h), kL, 4, f0, h);
  p.k1_prime = Poly(BandOf(t, kGroupC, f0, h), kC, 4, f0, h);
  p.k2_prime = Poly(BandOf(t, kGroupD, f0, h), kD, 4, f0, h);
  p.k3_prime = Poly(BandOf(t, kGroupB, f0, h), kB, 4, f0, h);
  p.k4_prime = Poly(BandOf(t, kGroupE, f0, h), kE, 4, f0, h);
  return p;
}

double Gost2004K4Second(const Gost2004Tables& t, int f0, double h, double kp, bool three_hour) {
  // e5..e8, or et5..et8 for the 3-hour kpp
  return Poly(BandOf(t, kGroupE, f0, h), three_hour ? kEt5 : kE + 5, 3, f0, kp);
}

DensityResult Gost2004Density(const Gost2004Tables& t, const SpaceWeather& w, double h,
                              const Eigen::Vector3d& r_E, const Epoch& epoch) {
  return Gost2004Density(t, w, h, r_E, InstantAnglesOf(epoch));
}

DensityResult Gost2004Density(const Gost2004Tables& t, const SpaceWeather& w, double h,
                              const Eigen::Vector3d& r_E, const InstantAngles& at) {
  DensityResult out;
  out.height_km = h;
  const Epoch& epoch = at.epoch;
  const SunDirection& sun = at.sun;
  out.sun_ra_rad = sun.ra_rad;
  out.sun_dec_rad = sun.dec_rad;
  const int f0 = Gost2004F0Index(w.f81);
  out.f0 = Gost2004Tables::kF0[static_cast<size_t>(f0)];

  if (h < 120.0) {
    // the static layers below 120 km
    const Gost2004Tables::StaticLayer* layer = &t.below_120km.front();
    for (const auto& l : t.below_120km) {
      if (h >= l.h0_km) layer = &l;
    }
    const double dh = h - layer->h0_km;
    out.rho_kg_m3 = out.rho_night_kg_m3 =
        layer->a_kg_m3 * std::exp(layer->k1_per_km * dh + layer->k2_per_km2 * dh * dh);
    return out;
  }

  const Gost2004Polynomials p = Gost2004HeightPolynomials(t, f0, h);
  out.rho_night_kg_m3 = p.rho_night_kg_m3;
  out.k0 = 1.0 + p.k0_prime * (w.f81 - out.f0) / out.f0;

  // the diurnal bulge: its direction lags the sub-solar point by φ1 in longitude
  const Band& c_band = BandOf(t, kGroupC, f0, h);
  const auto f = static_cast<size_t>(f0);
  const double phi1 = c_band[kPhi1][f];
  const double n = c_band[kN][f] + c_band[kN + 1][f] * h + c_band[kN + 2][f] * h * h;
  const double beta = sun.ra_rad - at.gmst_0h_rad - kEarthRate_rad_s * epoch.ut_s + phi1;
  const double cos_phi = (r_E.z() * at.sin_dec +
                          at.cos_dec * (r_E.x() * std::cos(beta) + r_E.y() * std::sin(beta))) /
                         r_E.norm();
  const double cos_half = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos_phi)));
  out.k1 = p.k1_prime * std::pow(cos_half, n);

  double a_d = 0.0, power = 1.0;
  for (const double a : t.semiannual) a_d += a * power, power *= epoch.day_of_year;
  out.k2 = p.k2_prime * a_d;
  out.k3 = p.k3_prime * (w.f107 - w.f81) / (w.f81 + std::abs(w.f107 - w.f81));
  out.k4 = p.k4_prime * Gost2004K4Second(t, f0, h, w.kp, w.three_hour);
  out.rho_kg_m3 = out.rho_night_kg_m3 * out.k0 * (1.0 + out.k1 + out.k2 + out.k3 + out.k4);
  return out;
}

}  // namespace aeroform
