#include "sim/sim_world.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/aruco.hpp>
#include <optional>
#include <sstream>

#include "core/data_paths.hpp"
#include "core/fiducial_marker.hpp"
#include "core/joint_values.hpp"
#include "core/units.hpp"
#include "planning/robot_tree.hpp"
#include "planning/spiral_path.hpp"
#include "sim/detail/offscreen_renderer.hpp"
#include "sim/detail/rope_layout.hpp"
#include "sim/detail/rope_mechanics.hpp"
#include "sim/detail/scene_xml.hpp"

namespace ropewrap::sim {
namespace {

// The arms' parking pose (the paper author's robot_default_l and its mirror), chain order
// joints 1, 2, 7, 3, 4, 5, 6: out of the rope's way, grippers low at the sides.
Result<detail::MarkerSpec> load_marker(const std::map<std::string, Pose>& link_poses) {
  const auto path = data_path("robots/yumi/marker.yaml");
  auto spec = load_fiducial_marker(path);
  if (!spec) return spec.error();
  if (!link_poses.count(spec->parent_link)) {
    return make_error(
        ErrorCode::kParseError,
        path.string() + ": parent_link '" + spec->parent_link + "' is not a link of the robot");
  }
  detail::MarkerSpec m;
  m.id = spec->id;
  m.size_m = spec->size_m;
  m.T_world_marker = link_poses.at(spec->parent_link) * spec->T_parent_marker;
  // one pixel per cell, border included, exactly as OpenCV prints the marker
  cv::Mat bits;
  cv::aruco::drawMarker(
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), m.id, 6, bits, 1);
  m.black.assign(6, std::vector<bool>(6, false));
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) m.black[r][c] = bits.at<uchar>(r, c) < 128;
  }
  return m;
}

//! Distance from `g` to the segment a–b [m].
double distance_to_segment(const Eigen::Vector3d& g,
                           const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((g - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - g).norm();
}

thread_local std::string g_mujoco_warning;
void record_warning(const char* msg) { g_mujoco_warning = msg; }

// The rope's initial layout — riding over the rod, with the active section straight through
// the grasp point — and the first spiral, whose θ = 0 point that grasp is.
struct InitialLayout {
  detail::RopeLayoutInput input;
  planning::SpiralParams spiral;
};

InitialLayout initial_layout(const Scenario& scenario,
                             const SimOptions& options,
                             const InitialGrasp& grasp) {
  const RopeProperties& rp = scenario.rope.properties;
  const double r = 0.5 * rp.diameter_m;
  InitialLayout out;
  detail::RopeLayoutInput& li = out.input;
  li.T_world_rod = scenario.rod.T_world_rod();
  li.rod_radius_m = scenario.rod.radius_m;
  li.rope_radius_m = r;
  li.rope_length_m = rp.length_m;
  li.segment_length_m = options.segment_length_m;
  li.prewraps = scenario.rope.prewraps;
  li.fixed_below_rod_m = options.fixed_below_rod_m;
  li.fixed_along_rod_m = options.fixed_along_rod_m;
  li.axial_start_m = 0.5 * scenario.rod.length_m - options.start_from_free_end_m;
  planning::SpiralParams& spiral = out.spiral;
  spiral.radius_m = grasp.grasped ? grasp.radius_m : scenario.rod.radius_m + r;
  spiral.lprime_m = grasp.lprime_m;
  li.p_rod_grasp = Eigen::Vector3d(spiral.radius_m, 0, -spiral.rope_length_to_grasp_m());
  return out;
}

}  // namespace

