// The session's response to a pick that closed on nothing, on the simulator with a robot that
// misses on purpose: the arm backs out along the way it came, the camera looks again, and the
// wrap is planned and run again, once. And to a rope gone from the gripper after the spiral:
// the section ran short, so the rope is unwrapped and the wrap planned and run again.

#include "control/session.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "core/data_paths.hpp"
#include "core/joint_values.hpp"
#include "core/scenario.hpp"
#include "sim/sim_backend.hpp"

namespace ropewrap::control {
namespace {

// The spiral up to `t_s`, where the arm comes to rest (what a robot that watched the gripper
// ran before it stopped there; the braking's detail does not matter here).
planning::JointTrajectory spiral_up_to(const planning::JointTrajectory& t, double t_s) {
  planning::JointTrajectory part = t;
  part.points.clear();
  for (const auto& p : t.points) {
    if (p.time_s < t_s) part.points.push_back(p);
  }
  planning::TrajectoryPoint end;
  end.time_s = t_s;
  end.q = planning::position_at(t, t_s);
  end.qd = end.qdd = Eigen::VectorXd::Zero(end.q.size());
  part.points.push_back(end);
  return part;
}

// The simulator's robot, except that its first `misses` grips report nothing held (the rope
// "was not where the frame showed it"), and from its `lost_in_spiral`-th spiral on `lost_count`
// spirals lose the rope (its end was pulled through the gripper): a robot that cannot watch the
// gripper in a motion (`watches` false) finds it gone when it checks after the spiral; one that
// can stops at the middle one of the stops it is given. Records every trajectory.
class FaultyRobot : public robot::Robot {
 public:
  FaultyRobot(
      robot::Robot& inner, int misses, int lost_in_spiral, bool watches = false, int lost_count = 1)
      : inner_(inner),
        misses_(misses),
        lost_in_spiral_(lost_in_spiral),
        lost_count_(lost_count),
        watches_(watches) {}
  Status execute(const planning::JointTrajectory& t) override {
    executed.push_back(t);
    moved_since_close_ = true;
    return inner_.execute(t);
  }
  Result<std::optional<std::size_t>> execute_watching(const planning::JointTrajectory& t,
                                                      robot::Arm arm,
                                                      const std::vector<double>& stops_s,
                                                      double braking_s) override {
    if (!watches_) return Robot::execute_watching(t, arm, stops_s, braking_s);
    watched_stops = stops_s;
    moved_since_close_ = true;
    if (!loses(++spirals_) || stops_s.empty()) {
      executed.push_back(t);
      return inner_.execute_watching(t, arm, stops_s, braking_s);
    }
    const std::size_t k = stops_s.size() / 2;
    const planning::JointTrajectory part = spiral_up_to(t, stops_s[k]);
    executed.push_back(part);
    if (Status st = inner_.execute(part); !st) return st.error();
    return std::optional<std::size_t>(k);
  }
  Status set_gripper(robot::Arm arm, bool closed) override {
    if (closed) closes.push_back(executed.size());
    closed_ = closed;
    moved_since_close_ = false;
    return inner_.set_gripper(arm, closed);
  }
  Result<bool> holding(robot::Arm arm) override {
    if (!watches_ && closed_ && moved_since_close_ && loses(++spirals_)) return false;
    if (!moved_since_close_ && misses_ > 0) {
      --misses_;
      return false;
    }
    return inner_.holding(arm);
  }
  Status reset_rope() override { return inner_.reset_rope(); }
  Status wait(double seconds) override { return inner_.wait(seconds); }
  double clock_s() const override { return inner_.clock_s(); }

  std::vector<planning::JointTrajectory> executed;
  std::vector<std::size_t> closes;    //!< trajectories run before each close
  std::vector<double> watched_stops;  //!< the last watched spiral's

 private:
  bool loses(int spiral) const {
    return spiral >= lost_in_spiral_ && spiral < lost_in_spiral_ + lost_count_;
  }

