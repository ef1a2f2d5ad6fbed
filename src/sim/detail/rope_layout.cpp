#include "sim/detail/rope_layout.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace ropewrap::sim::detail {
namespace {

// Walks a dense polyline and places nodes exactly `l` apart (chord length), so every capsule
// has the model's segment length.
std::vector<Eigen::Vector3d> resample(const std::vector<Eigen::Vector3d>& dense, double l, int n) {
  std::vector<Eigen::Vector3d> out{dense.front()};
  std::size_t k = 0;
  while (static_cast<int>(out.size()) < n + 1) {
    const Eigen::Vector3d c = out.back();
    // find the first dense point at distance >= l from c, then intersect the sphere
    while (k + 1 < dense.size() && (dense[k + 1] - c).norm() < l) ++k;
    if (k + 1 >= dense.size()) {
      // ran off the end: continue straight along the last direction
      const Eigen::Vector3d dir = (dense.back() - dense[dense.size() - 2]).normalized();
      out.push_back(c + l * dir);
      continue;
    }
    const Eigen::Vector3d a = dense[k], b = dense[k + 1];
    // solve |a + t (b - a) - c| = l for t in [0, 1]
    const Eigen::Vector3d d = b - a, f = a - c;
    const double A = d.squaredNorm(), B = 2 * f.dot(d), C = f.squaredNorm() - l * l;
    const double disc = std::max(0.0, B * B - 4 * A * C);
    const double t = (-B + std::sqrt(disc)) / (2 * A);
    out.push_back(a + std::clamp(t, 0.0, 1.0) * d);
  }
  return out;
}

void append_line(std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& to, double step) {
  const Eigen::Vector3d from = pts.back();
  const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / step)));
  for (int i = 1; i <= n; ++i) pts.push_back(from + (to - from) * (static_cast<double>(i) / n));
}

}  // namespace

RopeLayout layout_rope(const RopeLayoutInput& in) {
  const int n = std::max(4, static_cast<int>(std::lround(in.rope_length_m / in.segment_length_m)));
  const double l = in.segment_length_m;
  // Helix radius for the nodes: chord midpoints must not start inside the rod, so the node
  // radius is rho / cos(half the angle a chord subtends), with a 0.5 mm clearance.
  const double rho = in.rod_radius_m + in.rope_radius_m + 0.0005;
  const double rho_nodes = rho / std::cos(l / (2 * rho));
  const double pitch = 2 * in.rope_radius_m + 0.0005;
  const double step = 0.0005;

  // Dense centreline in the rod frame. Wrap angle phi: point (rho cos phi, y, -rho sin phi);
  // A (back tangent) is phi = pi, the top 3pi/2, B (front tangent) 2pi (1 + prewraps).
  std::vector<Eigen::Vector3d> p;
  const double y0 = in.axial_start_m;
  p.emplace_back(-rho_nodes, y0 - in.fixed_along_rod_m, -(in.rod_radius_m + in.fixed_below_rod_m));
  append_line(p, Eigen::Vector3d(-rho_nodes, y0, 0), step);
  const double phi_end = 2 * kPi * (1 + in.prewraps);
  const int n_arc = static_cast<int>((phi_end - kPi) * rho / step);
  for (int i = 1; i <= n_arc; ++i) {
    const double phi = kPi + (phi_end - kPi) * i / n_arc;
    const double y = y0 + pitch * (phi - kPi) / (2 * kPi);
    p.emplace_back(rho_nodes * std::cos(phi), y, -rho_nodes * std::sin(phi));
  }
  const double y_b = p.back().y();
  const Eigen::Vector3d grasp(in.p_rod_grasp.x(), y_b, in.p_rod_grasp.z());
  append_line(p, grasp, step);

  // Tail: straight on along the B→grasp direction down to the table, then along the table
  // toward the front (world +x), in world coordinates.
  std::vector<Eigen::Vector3d> w;
  w.reserve(p.size() + 2000);
  for (const auto& q : p) w.push_back(in.T_world_rod * q);
  const Eigen::Vector3d dir = (w.back() - w[w.size() - 2]).normalized();
  const double z_floor = in.table_z_m + in.rope_radius_m + 0.002;
  if (dir.z() < -1e-6 && w.back().z() > z_floor) {
    const double t = (w.back().z() - z_floor) / -dir.z();
    append_line(w, w.back() + t * dir, step);
  }
  append_line(w, w.back() + Eigen::Vector3d(in.rope_length_m, 0, 0), step);

  RopeLayout out;
  out.nodes = resample(w, l, n);
  out.axial_departure_m = y_b;
  const Eigen::Vector3d grasp_w = in.T_world_rod * grasp;
  double best = 1e9;
  for (int i = 0; i < n; ++i) {
    const double dist = (0.5 * (out.nodes[i] + out.nodes[i + 1]) - grasp_w).norm();
    if (dist < best) best = dist, out.grasp_segment = i;
  }

  // Frames by twist-free propagation in the order of the two hinges (about local y, then z):
  // child = parent * Ry(alpha) * Rz(beta) maps the parent x onto the new segment direction.
  out.frames.resize(n);
  out.hinge.assign(n, Eigen::Vector2d::Zero());
  const Eigen::Vector3d d0 = (out.nodes[1] - out.nodes[0]).normalized();
  out.frames[0] = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), d0);
  for (int i = 1; i < n; ++i) {
    const Eigen::Vector3d d = (out.nodes[i + 1] - out.nodes[i]).normalized();
    const Eigen::Vector3d dl = out.frames[i - 1].conjugate() * d;
    const double beta = std::asin(std::clamp(dl.y(), -1.0, 1.0));
    const double alpha = std::atan2(-dl.z(), dl.x());
    out.hinge[i] = Eigen::Vector2d(alpha, beta);
    out.frames[i] = (out.frames[i - 1] * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitZ()))
                        .normalized();
  }
  return out;
}

}  // namespace ropewrap::sim::detail
