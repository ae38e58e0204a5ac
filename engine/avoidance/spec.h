#pragma once
// Collision avoidance's scene section, [controller.avoid] (its declaration: family.h).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/field_meta.h"

namespace aeroform {

/// The controller.type values the family flies.
inline constexpr std::string_view kAvoidanceTypes[] = {"avoid_linear", "avoid_optimal"};

/// [controller.avoid]: collision avoidance by differential drag (models.md §4.2–4.4).
inline constexpr std::string_view kRootChoices[] = {"newton", "smallest", "outside"};

struct AvoidControllerSpec {
  double lead_orbits = 0.3;
  std::string root = "outside";
  double replan_interval_s = 60.0;
  double replan_stop_before_s = 60.0;

  template <class V>
  void Visit(V& v) {
    v.Field("lead_orbits", lead_orbits,
            {.unit = "T_orb", .doc = "start the manoeuvre this long before the predicted entry", .min = 0,
             .max = 1, .min_open = true});
    v.Field("root", root,
            {.doc = "outside: of the admissible roots whose coast after the tangency stays out of the zone "
                    "for an orbit, the least |u0|; newton: Newton's root from (0, T0) if admissible (the "
                    "thesis); smallest: the admissible root with the least |u0|",
             .choices = kRootChoices});
    v.Field("replan_interval_s", replan_interval_s,
            {.unit = "s", .doc = "re-plan from the state reached this often once the manoeuvre has begun, so that "
                                 "what the slew-limited plate lost is made up; 0: fly the plan made at t = 0 (the thesis)",
             .min = 0});
    v.Field("replan_stop_before_s", replan_stop_before_s,
            {.unit = "s", .doc = "no re-plan closer than this to the planned end of the manoeuvre", .min = 0});
  }
};

}  // namespace aeroform