  robot::Robot& inner_;
  int misses_;
  int lost_in_spiral_;
  int lost_count_;
  bool watches_;
  int spirals_{0};
  bool closed_{false};
  bool moved_since_close_{false};
};

struct SessionRun {
  SessionRecord record;
  std::vector<std::string> frames, log;
  std::vector<planning::JointTrajectory> executed;
  std::vector<std::size_t> closes;
  std::vector<double> watched_stops;
};

//! A paper scenario (rod1_rope1 unless named; changed by `edit_scene` when given) for up to
//! `max_wraps` wraps on a FaultyRobot(misses, lost_in_spiral, watches, lost_count), set up as
//! `ropewrap sim` does it and then changed by `configure` when given, into `run` (a fatal
//! failure, not a crash, when the data files do not load: call it in ASSERT_NO_FATAL_FAILURE).
void faulty_session(int misses,
                    int lost_in_spiral,
                    int max_wraps,
                    SessionRun& run,
                    bool watches = false,
                    int lost_count = 1,
                    const std::function<void(SessionSetup&)>& configure = nullptr,
                    const std::string& scenario = "rod1_rope1",
                    const std::function<void(Scenario&)>& edit_scene = nullptr) {
  auto sc = load_scenario(data_path("scenarios/paper/" + scenario + ".yaml"));
  ASSERT_TRUE(sc.ok()) << sc.error().brief();
  if (edit_scene) edit_scene(sc.value());
  auto backend = sim::SimBackend::create(sc.value(), sim::SimOptions{});
  ASSERT_TRUE(backend.ok()) << backend.error().brief();
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  ASSERT_TRUE(marker.ok()) << marker.error().brief();
  auto marker_pose = marker_world_pose(marker.value(), data_path("robots/yumi/yumi.urdf"));
  ASSERT_TRUE(marker_pose.ok()) << marker_pose.error().brief();
  auto controller = load_controller_config(data_path("config/default.yaml"), sc->controller);
  ASSERT_TRUE(controller.ok()) << controller.error().brief();
  FaultyRobot robot(*backend.value(), misses, lost_in_spiral, watches, lost_count);
  SessionSetup setup;
  setup.camera = backend.value().get();
  setup.robot = &robot;
  setup.marker = marker.value();
  setup.T_world_marker = marker_pose.value();
  setup.controller = controller.value();
  setup.controller.max_wraps = max_wraps;
  setup.urdf = data_path("robots/yumi/yumi.urdf");
  setup.home_yaml = data_path("robots/yumi/home.yaml");
  setup.clamp_below_rod_m = sim::SimOptions{}.fixed_below_rod_m;  // the paper scenes' clamp
  setup.prewraps = sc->rope.prewraps;
  setup.truth = [&] { return std::optional<TruthSample>(backend.value()->truth()); };
  if (configure) configure(setup);
  setup.on_frame = [&](const std::string& name, const RgbdFrame&) { run.frames.push_back(name); };
  setup.log = [&](const std::string& line) { run.log.push_back(line); };
  SessionRecord start;
  start.scenario = sc->name;
  start.seed = sc->seed;
  run.record = run_session(setup, start);
  run.executed = robot.executed;
  run.closes = robot.closes;
  run.watched_stops = robot.watched_stops;
}

//! One wrap whose first `misses` picks close on nothing.
void one_wrap(int misses, SessionRun& run) { faulty_session(misses, 0, 1, run); }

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
  EXPECT_NE(r.record.wraps[0].note.find("the pick closed on nothing"), std::string::npos)
      << r.record.wraps[0].note;
  // the look after the miss waits, looking every 0.3 s, until the section stood still (here it
  // hangs as it did: the miss was the robot's fault)
  ASSERT_GE(r.frames.size(), 4u);
  EXPECT_EQ(r.frames.front(), "initial");
  EXPECT_EQ(r.frames.back(), "wrap_01");
  const std::size_t looks = r.frames.size() - 2;
  EXPECT_EQ(std::count(r.frames.begin(), r.frames.end(), "wrap_01_repick"),
            static_cast<std::ptrdiff_t>(looks));
  EXPECT_TRUE(logged(r, "the section was still after"));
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
  // the robot's time for the wrap: every motion it ran, the 0.3 s of each gripper command
  // (the miss's close and open, the pick's close, the release's open) and the 0.3 s between
  // looks; the simulator rounds each motion to its 1 ms steps
  double motions_s = 0;
  for (const auto& t : r.executed) motions_s += t.duration_s();
  ASSERT_TRUE(r.record.wraps[0].execution_s.has_value());
  EXPECT_NEAR(*r.record.wraps[0].execution_s,
              motions_s + 4 * 0.3 + 0.3 * static_cast<double>(looks - 1),
              0.5e-3 * static_cast<double>(r.executed.size()));
}

TEST(Session, APickThatMissesTwiceStopsTheSessionAsRopeLost) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(one_wrap(2, r));
  EXPECT_TRUE(r.record.finished);
  EXPECT_TRUE(r.record.wraps.empty());
  EXPECT_EQ(r.record.stop_reason.rfind("rope_lost", 0), 0u) << r.record.stop_reason;
  EXPECT_NE(r.record.stop_reason.find("closed on nothing at the pick twice"), std::string::npos)
      << r.record.stop_reason;
}

