#include "sim/wrap_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "core/units.hpp"

namespace ropewrap::sim {

namespace {

// The calibrated setup (docs/simulation.md): the preset's rope (0.7 m) on the paper's 21 mm rod.
constexpr double kReferenceRodRadius_m = 0.021;

Result<Scenario> scenario_with_rope(const std::string& preset,
                                    double rod_radius_m,
                                    std::optional<double> length_m) {
  std::ostringstream y;
  y.precision(9);
  y << "name: sweep_" << preset << "_r" << std::lround(m_to_mm(rod_radius_m)) << "\nseed: 1\n"
    << "rod: {radius_mm: " << m_to_mm(rod_radius_m)
    << ", length_mm: 120, center_m: [0.45, -0.04, 0.40]}\n"
    << "rope: {preset: " << preset << ", prewraps: 1";
  if (length_m) y << ", length_m: " << *length_m;
  y << "}\ncamera: {position_m: [1.05, -0.03, 0.46], look_at_m: [0.45, -0.03, 0.34]}\n";
  return parse_scenario(y.str(), "<sweep>");
}

}  // namespace

Result<Scenario> sweep_scenario(const std::string& preset, double rod_radius_m) {
  auto sc = scenario_with_rope(preset, rod_radius_m, std::nullopt);
  if (!sc) return sc;
  auto reference = scenario_with_rope(preset, kReferenceRodRadius_m, std::nullopt);
  if (!reference) return reference.error();
  // the same tail past the grasp point (R = r, L' = 60 mm) as on the reference rod: a thinner
  // rod takes up less rope in its drape, pre-wrap and L, and the longer tail it would leave
  // drapes over the rod in the spiral and is pulled off by the release (docs/simulation.md)
  const double to_grasp = SimWorld::rope_to_grasp_m(sc.value(), {}, {true, rod_radius_m, 0.06});
  const double to_grasp_reference =
      SimWorld::rope_to_grasp_m(reference.value(), {}, {true, kReferenceRodRadius_m, 0.06});
  return scenario_with_rope(
      preset, rod_radius_m, sc->rope.properties.length_m - (to_grasp_reference - to_grasp));
}

SweepRun run_sweep_case(const SweepCase& c,
                        const SimOptions& options_in,
                        const WrapScript& script) {
  SweepRun run;
  run.c = c;
  auto sc = sweep_scenario(c.preset, c.rod_radius_m);
  if (!sc) {
    run.error_code = sc.error().code;
    run.error = sc.error().brief();
    return run;
  }
  run.rope_diameter_m = sc->rope.properties.diameter_m;
  run.rope_length_m = sc->rope.properties.length_m;
  SimOptions options = options_in;
  options.render = false;
  auto world = SimWorld::create(sc.value(), options, {true, c.spiral_radius_m, c.lprime_m});
  if (!world) {
    run.error_code = world.error().code;
    run.error = world.error().brief();
    return run;
  }
  planning::SpiralParams spiral;
  spiral.radius_m = c.spiral_radius_m;
  spiral.lprime_m = c.lprime_m;
  spiral.advance_m = c.advance_m;
  auto out = run_scripted_wrap(*world.value(), spiral, script);
  if (!out) {
    run.error_code = out.error().code;
    run.error = out.error().brief();
    run.metrics = world.value()->metrics();
    return run;
  }
  run.ok = true;
  run.metrics = out->metrics;
  run.wall_s = out->wall_time_s;
  run.real_time_factor = out->sim_time_s / out->wall_time_s;
  return run;
}

std::vector<SweepRun> run_sweep(const std::vector<SweepCase>& cases,
                                int jobs,
                                const SimOptions& options,
                                const WrapScript& script) {
  std::vector<SweepRun> runs(cases.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++)
      runs[i] = run_sweep_case(cases[i], options, script);
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return runs;
}

namespace {

// gap(a) by linear interpolation between samples; nullopt outside or next to a failed run
std::optional<double> gap_at(const std::vector<SweepRun>& runs, double a) {
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (std::abs(runs[i].c.advance_m - a) < 1e-9) {
      if (!runs[i].ok || !runs[i].metrics.gap_m) return std::nullopt;
      return *runs[i].metrics.gap_m;
    }
    if (i + 1 < runs.size() && runs[i].c.advance_m < a && a < runs[i + 1].c.advance_m) {
      if (!runs[i].ok || !runs[i + 1].ok || !runs[i].metrics.gap_m || !runs[i + 1].metrics.gap_m)
        return std::nullopt;
      const double t = (a - runs[i].c.advance_m) / (runs[i + 1].c.advance_m - runs[i].c.advance_m);
      return *runs[i].metrics.gap_m + t * (*runs[i + 1].metrics.gap_m - *runs[i].metrics.gap_m);
    }
  }
  return std::nullopt;
}

std::string fmt(double v, int prec = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(prec);
  s << v;
  return s.str();
}

}  // namespace

