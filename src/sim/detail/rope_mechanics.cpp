#include "sim/detail/rope_mechanics.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "core/check.hpp"
#include "sim/detail/scene_xml.hpp"

namespace ropewrap::sim::detail {
namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::map<const mjModel*, const RopeMechanics*>& registry() {
  static std::map<const mjModel*, const RopeMechanics*> r;
  return r;
}

void passive_callback(const mjModel* m, mjData* d) {
  const RopeMechanics* rope = nullptr;
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    const auto it = registry().find(m);
    if (it != registry().end()) rope = it->second;
  }
  if (rope) rope->apply_passive(m, d);
}

Eigen::Quaterniond body_quat(const mjData* d, int body) {
  const mjtNum* q = d->xquat + 4 * body;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

// rotation vector of a unit quaternion (log map), in the quaternion's own frame
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
  return aa.angle() * aa.axis();
}

}  // namespace

RopeMechanics::RopeMechanics(const mjModel* model,
                             int segments,
                             int subchain_bodies,
                             const RopeMechanicsParams& params)
    : model_(model), p_(params), k_(params.bending_stiffness_Nm2 / params.segment_length_m) {
  body_.resize(segments);
  hinge_qpos_.assign(segments, -1);
  for (int i = 0; i < segments; ++i) {
    body_[i] = mj_name2id(model, mjOBJ_BODY, rope_body_name(i).c_str());
    ROPEWRAP_CHECK(body_[i] >= 0, "rope body " + rope_body_name(i) + " missing from the model");
    if (i % subchain_bodies != 0) {
      const int jy = mj_name2id(model, mjOBJ_JOINT, rope_hinge_name(i, 'y').c_str());
      ROPEWRAP_CHECK(jy >= 0, "rope hinge missing");
      hinge_qpos_[i] = model->jnt_qposadr[jy];
    }
  }
  const double dt = model->opt.timestep;
  for (int i = subchain_bodies; i < segments; i += subchain_bodies) {
    Junction j{body_[i - 1], body_[i], Eigen::Quaterniond::Identity(), 0, 0};
    // explicit damping is only stable below ~I/dt; clamp it there (notes §2)
    const double c = k_ * p_.damping_time_s;
    j.c_bend = std::min(
        c, 0.5 * std::min(model->body_inertia[3 * j.b + 1], model->body_inertia[3 * j.a + 1]) / dt);
    j.c_twist = std::min(
        c, 0.5 * std::min(model->body_inertia[3 * j.b], model->body_inertia[3 * j.a]) / dt);
    junctions_.push_back(j);
  }
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry()[model] = this;
  mjcb_passive = passive_callback;
}

RopeMechanics::~RopeMechanics() {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry().erase(model_);
}

void RopeMechanics::update_plastic_set(mjModel* m, const mjData* d) {
  if (p_.yield_curvature_per_m <= 0) return;
  const double cap = p_.yield_curvature_per_m * p_.segment_length_m;
  for (int adr : hinge_qpos_) {
    if (adr < 0) continue;
    const double ey = d->qpos[adr] - m->qpos_spring[adr];
    const double ez = d->qpos[adr + 1] - m->qpos_spring[adr + 1];
    const double e = std::hypot(ey, ez);
    if (e > cap) {
      const double s = cap / e;
      m->qpos_spring[adr] = d->qpos[adr] - ey * s;
      m->qpos_spring[adr + 1] = d->qpos[adr + 1] - ez * s;
    }
  }
  for (Junction& j : junctions_) {
    const Eigen::Quaterniond rel = body_quat(d, j.a).conjugate() * body_quat(d, j.b);
    const Eigen::Vector3d v = rotation_vector(j.rest.conjugate() * rel);
    const double e = v.norm();
    if (e > cap) {
      j.rest = (rel * Eigen::Quaterniond(Eigen::AngleAxisd(cap, v / e)).conjugate()).normalized();
    }
  }
}

void RopeMechanics::apply_passive(const mjModel* m, mjData* d) const {
  // junction spring-dampers, in the frame of a·rest
  for (const Junction& j : junctions_) {
    const Eigen::Quaterniond qa = body_quat(d, j.a), qb = body_quat(d, j.b);
    const Eigen::Quaterniond frame = qa * j.rest;
    const Eigen::Vector3d v = rotation_vector(frame.conjugate() * qb);
    const Eigen::Map<const Eigen::Vector3d> wa(d->cvel + 6 * j.a), wb(d->cvel + 6 * j.b);
    const Eigen::Vector3d w_rel = frame.conjugate() * (wb - wa);
    Eigen::Vector3d tau = -k_ * v;
    tau.x() -= j.c_twist * w_rel.x();
    tau.y() -= j.c_bend * w_rel.y();
    tau.z() -= j.c_bend * w_rel.z();
    Eigen::Vector3d tau_w = frame * tau;
    mjtNum zero[3] = {0, 0, 0};
    mjtNum t[3] = {tau_w.x(), tau_w.y(), tau_w.z()};
    mj_applyFT(m, d, zero, t, d->xpos + 3 * j.b, j.b, d->qfrc_passive);
    mjtNum tn[3] = {-t[0], -t[1], -t[2]};
    mj_applyFT(m, d, zero, tn, d->xpos + 3 * j.a, j.a, d->qfrc_passive);
  }
  // air drag: ½ ρ C_d d l |v_n| v_n on the normal velocity, 10 % of that on the tangential one
  if (p_.drag_coefficient <= 0) return;
  const double coeff =
      0.5 * p_.air_density * p_.drag_coefficient * p_.rope_diameter_m * p_.segment_length_m;
  for (int b : body_) {
    mjtNum vel[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, b, vel, 0);
    const Eigen::Vector3d w(vel[0], vel[1], vel[2]);
    const Eigen::Map<const Eigen::Vector3d> origin(d->xpos + 3 * b), com(d->xipos + 3 * b);
    const Eigen::Vector3d v = Eigen::Vector3d(vel[3], vel[4], vel[5]) + w.cross(com - origin);
    const Eigen::Vector3d t =
        Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b).col(0);
    const Eigen::Vector3d vt = v.dot(t) * t, vn = v - vt;
    const Eigen::Vector3d f = -coeff * (vn.norm() * vn + 0.1 * vt.norm() * vt);
    mjtNum force[3] = {f.x(), f.y(), f.z()}, zero[3] = {0, 0, 0};
    mj_applyFT(m, d, force, zero, d->xipos + 3 * b, b, d->qfrc_passive);
  }
}

std::vector<Eigen::Vector3d> RopeMechanics::nodes(const mjData* d) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(body_.size() + 1);
  for (int b : body_) out.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  const int last = body_.back();
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * last);
  out.push_back(out.back() + p_.segment_length_m * R.col(0));
  return out;
}

std::vector<double> RopeMechanics::junction_rests() const {
  std::vector<double> out;
  for (const Junction& j : junctions_) {
    out.insert(out.end(), {j.rest.w(), j.rest.x(), j.rest.y(), j.rest.z()});
  }
  return out;
}

void RopeMechanics::set_junction_rests(const std::vector<double>& q) {
  for (std::size_t i = 0; i < junctions_.size(); ++i) {
    junctions_[i].rest = Eigen::Quaterniond(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
  }
}

}  // namespace ropewrap::sim::detail
