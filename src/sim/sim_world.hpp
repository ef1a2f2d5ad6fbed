#pragma once
// SimWorld: the MuJoCo 2.2.2 simulation of the paper's setup, built from a Scenario — table,
// rod on supports, the kinematic YuMi, the fiducial marker, the synthetic D415, a floating left
// gripper with the paper's slot, the fixed section held below the rod, and the rope.
//
// Most callers want `SimWorld::create`, then `set_gripper_pose` / `advance` to move, `capture`
// for a D415 frame and `metrics` / `truth_json` for ground truth (evaluation only: perception
// never sees these). Poses are world-frame, SI units. Not thread-safe; one SimWorld per thread,
// and capture() only on the thread that first rendered (one GL context per process).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/rgbd_frame.hpp"
#include "core/scenario.hpp"
#include "sim/d415_noise.hpp"
#include "sim/sim_options.hpp"
#include "sim/wrap_metrics.hpp"

namespace ropewrap::sim {

//! Where the left gripper starts.
struct InitialGrasp {
  bool grasped{true};      //!< false: gripper parked away, rope hanging free (perception input)
  double radius_m{0.021};  //!< R of the first spiral: the grasp point is its θ = 0 point
  double lprime_m{0.06};   //!< L′ of the first spiral
};

class SimWorld {
 public:
  //! Builds and compiles the scene. Errors: kFileNotFound (robot model or marker file),
  //! kSimulationError (MuJoCo rejected the model, with its message), kRenderError.
  static Result<std::unique_ptr<SimWorld>> create(const Scenario& scenario,
                                                  const SimOptions& options = {},
                                                  const InitialGrasp& grasp = {});
  //! Rope length from the fixed end to the grasp point (the first spiral's θ = 0 point) in the
  //! initial layout `create` would build [m]: the fixed section, the drape and pre-wraps, and
  //! L = 2πR + L′ from B. The rest, ℓ minus this, is the tail past the gripper. Nothing is
  //! compiled.
  static double rope_to_grasp_m(const Scenario& scenario,
                                const SimOptions& options = {},
                                const InitialGrasp& grasp = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  const Scenario& scenario() const;
  const SimOptions& options() const;
  RodGeometry rod() const;
  double time_s() const;

  //! Steps the physics for `seconds`; `command(t)` runs before each step to set mocap poses.
  //! Errors: kSimulationError (MuJoCo warning, NaN state, or the rope pushed deeper than
  //! options().max_penetration_m into the rod), naming the time and the measured value.
  Status advance(double seconds, const std::function<void(double)>& command = nullptr);

  //! Left gripper rope frame (x along the rope, y toward the gripper base) in world.
  void set_gripper_pose(const Pose& T_world_gripper);
  Pose gripper_pose() const;
  //! Closed: the slot squeezes the rope; open: the gripper no longer touches it. Closed with no
  //! rope within slot_capture_radius_m() of the slot's centre, the fingers have closed beside
  //! the rope and the pads get no contact: a real finger sweeps past or nudges it, where pads
  //! appearing inside the rope would kick it (a missed pick set a paracord section swinging
  //! 60 mm at its end).
  void set_gripper_closed(bool closed);

  //! Commands YuMi joint positions by URDF joint name [rad] (others keep their value): every
  //! robot link's mocap body is re-posed by forward kinematics. Error: kInvalidArgument naming
  //! a joint the robot model does not have, or a non-finite value; nothing moves then.
  Status set_arm_joints(const std::map<std::string, double>& q);

  //! Every robot joint's commanded position by URDF name [rad] (home until commanded).
  const std::map<std::string, double>& arm_joints() const;

  //! World pose of a robot link as drawn (after the last set_arm_joints). Precondition: the link
  //! carries collision primitives (e.g. "gripper_l_base", "yumi_link_7_l").
  Pose robot_link_pose(const std::string& link) const;

  //! Distance from the gripper's slot centre to the nearest rope centreline point [m].
  double rope_distance_to_gripper() const;

  //! A closing slot takes the rope whose centreline passes within this of its centre (rope
  //! radius + 6 mm), and holds it while it stays there.
  double slot_capture_radius_m() const;

  //! The gripper holds the rope: it closed with the rope within slot_capture_radius_m() (its
  //! pads took it) and the rope is still that near. Fingers that closed beside the rope hold
  //! nothing, also when the swinging section later passes between them.
  bool holds_rope() const;

  //! kRopeLost when the rope is not held (holds_rope()), the message starting with `what` ("the
  //! rope left the gripper during the spiral") and naming the distance seen, the time and the
  //! limit, or that the fingers closed beside the rope.
  Status check_rope_held(const std::string& what) const;

  //! The right gripper's state. It has no physics of its own: the rope's end is welded where
  //! it grips (options().right_arm_holds).
  void set_right_gripper_closed(bool closed);
  bool right_gripper_closed() const;

  //! Distance from a robot frame's origin (any URDF link, e.g. the right finger tips
  //! "gripper_r_tip") to the rope's first segment, whose start is the welded end [m].
  //! Precondition: the link is in the robot model.
  double distance_to_rope_end_m(const std::string& link) const;

  //! Rope centreline: the N+1 segment end points in world, from the fixed end.
  std::vector<Eigen::Vector3d> rope_centreline() const;

  //! Rod-frame y of the departure point B in the initial layout (the spiral's axial origin).
  double axial_departure_m() const;

  //! Ground-truth wrap metrics of the current rope.
  WrapMetrics metrics() const;

  //! A D415 frame of the current state, with T_world_camera set. Error: kRenderError.
  Result<RgbdFrame> capture(std::uint64_t noise_seed);

  //! truth.json (DESIGN §3.3): rod, rope, marker and the current wrap metrics.
  std::string truth_json() const;

  //! The whole dynamic state — physics (positions, velocities, the solver's warm start, time),
  //! the rope's plastic set, mocap poses, both grippers and the arm joints — as bytes, and back,
  //! so a session resumes bit-identically. Error of restore: kParseError (bytes of another
  //! scene, or truncated); nothing changes then.
  std::string save_state() const;
  Status restore_state(const std::string& bytes);

  //! Whether the left gripper's slot is closed.
  bool gripper_closed() const;

  //! Contacts in the last step (for speed reports).
  int contact_count() const;

 private:
  struct Impl;
  explicit SimWorld(std::unique_ptr<Impl> impl);
  void set_slot(bool closed, bool pads_touch);
  std::unique_ptr<Impl> impl_;
};

}  // namespace ropewrap::sim