//! A first advance that leaves a gap (35 mm), so that the session goes on to a second wrap
//! whatever the first one's turn does at the paper's 20 mm (rod1_rope1 converges in 1 or 2).
void first_wrap_open(SessionSetup& s) { s.controller.a0_m = 0.035; }

TEST(Session, ARopeGoneAfterTheSpiralIsUnwrappedAndTheWrapRunAgain) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(
      faulty_session(0, 2, 2, r, false, 1, first_wrap_open));  // the second wrap's spiral
  ASSERT_EQ(r.record.wraps.size(), 2u) << r.record.stop_reason;
  EXPECT_EQ(r.record.stop_reason.find("rope_lost"), std::string::npos) << r.record.stop_reason;
  EXPECT_TRUE(logged(
      r,
      "wrap 2: the rope left the left gripper during the spiral (wrap 2) -> unwrapping the rope"));
  EXPECT_TRUE(r.record.wraps[1].unwrapped_before);
  EXPECT_NE(r.record.wraps[1].note.find(
                "the rope left the gripper during the spiral: unwrapped, planned again"),
            std::string::npos)
      << r.record.wraps[1].note;
  EXPECT_EQ(r.record.unwraps, 1);
  // the lost wrap's arm: connect, spiral, release, withdraw, then straight home, with no
  // alignment push of a section about to be unwrapped (closes[1]: what ran before its pick closed)
  ASSERT_EQ(r.closes.size(), 3u);  // the first wrap's pick, the lost one's, the rerun's
  const std::size_t withdraw = r.closes[1] + 3;
  ASSERT_GT(r.executed.size(), withdraw + 1);
  auto home = load_joint_values(data_path("robots/yumi/home.yaml"));
  ASSERT_TRUE(home.ok()) << home.error().brief();
  const auto at_home = [&](const planning::JointTrajectory& t) {
    auto q = select_joints(home.value(), t.joint_names);
    return q.ok() && (t.points.back().q - q.value()).norm() < 1e-9;
  };
  EXPECT_FALSE(at_home(r.executed[withdraw]));
  EXPECT_TRUE(at_home(r.executed[withdraw + 1]));
}

// A rope short enough (0.53 m) that after the first wrap its end hangs in view 20 mm past the
// second wrap's grasp point (a camera aimed lower, look-at z 0.30 m, sees it): the session
// unwraps before that pick; before the rule, the spiral pulled the end through the gripper.
TEST(Session, ASectionEndingTooNearPastTheGraspPointIsUnwrappedBeforeThePick) {
  SessionRun r;
  const auto short_rope = [](Scenario& sc) {
    sc.rope.properties.length_m = 0.53;
    sc.camera.look_at_m.z() = 0.30;
  };
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 0, 2, r, true, 1, nullptr, "rod1_rope1", short_rope));
  ASSERT_EQ(r.record.wraps.size(), 2u) << r.record.stop_reason;
  EXPECT_TRUE(logged(r, "wrap 2: not_visible: the active section ends"));
  EXPECT_TRUE(logged(r, "mm past it for the gripper) -> unwrapping the rope"));
  EXPECT_TRUE(r.record.wraps[1].unwrapped_before);
  EXPECT_FALSE(logged(r, "left the gripper"));
  EXPECT_EQ(r.record.unwraps, 1);
}

