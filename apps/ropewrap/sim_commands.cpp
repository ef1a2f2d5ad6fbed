#include "sim_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/data_paths.hpp"
#include "core/scenario.hpp"
#include "core/units.hpp"
#include "exit_codes.hpp"
#include "plan.hpp"
#include "planning/wrap_planner.hpp"
#include "report/image_page.hpp"
#include "sim/arm_wrap.hpp"
#include "sim/scripted_wrap.hpp"
#include "sim/sim_world.hpp"
#include "sweep.hpp"

namespace ropewrap::app {
namespace fs = std::filesystem;
namespace {

int fail(const Error& e) { return report_failure(e); }

Status write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) return make_error(ErrorCode::kIoError, "cannot write " + p.string());
  return {};
}

struct FrameArgs {
  std::string scenario;
  std::string out;
  std::uint64_t seed{0};
  bool seed_given{false};
};

int run_sim_frame(const FrameArgs& a) {
  auto sc = load_scenario(a.scenario);
  if (!sc) return fail(sc.error());
  if (a.seed_given) sc.value().seed = a.seed;
  sim::InitialGrasp grasp;
  grasp.grasped = false;
  auto world = sim::SimWorld::create(sc.value(), {}, grasp);
  if (!world) return fail(world.error());
  // let the drape come to rest before the picture
  if (Status s = world.value()->advance(0.5); !s) return fail(s.error());
  auto frame = world.value()->capture(sc.value().seed);
  if (!frame) return fail(frame.error());
  const std::string truth = world.value()->truth_json();
  Status s = write_folder_atomically(a.out, [&](const fs::path& tmp) -> Status {
    if (Status w = write_frame_files(frame.value(), tmp); !w) return w;
    return write_text(tmp / "truth.json", truth);
  });
  if (!s) return fail(s.error());
  std::cout << "sim-frame: " << sc.value().name << " seed " << sc.value().seed << " -> " << a.out
            << "\n";
  return 0;
}

struct WrapArgs {
  std::string scenario;
  std::string out;
  double advance_mm{20};
  double radius_mm{0};
  double lprime_mm{60};
  std::uint64_t seed{0};
  bool seed_given{false};
  sim::SimOptions options;
  double frames_every_s{0};
  bool arm{false};
};

//! The left arm's plan for the scripted wrap on the scenario's true rod: the L′/R search from
//! (R, L′) as asked, the grasp point on the hanging rope, the spiral starting at the drape's
//! departure point.
Result<planning::WrapMotion> plan_scripted_arm_wrap(const planning::WrapPlanner& planner,
                                                    const Scenario& sc,
                                                    planning::SpiralParams spiral,
                                                    double axial_origin_m) {
  spiral.axial_origin_m = axial_origin_m;
  const double d = sc.rope.properties.diameter_m;
  return planner.plan(spiral, [&](const planning::SpiralParams& s) {
    return planning::geometric_grasp_point(planner.T_world_rod(), sc.rod.radius_m, d, s);
  });
}

