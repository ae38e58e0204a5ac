// What the perturbed truth starts from (engine/scene/truth.h).
#include "engine/scene/truth.h"

#include "engine/core/units.h"

namespace aeroform {

GravityParams TruthGravityOf(const SceneSpec& s) {
  return {s.physics.mu_m3_s2, s.physics.j2, s.physics.earth_radius_j2_km * kMPerKm};
}

Vector6d Satellite1Start_I(const SceneSpec& s, const Model& m) {
  const PhysicsSpec& p = s.physics;
  return CircularOrbitState_I(m.orbit.r0_m, m.orbit.mu_m3_s2, DegToRad(p.inclination_deg), DegToRad(p.raan_deg),
                              DegToRad(p.argument_of_latitude_deg));
}

}  // namespace aeroform