struct SimWorld::Impl {
  Scenario scenario;
  SimOptions options;
  mjModel* m{nullptr};
  mjData* d{nullptr};
  std::unique_ptr<detail::RopeMechanics> rope;
  std::unique_ptr<detail::OffscreenRenderer> renderer;
  detail::RopeLayout layout;
  detail::MarkerSpec marker;
  int camera_id{-1};
  int gripper_mocap{-1};
  std::vector<int> pad_geoms;
  int fixed_index{0};
  Eigen::Vector3d fixed_initial{0, 0, 0};
  std::optional<planning::RobotTree> robot;
  std::map<std::string, double> joints;
  std::vector<std::string> joint_names;  // the robot's movable joints
  std::vector<double> q_all;             // `joints` by RobotTree::joint_index
  std::vector<std::pair<int, int>>
      link_mocap;                // (RobotTree::link_index, mocap index) of drawn links
  std::vector<Pose> link_poses;  // scratch, by RobotTree::link_index
  bool gripper_closed{true};
  bool pads_touch{true};  //!< the slot's pads and stops have rope contact
  bool right_gripper_closed{false};

  //! The counts a saved state must agree on (see save_state).
  std::vector<double> state_header() const;

  ~Impl() {
    rope.reset();
    renderer.reset();
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

SimWorld::SimWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimWorld::~SimWorld() = default;

double SimWorld::rope_to_grasp_m(const Scenario& scenario,
                                 const SimOptions& options,
                                 const InitialGrasp& grasp) {
  const InitialLayout initial = initial_layout(scenario, options, grasp);
  return (detail::layout_rope(initial.input).grasp_segment + 0.5) * options.segment_length_m;
}

Result<std::unique_ptr<SimWorld>> SimWorld::create(const Scenario& scenario,
                                                   const SimOptions& options,
                                                   const InitialGrasp& grasp) {
  auto impl = std::make_unique<Impl>();
  impl->scenario = scenario;
  impl->options = options;
  const auto urdf_path = data_path("robots/yumi/yumi.urdf");
  auto robot = planning::RobotTree::load(urdf_path.string());
  if (!robot) return robot.error();
  auto home = load_joint_values(data_path("robots/yumi/home.yaml"));
  if (!home) return home.error();
  const auto link_poses = robot->link_poses(home.value());
  auto marker = load_marker(link_poses);
  if (!marker) return marker.error();
  impl->marker = marker.value();

  const RopeProperties& rp = scenario.rope.properties;
  InitialLayout initial = initial_layout(scenario, options, grasp);
  impl->layout = detail::layout_rope(initial.input);
  planning::SpiralParams& spiral = initial.spiral;
  spiral.axial_origin_m = impl->layout.axial_departure_m;

  detail::SceneXmlInput xi;
  xi.scenario = &impl->scenario;
  xi.options = &impl->options;
  xi.rope = &impl->layout;
  xi.robot = &robot.value();
  xi.robot_link_poses = link_poses;
  xi.marker = impl->marker;
  const Pose T_wr = scenario.rod.T_world_rod();
  xi.T_world_left_gripper = grasp.grasped ? T_wr * planning::spiral_pose_in_rod(spiral, 0.0)
                                          : pose_from_xyz_rpy({0.30, 0.40, 0.25}, {0, 0, 0});
  {
    // right gripper clamps segment 0: x up along the rope, y (toward its base) horizontal and
    // away from the camera's side of the rod, the body behind the rod as the right arm's own hold
    // has it (planning/fixed_section_hold.hpp). Its base along −rod axis stood through the rod
    // and, on rods thinner than ~18 mm, in front of it, hiding the rod's fixed end from the
    // camera (seed-7 variant_7_2: the rod read 74 mm long, 120 mm in truth).
    const auto& nodes = impl->layout.nodes;
    const Eigen::Vector3d x = (nodes[1] - nodes[0]).normalized();
    Eigen::Vector3d y = -T_wr.linear().col(0);
    y = (y - y.dot(x) * x).normalized();
    Pose T = Pose::Identity();
    T.linear().col(0) = x;
    T.linear().col(1) = y;
    T.linear().col(2) = x.cross(y);
    T.translation() = nodes[0] + 0.5 * options.segment_length_m * x;
    xi.T_world_right_gripper = T;
  }
  const std::string xml = detail::scene_xml(xi);

  std::unique_ptr<mjVFS> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml.data(), xml.size());
  char err[1000] = "";
  {
    static std::mutex compile_mutex;  // the XML compiler is not known to be thread-safe
    std::lock_guard<std::mutex> lock(compile_mutex);
    mju_user_warning = record_warning;
    impl->m = mj_loadXML("scene.xml", vfs.get(), err, sizeof(err));
  }
  mj_deleteVFS(vfs.get());
  if (!impl->m)
    return make_error(ErrorCode::kSimulationError,
                      std::string("MuJoCo rejected the scene: ") + err);
  impl->d = mj_makeData(impl->m);

  // write the draped shape into qpos: freejoint roots get the segment pose, hinges their angles
  const int n = static_cast<int>(impl->layout.frames.size());
  for (int i = 0; i < n; ++i) {
    if (i % options.subchain_bodies == 0) {
      if (i == 0) continue;
      const int j = mj_name2id(impl->m, mjOBJ_JOINT, ("rope_free" + std::to_string(i)).c_str());
      mjtNum* q = impl->d->qpos + impl->m->jnt_qposadr[j];
      const Eigen::Vector3d& p = impl->layout.nodes[i];
      const Eigen::Quaterniond& o = impl->layout.frames[i];
      q[0] = p.x(), q[1] = p.y(), q[2] = p.z(), q[3] = o.w(), q[4] = o.x(), q[5] = o.y(),
      q[6] = o.z();
    } else {
      for (int a = 0; a < 2; ++a) {
        const int j = mj_name2id(
            impl->m, mjOBJ_JOINT, detail::rope_hinge_name(i, a == 0 ? 'y' : 'z').c_str());
        impl->d->qpos[impl->m->jnt_qposadr[j]] = impl->layout.hinge[i][a];
      }
    }
  }
  detail::RopeMechanicsParams mp;
  mp.segment_length_m = options.segment_length_m;
  mp.rope_diameter_m = rp.diameter_m;
  mp.bending_stiffness_Nm2 = rp.bending_stiffness_Nm2;
  mp.yield_curvature_per_m = rp.yield_curvature_per_m;
  mp.damping_time_s = options.damping_time_s;
  mp.air_density = options.air_density;
  mp.drag_coefficient = options.drag_coefficient;
  impl->rope = std::make_unique<detail::RopeMechanics>(impl->m, n, options.subchain_bodies, mp);
  mj_forward(impl->m, impl->d);

  impl->robot = robot.value();
  impl->joints = home.value();
  impl->joint_names = impl->robot->joint_names();
  impl->q_all.assign(impl->robot->joint_count(), 0.0);
  for (const auto& [name, value] : impl->joints) {
    if (const int j = impl->robot->joint_index(name); j >= 0) impl->q_all[j] = value;
  }
  for (const auto& link : impl->robot->links()) {
    const int body = mj_name2id(impl->m, mjOBJ_BODY, detail::robot_body_name(link.name).c_str());
    if (body >= 0)
      impl->link_mocap.emplace_back(impl->robot->link_index(link.name),
                                    impl->m->body_mocapid[body]);
  }
  impl->camera_id = mj_name2id(impl->m, mjOBJ_CAMERA, "d415");
  impl->gripper_mocap = impl->m->body_mocapid[mj_name2id(impl->m, mjOBJ_BODY, "gripper_l")];
  for (const char* g : {"gripper_l_padp", "gripper_l_padn", "gripper_l_stopp", "gripper_l_stopn"}) {
    impl->pad_geoms.push_back(mj_name2id(impl->m, mjOBJ_GEOM, g));
  }
  if (!grasp.grasped) {
    for (int g : impl->pad_geoms) impl->m->geom_contype[g] = 0;
    impl->gripper_closed = false;
    impl->pads_touch = false;
  }
  // the fixed section's reference point: the node nearest the back tangent point A
  {
    const Eigen::Vector3d a =
        T_wr * Eigen::Vector3d(-(scenario.rod.radius_m + initial.input.rope_radius_m),
                               initial.input.axial_start_m,
                               0);
    double best = 1e9;
    for (int i = 0; i <= n; ++i) {
      const double dist = (impl->layout.nodes[i] - a).norm();
      if (dist < best) best = dist, impl->fixed_index = i;
    }
    impl->fixed_initial = impl->layout.nodes[impl->fixed_index];
  }
  if (options.render) {
    auto renderer = detail::OffscreenRenderer::create(
        impl->m, scenario.camera.intrinsics.width, scenario.camera.intrinsics.height);
    if (!renderer) return renderer.error();
    impl->renderer = std::move(renderer).value();
  }
  return std::unique_ptr<SimWorld>(new SimWorld(std::move(impl)));
}

const Scenario& SimWorld::scenario() const { return impl_->scenario; }
const SimOptions& SimWorld::options() const { return impl_->options; }
double SimWorld::time_s() const { return impl_->d->time; }
int SimWorld::contact_count() const { return impl_->d->ncon; }
double SimWorld::axial_departure_m() const { return impl_->layout.axial_departure_m; }

RodGeometry SimWorld::rod() const {
  return {impl_->scenario.rod.T_world_rod(),
          impl_->scenario.rod.radius_m,
          impl_->scenario.rod.length_m};
}

Status SimWorld::advance(double seconds, const std::function<void(double)>& command) {
  Impl& s = *impl_;
  const int steps = static_cast<int>(std::lround(seconds / s.m->opt.timestep));
  const RodGeometry rod_geom = rod();
  const Pose T_rod_world = rod_geom.T_world_rod.inverse();
  const double r = 0.5 * s.scenario.rope.properties.diameter_m;
  for (int k = 0; k < steps; ++k) {
    if (command) command(s.d->time);
    g_mujoco_warning.clear();
    mj_step(s.m, s.d);
    s.rope->update_plastic_set(s.m, s.d);
    if (k % 20 != 19 && k != steps - 1) continue;
    for (int w = 0; w < mjNWARNING; ++w) {
      if (s.d->warning[w].number > 0 && w != mjWARN_INERTIA) {
        std::ostringstream msg;
        msg << "MuJoCo warning " << w << " at t = " << s.d->time << " s"
            << (g_mujoco_warning.empty() ? "" : ": " + g_mujoco_warning);
        return make_error(ErrorCode::kSimulationError, msg.str());
      }
    }
    for (int i = 0; i < s.m->nq; ++i) {
      if (!std::isfinite(s.d->qpos[i])) {
        return make_error(
            ErrorCode::kSimulationError,
            "the state became NaN at t = " + std::to_string(s.d->time) + " s (rope exploded)");
      }
    }
    for (const Eigen::Vector3d& p : s.rope->nodes(s.d)) {
      const Eigen::Vector3d q = T_rod_world * p;
      if (std::abs(q.y()) > 0.5 * rod_geom.length_m) continue;
      const double depth = rod_geom.radius_m + r - std::hypot(q.x(), q.z());
      if (depth > s.options.max_penetration_m) {
        std::ostringstream msg;
        msg.precision(3);
        msg << "the rope is " << m_to_mm(depth) << " mm inside the rod at t = " << s.d->time
            << " s, expected at most " << m_to_mm(s.options.max_penetration_m)
            << " mm (tunnelling)";
        return make_error(ErrorCode::kSimulationError, msg.str());
      }
    }
  }
  return {};
}

void SimWorld::set_gripper_pose(const Pose& T) {
  mjtNum* p = impl_->d->mocap_pos + 3 * impl_->gripper_mocap;
  mjtNum* q = impl_->d->mocap_quat + 4 * impl_->gripper_mocap;
  const Eigen::Quaterniond o(T.linear());
  p[0] = T.translation().x(), p[1] = T.translation().y(), p[2] = T.translation().z();
  q[0] = o.w(), q[1] = o.x(), q[2] = o.y(), q[3] = o.z();
}

Pose SimWorld::gripper_pose() const {
  const mjtNum* p = impl_->d->mocap_pos + 3 * impl_->gripper_mocap;
  const mjtNum* q = impl_->d->mocap_quat + 4 * impl_->gripper_mocap;
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return T;
}

Status SimWorld::set_arm_joints(const std::map<std::string, double>& q) {
  const auto& names = impl_->joint_names;
  for (const auto& [name, value] : q) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      return make_error(ErrorCode::kInvalidArgument,
                        "joint '" + name + "' is not in the robot model");
    }
    if (!std::isfinite(value)) {
      return make_error(ErrorCode::kInvalidArgument,
                        "joint '" + name + "' commanded to a non-finite value");
    }
  }
  for (const auto& [name, value] : q) {
    impl_->joints[name] = value;
    impl_->q_all[impl_->robot->joint_index(name)] = value;
  }
  impl_->robot->link_poses(impl_->q_all, impl_->link_poses);
  for (const auto& [link, mocap] : impl_->link_mocap) {
    const Pose& T = impl_->link_poses[link];
    const Eigen::Quaterniond o(T.linear());
    mjtNum* p = impl_->d->mocap_pos + 3 * mocap;
    mjtNum* r = impl_->d->mocap_quat + 4 * mocap;
    p[0] = T.translation().x(), p[1] = T.translation().y(), p[2] = T.translation().z();
    r[0] = o.w(), r[1] = o.x(), r[2] = o.y(), r[3] = o.z();
  }
  mj_kinematics(impl_->m, impl_->d);
  return {};
}