// A robot that watches the gripper in the spiral stops at one of the spiral's stops when the
// rope goes, and the arm goes home from there: no rest of the spiral, slide or withdrawal.
TEST(Session, ARopeGoneInAWatchedSpiralStopsTheArmInItAndGoesHomeFromThere) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 2, 2, r, true, 1, first_wrap_open));
  ASSERT_EQ(r.record.wraps.size(), 2u) << r.record.stop_reason;
  EXPECT_EQ(r.record.stop_reason.find("rope_lost"), std::string::npos) << r.record.stop_reason;
  EXPECT_TRUE(logged(r, "wrap 2: the rope left the gripper in the spiral: the arm stopped at"));
  EXPECT_TRUE(logged(
      r,
      "wrap 2: the rope left the left gripper during the spiral (wrap 2) -> unwrapping the rope"));
  EXPECT_TRUE(r.record.wraps[1].unwrapped_before);
  EXPECT_EQ(r.record.unwraps, 1);
  ASSERT_FALSE(r.watched_stops.empty());
  // the lost wrap: connect, the spiral up to the middle stop, then the way home planned there
  // (one or more motions, each starting where the last ended)
  ASSERT_EQ(r.closes.size(), 3u);
  const std::size_t part = r.closes[1] + 1;
  const double stop = r.watched_stops[r.watched_stops.size() / 2];
  ASSERT_GT(r.executed.size(), part + 2);
  EXPECT_NEAR(r.executed[part].duration_s(), stop, 1e-12);
  auto q_home = load_joint_values(data_path("robots/yumi/home.yaml"));
  ASSERT_TRUE(q_home.ok()) << q_home.error().brief();
  auto q = select_joints(q_home.value(), r.executed[part].joint_names);
  ASSERT_TRUE(q.ok()) << q.error().brief();
  std::size_t i = part + 1;
  for (; i < r.executed.size(); ++i) {
    EXPECT_LT((r.executed[i].points.front().q - r.executed[i - 1].points.back().q).norm(), 1e-9)
        << i;
    if ((r.executed[i].points.back().q - q.value()).norm() < 1e-9) break;
  }
  ASSERT_LT(i + 1, r.executed.size()) << "the arm did not get home after the stop";
  EXPECT_LE(i, part + 5)
      << "more than the way back along the spiral, the connection, the pick and the approach";
  // and the wrap run again from home: its approach next
  EXPECT_LT((r.executed[i + 1].points.front().q - q.value()).norm(), 1e-9);
}

// On the initial drape no unwrap gives the section more rope: the drape is laid again and the
// spiral made shorter, R one step (5 mm) smaller than the one that lost the rope.
TEST(Session, ARopeGoneInTheFirstSpiralIsRunAgainFromTheDrapeWithASmallerR) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 1, 1, r));
  ASSERT_EQ(r.record.wraps.size(), 1u) << r.record.stop_reason;
  EXPECT_EQ(r.record.stop_reason.find("rope_lost"), std::string::npos) << r.record.stop_reason;
  EXPECT_TRUE(logged(r, "wrap 1: on the initial drape: R 26.5 -> 21.5 mm, a shorter spiral"));
  EXPECT_FALSE(logged(r, "below plans)"));
  EXPECT_TRUE(r.record.wraps[0].unwrapped_before);
  EXPECT_EQ(r.record.unwraps, 1);
  EXPECT_NEAR(r.record.wraps[0].radius_m, 0.0215, 1e-4);  // 1.5 r (estimated) - 5 - 5 mm
  EXPECT_NE(r.record.wraps[0].note.find("on the initial drape: reset, R one step smaller"),
            std::string::npos)
      << r.record.wraps[0].note;
}

// Where nothing plans at the smaller R the search climbs, to one climb step below the R that
// lost the rope at most. With 6 mm of padding the gripper's housing meets the 21 mm rod near
// θ = 355° below R = 23 mm.
TEST(Session, ARetryOnTheDrapeClimbsWhereNothingPlansAtTheSmallerR) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(faulty_session(
      0, 1, 1, r, false, 1, [](SessionSetup& s) { s.controller.collision_padding_m = 0.006; }));
  ASSERT_EQ(r.record.wraps.size(), 1u) << r.record.stop_reason;
  EXPECT_TRUE(logged(
      r,
      "wrap 1: on the initial drape: R 26.5 -> 23.5 mm, a shorter spiral (nothing at 21.5 mm or "
      "below plans)"));
  EXPECT_NEAR(r.record.wraps[0].radius_m, 0.0235, 1e-4);  // 1.5 r (estimated) - 5 - 5 + 2 mm
}

// R₀ = 1.185 r (24.9 mm on the 21 mm rod) lays the first spiral; one step smaller is R's bound
// r, where the gripper's base meets the rod with 6 mm of padding, and the climb from there
// (23.0 mm) is above the retry's ceiling, one climb step below 24.9 mm: no spiral, and the
// session says why.
TEST(Session, ARetryOnTheDrapeWithNoSpiralBelowTheLostRStopsTheSessionNamingBothBounds) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 1, 1, r, false, 1, [](SessionSetup& s) {
    s.controller.R0_rod_radii = 1.185;
    s.controller.collision_padding_m = 0.006;
  }));
  EXPECT_TRUE(r.record.finished);
  EXPECT_TRUE(r.record.wraps.empty());
  EXPECT_EQ(r.record.stop_reason.rfind("unreachable", 0), 0u) << r.record.stop_reason;
  EXPECT_NE(r.record.stop_reason.find(
                "during the spiral (wrap 1); on the initial drape no spiral with R from 21 mm "
                "down, or up to 22.9 mm, plans: "),
            std::string::npos)
      << r.record.stop_reason;
  EXPECT_TRUE(logged(r, "unwrapping the rope to its initial drape"));
}

