#include "sim/wrap_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/units.hpp"

namespace ropewrap::sim {
namespace {

struct Polar {
  double phi, rho, y, z;
  bool on_rod, touching;
};

// y of a turn at angle phi, interpolated; nullopt outside the turn's angle range
std::optional<double> axial_at(const std::vector<Polar>& p, int begin, int end, double phi) {
  for (int i = begin; i < end; ++i) {
    const double a = p[i].phi, b = p[i + 1].phi;
    if ((phi - a) * (phi - b) <= 0 && a != b) {
      const double t = (phi - a) / (b - a);
      return p[i].y + t * (p[i + 1].y - p[i].y);
    }
  }
  return std::nullopt;
}

}  // namespace

WrapMetrics compute_wrap_metrics(const std::vector<Eigen::Vector3d>& c,
                                 const RodGeometry& rod,
                                 double d,
                                 int fixed_index,
                                 const Eigen::Vector3d& p_fixed0) {
  WrapMetrics m;
  if (c.size() < 2) return m;
  const double r = 0.5 * d;
  const double touch = rod.radius_m + r + std::max(0.008, 1.2 * d);
  const Pose T_rod_world = rod.T_world_rod.inverse();
  std::vector<Polar> p(c.size());
  double prev = 0;
  m.min_clearance_m = 1e9;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3d q = T_rod_world * c[i];
    double phi = std::atan2(-q.z(), q.x());
    if (i > 0) {  // unwrap along the rope
      while (phi - prev > kPi) phi -= 2 * kPi;
      while (phi - prev < -kPi) phi += 2 * kPi;
    } else if (phi < 0) {
      phi += 2 * kPi;  // start in [0, 2π): the fixed end hangs at the back, φ ≈ π
    }
    prev = phi;
    const double rho = std::hypot(q.x(), q.z());
    const bool on_rod = std::abs(q.y()) <= 0.5 * rod.length_m;
    p[i] = {phi, rho, q.y(), q.z(), on_rod, on_rod && rho <= touch};
    if (on_rod) m.min_clearance_m = std::min(m.min_clearance_m, rho - rod.radius_m - r);
  }
  if (m.min_clearance_m > 1e8) m.min_clearance_m = 0;

