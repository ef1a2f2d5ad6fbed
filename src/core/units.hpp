#pragma once
// Unit conversions used at the edges (config, results, CLI). Inside ropewrap everything is SI:
// metres, radians, seconds, kilograms. A value in other units carries the unit as a suffix in
// its name (`radius_mm`, `hue_deg`) and is converted with these helpers where it is read.

namespace ropewrap {

constexpr double kPi = 3.14159265358979323846;

constexpr double mm_to_m(double mm) { return mm * 1e-3; }
constexpr double m_to_mm(double m) { return m * 1e3; }
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }
constexpr double g_per_m_to_kg_per_m(double g_per_m) { return g_per_m * 1e-3; }

}  // namespace ropewrap