TEST(Session, ARopeGoneInTheFirstSpiralAgainWithTheSmallerRStopsTheSessionAsRopeLost) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 1, 1, r, false, 2));
  EXPECT_TRUE(r.record.wraps.empty());
  EXPECT_EQ(r.record.stop_reason.rfind("rope_lost", 0), 0u) << r.record.stop_reason;
  EXPECT_NE(
      r.record.stop_reason.find("during the spiral (wrap 1), again after unwrapping the rope"),
      std::string::npos)
      << r.record.stop_reason;
}

// A later wrap's loss unwraps, and the wrap's rerun starts on the drape: when it loses the rope
// again there, the drape's rule takes over, R one step smaller (variant_21_0, light yarn at
// R₀: its second wrap lost the rope twice at the same R, and the session stopped).
TEST(Session, ALaterWrapLosingTheRopeAgainOnTheDrapeRunsOnceMoreWithASmallerR) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 2, 2, r, false, 2, first_wrap_open));
  ASSERT_EQ(r.record.wraps.size(), 2u) << r.record.stop_reason;
  EXPECT_EQ(r.record.stop_reason.find("rope_lost"), std::string::npos) << r.record.stop_reason;
  EXPECT_EQ(r.record.unwraps, 2);
  EXPECT_TRUE(logged(r, "wrap 2: on the initial drape: R 26.5 -> 21.5 mm, a shorter spiral"));
  EXPECT_NEAR(r.record.wraps[1].radius_m, r.record.wraps[0].radius_m - 0.005, 1e-4);
  EXPECT_NE(r.record.wraps[1].note.find(
                "the rope left the gripper during the spiral: unwrapped, planned again; the rope "
                "left the gripper during the spiral on the initial drape: reset, R one step "
                "smaller, planned again"),
            std::string::npos)
      << r.record.wraps[1].note;
}

TEST(Session, ALaterWrapLosingTheRopeThriceStopsTheSessionAsRopeLost) {
  SessionRun r;
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 2, 2, r, false, 3, first_wrap_open));
  EXPECT_EQ(r.record.wraps.size(), 1u);
  EXPECT_EQ(r.record.stop_reason.rfind("rope_lost", 0), 0u) << r.record.stop_reason;
  EXPECT_NE(
      r.record.stop_reason.find("during the spiral (wrap 2), again after unwrapping the rope"),
      std::string::npos)
      << r.record.stop_reason;
  EXPECT_EQ(r.record.unwraps, 2);
  EXPECT_TRUE(logged(r, "wrap 2: on the initial drape: R 26.5 -> 21.5 mm"));
}

// The clamp's fixed section shows under the rod between the right gripper's finger tips, behind
// the rod (rod1_rope3: a paracord on the 21 mm rod, one pre-wrap): read as the last turn's lowest
// point it gave h = 9.2 mm on every wrap (truth 1.9-4.5 mm), and R fell to the rod's radius.
TEST(Session, AFixedSectionClampedUnderTheRodIsLeftOutOfTheWrapsHeight) {
  SessionRun clamped, unknown;
  ASSERT_NO_FATAL_FAILURE(faulty_session(0, 0, 1, clamped, false, 1, nullptr, "rod1_rope3"));
  ASSERT_NO_FATAL_FAILURE(faulty_session(
      0,
      0,
      1,
      unknown,
      false,
      1,
      [](SessionSetup& s) { s.clamp_below_rod_m.reset(); },
      "rod1_rope3"));
  ASSERT_EQ(clamped.record.wraps.size(), 1u) << clamped.record.stop_reason;
  ASSERT_EQ(unknown.record.wraps.size(), 1u) << unknown.record.stop_reason;
  ASSERT_TRUE(clamped.record.wraps[0].truth && clamped.record.wraps[0].truth->sag_m);
  const double d = 0.0032, sag = *clamped.record.wraps[0].truth->sag_m;
  EXPECT_NEAR(clamped.record.wraps[0].height_m, sag, 0.5 * d);
  EXPECT_GT(unknown.record.wraps[0].height_m, sag + d);  // the section's end, not the turn
}

}  // namespace
}  // namespace ropewrap::control