Pose SimWorld::robot_link_pose(const std::string& link) const {
  const int body = mj_name2id(impl_->m, mjOBJ_BODY, detail::robot_body_name(link).c_str());
  ROPEWRAP_CHECK(body >= 0, "robot link '" + link + "' is not drawn");
  Pose T = Pose::Identity();
  const mjtNum* q = impl_->d->xquat + 4 * body;
  T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(
      impl_->d->xpos[3 * body], impl_->d->xpos[3 * body + 1], impl_->d->xpos[3 * body + 2]);
  return T;
}

void SimWorld::set_gripper_closed(bool closed) {
  set_slot(closed, closed && rope_distance_to_gripper() <= slot_capture_radius_m());
}

void SimWorld::set_slot(bool closed, bool pads_touch) {
  impl_->gripper_closed = closed;
  impl_->pads_touch = pads_touch;
  for (int g : impl_->pad_geoms) impl_->m->geom_contype[g] = pads_touch ? 4 : 0;
}

bool SimWorld::gripper_closed() const { return impl_->gripper_closed; }

void SimWorld::set_right_gripper_closed(bool closed) { impl_->right_gripper_closed = closed; }
bool SimWorld::right_gripper_closed() const { return impl_->right_gripper_closed; }

const std::map<std::string, double>& SimWorld::arm_joints() const { return impl_->joints; }

