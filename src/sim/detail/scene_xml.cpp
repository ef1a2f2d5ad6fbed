#include "sim/detail/scene_xml.hpp"

#include <cmath>
#include <sstream>

#include "core/units.hpp"

namespace ropewrap::sim::detail {
namespace {

// Contact bits: rope 1 (affinity 1|4|8 = 13), static world 1/0, gripper pads 4/0, robot 8/0.
constexpr int kRopeType = 1, kRopeAffinity = 13, kPadType = 4, kRobotType = 8;
constexpr int kHiddenGroup = 3;

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(9);
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

std::string quat(const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s.precision(12);
  s << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return s.str();
}

std::string pose_attrs(const Pose& T) {
  return "pos=\"" + vec(T.translation()) + "\" quat=\"" + quat(Eigen::Quaterniond(T.linear())) +
         "\"";
}

std::string rgba(const std::array<std::uint8_t, 3>& c, double a = 1.0) {
  std::ostringstream s;
  s << c[0] / 255.0 << " " << c[1] / 255.0 << " " << c[2] / 255.0 << " " << a;
  return s.str();
}

// The fingers' boxes (centre and half length along y): their tips lie at y = kFingerTipY.
constexpr double kFingerCentreY = -0.0167, kFingerHalfLength = 0.026;
constexpr double kFingerTipY = kFingerCentreY - kFingerHalfLength;

// The gripper as drawn (visual only) plus, for the left one, its slot: two pads squeezing the
// rope with interference and two capsules parallel to the rope closing the slot radially
// (notes/simulation-findings.md §2, "the part that needed the most iteration"). Frame: x along
// the rope, y toward the gripper base (the fingers point along −y), z = x × y.
void gripper_body(std::ostringstream& x,
                  const std::string& name,
                  const Pose& T,
                  bool with_slot,
                  double rope_radius,
                  const SimOptions& o) {
  x << "    <body name=\"" << name << "\" mocap=\"true\" " << pose_attrs(T) << ">\n";
  x << "      <geom name=\"" << name
    << "_base\" type=\"box\" size=\"0.042 0.0465 0.035\" pos=\"0 0.0558 0\" "
       "contype=\"0\" conaffinity=\"0\" material=\"robot\" group=\"1\"/>\n";
  for (int s : {-1, 1}) {
    x << "      <geom name=\"" << name << "_finger" << (s > 0 ? "p" : "n")
      << "\" type=\"box\" size=\"0.0105 " << kFingerHalfLength << " 0.0055\" pos=\"0 "
      << kFingerCentreY << " " << s * (0.00125 + 0.0055)
      << "\" contype=\"0\" conaffinity=\"0\" material=\"finger\" group=\"1\"/>\n";
  }
  if (with_slot) {
    const double half_opening = rope_radius + 0.5 * o.slot_radial_play_m;
    const double hx = 0.5 * o.slot_length_m;
    const double slot_half_width = 0.5 * (2 * rope_radius - o.slot_squeeze * rope_radius);
    for (int s : {-1, 1}) {
      x << "      <geom name=\"" << name << "_pad" << (s > 0 ? "p" : "n")
        << "\" type=\"box\" size=\"" << hx << " 0.005 " << half_opening + 0.005 << "\" pos=\"0 "
        << s * (slot_half_width + 0.005) << " 0\" contype=\"" << kPadType
        << "\" conaffinity=\"0\" friction=\"" << o.pad_friction << " 0.005 0.0001\" solref=\""
        << o.pad_solref_s << " 1\" group=\"" << kHiddenGroup << "\"/>\n";
      x << "      <geom name=\"" << name << "_stop" << (s > 0 ? "p" : "n")
        << "\" type=\"capsule\" size=\"0.005\" fromto=\"" << -hx << " 0 "
        << s * (half_opening + 0.005) << " " << hx << " 0 " << s * (half_opening + 0.005)
        << "\" contype=\"" << kPadType << "\" conaffinity=\"0\" friction=\"" << o.pad_friction
        << " 0.005 0.0001\" group=\"" << kHiddenGroup << "\"/>\n";
    }
  }
  x << "    </body>\n";
}

}  // namespace

std::string rope_body_name(int segment) { return "rope_b" + std::to_string(segment); }
std::string rope_hinge_name(int segment, char axis) {
  return "rope_h" + std::to_string(segment) + axis;
}
std::string robot_body_name(const std::string& link) { return "robot_" + link; }

std::string scene_xml(const SceneXmlInput& in) {
  const Scenario& sc = *in.scenario;
  const SimOptions& o = *in.options;
  const RopeLayout& rope = *in.rope;
  const RopeProperties& rp = sc.rope.properties;
  const double r = 0.5 * rp.diameter_m;
  const double l = o.segment_length_m;
  const CameraIntrinsics& k = sc.camera.intrinsics;
  std::ostringstream x;
  x.precision(9);

  x << "<mujoco model=\"ropewrap_" << sc.name << "\">\n";
  x << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
  x << "  <option timestep=\"" << o.timestep_s
    << "\" integrator=\"Euler\" solver=\"Newton\" iterations=\"50\" tolerance=\"1e-10\" "
       "cone=\"pyramidal\" "
       "impratio=\"1\" jacobian=\"auto\" gravity=\"0 0 -9.81\"/>\n";
  x << "  <size njmax=\"2000\" nconmax=\"600\" nstack=\"1500000\"/>\n";
  x << "  <visual>\n    <global offwidth=\"" << k.width << "\" offheight=\"" << k.height
    << "\" fovy=\"" << rad_to_deg(k.fovy_rad()) << "\"/>\n";
  x << "    <map znear=\"0.01\" zfar=\"20\"/>\n    <quality shadowsize=\"0\" offsamples=\"0\" "
       "numslices=\"16\" numstacks=\"8\"/>\n";
  x << "    <headlight ambient=\"0.30 0.30 0.30\" diffuse=\"0.45 0.45 0.45\" specular=\"0.05 0.05 "
       "0.05\"/>\n";
  x << "  </visual>\n";
  x << "  <default>\n    <geom solref=\"0.004 1\" solimp=\"0.95 0.99 0.0005 0.5 2\" "
       "condim=\"3\"/>\n  </default>\n";
  x << "  <asset>\n";
  x << "    <texture name=\"table_tex\" type=\"2d\" builtin=\"checker\" width=\"256\" "
       "height=\"256\" "
       "rgb1=\"0.78 0.74 0.68\" rgb2=\"0.72 0.68 0.62\"/>\n";
  x << "    <material name=\"table\" texture=\"table_tex\" texrepeat=\"8 8\" specular=\"0.1\"/>\n";
  x << "    <material name=\"rod\" rgba=\"" << rgba(sc.rod.color_rgb)
    << "\" specular=\"0.2\" shininess=\"0.3\"/>\n";
  x << "    <material name=\"rope\" rgba=\"" << rgba(rp.color_rgb)
    << "\" specular=\"0.02\" shininess=\"0.05\"/>\n";
  x << "    <material name=\"robot\" rgba=\"0.86 0.86 0.84 1\" specular=\"0.15\"/>\n";
  x << "    <material name=\"finger\" rgba=\"0.25 0.25 0.27 1\" specular=\"0.1\"/>\n";
  x << "    <material name=\"support\" rgba=\"0.55 0.55 0.57 1\" specular=\"0.1\"/>\n";
  x << "    <material name=\"white\" rgba=\"0.97 0.97 0.97 1\" specular=\"0\"/>\n";
  x << "    <material name=\"black\" rgba=\"0.03 0.03 0.03 1\" specular=\"0\"/>\n";
  x << "    <material name=\"wall\" rgba=\"0.82 0.84 0.86 1\" specular=\"0\"/>\n";
  {
    // The rod as the camera sees it: a 128-sided prism (radius error 6 µm at r = 21 mm). The
    // renderer's own cylinder is a 16-gon whose flats sit 1.9 % inside r, a bias perception
    // would measure.
    constexpr int kSides = 128;
    x << "    <mesh name=\"rod_mesh\" vertex=\"";
    for (int e = 0; e < 2; ++e) {
      for (int i = 0; i < kSides; ++i) {
        const double a = 2 * kPi * i / kSides;
        x << sc.rod.radius_m * std::cos(a) << " " << (e ? 0.5 : -0.5) * sc.rod.length_m << " "
          << sc.rod.radius_m * std::sin(a) << " ";
      }
    }
    x << "\"/>\n";
  }
  x << "  </asset>\n";

  x << "  <worldbody>\n";
  x << "    <light name=\"sun\" directional=\"true\" pos=\"1 0 2\" dir=\"-0.45 0 -1\" "
       "diffuse=\"0.5 0.5 0.5\" "
       "specular=\"0.1 0.1 0.1\" castshadow=\"false\"/>\n";
  x << "    <geom name=\"table\" type=\"plane\" size=\"1.6 1.2 0.01\" pos=\"0.4 0 0\" "
       "material=\"table\" contype=\"1\" "
       "conaffinity=\"0\" friction=\"0.5 0.005 0.0001\"/>\n";
  x << "    <geom name=\"wall\" type=\"box\" size=\"0.01 1.5 1.0\" pos=\"-0.75 0 1.0\" "
       "material=\"wall\" "
       "contype=\"0\" conaffinity=\"0\"/>\n";

  // camera: MuJoCo looks along its −z with x right and y up
  const Pose Tc = sc.camera.T_world_camera();
  x << "    <camera name=\"d415\" pos=\"" << vec(Tc.translation()) << "\" xyaxes=\""
    << vec(Tc.linear().col(0)) << " " << vec(-Tc.linear().col(1)) << "\" fovy=\""
    << rad_to_deg(k.fovy_rad()) << "\"/>\n";

  // rod: collision capsule (analytic contacts), visual prism on top; cantilevered from one post
  // under its right (-y) end, so the left wrist can pass beyond its free (+y) end
  const Pose Tr = sc.rod.T_world_rod();
  const double hl = 0.5 * sc.rod.length_m;
  x << "    <body name=\"rod\" " << pose_attrs(Tr) << ">\n";
  x << "      <geom name=\"rod_collision\" type=\"capsule\" size=\"" << sc.rod.radius_m
    << "\" fromto=\"0 " << -hl << " 0 0 " << hl
    << " 0\" contype=\"1\" conaffinity=\"0\" friction=\"" << rp.friction
    << " 0.005 0.0001\" group=\"" << kHiddenGroup << "\"/>\n";
  x << "      <geom name=\"rod_visual\" type=\"mesh\" mesh=\"rod_mesh\" contype=\"0\" "
       "conaffinity=\"0\" "
       "material=\"rod\" mass=\"0\"/>\n";
  {
    // the post under the right end, down to the table (world z = 0)
    const Eigen::Vector3d end_w = Tr * Eigen::Vector3d(0, -(hl - 0.012), 0);
    const Eigen::Vector3d foot = Tr.inverse() * Eigen::Vector3d(end_w.x(), end_w.y(), 0.0);
    const Eigen::Vector3d top = Eigen::Vector3d(0, -(hl - 0.012), -sc.rod.radius_m);
    x << "      <geom name=\"support_r\" type=\"capsule\" size=\"0.012\" fromto=\"" << vec(foot)
      << " " << vec(top) << "\" material=\"support\" contype=\"1\" conaffinity=\"0\"/>\n";
  }
  x << "    </body>\n";

  // robot links: kinematic mocap bodies posed by forward kinematics
  for (const planning::RobotLink& link : in.robot->links()) {
    const auto it = in.robot_link_poses.find(link.name);
    if (it == in.robot_link_poses.end()) continue;
    x << "    <body name=\"" << robot_body_name(link.name) << "\" mocap=\"true\" "
      << pose_attrs(it->second) << ">\n";
    int n = 0;
    for (const planning::CollisionPrimitive& p : link.primitives) {
      x << "      <geom name=\"" << robot_body_name(link.name) << "_" << n++ << "\" "
        << pose_attrs(p.T_link_geom);
      if (p.shape == planning::CollisionPrimitive::Shape::kBox) {
        x << " type=\"box\" size=\"" << vec(0.5 * p.size) << "\"";
      } else if (p.shape == planning::CollisionPrimitive::Shape::kCylinder) {
        x << " type=\"cylinder\" size=\"" << p.size.x() << " " << 0.5 * p.size.y() << "\"";
      } else {
        x << " type=\"sphere\" size=\"" << p.size.x() << "\"";
      }
      const bool finger = link.name.find("finger") != std::string::npos;
      // the left gripper touches the rope through the slot model of gripper_body only: the
      // URDF's coarse boxes hold the rope point (the base box ends at it, the finger boxes meet
      // there), the paper's slot is not in them
      const bool left_gripper = link.name.rfind("gripper_l_", 0) == 0;
      // likewise the right fingers when they hold the rope's end (the weld stands for their grip)
      const bool holding_finger =
          o.right_arm_holds && finger && link.name.rfind("gripper_r_", 0) == 0;
      x << " material=\"" << (finger ? "finger" : "robot") << "\" contype=\""
        << (left_gripper || holding_finger ? 0 : kRobotType) << "\" conaffinity=\"0\"/>\n";
    }
    x << "    </body>\n";
  }

  // the fiducial marker: a white quiet-zone square with the black cells just in front of it
  {
    const MarkerSpec& m = in.marker;
    const int cells = static_cast<int>(m.black.size());
    const double cell = m.size_m / cells;
    x << "    <body name=\"marker\" " << pose_attrs(m.T_world_marker) << ">\n";
    x << "      <geom name=\"marker_white\" type=\"box\" size=\"" << 0.5 * (m.size_m + 2 * cell)
      << " " << 0.5 * (m.size_m + 2 * cell)
      << " 0.0005\" material=\"white\" contype=\"0\" conaffinity=\"0\"/>\n";
    for (int row = 0; row < cells; ++row) {
      for (int col = 0; col < cells; ++col) {
        if (!m.black[row][col]) continue;
        x << "      <geom type=\"box\" size=\"" << 0.5 * cell << " " << 0.5 * cell
          << " 0.0002\" pos=\"" << (col - 0.5 * (cells - 1)) * cell << " "
          << (0.5 * (cells - 1) - row) * cell
          << " 0.0006\" material=\"black\" contype=\"0\" conaffinity=\"0\"/>\n";
      }
    }
    x << "    </body>\n";
  }

  gripper_body(x, "gripper_l", in.T_world_left_gripper, true, r, o);
  if (sc.rope.hold == FixedHold::kRightGripper ||
      (sc.rope.hold == FixedHold::kRightArm && !o.right_arm_holds)) {
    // it holds the rope at its finger tips (the right arm's hold does): the body stays clear
    Pose T = in.T_world_right_gripper;
    T.translation() -= kFingerTipY * T.linear().col(1);
    gripper_body(x, "gripper_r", T, false, r, o);
  } else if (sc.rope.hold == FixedHold::kFixture) {
    const Eigen::Vector3d p = in.T_world_right_gripper.translation();
    x << "    <geom name=\"fixture_clamp\" type=\"box\" size=\"0.012 0.012 0.01\" pos=\"" << vec(p)
      << "\" material=\"support\" contype=\"0\" conaffinity=\"0\"/>\n";
    x << "    <geom name=\"fixture_post\" type=\"capsule\" size=\"0.005\" fromto=\"" << p.x() << " "
      << p.y() << " 0 " << vec(p) << "\" material=\"support\" contype=\"0\" conaffinity=\"0\"/>\n";
  }

  // rope: straight in the XML (rest shape = identity); the drape is written into qpos later.
  // Chain 0's root is welded at the fixed section; the others are freejoint-rooted sub-chains.
  const int n = static_cast<int>(rope.frames.size());
  const double mass = rp.linear_density_kg_per_m * l;
  const double k_bend = rp.bending_stiffness_Nm2 / l;
  const double i_axial = 0.5 * mass * r * r;
  const double i_perp = mass * (3 * r * r + l * l) / 12.0;
  const double i_floor = 4.0 * k_bend * o.timestep_s * o.timestep_s;  // explicit-spring stability
  const double ia = std::max(o.inertia_scale * i_axial, i_floor);
  const double ip = std::max(o.inertia_scale * i_perp, i_floor);
  const Eigen::Quaterniond q0 = rope.frames[0];
  const Eigen::Vector3d p0 = rope.nodes[0];
  int open = 0;
  for (int i = 0; i < n; ++i) {
    const bool root = i % o.subchain_bodies == 0;
    if (root) {
      while (open > 0) {
        x << "    </body>\n";
        --open;
      }
      x << "    <body name=\"" << rope_body_name(i) << "\" pos=\""
        << vec(p0 + q0 * Eigen::Vector3d(i * l, 0, 0)) << "\" quat=\"" << quat(q0) << "\">\n";
      if (i > 0) x << "      <freejoint name=\"rope_free" << i << "\"/>\n";
    } else {
      x << "    <body name=\"" << rope_body_name(i) << "\" pos=\"" << l << " 0 0\">\n";
      for (char axis : {'y', 'z'}) {
        x << "      <joint name=\"" << rope_hinge_name(i, axis) << "\" type=\"hinge\" axis=\""
          << (axis == 'y' ? "0 1 0" : "0 0 1") << "\" stiffness=\"" << k_bend << "\" damping=\""
          << k_bend * o.damping_time_s << "\"/>\n";
      }
    }
    ++open;
    x << "      <inertial pos=\"" << 0.5 * l << " 0 0\" mass=\"" << mass << "\" diaginertia=\""
      << ia << " " << ip << " " << ip << "\"/>\n";
    x << "      <geom name=\"rope_g" << i << "\" type=\"capsule\" size=\"" << r
      << "\" fromto=\"0 0 0 " << l << " 0 0\" material=\"rope\" contype=\"" << kRopeType
      << "\" conaffinity=\"" << kRopeAffinity << "\" friction=\"" << rp.friction
      << " 0.005 0.0001\"/>\n";
  }
  while (open > 0) {
    x << "    </body>\n";
    --open;
  }
  x << "  </worldbody>\n";

  // contact exclusions: the junction pairs, and neighbours whose capsules overlap at rest
  x << "  <contact>\n";
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n && (j - i - 1) * l < 2 * r + 1e-9; ++j) {
      const bool parent_child = j == i + 1 && j % o.subchain_bodies != 0;
      if (parent_child) continue;  // MuJoCo already excludes parent-child pairs
      x << "    <exclude body1=\"" << rope_body_name(i) << "\" body2=\"" << rope_body_name(j)
        << "\"/>\n";
    }
  }
  x << "  </contact>\n";
  x << "  <equality>\n";
  for (int i = o.subchain_bodies; i < n; i += o.subchain_bodies) {
    x << "    <connect body1=\"" << rope_body_name(i - 1) << "\" body2=\"" << rope_body_name(i)
      << "\" anchor=\"" << l << " 0 0\" solref=\"0.002 1\"/>\n";
  }
  x << "  </equality>\n";
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace ropewrap::sim::detail
