#include "sweep.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/data_paths.hpp"
#include "core/units.hpp"
#include "sim/wrap_sweep.hpp"

namespace ropewrap::app {
namespace {

struct SweepArgs {
  std::string out{"out/sweep"};
  std::vector<std::string> presets{"yarn_light", "yarn_heavy", "paracord"};
  std::vector<double> rods_mm{21, 17};
  std::vector<double> advances_mm;  // empty: each preset's default grid (default_grid_mm)
  double wide_advance_mm{10};
  int jobs{2};
  double tolerance_mm{0.1};
  std::string doc{"docs/simulation.md"};
  bool no_doc{false};
};

// Ten advances, 10 mm apart from −40 to +50 mm, the same for every preset: it spans the knees
// the prototype found (notes/simulation-findings.md §10.3: paracord −17.5…−10, light yarn
// 5…12.5, chenille 12.5…20 mm) with [a*, a* + 30 mm] inside. At 5 mm spacing single runs
// scatter by about 1 mm (stick-slip of the pre-wrap), comparable to the rise per step.
std::vector<double> default_grid_mm() {
  std::vector<double> grid;
  for (int i = 0; i < 10; ++i) grid.push_back(-40 + 10 * i);
  return grid;
}

constexpr const char* kBegin = "<!-- sim-sweep:begin -->";
constexpr const char* kEnd = "<!-- sim-sweep:end -->";

int run(const SweepArgs& a) {
  std::vector<sim::SweepCase> cases;
  for (const auto& p : a.presets) {
    for (double rod : a.rods_mm) {
      const auto grid = a.advances_mm.empty() ? default_grid_mm() : a.advances_mm;
      for (double adv : grid) cases.push_back({p, mm_to_m(rod), mm_to_m(adv), mm_to_m(rod), 0.06});
      cases.push_back({p, mm_to_m(rod), mm_to_m(a.wide_advance_mm), 1.5 * mm_to_m(rod), 0.06});
    }
  }
  std::cerr << "sim-sweep: " << cases.size() << " runs on " << a.jobs << " threads\n";
  const auto runs = sim::run_sweep(cases, a.jobs);
  const std::string md = sim::sweep_report_markdown(runs, mm_to_m(a.tolerance_mm));
  std::cout << md;
  nlohmann::json j = nlohmann::json::array();
  for (const auto& r : runs) {
    j.push_back({{"preset", r.c.preset},
                 {"rod_radius_mm", m_to_mm(r.c.rod_radius_m)},
                 {"advance_mm", m_to_mm(r.c.advance_m)},
                 {"R_mm", m_to_mm(r.c.spiral_radius_m)},
                 {"Lprime_mm", m_to_mm(r.c.lprime_m)},
                 {"ok", r.ok},
                 {"error", r.error},
                 {"real_time_factor", r.real_time_factor},
                 {"wall_s", r.wall_s},
                 {"wrap", nlohmann::json::parse(r.metrics.to_json())}});
  }
  const std::filesystem::path out(a.out);
  if (Status s = write_file_atomically(out / "sweep.json", j.dump(1)); !s) {
    std::cerr << "ropewrap: " << s.error().brief() << "\n";
    return 1;
  }
  if (Status s = write_file_atomically(out / "sweep.md", md); !s) {
    std::cerr << "ropewrap: " << s.error().brief() << "\n";
    return 1;
  }
  if (!a.no_doc) {
    const std::filesystem::path doc = a.doc;
    std::ifstream in(doc);
    std::stringstream text;
    text << in.rdbuf();
    std::string body = text.str();
    const auto b = body.find(kBegin), e = body.find(kEnd);
    if (b == std::string::npos || e == std::string::npos || e < b) {
      std::cerr << "ropewrap: " << doc << " has no " << kBegin << " ... " << kEnd
                << " block to replace\n";
      return 1;
    }
    body = body.substr(0, b + std::string(kBegin).size()) + "\n" + md + body.substr(e);
    if (Status s = write_file_atomically(doc, body); !s) {
      std::cerr << "ropewrap: " << s.error().brief() << "\n";
      return 1;
    }
    std::cerr << "sim-sweep: table written to " << doc << "\n";
  }
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* c = app.add_subcommand(
      "sim-sweep", "Gap and sag vs advance over presets x rods (physics acceptance sweep)");
  c->add_option("--out", a->out, "output folder for sweep.json and sweep.md")
      ->capture_default_str();
  c->add_option("--presets", a->presets, "rope presets")->capture_default_str();
  c->add_option("--rods-mm", a->rods_mm, "rod radii [mm]")->capture_default_str();
  c->add_option("--advances-mm",
                a->advances_mm,
                "advances a [mm] for every preset (default: -40 to 50 in 10 mm steps)");
  c->add_option("--wide-advance-mm", a->wide_advance_mm, "a of the R = 1.5 r runs [mm]")
      ->capture_default_str();
  c->add_option("--jobs", a->jobs, "parallel simulations")->capture_default_str();
  c->add_option("--tolerance-mm", a->tolerance_mm, "monotonicity tolerance [mm]")
      ->capture_default_str();
  c->add_option("--doc", a->doc, "Markdown file whose sim-sweep block is replaced")
      ->capture_default_str();
  c->add_flag("--no-doc", a->no_doc, "do not touch the Markdown file");
  c->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace ropewrap::app