double SimWorld::distance_to_rope_end_m(const std::string& link) const {
  const int index = impl_->robot->link_index(link);
  ROPEWRAP_CHECK(index >= 0, "robot link '" + link + "' is not in the robot model");
  std::vector<Pose> poses;
  impl_->robot->link_poses(impl_->q_all, poses);
  const Eigen::Vector3d g = poses[static_cast<std::size_t>(index)].translation();
  const auto nodes = rope_centreline();
  return distance_to_segment(g, nodes[0], nodes[1]);
}

// The state's layout, all doubles: a header of counts (so bytes of another scene are refused),
// the time, the physics blocks of `physics_blocks`, the junction rests, the arm joints (in map
// order), the left gripper and the right one.
namespace {

struct Block {
  mjtNum* data;
  std::size_t n;
};

std::vector<Block> physics_blocks(const mjModel* m, mjData* d) {
  return {{d->qpos, static_cast<std::size_t>(m->nq)},
          {d->qvel, static_cast<std::size_t>(m->nv)},
          {d->act, static_cast<std::size_t>(m->na)},
          {d->qacc_warmstart, static_cast<std::size_t>(m->nv)},
          {d->mocap_pos, static_cast<std::size_t>(3 * m->nmocap)},
          {d->mocap_quat, static_cast<std::size_t>(4 * m->nmocap)},
          {m->qpos_spring, static_cast<std::size_t>(m->nq)}};
}

}  // namespace