int run_sim_wrap(const WrapArgs& a) {
  auto sc = load_scenario(a.scenario);
  if (!sc) return fail(sc.error());
  if (a.seed_given) sc.value().seed = a.seed;
  const Scenario& scenario = sc.value();
  planning::SpiralParams spiral;
  spiral.radius_m = a.radius_mm > 0 ? mm_to_m(a.radius_mm) : scenario.rod.radius_m;
  spiral.lprime_m = mm_to_m(a.lprime_mm);
  spiral.advance_m = mm_to_m(a.advance_mm);
  if (a.radius_mm < 0 || spiral.radius_m > 3 * scenario.rod.radius_m || spiral.lprime_m < 0.01 ||
      spiral.lprime_m > 0.15 || std::abs(spiral.advance_m) > 0.1) {
    std::ostringstream m;
    m << "--radius-mm " << a.radius_mm << ", --lprime-mm " << a.lprime_mm << ", --advance-mm "
      << a.advance_mm << ": expected 0 < R <= 3 r_rod (" << 3 * m_to_mm(scenario.rod.radius_m)
      << " mm), 10 <= L' <= 150 mm, |a| <= 100 mm";
    return fail(make_error(ErrorCode::kInvalidArgument, m.str()));
  }
  // floating gripper: it starts holding the rope at the spiral's θ = 0 point; arm: the rope
  // hangs free and the arm picks it
  sim::InitialGrasp grasp{!a.arm, spiral.radius_m, spiral.lprime_m};
  auto world = sim::SimWorld::create(scenario, a.options, grasp);
  if (!world) return fail(world.error());
  sim::SimWorld& w = *world.value();
  auto before = w.capture(scenario.seed);
  if (!before) return fail(before.error());
  const std::string truth_before = w.truth_json();
  // optional film of the run (noise-free colour), for seeing why a wrap went wrong
  const fs::path film = fs::path(a.out + ".frames");
  double next_frame = 0;
  int frame_index = 0;
  std::function<void(double)> observer;
  if (a.frames_every_s > 0) {
    fs::create_directories(film);
    observer = [&](double t) {
      if (t + 1e-9 < next_frame) return;
      next_frame = t + a.frames_every_s;
      auto f = w.capture(0);
      if (f)
        cv::imwrite((film / (std::to_string(10000 + frame_index++).substr(1) + ".png")).string(),
                    f->color);
    };
  }
  Result<sim::WrapOutcome> outcome = make_error(ErrorCode::kInvalidArgument, "no wrap ran");
  std::string mode = "floating gripper";
  if (a.arm) {
    const planning::RodModel rod{
        scenario.rod.center_m, scenario.rod.axis(), scenario.rod.radius_m, scenario.rod.length_m};
    auto planner = session_planner(scenario, rod);
    if (!planner) return fail(planner.error());
    auto motion = plan_scripted_arm_wrap(planner.value(), scenario, spiral, w.axial_departure_m());
    if (!motion) return fail(motion.error());
    spiral = motion->spiral.spiral;
    mode = "YuMi left arm, " + std::to_string(motion->segments.size()) + " segments";
    outcome = sim::run_arm_wrap(w, motion.value(), planner->arm(), {}, observer);
  } else {
    outcome = sim::run_scripted_wrap(w, spiral, {}, observer);
  }
  if (!outcome) {
    // keep the state the run failed in, apart from the output folder, for diagnosis
    const fs::path failed = fs::path(a.out + ".failed");
    const std::string state = w.truth_json();
    auto last = w.capture(0);
    (void)write_folder_atomically(failed, [&](const fs::path& tmp) -> Status {
      if (last) (void)write_frame_files(last.value(), tmp);
      (void)write_text(tmp / "error.txt", outcome.error().brief() + "\n");
      return write_text(tmp / "truth.json", state);
    });
    std::cerr << "ropewrap: the state at the failure is in " << failed.string() << "\n";
    return fail(outcome.error());
  }
  auto after = w.capture(scenario.seed + 1);
  if (!after) return fail(after.error());
  const sim::WrapOutcome& o = outcome.value();
  const sim::WrapMetrics& m = o.metrics;
  auto mm = [](const std::optional<double>& v) {
    std::ostringstream s;
    s.precision(3);
    if (v)
      s << m_to_mm(*v) << " mm";
    else
      s << "n/a";
    return s.str();
  };
  std::ostringstream line;
  line.precision(3);
  line << "sim-wrap: " << scenario.name << " a " << a.advance_mm << " R "
       << m_to_mm(spiral.radius_m) << " L' " << m_to_mm(spiral.lprime_m) << " mm (" << mode
       << "): gap " << mm(m.gap_m) << ", sag " << mm(m.sag_m) << ", pitch " << mm(m.pitch_m)
       << ", winding " << rad_to_deg(m.winding_rad) << " deg, crossed "
       << (m.crossed ? "yes" : "no") << ", fixed shift " << m_to_mm(m.fixed_shift_m) << " mm, sim "
       << o.sim_time_s << " s in " << o.wall_time_s << " s wall (RTF "
       << o.sim_time_s / o.wall_time_s << ")";

  report::ImagePage page;
  page.title = "ropewrap sim-wrap: " + scenario.name;
  page.summary = line.str();
  page.table = {{"rope preset", scenario.rope.preset},
                {"advance a", std::to_string(a.advance_mm) + " mm"},
                {"spiral radius R", std::to_string(m_to_mm(spiral.radius_m)) + " mm"},
                {"safe distance L'", std::to_string(m_to_mm(spiral.lprime_m)) + " mm"},
                {"gripper", mode},
                {"axial gap (truth)", mm(m.gap_m)},
                {"sag below rod (truth)", mm(m.sag_m)},
                {"pitch (truth)", mm(m.pitch_m)},
                {"winding (truth)", std::to_string(rad_to_deg(m.winding_rad)) + " deg"},
                {"crossed", m.crossed ? "yes" : "no"},
                {"real-time factor", std::to_string(o.sim_time_s / o.wall_time_s)}};
  page.images = {{"before/color.png", "before the wrap (simulated D415 colour)"},
                 {"after/color.png", "after the wrap and release"}};
  const std::string truth_after = w.truth_json();
  nlohmann::json truth = nlohmann::json::parse(truth_after);
  truth["command"] = {{"advance_mm", a.advance_mm},
                      {"R_mm", m_to_mm(spiral.radius_m)},
                      {"Lprime_mm", m_to_mm(spiral.lprime_m)},
                      {"gripper", a.arm ? "arm" : "floating"}};
  truth["wrap_at_spiral_end"] = nlohmann::json::parse(o.at_spiral_end.to_json());
  truth["timing"] = {{"sim_time_s", o.sim_time_s},
                     {"wall_time_s", o.wall_time_s},
                     {"real_time_factor", o.sim_time_s / o.wall_time_s},
                     {"max_contacts", o.max_contacts}};
  Status s = write_folder_atomically(a.out, [&](const fs::path& tmp) -> Status {
    for (const char* sub : {"before", "after"}) fs::create_directories(tmp / sub);
    if (Status x = write_frame_files(before.value(), tmp / "before"); !x) return x;
    if (Status x = write_text(tmp / "before" / "truth.json", truth_before); !x) return x;
    if (Status x = write_frame_files(after.value(), tmp / "after"); !x) return x;
    if (Status x = write_text(tmp / "after" / "truth.json", truth_after); !x) return x;
    if (Status x = write_text(tmp / "truth.json", truth.dump(1)); !x) return x;
    if (Status x = write_text(tmp / "summary.txt", line.str() + "\n"); !x) return x;
    return write_text(tmp / "index.html", report::render_image_page(page));
  });
  if (!s) return fail(s.error());
  std::cout << line.str() << "\n";
  return 0;
}

}  // namespace

