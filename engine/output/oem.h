#pragma once
// sat1.oem, sat2.oem: each satellite's trajectory as a CCSDS Orbit Ephemeris Message (OEM 2.0,
// KVN; CCSDS 502.0-B-2 §5), for tools such as GMAT, Orekit and Basilisk (docs/manual.md, "OEM").
#include <array>
#include <string>
#include <vector>

#include "engine/atmosphere/sun.h"
#include "engine/core/sim.h"

namespace aeroform {

/// Keeps both satellites' states at every step and writes them as OEM messages. Under the
/// perturbed model the states are inertial (TOD of the epoch, centred on the Earth); under the
/// linear one they are about O in its orbital axes, written as RTN = (z, x, y) of frame O.
class OemRecorder final : public RunObserver {
 public:
  explicit OemRecorder(const Model& model);
  bool OnStep(const StepRecord& record) override;
  void OnEnd(const State& state) override;

  /// Satellite `index`'s message (0 or 1): `epoch` is t = 0 (UTC), `created` the CREATION_DATE.
  std::string Message(int index, const Epoch& epoch, const std::string& created) const;

 private:
  const Model& model_;
  bool inertial_;
  std::vector<double> t_s_;
  std::array<std::vector<Vector6d>, 2> x_;  // m, m/s
};

/// An instant as OEM writes it: "YYYY-MM-DDThh:mm:ss.ffffff", `dt_s` ≥ 0 after `epoch`.
std::string OemTime(const Epoch& epoch, double dt_s);

/// The current UTC time in the same form (CREATION_DATE).
std::string OemNow();

}  // namespace aeroform