std::vector<double> SimWorld::Impl::state_header() const {
  return {static_cast<double>(m->nq),
          static_cast<double>(m->nv),
          static_cast<double>(m->na),
          static_cast<double>(m->nmocap),
          static_cast<double>(rope->junction_rests().size()),
          static_cast<double>(joints.size())};
}

std::string SimWorld::save_state() const {
  const Impl& s = *impl_;
  std::vector<double> v = s.state_header();
  v.push_back(s.d->time);
  for (const Block& b : physics_blocks(s.m, s.d)) v.insert(v.end(), b.data, b.data + b.n);
  const std::vector<double> rests = s.rope->junction_rests();
  v.insert(v.end(), rests.begin(), rests.end());
  for (const auto& [name, value] : s.joints) v.push_back(value);
  // 0 open, 1 closed on the rope, 2 closed beside it (pads without contact)
  v.push_back(!s.gripper_closed ? 0.0 : s.pads_touch ? 1.0 : 2.0);
  v.push_back(s.right_gripper_closed ? 1.0 : 0.0);
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

Status SimWorld::restore_state(const std::string& bytes) {
  Impl& s = *impl_;
  const std::vector<double> header = s.state_header();
  const auto blocks = physics_blocks(s.m, s.d);
  const std::size_t n_rests = static_cast<std::size_t>(header[4]);
  std::size_t expected = header.size() + 1 + n_rests + s.joints.size() + 2;
  for (const Block& b : blocks) expected += b.n;
  if (bytes.size() != expected * sizeof(double)) {
    return make_error(ErrorCode::kParseError,
                      "simulator state: " + std::to_string(bytes.size()) + " bytes, expected " +
                          std::to_string(expected * sizeof(double)) + " for this scene");
  }
  std::vector<double> v(expected);
  std::memcpy(v.data(), bytes.data(), bytes.size());
  if (!std::equal(header.begin(), header.end(), v.begin())) {
    return make_error(ErrorCode::kParseError, "simulator state: saved from another scene");
  }
  std::size_t k = header.size();
  s.d->time = v[k++];
  const std::size_t blocks_at = k;
  const auto copy_blocks = [&] {
    std::size_t at = blocks_at;
    for (const Block& b : blocks) {
      std::copy(v.begin() + static_cast<std::ptrdiff_t>(at),
                v.begin() + static_cast<std::ptrdiff_t>(at + b.n),
                b.data);
      at += b.n;
    }
    return at;
  };
  k = copy_blocks();
  s.rope->set_junction_rests(std::vector<double>(v.begin() + k, v.begin() + k + n_rests));
  k += n_rests;
  for (auto& [name, value] : s.joints) {
    value = v[k++];
    if (const int j = s.robot->joint_index(name); j >= 0) s.q_all[j] = value;
  }
  const double slot = v[k++];
  set_slot(slot != 0, slot == 1);
  s.right_gripper_closed = v[k++] != 0;
  // derived quantities for rendering and metrics, then the saved blocks again: mj_forward
  // renormalises the free joints' quaternions in qpos and its solver writes the warm start, and
  // the next step must start from the bits the uninterrupted world had (renormalising twice is
  // not exact; a resumed session drifted by millimetres over one wrap)
  mj_forward(s.m, s.d);
  copy_blocks();
  return {};
}

double SimWorld::rope_distance_to_gripper() const {
  const Eigen::Vector3d g = gripper_pose().translation();
  const auto nodes = rope_centreline();
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    best = std::min(best, distance_to_segment(g, nodes[i], nodes[i + 1]));
  }
  return best;
}

