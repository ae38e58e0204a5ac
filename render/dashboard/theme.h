#pragma once
// The dark theme shared by frames and charts: one palette, named by what the colour shows.
#include "render/draw/draw_list.h"

namespace aeroform::dashboard::theme {

inline constexpr draw::Color kBackground = draw::Hex(0x0f131b);  // behind charts
inline constexpr draw::Color kPanel = draw::Hex(0x161b26);
inline constexpr draw::Color kGrid = draw::Hex(0x262e3d);
inline constexpr draw::Color kAxis = draw::Hex(0x5b6780);
inline constexpr draw::Color kText = draw::Hex(0xe6e9ef);
inline constexpr draw::Color kMuted = draw::Hex(0x9aa3b5);
inline constexpr draw::Color kSat1 = draw::Hex(0x4fc3f7);  // blue: satellite 1, first series
inline constexpr draw::Color kSat2 = draw::Hex(0xffb74d);  // orange: satellite 2, second series
inline constexpr draw::Color kPlate = draw::Hex(0xc5cae9);
inline constexpr draw::Color kFlow = draw::Hex(0x5c7da8);
inline constexpr draw::Color kZone = draw::Hex(0x26a69a);      // teal: zone, admissible region
inline constexpr draw::Color kViolated = draw::Hex(0xef5350);  // red: violation, infeasible, limits
inline constexpr draw::Color kPredicted = draw::Hex(0x90a4ae);
inline constexpr draw::Color kReference = draw::Hex(0x9ccc65);  // green: reference, fourth series
inline constexpr draw::Color kPlanned = draw::Hex(0xce93d8);    // violet: plan, third series
inline constexpr draw::Color kDrag = draw::Hex(0xff8a65);
inline constexpr draw::Color kLift = draw::Hex(0x81d4fa);

}  // namespace aeroform::dashboard::theme