std::optional<double> knee_advance(const std::vector<SweepRun>& runs_in, double tol) {
  std::vector<SweepRun> runs = runs_in;
  std::sort(runs.begin(), runs.end(), [](const SweepRun& a, const SweepRun& b) {
    return a.c.advance_m < b.c.advance_m;
  });
  std::optional<double> best;
  for (const SweepRun& r : runs) {
    if (!r.ok || !r.metrics.gap_m || r.metrics.crossed) continue;
    const double d = r.rope_diameter_m, a0 = r.c.advance_m;
    if (*r.metrics.gap_m > 0.1 * d) continue;
    const auto g20 = gap_at(runs, a0 + 0.020);
    if (!g20 || *g20 < 0.5 * d) continue;
    bool monotone = true;
    double prev = *r.metrics.gap_m;
    for (const SweepRun& q : runs) {
      if (q.c.advance_m <= a0 || q.c.advance_m > a0 + 0.030 + 1e-9) continue;
      if (!q.ok || !q.metrics.gap_m || q.metrics.crossed || *q.metrics.gap_m < prev - tol)
        monotone = false;
      if (q.ok && q.metrics.gap_m) prev = std::max(prev, *q.metrics.gap_m);
    }
    const auto g30 = gap_at(runs, a0 + 0.030);
    if (!g30) monotone = false;
    if (monotone) best = a0;
  }
  return best;
}