double SimWorld::slot_capture_radius_m() const {
  return 0.5 * impl_->scenario.rope.properties.diameter_m + 0.006;
}

bool SimWorld::holds_rope() const {
  return impl_->gripper_closed && impl_->pads_touch &&
         rope_distance_to_gripper() <= slot_capture_radius_m();
}

Status SimWorld::check_rope_held(const std::string& what) const {
  if (holds_rope()) return {};
  const double dist = rope_distance_to_gripper();
  const double limit = slot_capture_radius_m();
  std::ostringstream m;
  m.precision(3);
  m << what << ": ";
  if (!impl_->gripper_closed) {
    m << "the gripper is open";
  } else if (!impl_->pads_touch) {
    m << "the fingers closed beside the rope (nearest rope point now " << m_to_mm(dist)
      << " mm from the slot centre, at t = " << time_s() << " s)";
  } else {
    m << "nearest rope point " << m_to_mm(dist) << " mm from the slot centre at t = " << time_s()
      << " s, expected <= " << m_to_mm(limit) << " mm";
  }
  return make_error(ErrorCode::kRopeLost, m.str());
}

std::vector<Eigen::Vector3d> SimWorld::rope_centreline() const {
  return impl_->rope->nodes(impl_->d);
}

WrapMetrics SimWorld::metrics() const {
  return compute_wrap_metrics(rope_centreline(),
                              rod(),
                              impl_->scenario.rope.properties.diameter_m,
                              impl_->fixed_index,
                              impl_->fixed_initial);
}