  // winding and top crossings (φ = 3π/2 + 2πk), recording the segment index of each and the
  // turn number k of the last
  std::optional<double> last_crossing_k;
  std::vector<int> crossing_seg;
  std::vector<double> front_axial;
  const double contact = 0.001 + 0.1 * d;  // lift that still counts as lying on the rod
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double a = p[i].phi, b = p[i + 1].phi;
    const bool touching = p[i].touching && p[i + 1].touching;
    // front passes (φ = 2πk, the camera's side of the rod): on the rod, or the front pass of a
    // turn whose top crossing (φ = 2πk − π/2) lay on it, however far that turn sprang off (a
    // paracord turn 11 mm off the rod's face: leaving it out measured between earlier turns)
    if (p[i].on_rod && p[i + 1].on_rod && b > a) {
      // φ in (a, b]: a pass exactly on a node counts once, with the segment that ends there
      for (double k = std::floor(a / (2 * kPi)) + 1; k <= std::floor(b / (2 * kPi)); ++k) {
        const bool turn_on_rod = last_crossing_k == k - 1;  // whole numbers: exact
        if (!touching && !turn_on_rod) continue;
        const double t = (2 * kPi * k - a) / (b - a);
        front_axial.push_back(p[i].y + t * (p[i + 1].y - p[i].y));
      }
    }
    if (!touching) continue;
    if (p[i].rho - rod.radius_m - r <= contact && p[i + 1].rho - rod.radius_m - r <= contact) {
      m.winding_rad += std::abs(p[i + 1].phi - p[i].phi);
    }
    const double k_lo = std::ceil((std::min(a, b) - 1.5 * kPi) / (2 * kPi));
    const double k_hi = std::floor((std::max(a, b) - 1.5 * kPi) / (2 * kPi));
    for (double k = k_lo; k <= k_hi; ++k) {
      const double target = 1.5 * kPi + 2 * kPi * k;
      if (b <= a) continue;  // count forward (wrapping) crossings only
      const double t = (target - a) / (b - a);
      m.crossing_axial_m.push_back(p[i].y + t * (p[i + 1].y - p[i].y));
      last_crossing_k = k;
      crossing_seg.push_back(static_cast<int>(i));
    }
  }

  if (front_axial.size() >= 2)
    m.gap_at_front_m = front_axial.back() - front_axial[front_axial.size() - 2] - d;
  const std::size_t nc = m.crossing_axial_m.size();
  if (nc >= 2) {
    m.gap_at_top_m = m.crossing_axial_m[nc - 1] - m.crossing_axial_m[nc - 2] - d;
    // last wrap: between the last two crossings
    const int begin = crossing_seg[nc - 2] + 1, end = crossing_seg[nc - 1];
    double lowest = 1e9, lift = 0;
    for (int i = begin; i <= end; ++i) {
      lowest = std::min(lowest, p[i].z);
      lift = std::max(lift, p[i].rho - rod.radius_m - r);
    }
    if (begin <= end) {
      m.sag_m = -rod.radius_m - lowest;
      m.max_radial_gap_m = lift;
    }
  }
  // crossing: two consecutive turns closer than 0.75 d axially at the same wrap angle. Touching
  // turns sit one diameter apart and cannot pass through each other, so closer means one rides
  // on or crosses the other. Turn t runs from crossing t to crossing t+1. After the last
  // crossing only points still lying on the rod (lift < d/2) count: where the rope leaves the
  // rod it rises over the previous turn without touching it.
  if (nc >= 2) {
    int last_touch = crossing_seg[nc - 1];
    while (last_touch + 1 < static_cast<int>(p.size()) && p[last_touch + 1].touching) ++last_touch;
    auto turn_end = [&](std::size_t t) { return t + 1 < nc ? crossing_seg[t + 1] : last_touch; };
    for (std::size_t t = 0; t + 1 < nc; ++t) {
      const int b0 = crossing_seg[t] + 1, e0 = turn_end(t);
      const int b1 = e0 + 1, e1 = turn_end(t + 1);
      const bool partial = t + 2 >= nc;
      for (int i = b1; i <= e1; ++i) {
        if (partial && p[i].rho - rod.radius_m - r > 0.5 * d) continue;
        const auto y_prev = axial_at(p, b0, e0, p[i].phi - 2 * kPi);
        if (y_prev && p[i].y - *y_prev < 0.75 * d) m.crossed = true;
      }
    }
  }
  // axial gap of the last two turns, averaged over the newest turn: the last 2π of rope lying on
  // the rod (lift < d/2) before it leaves, against the rope one turn earlier at the same angle.
  // Averaging makes it robust to the turns' waviness, which a single angle is not.
  if (nc >= 2) {
    int end = static_cast<int>(p.size()) - 1;
    while (end > 0 && !(p[end].touching && p[end].rho - rod.radius_m - r < 0.5 * d)) --end;
    const double phi_end = p[end].phi;
    int a = end;
    while (a > 0 && p[a].phi > phi_end - 2 * kPi) --a;
    int b = a;
    while (b > 0 && p[b].phi > phi_end - 4 * kPi) --b;
    double sum = 0;
    int count = 0;
    for (int i = a + 1; i <= end; ++i) {
      if (p[i].rho - rod.radius_m - r >= 0.5 * d) continue;
      const auto y_prev = axial_at(p, b, a, p[i].phi - 2 * kPi);
      if (!y_prev) continue;
      sum += p[i].y - *y_prev;
      ++count;
    }
    if (count > 0) {
      m.pitch_m = sum / count;
      m.gap_m = sum / count - d;
    }
  }
  if (fixed_index >= 0 && fixed_index < static_cast<int>(c.size())) {
    m.fixed_shift_m = (c[fixed_index] - p_fixed0).norm();
  }
  return m;
}

std::string WrapMetrics::to_json() const {
  nlohmann::json j;
  auto opt_mm = [](const std::optional<double>& v) {
    return v ? nlohmann::json(m_to_mm(*v)) : nlohmann::json();
  };
  j["winding_deg"] = rad_to_deg(winding_rad);
  j["turns"] = turns();
  j["gap_mm"] = opt_mm(gap_m);
  j["gap_at_top_mm"] = opt_mm(gap_at_top_m);
  j["gap_at_front_mm"] = opt_mm(gap_at_front_m);
  j["sag_mm"] = opt_mm(sag_m);
  j["pitch_mm"] = opt_mm(pitch_m);
  j["max_radial_gap_mm"] = opt_mm(max_radial_gap_m);
  j["crossed"] = crossed;
  j["fixed_shift_mm"] = m_to_mm(fixed_shift_m);
  j["min_clearance_mm"] = m_to_mm(min_clearance_m);
  nlohmann::json ys = nlohmann::json::array();
  for (double y : crossing_axial_m) ys.push_back(m_to_mm(y));
  j["crossing_axial_mm"] = ys;
  return j.dump();
}

}  // namespace ropewrap::sim