std::string sweep_report_markdown(const std::vector<SweepRun>& runs, double tol) {
  std::map<std::pair<std::string, double>, std::vector<SweepRun>> main_runs, wide_runs;
  for (const SweepRun& r : runs) {
    const bool main = std::abs(r.c.spiral_radius_m - r.c.rod_radius_m) < 1e-9;
    (main ? main_runs : wide_runs)[{r.c.preset, r.c.rod_radius_m}].push_back(r);
  }
  std::size_t columns = 0;
  for (const auto& [key, list] : main_runs) columns = std::max(columns, list.size());
  std::ostringstream md;
  md << "Settled signed axial gap (mm) after one scripted wrap from one pre-wrap, R = r_rod, L' = "
        "60 mm, "
        "every rod with as much rope past the grasp point as the preset's 0.7 m rope leaves on the "
        "21 mm rod "
        "(the rope's length in the sag table), at each preset's advances a (mm). `X` = the new "
        "turn crossed or rode on the previous one, "
        "`lost` = the rope left the gripper, `err` = simulation error.\n\n| preset | rod r (mm) | "
        "|";
  for (std::size_t i = 0; i < columns; ++i) md << " " << i + 1 << " |";
  md << " a* (mm) |\n|---|---|---|";
  for (std::size_t i = 0; i < columns; ++i) md << "---|";
  md << "---|\n";
  std::map<std::pair<std::string, double>, std::optional<double>> knees;
  int lost = 0, failed = 0, total = 0, inside = 0;
  double worst_sag_ratio = 0, rtf_min = 1e9, rtf_max = 0;
  std::map<std::string, std::pair<double, int>> rtf_by_preset;
  for (auto& [key, list] : main_runs) {
    std::sort(list.begin(), list.end(), [](const SweepRun& a, const SweepRun& b) {
      return a.c.advance_m < b.c.advance_m;
    });
    knees[key] = knee_advance(list, tol);
    md << "| " << key.first << " | " << fmt(m_to_mm(key.second), 0) << " | a |";
    for (const SweepRun& r : list) md << " " << fmt(m_to_mm(r.c.advance_m), 0) << " |";
    md << " |\n| | | gap |";
    for (const SweepRun& r : list) {
      ++total;
      if (!r.ok) {
        const bool is_lost = r.error_code == ErrorCode::kRopeLost;
        (is_lost ? lost : failed)++;
        md << (is_lost ? " lost |" : " err |");
        continue;
      }
      if (r.metrics.min_clearance_m < -0.001) ++inside;
      rtf_min = std::min(rtf_min, r.real_time_factor);
      rtf_max = std::max(rtf_max, r.real_time_factor);
      rtf_by_preset[r.c.preset].first += r.real_time_factor;
      rtf_by_preset[r.c.preset].second += 1;
      if (r.metrics.sag_m)
        worst_sag_ratio = std::max(worst_sag_ratio, *r.metrics.sag_m / r.rope_diameter_m);
      md << " " << (r.metrics.crossed ? "X " : "")
         << (r.metrics.gap_m ? fmt(m_to_mm(*r.metrics.gap_m)) : "n/a") << " |";
    }
    md << " " << (knees[key] ? fmt(m_to_mm(*knees[key]), 0) : "none") << " |\n";
  }
  md << "\nSag of the last turn below the rod (mm), same runs:\n\n| preset | rod r (mm) | d (mm) | "
        "1.5 d | rope length (m) | sag min–max |\n|---|---|---|---|---|---|\n";
  for (const auto& [key, list] : main_runs) {
    double lo = 1e9, hi = 0, d = 0, length = 0;
    for (const SweepRun& r : list) {
      d = r.rope_diameter_m;
      length = r.rope_length_m;
      if (r.ok && r.metrics.sag_m)
        lo = std::min(lo, *r.metrics.sag_m), hi = std::max(hi, *r.metrics.sag_m);
    }
    md << "| " << key.first << " | " << fmt(m_to_mm(key.second), 0) << " | " << fmt(m_to_mm(d))
       << " | " << fmt(1.5 * m_to_mm(d)) << " | " << fmt(length, 4) << " | "
       << (hi > 0 ? fmt(m_to_mm(lo)) + "–" + fmt(m_to_mm(hi)) : "n/a") << " |\n";
  }
  bool wide_larger = false;
  if (!wide_runs.empty()) {
    md << "\nR = 1.5 r_rod (the paper's R0) against R = r_rod at the same a:\n\n| preset | rod r "
          "(mm) | a (mm) | sag R=r (mm) | sag R=1.5r (mm) | gap R=1.5r (mm) "
          "|\n|---|---|---|---|---|---|\n";
    for (const auto& [key, list] : wide_runs) {
      for (const SweepRun& w : list) {
        std::optional<double> base;
        for (const SweepRun& r : main_runs[key]) {
          if (std::abs(r.c.advance_m - w.c.advance_m) < 1e-9 && r.ok) base = r.metrics.sag_m;
        }
        const bool has_sag = w.ok && w.metrics.sag_m.has_value();
        const double sag = has_sag ? w.metrics.sag_m.value() : 0.0;
        if (has_sag && base && sag > *base + 0.25 * w.rope_diameter_m) wide_larger = true;
        md << "| " << key.first << " | " << fmt(m_to_mm(key.second), 0) << " | "
           << fmt(m_to_mm(w.c.advance_m), 0) << " | " << (base ? fmt(m_to_mm(*base)) : "n/a")
           << " | " << (has_sag ? fmt(m_to_mm(sag)) : (w.ok ? "n/a" : "failed")) << " | "
           << (w.ok && w.metrics.gap_m ? fmt(m_to_mm(*w.metrics.gap_m)) : "n/a") << " |\n";
      }
    }
  }
  // verdicts
  // each verdict names the preset and rod cases that break it
  std::string c1_missing, c2_missing;
  const auto also = [](std::string& list, const std::string& item) {
    list += (list.empty() ? "" : ", ") + item;
  };
  std::set<double> rods;
  for (const auto& [key, k] : knees) {
    if (!k) also(c1_missing, key.first + " on the " + fmt(m_to_mm(key.second), 0) + " mm rod");
    rods.insert(key.second);
  }
  for (double rod : rods) {
    const auto kp = knees[{"paracord", rod}], ky = knees[{"yarn_light", rod}];
    if (!(kp && ky && *kp <= *ky - 0.010 + 1e-9))
      also(c2_missing, "the " + fmt(m_to_mm(rod), 0) + " mm rod");
  }
  md << "\nCriteria (monotonicity tolerance " << fmt(m_to_mm(tol), 1) << " mm):\n\n";
  md << "- C.1 a tight wrap exists and the gap rises monotonically above it (a* found for every "
        "preset and rod): **"
     << (c1_missing.empty() ? "holds" : "fails") << "**"
     << (c1_missing.empty() ? "" : " (no a* for " + c1_missing + ")") << "\n";
  md << "- C.2 a*(paracord) <= a*(yarn_light) - 10 mm on every rod: **"
     << (c2_missing.empty() ? "holds" : "fails") << "**"
     << (c2_missing.empty() ? "" : " (not on " + c2_missing + ")") << "\n";
  md << "- C.3 sag <= 1.5 d with R = r_rod (worst " << fmt(worst_sag_ratio, 2) << " d): **"
     << (worst_sag_ratio <= 1.5 ? "holds" : "fails")
     << "**; R = 1.5 r_rod gives a visibly larger sag (> +0.25 d) "
     << "for at least one preset: **"
     << (wide_larger ? "holds" : (wide_runs.empty() ? "not run" : "fails")) << "**\n";
  md << "- C.4 of " << total << " runs: " << lost << " lost the rope, " << inside
     << " pushed a capsule more than 1 mm inside the rod, " << failed << " failed otherwise: **"
     << (lost == 0 && inside == 0 && failed == 0 ? "holds" : "fails") << "**\n";
  md << "\nReal-time factor (simulated / wall time, this machine, sweep on 2 threads):";
  for (const auto& [preset, acc] : rtf_by_preset)
    md << " " << preset << " " << fmt(acc.first / acc.second, 2) << ";";
  md << " range " << fmt(rtf_min == 1e9 ? 0 : rtf_min, 2) << "–" << fmt(rtf_max, 2) << ".\n";
  return md.str();
}

}  // namespace ropewrap::sim