Result<RgbdFrame> SimWorld::capture(std::uint64_t noise_seed) {
  if (!impl_->renderer) {
    return make_error(ErrorCode::kRenderError,
                      "capture() on a SimWorld created with options.render = false");
  }
  const detail::RenderedImages& img = impl_->renderer->render(impl_->m, impl_->d, impl_->camera_id);
  D415NoiseOptions noise;
  noise.enabled = impl_->scenario.camera.noise;
  RgbdFrame f = make_d415_frame(
      img.color_bgr, img.depth_m, impl_->scenario.camera.intrinsics, noise, noise_seed);
  f.T_world_camera = impl_->scenario.camera.T_world_camera();
  return f;
}

std::string SimWorld::truth_json() const {
  const Scenario& sc = impl_->scenario;
  nlohmann::json j;
  const Eigen::Vector3d c = sc.rod.center_m, a = sc.rod.axis();
  j["scenario"] = sc.name;
  j["seed"] = sc.seed;
  j["time_s"] = time_s();
  j["rod"] = {{"radius_mm", m_to_mm(sc.rod.radius_m)},
              {"length_mm", m_to_mm(sc.rod.length_m)},
              {"center_m", {c.x(), c.y(), c.z()}},
              {"axis", {a.x(), a.y(), a.z()}}};
  nlohmann::json line = nlohmann::json::array();
  for (const auto& p : rope_centreline()) line.push_back({p.x(), p.y(), p.z()});
  j["rope"] = {{"preset", sc.rope.preset},
               {"diameter_mm", m_to_mm(sc.rope.properties.diameter_m)},
               {"length_m", sc.rope.properties.length_m},
               {"centreline_m", line}};
  const Eigen::Matrix4d M = impl_->marker.T_world_marker.matrix();
  std::vector<double> flat;
  for (int i = 0; i < 16; ++i) flat.push_back(M(i / 4, i % 4));
  j["marker"] = {{"id", impl_->marker.id},
                 {"size_mm", m_to_mm(impl_->marker.size_m)},
                 {"T_world_marker", flat}};
  j["wrap"] = nlohmann::json::parse(metrics().to_json());
  return j.dump(1);
}

}  // namespace ropewrap::sim
