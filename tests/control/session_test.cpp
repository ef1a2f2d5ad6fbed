// The session's response to a pick that closed on nothing, on the simulator with a robot that
// misses on purpose: the arm backs out along the way it came, the camera looks again, and the
// wrap is planned and run again, once.

#include "control/session.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/data_paths.hpp"
#include "core/scenario.hpp"
#include "sim/sim_backend.hpp"

namespace ropewrap::control {
namespace {

// The simulator's robot, except that its first `misses` grips report nothing held: the rope
// "was not where the frame showed it". Records every trajectory it runs.
class MissingRobot : public robot::Robot {
 public:
  MissingRobot(robot::Robot& inner, int misses) : inner_(inner), misses_(misses) {}
  Status execute(const planning::JointTrajectory& t) override {
    executed.push_back(t);
    return inner_.execute(t);
  }
  Status set_gripper(robot::Arm arm, bool closed) override {
    if (closed) closes.push_back(executed.size());
    return inner_.set_gripper(arm, closed);
  }
  Result<bool> holding(robot::Arm arm) override {
    if (misses_ > 0) {
      --misses_;
      return false;
    }
    return inner_.holding(arm);
  }
  Status reset_rope() override { return inner_.reset_rope(); }

  std::vector<planning::JointTrajectory> executed;
  std::vector<std::size_t> closes;  //!< trajectories run before each close

 private:
  robot::Robot& inner_;
  int misses_;
};

struct SessionRun {
  SessionRecord record;
  std::vector<std::string> frames, log;
  std::vector<planning::JointTrajectory> executed;
  std::vector<std::size_t> closes;
};

//! One wrap of rod1_rope1 whose first `misses` picks close on nothing, into `run` (a fatal
//! failure, not a crash, when the data files do not load: call it in ASSERT_NO_FATAL_FAILURE).
void one_wrap(int misses, SessionRun& run) {
  auto sc = load_scenario(data_path("scenarios/paper/rod1_rope1.yaml"));
  ASSERT_TRUE(sc.ok()) << sc.error().brief();
  auto backend = sim::SimBackend::create(sc.value(), sim::SimOptions{});
  ASSERT_TRUE(backend.ok()) << backend.error().brief();
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  ASSERT_TRUE(marker.ok()) << marker.error().brief();
  auto marker_pose = marker_world_pose(marker.value(), data_path("robots/yumi/yumi.urdf"));
  ASSERT_TRUE(marker_pose.ok()) << marker_pose.error().brief();
  auto controller = load_controller_config(data_path("config/default.yaml"), sc->controller);
  ASSERT_TRUE(controller.ok()) << controller.error().brief();
  MissingRobot robot(*backend.value(), misses);
  SessionSetup setup;
  setup.camera = backend.value().get();
  setup.robot = &robot;
  setup.marker = marker.value();
  setup.T_world_marker = marker_pose.value();
  setup.controller = controller.value();
  setup.controller.max_wraps = 1;
  setup.urdf = data_path("robots/yumi/yumi.urdf");
  setup.home_yaml = data_path("robots/yumi/home.yaml");
  setup.on_frame = [&](const std::string& name, const RgbdFrame&) { run.frames.push_back(name); };
  setup.log = [&](const std::string& line) { run.log.push_back(line); };
  SessionRecord start;
  start.scenario = sc->name;
  start.seed = sc->seed;
  run.record = run_session(setup, start);
  run.executed = robot.executed;
  run.closes = robot.closes;
}

bool logged(const SessionRun& r, const std::string& text) {
  for (const auto& line : r.log) {
    if (line.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Session, APickThatClosedOnNothingBacksOutLooksAgainAndWraps) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(one_wrap(1, r));
  ASSERT_EQ(r.record.wraps.size(), 1u) << r.record.stop_reason;
  EXPECT_EQ(r.record.stop_reason.find("rope_lost"), std::string::npos) << r.record.stop_reason;
  EXPECT_TRUE(logged(r, "the pick closed on nothing: backed out, looked again, planned again"));
  EXPECT_NE(r.record.wraps[0].note.find("the pick closed on nothing"), std::string::npos) << r.record.wraps[0].note;
  EXPECT_EQ(r.frames, (std::vector<std::string>{"initial", "wrap_01_repick", "wrap_01"}));
  // approach and pick, then the two run backwards to where the approach started (home)
  ASSERT_GE(r.closes.size(), 2u);
  ASSERT_EQ(r.closes[0], 2u);
  const auto& approach = r.executed[0];
  const auto& pick = r.executed[1];
  const auto& pick_back = r.executed[2];
  const auto& approach_back = r.executed[3];
  EXPECT_EQ(pick_back.points.front().q, pick.points.back().q);
  EXPECT_EQ(pick_back.points.back().q, pick.points.front().q);
  EXPECT_EQ(approach_back.points.back().q, approach.points.front().q);
  // the second try starts from there, and its grip held
  EXPECT_EQ(r.executed[4].points.front().q, approach.points.front().q);
  EXPECT_EQ(r.closes[1], 6u);
}

TEST(Session, APickThatMissesTwiceStopsTheSessionAsRopeLost) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(one_wrap(2, r));
  EXPECT_TRUE(r.record.finished);
  EXPECT_TRUE(r.record.wraps.empty());
  EXPECT_EQ(r.record.stop_reason.rfind("rope_lost", 0), 0u) << r.record.stop_reason;
  EXPECT_NE(r.record.stop_reason.find("closed on nothing at the pick twice"), std::string::npos) << r.record.stop_reason;
}

}  // namespace
}  // namespace ropewrap::control
