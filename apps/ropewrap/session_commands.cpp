#include "session_commands.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <thread>

#include "control/controller_config.hpp"
#include "control/session.hpp"
#include "core/atomic_file.hpp"
#include "core/count_text.hpp"
#include "core/data_paths.hpp"
#include "core/fiducial_marker.hpp"
#include "core/scenario.hpp"
#include "core/scenario_variants.hpp"
#include "exit_codes.hpp"
#include "report/experiment_summary.hpp"
#include "report/session_report.hpp"
#include "sim/sim_backend.hpp"

namespace ropewrap::app {
namespace fs = std::filesystem;
namespace {

struct SimArgs {
  std::string scenario;
  std::string out;
  std::string resume;
  std::uint64_t seed{0};
  bool seed_given{false};
  int max_wraps{0};
  int kill_after_wraps{0};
  double film_every_s{0};
  bool quiet{false};
};

// the simulator's state after `wraps` completed wraps, beside that wrap's frame
fs::path state_file(const fs::path& dir, int wraps) {
  return dir / control::wrap_frame_name(wraps) / "sim_state.bin";
}

Result<std::string> read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return make_error(ErrorCode::kFileNotFound, p.string() + " cannot be opened");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

report::ScenarioTruth scenario_truth(const Scenario& sc) {
  return {sc.rod.radius_m,
          sc.rod.length_m,
          sc.rod.center_m,
          sc.rod.axis(),
          sc.rope.properties.diameter_m};
}

// The output folder's files after a checkpoint: result.json and report.html from the record.
Status write_outputs(const fs::path& dir, const control::SessionRecord& r, const Scenario& sc) {
  if (Status s = write_file_atomically(dir / "result.json",
                                       report::result_json(r, scenario_truth(sc)) + "\n");
      !s) {
    return s;
  }
  return write_file_atomically(dir / "report.html",
                               report::session_report_html(r, scenario_truth(sc)));
}

int run_sim(const SimArgs& a) {
  const bool resume = !a.resume.empty();
  const fs::path dir = resume ? fs::path(a.resume) : fs::path(a.out);
  if (dir.empty())
    return report_failure(
        make_error(ErrorCode::kInvalidArgument, "give --out DIR (or --resume DIR)"));
  // the scenario travels with the session folder, so --resume needs nothing else
  const fs::path scenario_path = resume ? dir / "scenario.yaml" : fs::path(a.scenario);
  auto sc = load_scenario(scenario_path);
  if (!sc) return report_failure(sc.error());
  if (!resume && a.seed_given) sc->seed = a.seed;
  if (resume) {
    auto seed_text = read_text(dir / "seed.txt");
    if (!seed_text) return report_failure(seed_text.error());
    try {
      sc->seed = std::stoull(seed_text.value());
    } catch (const std::exception&) {
      return report_failure(make_error(ErrorCode::kParseError,
                                       (dir / "seed.txt").string() + ": '" + seed_text.value() +
                                           "' is not a seed (expected a non-negative integer)"));
    }
  }
  auto controller =
      control::load_controller_config(data_path("config/default.yaml"), sc->controller);
  if (!controller) return report_failure(controller.error());
  if (a.max_wraps > 0) controller->max_wraps = a.max_wraps;

  control::SessionRecord record;
  std::optional<RgbdFrame> initial, current;
  fs::path state_path;
  if (resume) {
    auto text = read_text(dir / "session.json");
    if (!text) return report_failure(text.error());
    auto rec = control::session_from_json(text.value());
    if (!rec) return report_failure(rec.error());
    record = rec.value();
    if (record.finished) {
      std::cout << "sim: " << dir.string() << " already finished (" << record.stop_reason << ")\n";
      return record.converged ? 0 : 1;
    }
    auto f0 = load_frame(dir / "initial");
    if (!f0) return report_failure(f0.error());
    initial = std::move(f0).value();
    auto fn = load_frame(dir / control::wrap_frame_name(static_cast<int>(record.wraps.size())));
    if (!fn) return report_failure(fn.error());
    current = std::move(fn).value();
    state_path = state_file(dir, static_cast<int>(record.wraps.size()));
  } else {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return report_failure(make_error(ErrorCode::kIoError, "cannot create " + dir.string()));
    auto text = read_text(scenario_path);
    if (!text) return report_failure(text.error());
    if (Status s = write_file_atomically(dir / "scenario.yaml", text.value()); !s)
      return report_failure(s.error());
    if (Status s = write_file_atomically(dir / "seed.txt", std::to_string(sc->seed) + "\n"); !s) {
      return report_failure(s.error());
    }
    record.scenario = sc->name;
    record.seed = sc->seed;
  }

  sim::SimOptions options;
  // the drape leaves the fixed section's end where the session's right arm will take it
  if (sc->rope.hold == FixedHold::kRightArm) {
    options.fixed_below_rod_m = controller->hold_below_rod_m;
    options.fixed_along_rod_m = controller->hold_along_rod_m;
  }
  auto backend = sim::SimBackend::create(sc.value(), options);
  if (!backend) return report_failure(backend.error());
  sim::SimBackend& sim = *backend.value();
  if (resume) {
    if (Status s = sim.restore_state(state_path); !s) return report_failure(s.error());
  }
  auto marker = load_fiducial_marker(data_path("robots/yumi/marker.yaml"));
  if (!marker) return report_failure(marker.error());
  auto marker_pose = marker_world_pose(marker.value(), data_path("robots/yumi/yumi.urdf"));
  if (!marker_pose) return report_failure(marker_pose.error());

  std::error_code film_ec;
  if (a.film_every_s > 0) {
    // noise-free frames of the motion itself, for seeing why a wrap went wrong
    fs::create_directories(dir / "film", film_ec);
    sim.set_observer([&sim, &a, dir, next = 0.0, k = 0](double t) mutable {
      if (t + 1e-9 < next) return;
      next = t + a.film_every_s;
      auto f = sim.world().capture(0);
      if (f)
        cv::imwrite((dir / "film" / (std::to_string(100000 + k++).substr(1) + ".png")).string(),
                    f->color);
    });
  }
  std::ofstream log(dir / "session.log", std::ios::app);
  const auto t_start = std::chrono::steady_clock::now();
  const int wraps_at_start = static_cast<int>(record.wraps.size());
  control::SessionSetup setup;
  setup.camera = &sim;
  setup.robot = &sim;
  setup.marker = marker.value();
  setup.T_world_marker = marker_pose.value();
  setup.controller = controller.value();
  setup.urdf = data_path("robots/yumi/yumi.urdf");
  setup.home_yaml = data_path("robots/yumi/home.yaml");
  setup.hold_fixed_section = sc->rope.hold == FixedHold::kRightArm;
  // a clamp (the right gripper's or a fixture's) holds the section's end at the paper's l_gp
  if (sc->rope.hold != FixedHold::kRightArm) setup.clamp_below_rod_m = options.fixed_below_rod_m;
  setup.prewraps = sc->rope.prewraps;
  setup.truth = [&] { return std::optional<control::TruthSample>(sim.truth()); };
  setup.on_frame = [&](const std::string& name, const RgbdFrame& f) {
    std::error_code dir_ec;
    fs::create_directories(dir / name, dir_ec);
    if (Status s = write_frame_files(f, dir / name); !s)
      std::cerr << "ropewrap: " << s.error().brief() << "\n";
    std::ofstream(dir / name / "truth.json") << sim.world().truth_json() << "\n";
  };
  setup.debug_dir = [&](int n) { return dir / control::wrap_frame_name(n) / "debug"; };
  setup.checkpoint = [&](const control::SessionRecord& r) -> Status {
    if (Status s = sim.save_state(state_file(dir, static_cast<int>(r.wraps.size()))); !s) return s;
    if (Status s = write_file_atomically(dir / "session.json", control::session_to_json(r) + "\n");
        !s)
      return s;
    Status out = write_outputs(dir, r, sc.value());
    if (a.kill_after_wraps > 0 && static_cast<int>(r.wraps.size()) == a.kill_after_wraps) {
      std::cerr << "\nropewrap: --kill-after-wraps " << a.kill_after_wraps
                << ": exiting as a crash would\n";
      std::_Exit(137);
    }
    return out;
  };
  setup.progress = [&](int wrap, const std::string& phase) {
    if (a.quiet) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    const int done = std::max(0, wrap - 1 - wraps_at_start);
    std::ostringstream eta;
    if (done > 0) {
      eta << ", ETA <= "
          << static_cast<int>(elapsed / done * (setup.controller.max_wraps - wrap + 1)) << " s";
    }
    std::cerr << "\r\033[K" << sc->name << ": wrap " << wrap << "/" << setup.controller.max_wraps
              << " " << phase << " (" << static_cast<int>(elapsed) << " s" << eta.str() << ")"
              << std::flush;
  };
  setup.log = [&](const std::string& line) {
    log << line << "\n" << std::flush;
    if (!a.quiet) std::cerr << "\r\033[K" << line << "\n";
  };
  if (resume) setup.log("resuming after wrap " + std::to_string(record.wraps.size()));

  const control::SessionRecord final = control::run_session(setup, record, initial, current);
  if (!a.quiet) std::cerr << "\r\033[K";
  // the final record (a stop without a completed wrap included) is written too
  if (Status s =
          write_file_atomically(dir / "session.json", control::session_to_json(final) + "\n");
      !s) {
    return report_failure(s.error());
  }
  if (Status s = write_outputs(dir, final, sc.value()); !s) return report_failure(s.error());
  std::cout << "sim: " << sc->name << ": " << final.stop_reason << " after "
            << count_text(final.wraps.size(), "wrap") << "; report "
            << (dir / "report.html").string() << "\n";
  return final.converged ? 0 : 1;
}

// ---- experiment ----

struct ExperimentArgs {
  std::string out;
  int jobs{2};
  int max_wraps{0};
  int variants{0};
  std::uint64_t variant_seed{1};
};

// One session of the experiment: its folder's name, the scenario file it runs and the parsed
// scene the acceptance measures read.
struct ExperimentScene {
  std::string name;
  fs::path file;
  Scenario scene;
};

// The paper's six scenes, then `variants` generated ones (their files written to
// OUT/variants/, each named by its scene's `name:`).
Result<std::vector<ExperimentScene>> experiment_scenes(const ExperimentArgs& a) {
  std::vector<ExperimentScene> scenes;
  for (const char* n :
       {"rod1_rope1", "rod1_rope2", "rod1_rope3", "rod2_rope1", "rod2_rope2", "rod2_rope3"}) {
    const fs::path file = data_path(std::string("scenarios/paper/") + n + ".yaml");
    auto sc = load_scenario(file);
    if (!sc) return sc.error();
    scenes.push_back({n, file, std::move(sc).value()});
  }
  std::error_code ec;
  const fs::path variants_dir = fs::path(a.out) / "variants";
  const fs::path first_dir = a.variants > 0 ? variants_dir : fs::path(a.out);
  fs::create_directories(first_dir, ec);
  if (ec)
    return make_error(ErrorCode::kIoError,
                      "cannot create " + first_dir.string() + ": " + ec.message());
  for (int i = 0; i < a.variants; ++i) {
    const std::string yaml = variant_scenario_yaml(a.variant_seed, i);
    auto sc = parse_scenario(yaml, "variant " + std::to_string(i));
    if (!sc) return sc.error();
    const fs::path file = variants_dir / (sc->name + ".yaml");
    if (Status st = write_file_atomically(file, yaml); !st) return st.error();
    scenes.push_back({sc->name, file, std::move(sc).value()});  // braced: left to right
  }
  return scenes;
}

int run_experiment(const ExperimentArgs& a, const std::string& self) {
  auto loaded = experiment_scenes(a);
  if (!loaded) return report_failure(loaded.error());
  const std::vector<ExperimentScene>& scenes = loaded.value();
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto worker = [&] {
    for (std::size_t i = next++; i < scenes.size(); i = next++) {
      const ExperimentScene& sc = scenes[i];
      const fs::path out = fs::path(a.out) / sc.name;
      std::ostringstream cmd;
      cmd << "'" << self << "' sim --quiet --scenario '" << sc.file.string() << "' --out '"
          << out.string() << "'";
      if (a.max_wraps > 0) cmd << " --max-wraps " << a.max_wraps;
      cmd << " > '" << (fs::path(a.out) / (sc.name + ".out")).string() << "' 2>&1";
      const int rc = std::system(cmd.str().c_str());
      std::lock_guard<std::mutex> lock(print);
      std::cerr << "experiment: " << sc.name << " finished (exit " << rc / 256 << ")\n";
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, a.jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  // Table III (advance per trial, complete or not) and Table II (selected R and L')
  nlohmann::json tables = nlohmann::json::array();
  std::ostringstream md;
  md.precision(3);
  md << "# ropewrap experiment: the paper's six scenarios"
     << (a.variants > 0
             ? " and " + std::to_string(a.variants) + " generated variants (OUT/variants/)"
             : std::string())
     << "\n\n## Table III equivalent: advance a per wrap [mm]\n\n"
     << "| scenario | converged | wraps | a per wrap [mm] | final true gap, turn average [mm] | at "
        "the front [mm] | "
        "final true sag [mm] |\n|---|---|---|---|---|---|---|\n";
  std::ostringstream t2;
  t2.precision(3);
  t2 << "\n## Table II equivalent: selected R and L' per wrap [mm]\n\n| scenario | R per wrap | L' "
        "per wrap |\n|---|---|---|\n";
  bool all = true;
  std::vector<report::ExperimentSession> sessions;
  for (const ExperimentScene& sc : scenes) {
    const std::string& n = sc.name;
    // the acceptance measures read the session's own record (its times per wrap included); a
    // session without one counts as one that did not converge
    report::ExperimentSession session{n, {}, 0};
    session.rod_radius_m = sc.scene.rod.radius_m;
    session.rod_length_m = sc.scene.rod.length_m;
    session.rope_bending_stiffness_Nm2 = sc.scene.rope.properties.bending_stiffness_Nm2;
    auto text = read_text(fs::path(a.out) / n / "result.json");
    if (!text) {
      md << "| " << n << " | no result | | | | | |\n";
      all = false;
      sessions.push_back(std::move(session));
      continue;
    }
    const auto j = nlohmann::json::parse(text.value());
    session.true_rope_diameter_m = 1e-3 * j["truth"]["rope_diameter_mm"].get<double>();
    auto session_text = read_text(fs::path(a.out) / n / "session.json");
    auto record = session_text ? control::session_from_json(session_text.value())
                               : Result<control::SessionRecord>(session_text.error());
    if (record) {
      session.record = std::move(record).value();
    } else {
      std::cerr << "experiment: " << n
                << " counts as not converged in the acceptance measures: " << record.error().brief()
                << "\n";
    }
    sessions.push_back(std::move(session));
    std::ostringstream adv, R, L;
    adv.precision(3), R.precision(3), L.precision(3);
    nlohmann::json row{{"scenario", n},
                       {"converged", j["converged"]},
                       {"wraps_to_converge", j["wraps_to_converge"]},
                       {"stop_reason", j["stop_reason"]}};
    for (const auto& w : j["wraps"]) {
      adv << w["advance_mm"].get<double>() << " ";
      R << w["R_mm"].get<double>() << " ";
      L << w["Lprime_mm"].get<double>() << " ";
      row["advance_mm"].push_back(w["advance_mm"]);
      row["R_mm"].push_back(w["R_mm"]);
      row["Lprime_mm"].push_back(w["Lprime_mm"]);
    }
    const auto& last = j["wraps"].empty() ? nlohmann::json() : j["wraps"].back();
    const auto num = [](const nlohmann::json& v) {
      std::ostringstream s;
      s.precision(3);
      if (v.is_number()) s << v.get<double>();
      return s.str();
    };
    md << "| " << n << " | " << (j["converged"].get<bool>() ? "yes" : "no") << " | "
       << j["wraps"].size() << " | " << adv.str() << "| "
       << (last.is_null() ? "" : num(last["truth"]["gap_mm"])) << " | "
       << (last.is_null() ? "" : num(last["truth"]["gap_at_front_mm"])) << " | "
       << (last.is_null() ? "" : num(last["truth"]["sag_mm"])) << " |\n";
    t2 << "| " << n << " | " << R.str() << "| " << L.str() << "|\n";
    all = all && j["converged"].get<bool>();
    tables.push_back(row);
  }
  md << t2.str() << report::experiment_summary_markdown(report::summarise_experiment(sessions));
  if (Status s = write_file_atomically(fs::path(a.out) / "tables.md", md.str()); !s)
    return report_failure(s.error());
  if (Status s = write_file_atomically(fs::path(a.out) / "tables.json", tables.dump(1) + "\n");
      !s) {
    return report_failure(s.error());
  }
  std::cout << md.str() << "\nexperiment: tables in " << (fs::path(a.out) / "tables.md").string()
            << "\n";
  return all ? 0 : 1;
}

}  // namespace

void add_session_commands(CLI::App& app, int& exit_code, const std::string& self_path) {
  auto s = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand("sim",
                                     "One autonomous wrapping session in the simulator until both "
                                     "stop rules hold; result.json + report.html");
  cmd->add_option("--scenario", s->scenario, "scenario YAML");
  cmd->add_option("--out", s->out, "output folder");
  cmd->add_option("--resume",
                  s->resume,
                  "continue the killed session in this folder from its last completed wrap");
  cmd->add_option("--seed", s->seed, "seed (default: the scenario's)")
      ->each([s](const std::string&) { s->seed_given = true; });
  cmd->add_option("--max-wraps", s->max_wraps, "wrap limit (default: config/default.yaml's)");
  cmd->add_flag("--quiet", s->quiet, "no progress line or log on stderr");
  cmd->add_option("--film-every-s",
                  s->film_every_s,
                  "also film the robot's motion into DIR/film/ every S simulated seconds");
  cmd->add_option(
      "--kill-after-wraps",
      s->kill_after_wraps,
      "testing aid: exit abruptly (as a crash would) right after the Nth wrap's checkpoint");
  cmd->callback([s, &exit_code] {
    if (s->resume.empty() && (s->scenario.empty() || s->out.empty())) {
      exit_code = report_failure(make_error(ErrorCode::kInvalidArgument,
                                            "sim needs --scenario and --out, or --resume DIR"));
      return;
    }
    exit_code = run_sim(*s);
  });

  auto e = std::make_shared<ExperimentArgs>();
  CLI::App* ex = app.add_subcommand("experiment",
                                    "The paper's six rod x rope scenarios (and --variants "
                                    "generated ones), each a session into OUT/<name>/, and "
                                    "Tables II/III");
  ex->add_option("--out", e->out, "output folder")->required();
  ex->add_option("--jobs", e->jobs, "sessions at a time")->capture_default_str();
  ex->add_option("--max-wraps", e->max_wraps, "wrap limit per session");
  ex->add_option("--variants",
                 e->variants,
                 "also run this many generated variants (other rods, colours, camera poses)")
      ->check(CLI::Range(0, 100));
  ex->add_option("--variant-seed", e->variant_seed, "seed of the variant generator")
      ->capture_default_str();
  ex->callback([e, &exit_code, self_path] { exit_code = run_experiment(*e, self_path); });
}

}  // namespace ropewrap::app