void add_sim_commands(CLI::App& app, int& exit_code) {
  auto frame = std::make_shared<FrameArgs>();
  CLI::App* f = app.add_subcommand(
      "sim-frame", "Render the initial scene (rope over the rod, unwrapped) as a frame folder");
  f->add_option("--scenario", frame->scenario, "scenario YAML")->required();
  f->add_option("--out", frame->out, "output frame folder")->required();
  f->add_option("--seed", frame->seed, "noise seed (default: the scenario's)")
      ->each([frame](const std::string&) { frame->seed_given = true; });
  f->callback([frame, &exit_code] { exit_code = run_sim_frame(*frame); });

  auto wrap = std::make_shared<WrapArgs>();
  CLI::App* w = app.add_subcommand("sim-wrap",
                                   "One scripted wrap with the floating gripper (or --arm: the "
                                   "planned YuMi left arm); frames before/after + truth");
  w->add_option("--scenario", wrap->scenario, "scenario YAML")->required();
  w->add_option("--out", wrap->out, "output folder")->required();
  w->add_option("--advance-mm", wrap->advance_mm, "advance a per wrap [mm]")->capture_default_str();
  w->add_option("--radius-mm", wrap->radius_mm, "spiral radius R [mm] (default: the rod radius)");
  w->add_option("--lprime-mm", wrap->lprime_mm, "safe distance L' [mm]")->capture_default_str();
  w->add_option("--seed", wrap->seed, "noise seed (default: the scenario's)")
      ->each([wrap](const std::string&) { wrap->seed_given = true; });
  w->add_option("--timestep-s", wrap->options.timestep_s, "physics step [s]")
      ->capture_default_str();
  w->add_option("--segment-m", wrap->options.segment_length_m, "rope segment length [m]")
      ->capture_default_str();
  w->add_flag("--arm",
              wrap->arm,
              "the YuMi left arm executes the planned motion (L'/R search from "
              "--radius-mm/--lprime-mm, pick, spiral, "
              "release, align) instead of the floating gripper");
  w->add_option("--frames-every-s",
                wrap->frames_every_s,
                "also film the run into <out>.frames/ every S seconds");
  w->callback([wrap, &exit_code] { exit_code = run_sim_wrap(*wrap); });

  add_sweep_command(app, exit_code);
}

}  // namespace ropewrap::app
