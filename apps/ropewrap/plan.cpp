#include "plan.hpp"

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "control/controller_config.hpp"
#include "core/atomic_file.hpp"
#include "core/data_paths.hpp"
#include "core/scenario.hpp"
#include "core/units.hpp"
#include "exit_codes.hpp"
#include "planning/wrap_planner.hpp"

namespace ropewrap::app {
namespace fs = std::filesystem;

Result<planning::WrapPlanner> session_planner(const Scenario& scenario,
                                              const planning::RodModel& rod) {
  auto controller =
      control::load_controller_config(data_path("config/default.yaml"), scenario.controller);
  if (!controller) return controller.error();
  return planning::WrapPlanner::create(data_path("robots/yumi/yumi.urdf"),
                                       data_path("robots/yumi/home.yaml"),
                                       rod,
                                       control::planner_options(controller.value(), rod.radius_m));
}

namespace {

struct PlanArgs {
  std::string scenario;
  std::string rod_estimate;
  std::string out;
  double advance_mm{20};
  double radius_mm{0};  // 0: 1.5 r
  double start_y_mm{0};
};

struct RodInput {
  Eigen::Vector3d center, axis;
  double radius_m, length_m;
};

Result<RodInput> rod_from_estimate(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    return make_error(ErrorCode::kFileNotFound, "rod estimate " + path + " cannot be opened");
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (j.contains("rod_estimate")) j = j["rod_estimate"];
    RodInput r;
    const auto c = j.at("center_m").get<std::vector<double>>();
    const auto a = j.at("axis").get<std::vector<double>>();
    r.radius_m = mm_to_m(j.at("radius_mm").get<double>());
    r.length_m = mm_to_m(j.at("length_mm").get<double>());
    if (c.size() != 3 || a.size() != 3)
      throw std::runtime_error("center_m and axis need 3 numbers");
    r.center = Eigen::Vector3d(c[0], c[1], c[2]);
    r.axis = Eigen::Vector3d(a[0], a[1], a[2]);
    if (!r.center.allFinite() || !(r.axis.norm() > 0.5) || !(r.radius_m > 0) || !(r.length_m > 0)) {
      throw std::runtime_error(
          "expected a finite centre, a unit axis, radius_mm > 0 and length_mm > 0");
    }
    return r;
  } catch (const std::exception& e) {
    return make_error(
        ErrorCode::kParseError,
        "rod estimate " + path + ": " + e.what() +
            " (expected perceive's rod_estimate: center_m, axis, radius_mm, length_mm)");
  }
}

//! One trajectory segment as the driver reads it: name, the gripper command after it, and every
//! point's time, positions and velocities.
nlohmann::json segment_json(const std::string& name,
                            planning::GripperCommand after,
                            const planning::JointTrajectory& trajectory) {
  nlohmann::json js;
  js["name"] = name;
  js["gripper_after"] = after == planning::GripperCommand::kClose  ? "close"
                        : after == planning::GripperCommand::kOpen ? "open"
                                                                   : "none";
  for (const auto& p : trajectory.points) {
    js["points"].push_back(
        {{"time_s", p.time_s},
         {"positions", std::vector<double>(p.q.data(), p.q.data() + p.q.size())},
         {"velocities", std::vector<double>(p.qd.data(), p.qd.data() + p.qd.size())}});
  }
  return js;
}

//! Cross-section (rod frame x-z) plot of the planned rope-point path around the rod.
cv::Mat path_plot(const planning::FeasibleSpiral& f,
                  const planning::WrapMotion& motion,
                  const planning::ArmModel& arm,
                  const Pose& T_world_rod,
                  double rod_radius_m) {
  const int size = 640;
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  const double extent = 1.2 * (f.spiral.rope_length_to_grasp_m() + f.spiral.radius_m);
  const double scale = 0.5 * size / extent;
  const auto px = [&](const Eigen::Vector3d& p_world) {
    const Eigen::Vector3d p = T_world_rod.inverse() * p_world;
    return cv::Point(cvRound(0.5 * size + p.x() * scale), cvRound(0.5 * size - p.z() * scale));
  };
  cv::circle(img,
             {size / 2, size / 2},
             cvRound(rod_radius_m * scale),
             cv::Scalar(200, 70, 40),
             cv::FILLED);
  for (std::size_t k = 0; k + 1 < f.path.T_world_tip.size(); ++k) {
    cv::line(img,
             px(f.path.T_world_tip[k].translation()),
             px(f.path.T_world_tip[k + 1].translation()),
             cv::Scalar(30, 30, 200),
             2,
             cv::LINE_AA);
  }
  for (const auto& T : f.path.T_world_tip)
    cv::circle(img, px(T.translation()), 2, cv::Scalar(0, 0, 0), cv::FILLED);
  // the auxiliary segments, thin and grey
  for (const auto& seg : motion.segments) {
    if (seg.name == "spiral") continue;
    for (std::size_t i = 0; i + 1 < seg.trajectory.points.size(); ++i) {
      cv::line(img,
               px(arm.fk(seg.trajectory.points[i].q).translation()),
               px(arm.fk(seg.trajectory.points[i + 1].q).translation()),
               cv::Scalar(140, 140, 140),
               1,
               cv::LINE_AA);
    }
  }
  std::ostringstream title;
  title.precision(3);
  title << "R " << m_to_mm(f.spiral.radius_m) << " mm  L' " << m_to_mm(f.spiral.lprime_m)
        << " mm  a " << m_to_mm(f.spiral.advance_m) << " mm  (rod frame: x front, z up)";
  cv::putText(img,
              title.str(),
              {10, 24},
              cv::FONT_HERSHEY_SIMPLEX,
              0.5,
              cv::Scalar(0, 0, 0),
              1,
              cv::LINE_AA);
  return img;
}

int run_plan(const PlanArgs& a) {
  auto sc = load_scenario(a.scenario);
  if (!sc) return report_failure(sc.error());
  RodInput rod{sc->rod.center_m, sc->rod.axis(), sc->rod.radius_m, sc->rod.length_m};
  if (!a.rod_estimate.empty()) {
    auto r = rod_from_estimate(a.rod_estimate);
    if (!r) return report_failure(r.error());
    rod = r.value();
  }
  auto planner = session_planner(sc.value(), {rod.center, rod.axis, rod.radius_m, rod.length_m});
  if (!planner) return report_failure(planner.error());
  const Pose& T_world_rod = planner->T_world_rod();
  planning::SpiralParams start;
  start.radius_m = a.radius_mm > 0 ? mm_to_m(a.radius_mm) : 1.5 * rod.radius_m;
  start.lprime_m = 0.06;
  start.advance_m = mm_to_m(a.advance_mm);
  start.axial_origin_m = mm_to_m(a.start_y_mm);
  const double rope_d = sc->rope.properties.diameter_m;
  const auto grasp_at = [&](const planning::SpiralParams& s) {
    return planning::geometric_grasp_point(T_world_rod, rod.radius_m, rope_d, s);
  };
  // the right arm holds the fixed section first (behind the rod, where the rope first meets it)
  auto hold = planner->hold_fixed_section(
      rope_d, planning::fixed_section_axial_m(start.axial_origin_m, rope_d, sc->rope.prewraps));
  if (!hold) return report_failure(hold.error());
  auto motion = planner->plan(start, grasp_at);
  if (!motion) return report_failure(motion.error());
  const planning::FeasibleSpiral* f = &motion->spiral;
  nlohmann::json j;
  j["arm"] = "left";
  j["tip_link"] = "gripper_l_rope";
  j["joint_names"] = f->trajectory.joint_names;
  j["spiral"] = {{"R_mm", m_to_mm(f->spiral.radius_m)},
                 {"Lprime_mm", m_to_mm(f->spiral.lprime_m)},
                 {"advance_mm", m_to_mm(f->spiral.advance_m)},
                 {"start_y_mm", a.start_y_mm}};
  j["rejected"] = f->rejected;
  j["duration_s"] = motion->duration_s();
  j["grasp_point_m"] = {grasp_at(f->spiral).x(), grasp_at(f->spiral).y(), grasp_at(f->spiral).z()};
  for (const auto& seg : motion->segments)
    j["segments"].push_back(segment_json(seg.name, seg.after, seg.trajectory));
  nlohmann::json right;
  right["arm"] = "right";
  right["tip_link"] = "gripper_r_tip";
  right["joint_names"] = hold->pick.joint_names;
  right["approach_yaw_deg"] = rad_to_deg(hold->yaw_rad);
  const Eigen::Vector3d tip = hold->T_world_tip.translation();
  right["grasp_point_m"] = {tip.x(), tip.y(), tip.z()};
  right["rejected"] = hold->rejected;
  right["segments"].push_back(
      segment_json("approach", planning::GripperCommand::kNone, hold->approach));
  right["segments"].push_back(segment_json("pick", planning::GripperCommand::kClose, hold->pick));
  const cv::Mat plot = path_plot(*f, motion.value(), planner->arm(), T_world_rod, rod.radius_m);
  Status s = write_folder_atomically(a.out, [&](const fs::path& tmp) -> Status {
    std::ofstream(tmp / "left_arm.json") << j.dump(1) << "\n";
    std::ofstream(tmp / "right_arm.json") << right.dump(1) << "\n";
    if (!cv::imwrite((tmp / "gripper_path.png").string(), plot)) {
      return make_error(ErrorCode::kIoError, "cannot write " + (tmp / "gripper_path.png").string());
    }
    return Status{};
  });
  if (!s) return report_failure(s.error());
  std::cout << "plan: R " << m_to_mm(f->spiral.radius_m) << " mm, L' "
            << m_to_mm(f->spiral.lprime_m) << " mm, " << motion->segments.size() << " segments, "
            << f->path.q.size() << " spiral waypoints, " << motion->duration_s() << " s -> "
            << a.out << "\n";
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan",
                                     "The left arm's motion for one wrap (L'/R search, spiral, "
                                     "pick, release, align) with IK, limits and "
                                     "collisions; JSON + PNG");
  cmd->add_option("--scenario", args->scenario, "scenario YAML (the rod, unless --rod-estimate)")
      ->required();
  cmd->add_option(
      "--rod-estimate", args->rod_estimate, "perceive's JSON (its rod_estimate is used)");
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--advance-mm", args->advance_mm, "advance a per wrap [mm]")
      ->capture_default_str();
  cmd->add_option("--radius-mm", args->radius_mm, "first R of the search [mm] (default 1.5 r_rod)");
  cmd->add_option(
         "--start-y-mm", args->start_y_mm, "rod-frame axial position of the departure point B [mm]")
      ->capture_default_str();
  cmd->callback([args, &exit_code] { exit_code = run_plan(*args); });
}

}  // namespace ropewrap::app
