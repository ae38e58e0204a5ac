#pragma once
// The flat plate and the aerodynamic specific force on it (models.md §3).
//
// Plate angles (K-36): n = [sin θ, cos θ cos φ, cos θ sin φ] in frame O, θ ∈ [0, π/2]
// (0 edge-on, π/2 face-on), φ ∈ [0, 2π). The plate is two-sided: n is always the side facing
// the flow e_v (e_v·n ≥ 0).
#include <Eigen/Core>

namespace aeroform {

/// Plate angles in radians.
struct PlateAngles {
  double theta_rad = 0.0;
  double phi_rad = 0.0;
};

/// Aerodynamic surface constants of (K-6): ε the diffuse share, η = ν/V.
struct PlateSurface {
  double epsilon = 0.1;
  double eta = 0.1;
};

/// Unit plate normal n_O of the angles (K-36).
Eigen::Vector3d PlateNormal(const PlateAngles& angles);

/// Angles of a normal n_O (either side); θ ∈ [0, π/2], φ ∈ [0, 2π), φ = 0 when face-on and
/// φ ∈ [0, π) when edge-on (θ = 0, where φ and φ + π are the same plate).
PlateAngles AnglesOfNormal(const Eigen::Vector3d& n_O);

/// p(θ) of (K-37): along-flow force per unit k.
double PlateP(double theta_rad, const PlateSurface& surface);

/// g(θ) of (K-38): lateral force per unit k (g ≤ 0 on [0, π/2]).
double PlateG(double theta_rad, const PlateSurface& surface);

/// Specific force f (m/s^2) of (K-6) on a plate with normal n (either side) in a flow along the
/// unit vector e_v, with k = ρV²S/m in m/s^2.
Eigen::Vector3d PlateForce(const Eigen::Vector3d& n, const Eigen::Vector3d& e_v, double k_mps2,
                           const PlateSurface& surface);

/// Drag-only specific force of §3.1: the first term of (K-6), along -e_v.
Eigen::Vector3d PlateDragOnlyForce(const Eigen::Vector3d& n, const Eigen::Vector3d& e_v,
                                   double k_mps2, const PlateSurface& surface);

}  // namespace aeroform
