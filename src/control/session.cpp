#include "control/session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "control/fixed_section.hpp"
#include "core/count_text.hpp"
#include "core/units.hpp"
#include "perception/camera_localisation.hpp"
#include "perception/grasp_selection.hpp"
#include "perception/rod_estimation.hpp"
#include "perception/rope_estimation.hpp"
#include "perception/wrap_quality.hpp"
#include "planning/trajectory.hpp"
#include "planning/wrap_planner.hpp"

namespace ropewrap::control {
namespace {

//! A length in millimetres, three significant digits (for the log and the stop reasons).
std::string mm_text(double m) {
  std::ostringstream s;
  s.precision(3);
  s << m_to_mm(m);
  return s.str();
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A wrap's notes, "; "-separated, in the order they happened.
void append_note(std::string& notes, const std::string& note) {
  notes += (notes.empty() ? "" : "; ") + note;
}

// A session's perception of the rod and rope (re-derived on resume from the first frame).
struct Estimates {
  perception::RodEstimate rod;
  perception::RopeEstimate rope;
};

class Runner {
 public:
  Runner(const SessionSetup& setup, SessionRecord record) : s_(setup), r_(std::move(record)) {}

  SessionRecord run(const std::optional<RgbdFrame>& initial,
                    const std::optional<RgbdFrame>& current) {
    const bool fresh = r_.wraps.empty();
    progress(0, "rod estimation");
    std::optional<RgbdFrame> first = initial;
    if (!first) {
      auto f = capture("initial");
      if (!f) return stop(f.error());
      first = std::move(f).value();
    }
    if (Status st = estimate(*first, fresh); !st) return stop(st.error());
    frame_ = current ? *current : *first;
    auto planner = planning::WrapPlanner::create(
        s_.urdf,
        s_.home_yaml,
        {est_.rod.center_world, est_.rod.axis_world, est_.rod.radius_m, est_.rod.length_m},
        planner_options());
    if (!planner) return stop(planner.error());
    planner_.emplace(std::move(planner).value());
    if (fresh) r_.feedback = initial_feedback_state(s_.controller, est_.rod.radius_m);
    if (s_.hold_fixed_section) {
      if (Status st = hold_fixed_section(*first, fresh); !st) return stop(st.error());
    } else if (s_.clamp_below_rod_m) {
      if (Status st = locate_clamped_section(*first); !st) return stop(st.error());
    }

    while (!r_.finished) {
      const int n = static_cast<int>(r_.wraps.size()) + 1;
      if (n > s_.controller.max_wraps) {
        r_.finished = true;
        r_.stop_reason =
            "max_wraps: " + count_text(static_cast<std::size_t>(s_.controller.max_wraps), "wrap") +
            " without convergence";
        break;
      }
      auto wrap = one_wrap(n);
      if (!wrap) return stop(wrap.error());
      if (Status st = s_.checkpoint ? s_.checkpoint(r_) : Status{}; !st) return stop(st.error());
    }
    return r_;
  }

 private:
  planning::WrapPlannerOptions planner_options() const {
    return control::planner_options(s_.controller, est_.rod.radius_m);
  }

  void progress(int wrap, const std::string& phase) const {
    if (s_.progress) s_.progress(wrap, phase);
  }
  void log(const std::string& line) const {
    if (s_.log) s_.log(line);
  }

  SessionRecord stop(const Error& e) {
    r_.finished = true;
    r_.converged = false;
    r_.stop_reason = e.brief();
    log("session stopped: " + e.brief());
    return r_;
  }

  Result<RgbdFrame> capture(const std::string& name) {
    auto f = s_.camera->capture();
    if (!f) return f.error();
    ++r_.captures;
    if (s_.on_frame) s_.on_frame(name, f.value());
    return f;
  }

  Status estimate(const RgbdFrame& f, bool fresh) {
    auto cam = perception::localise_camera(f, s_.marker, s_.T_world_marker);
    if (!cam) return cam.error();
    auto t0 = std::chrono::steady_clock::now();
    auto rod = perception::estimate_rod(
        f, cam->T_world_camera, s_.T_world_marker.translation(), s_.perception.rod);
    if (!rod) return rod.error();
    const double rod_ms = ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    perception::RopeEstimationConfig rope_config = s_.perception.rope;
    // the fixed section the right arm will hold hangs this far below the rod, beside the active one
    if (s_.hold_fixed_section)
      rope_config.width_below_held_section_m = s_.controller.hold_below_rod_m;
    auto rope = perception::estimate_rope(f, rod.value(), rope_config);
    if (!rope) return rope.error();
    est_ = {rod.value(), rope.value()};
    if (fresh) {
      r_.rod_ms = rod_ms;
      r_.rope_ms = ms_since(t0);
      r_.rod_radius_m = rod->radius_m;
      r_.rod_length_m = rod->length_m;
      r_.rod_center_m = rod->center_world;
      r_.rod_axis = rod->axis_world;
      r_.rope_diameter_m = rope->diameter_m;
      r_.rope_diameter_px = rope->diameter_px;
      r_.hue_lo = rope->hue.lo;
      r_.hue_hi = rope->hue.hi;
      std::ostringstream m;
      m.precision(4);
      m << "rod: r " << m_to_mm(rod->radius_m) << " mm, length " << m_to_mm(rod->length_m)
        << " mm; rope: d " << m_to_mm(rope->diameter_m) << " mm, hue " << rope->hue.lo << "-"
        << rope->hue.hi;
      log(m.str());
    }
    return {};
  }

  // perception's grasp point for a spiral on the frame's active section (found once per plan)
  Result<Eigen::Vector3d> grasp_point(const perception::RopeSections& sections,
                                      const planning::SpiralParams& spiral) {
    const double l_gp = planning::grasp_length_below_rod_m(spiral, est_.rod.radius_m);
    auto g = perception::point_on_section(
        frame_, est_.rod, est_.rope, sections.active_px, l_gp, s_.perception.grasp);
    if (!g) return g.error();
    // a rope end the camera sees before l_gp, or too near past it for the gripper to keep the
    // rope through the spiral: the active section ran short
    const perception::GraspSelectionConfig& c = s_.perception.grasp;
    if (perception::section_too_short(g.value(), l_gp, frame_.color.rows, c)) {
      std::ostringstream m;
      m.precision(3);
      m << "the active section ends " << m_to_mm(g->line_length_m)
        << " mm below the rod, short of the " << m_to_mm(l_gp + c.min_tail_m) << " mm a grasp "
        << m_to_mm(l_gp) << " mm below it needs (" << m_to_mm(c.min_tail_m)
        << " mm past it for the gripper)";
      return make_error(ErrorCode::kNotVisible, m.str());
    }
    return g->point_world;
  }

  // rod-frame y of B, where the active section leaves the rod
  Result<double> departure_axial_m(const RgbdFrame& f,
                                   const perception::RopeSections& sections) const {
    return control::departure_axial_m(f, est_.rod, est_.rope, sections, s_.perception);
  }

  Result<double> fixed_section_axial_m(const RgbdFrame& first) const {
    return control::fixed_section_axial_m(first, est_.rod, est_.rope, s_.perception, s_.prewraps);
  }

  // The clamp's section (`clamp_below_rod_m`), located on the first frame, for the wrap check to
  // leave out.
  Status locate_clamped_section(const RgbdFrame& first) {
    auto axial_m = fixed_section_axial_m(first);
    if (!axial_m) return axial_m.error();
    held_ = clamped_section(est_.rod, est_.rope, axial_m.value(), *s_.clamp_below_rod_m);
    return {};
  }

  // The right arm's grasp of the fixed section, planned on the first frame; run unless resumed.
  Status hold_fixed_section(const RgbdFrame& first, bool run) {
    progress(0, "right arm: hold the fixed section");
    auto axial = fixed_section_axial_m(first);
    if (!axial) return axial.error();
    const double d = est_.rope.diameter_m, axial_m = axial.value();
    auto hold = planner_->hold_fixed_section(d, axial_m);
    if (!hold) return hold.error();
    held_ = perception::HeldSection{behind_rod(est_.rod, est_.rope, axial_m, 0),
                                    hold->T_world_tip.translation()};
    std::ostringstream m;
    m.precision(3);
    m << "right arm: holds the fixed section at rod-frame y " << m_to_mm(axial_m) << " mm, "
      << m_to_mm(s_.controller.hold_below_rod_m) << " mm below the rod and "
      << m_to_mm(s_.controller.hold_along_rod_m) << " mm along it (approach yaw "
      << rad_to_deg(hold->yaw_rad) << " deg, " << hold->rejected.size() << " directions rejected)";
    if (!run) {
      log(m.str() + ", held since the start of the session");
      return {};
    }
    for (const planning::JointTrajectory* t : {&hold->approach, &hold->pick}) {
      if (Status st = s_.robot->execute(*t); !st) return st;
    }
    if (Status st = s_.robot->set_gripper(robot::Arm::kRight, true); !st) return st;
    auto held = s_.robot->holding(robot::Arm::kRight);
    if (!held) return held.error();
    if (!held.value()) {
      std::ostringstream why;
      why.precision(3);
      why << "the right gripper closed on nothing at the fixed section (rod-frame y "
          << m_to_mm(axial_m)
          << " mm): it does not hang where the drape and the first frame put it";
      return make_error(ErrorCode::kRopeLost, why.str());
    }
    log(m.str());
    return {};
  }

  // the spiral the L'/R search starts from for wrap w: the feedback's R, the largest L', w's a
  planning::SpiralParams first_spiral(const WrapRecord& w) const {
    planning::SpiralParams sp;
    sp.radius_m = r_.feedback.radius_m;
    sp.lprime_m = s_.controller.lprime_max_m;
    sp.advance_m = w.advance_m;
    return sp;
  }

  // grasp point, then the plan (R climbing no higher than `radius_ceiling_m` when given: the
  // planner's options' ceiling else); errors say which
  Result<planning::WrapMotion> plan(WrapRecord& w,
                                    std::optional<double> radius_ceiling_m = std::nullopt) {
    planning::SpiralParams start = first_spiral(w);
    auto t0 = std::chrono::steady_clock::now();
    const perception::HueSegmenter segmenter(est_.rope.hue, s_.perception.rope.gate);
    auto sections =
        perception::find_rope_sections(frame_, est_.rod, est_.rope, s_.perception.grasp, segmenter);
    if (!sections) return sections.error();
    auto g0 = grasp_point(sections.value(), start);
    w.grasp_ms = ms_since(t0);
    if (!g0) return g0.error();
    // the spiral starts where the hanging section leaves the rod (B)
    auto b = departure_axial_m(frame_, sections.value());
    if (!b) return b.error();
    start.axial_origin_m = b.value();
    w.axial_origin_m = start.axial_origin_m;
    t0 = std::chrono::steady_clock::now();
    auto motion = planner_->plan(
        start,
        [&](const planning::SpiralParams& sp) {
          auto g = grasp_point(sections.value(), sp);
          return g ? g.value()
                   : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
        },
        radius_ceiling_m);
    w.motion_ms = ms_since(t0);
    return motion;
  }

  // plan() once more within wrap w, whose computation then counts every plan
  Result<planning::WrapMotion> plan_again(WrapRecord& w,
                                          std::optional<double> radius_ceiling_m = std::nullopt) {
    const double grasp_ms = w.grasp_ms, motion_ms = w.motion_ms;
    auto motion = plan(w, radius_ceiling_m);
    w.grasp_ms += grasp_ms;
    w.motion_ms += motion_ms;
    return motion;
  }

  enum class Ran { kWrapped, kMissedPick, kLostInSpiral };

  // Runs the motion. kMissedPick: the gripper closed on nothing (the rope was not where the
  // frame showed it), and the arm has opened and backed out along the way it came (the same path
  // reversed, collision-free by construction) to its start, out of the camera's view.
  // kLostInSpiral: the rope left the gripper during the spiral (the spiral pulled the section's
  // end through: it was shorter than the frame showed). The robot watches the gripper in the
  // spiral: the arm brakes to the next of the spiral's stops, opens and goes home from there
  // (the way planned then, its computation added to wrap w's).
  // A robot that cannot watch finishes the spiral, releases and withdraws as planned, then goes
  // straight home: the alignment would push a section that is about to be unwrapped (the
  // planned way home after it when the direct one collides).
  Result<Ran> execute(const planning::WrapMotion& motion, WrapRecord& w) {
    const int n = w.index;
    bool lost = false;
    for (std::size_t i = 0; i < motion.segments.size(); ++i) {
      const planning::MotionSegment& seg = motion.segments[i];
      progress(n, seg.name);
      if (seg.name == "spiral" &&
          !motion.spiral_stops_s.empty()) {  // planning::plan_wrap_motion's name for it
        const std::vector<double>& stops = motion.spiral_stops_s;
        auto stopped = s_.robot->execute_watching(
            seg.trajectory, robot::Arm::kLeft, stops, motion.stop_braking_s);
        if (!stopped) return stopped.error();
        if (stopped.value()) {
          const double at_s = stops[*stopped.value()];
          const auto t0 = std::chrono::steady_clock::now();
          auto exit = planner_->plan_spiral_exit(motion, at_s);
          w.motion_ms += ms_since(t0);
          if (!exit) return exit.error();
          std::ostringstream m;
          m.precision(3);
          m << "wrap " << n << ": the rope left the gripper in the spiral: the arm stopped at "
            << at_s << " s of " << seg.trajectory.duration_s() << " s and went home"
            << (exit->size() > 1 ? " (back along the spiral first: the straight way home meets the "
                                   "rod or the robot)"
                                 : "");
          log(m.str());
          progress(n, "home");
          if (Status st = s_.robot->set_gripper(robot::Arm::kLeft, false); !st) return st.error();
          for (const planning::JointTrajectory& t : exit.value()) {
            if (Status st = s_.robot->execute(t); !st) return st.error();
          }
          return Ran::kLostInSpiral;
        }
      } else if (Status st = s_.robot->execute(seg.trajectory); !st) {
        return st.error();
      }
      if (seg.name == "spiral") {
        auto held = s_.robot->holding(robot::Arm::kLeft);
        if (!held) return held.error();
        lost = !held.value();
      }
      if (lost && seg.name == "withdraw" &&
          motion.home_after_withdraw) {  // withdraw: no gripper command
        progress(n, "home");
        if (Status st = s_.robot->execute(*motion.home_after_withdraw); !st) return st.error();
        return Ran::kLostInSpiral;
      }
      if (seg.after == planning::GripperCommand::kNone) continue;
      const bool close = seg.after == planning::GripperCommand::kClose;
      if (Status st = s_.robot->set_gripper(robot::Arm::kLeft, close); !st) return st.error();
      if (!close) continue;
      auto held = s_.robot->holding(robot::Arm::kLeft);
      if (!held) return held.error();
      if (held.value()) continue;
      progress(n, "back out");
      if (Status st = s_.robot->set_gripper(robot::Arm::kLeft, false); !st) return st.error();
      for (std::size_t k = i + 1; k-- > 0;) {
        if (Status st = s_.robot->execute(planning::reversed(motion.segments[k].trajectory)); !st)
          return st.error();
      }
      return Ran::kMissedPick;
    }
    return lost ? Ran::kLostInSpiral : Ran::kWrapped;
  }

  // Runs `motion`; after a pick that closed on nothing, looks again, plans again and runs that,
  // once (appended to `retry`). kWrapped or kLostInSpiral.
  Result<Ran> run_motion(Result<planning::WrapMotion>& motion,
                         WrapRecord& w,
                         int n,
                         std::string& retry) {
    for (int look = 1;; ++look) {
      auto ran = execute(motion.value(), w);
      if (!ran) return ran.error();
      if (ran.value() != Ran::kMissedPick) return ran.value();
      if (look == 2) {
        return make_error(ErrorCode::kRopeLost,
                          "the left gripper closed on nothing at the pick twice, on two looks "
                          "at the rope (wrap " +
                              std::to_string(n) + ")");
      }
      // the approaching arm can move a hanging section (a paracord pushed 16 mm toward the
      // camera after a frame that placed the grasp within 2 mm): look again and plan again, once
      const std::string why = "the pick closed on nothing: backed out, looked again, planned again";
      append_note(retry, why);
      log("wrap " + std::to_string(n) + ": " + why);
      auto f = capture_still(w);
      if (!f) return f.error();
      frame_ = std::move(f).value();
      progress(n, "grasp point + plan");
      motion = plan_again(w);
      if (!motion) return motion.error();
    }
  }

  // The look after a missed pick. The section may swing: the approaching fingers pushed it, or
  // it still swung from the alignment's push when the frame was taken (seed-7 variant_7_5: the
  // fingers closed 9 mm in front of it, the frame had it 6 mm from where it came to rest). The
  // robot stands still and looks every repick_look_every_s until the section's point at the
  // grasp length moved by at most repick_still_tolerance_m between two looks, or
  // repick_still_max_s has passed; the last look is planned on either way, as the log says.
  Result<RgbdFrame> capture_still(const WrapRecord& w) {
    const ControllerConfig& c = s_.controller;
    const double l_gp = planning::grasp_length_below_rod_m(first_spiral(w), est_.rod.radius_m);
    const perception::HueSegmenter segmenter(est_.rope.hue, s_.perception.rope.gate);
    auto section_point = [&](const RgbdFrame& f) -> Result<Eigen::Vector3d> {
      auto sections =
          perception::find_rope_sections(f, est_.rod, est_.rope, s_.perception.grasp, segmenter);
      if (!sections) return sections.error();
      auto p = perception::point_on_section(
          f, est_.rod, est_.rope, sections->active_px, l_gp, s_.perception.grasp);
      if (!p) return p.error();
      return p->point_world;
    };
    const std::string name = wrap_frame_name(w.index) + "_repick";
    auto f = capture(name);
    if (!f) return f.error();
    auto p = section_point(f.value());
    double waited_s = 0, moved_m = 0;
    bool still = false;
    while (p && !still && waited_s + 1e-9 < c.repick_still_max_s) {
      if (Status st = s_.robot->wait(c.repick_look_every_s); !st) return st.error();
      waited_s += c.repick_look_every_s;
      auto g = capture(name);
      if (!g) return g.error();
      auto q = section_point(g.value());
      moved_m = q ? (q.value() - p.value()).norm() : 0;
      still = q && moved_m <= c.repick_still_tolerance_m;
      f = std::move(g);
      p = std::move(q);
    }
    std::ostringstream m;
    m.precision(3);
    m << "wrap " << w.index << ": ";
    if (still) {
      m << "the section was still after " << waited_s << " s (" << m_to_mm(moved_m) << " mm in "
        << c.repick_look_every_s << " s)";
    } else if (p) {
      m << "the section still moved " << m_to_mm(moved_m) << " mm in " << c.repick_look_every_s
        << " s after " << waited_s << " s: planned on that look";
    } else {
      m << "no grasp point on the look after " << waited_s << " s (" << p.error().brief() << ")";
    }
    log(m.str());
    return f;
  }

  // perception's overlays of the wrap-quality check, outside the timed feedback (writing PNGs
  // is not part of the controller), also when the check failed
  void write_wrap_overlays(int n) const {
    if (!s_.debug_dir) return;
    const perception::DebugWriter debug(s_.debug_dir(n));
    (void)perception::check_wrap(frame_, est_.rod, est_.rope, s_.perception.wrap, &debug, held());
  }

  // resets the rope to its initial drape before wrap w, as the paper's authors did by hand
  Status unwrap(WrapRecord& w, const std::string& why) {
    log("wrap " + std::to_string(w.index) + ": " + why +
        " -> unwrapping the rope to its initial drape (learnt R and a kept)");
    progress(w.index, "unwrap");
    if (Status st = s_.robot->reset_rope(); !st) return st;
    ++r_.unwraps;
    r_.wraps_since_unwrap = 0;
    w.unwrapped_before = true;
    auto f = capture(wrap_frame_name(w.index) + "_unwrapped");
    if (!f) return f.error();
    frame_ = std::move(f).value();
    return {};
  }

  Result<bool> one_wrap(int n) {
    WrapRecord w;
    w.index = n;
    w.radius_m = r_.feedback.radius_m;
    w.advance_m = r_.feedback.advance_m;
    // a last turn that went back leaves the section hanging on the fixed section's side of the
    // turns, where the next spiral would start (B): every turn from there goes back too
    // (paracord, a from 1 to 18 mm over five wraps), so it is undone first. So is one that
    // sprang: the next turn would start from its loose coil and spring again (paracord at R
    // 19.9 mm, a -30 mm, four wraps), and the section hanging from it was missed at the pick.
    if (r_.wraps_since_unwrap > 0 && !r_.wraps.empty() &&
        (r_.wraps.back().went_back || r_.wraps.back().sprung)) {
      const bool back = r_.wraps.back().went_back;
      if (Status st = unwrap(w,
                             back ? "the last turn went back over earlier ones"
                                  : "the last turn sprang off its helix");
          !st) {
        return st.error();
      }
    }
    progress(n, "grasp point + plan");
    auto motion = plan(w);
    if (!motion && r_.wraps_since_unwrap > 0 &&
        (motion.error().code == ErrorCode::kUnreachable ||
         motion.error().code == ErrorCode::kNotVisible)) {
      // the active section ran short, or the wrap zone left the reachable part of the rod
      if (Status st = unwrap(w, motion.error().brief()); !st) return st.error();
      motion = plan_again(w);
    }
    std::string retry;
    // an advance whose spiral the arm cannot lay even from the drape (its end meets the rod or
    // the other arm): the nearest one toward 0 that it can, in a_unreachable_step_mm steps, from
    // the reach an earlier wrap found (the feedback's bound that way) when that lies between,
    // and when it was found on this helix
    const std::optional<double> reach =
        on_radius_used(r_.feedback, r_.feedback.radius_m, est_.rope.diameter_m).advance_reach_m;
    bool cut = false;
    while (!motion && motion.error().code == ErrorCode::kUnreachable && w.advance_m != 0 &&
           s_.controller.a_unreachable_step_m > 0) {
      const double asked = w.advance_m;
      w.advance_m = advance_toward_reach(asked, reach, s_.controller.a_unreachable_step_m);
      cut = true;
      std::ostringstream m;
      m.precision(3);
      m << "no spiral at a " << m_to_mm(asked) << " mm: a " << m_to_mm(w.advance_m) << " mm";
      log("wrap " + std::to_string(n) + ": " + m.str());
      append_note(retry, m.str());
      motion = plan_again(w);
    }
    if (!motion) return motion.error();
    const auto sim0 = std::chrono::steady_clock::now();
    const double clock0 = s_.robot->clock_s();
    auto ran = run_motion(motion, w, n, retry);
    if (!ran) return ran.error();
    // the section's end passed through the gripper during the spiral: it ran short. After
    // earlier wraps the unwrap gives it back and the wrap runs again. On the initial drape,
    // where no unwrap can, the spiral takes less of it: R one step (the paper's 5 mm) smaller,
    // L = 2πR + L′ shorter — also when the drape's rerun of a later wrap loses it (variant_21_0,
    // light yarn at R₀ 29.7 mm: its second wrap lost the rope twice at the same R and the
    // session stopped). Where nothing at or below that R plans, the search climbs, but to one
    // climb step below the R that lost the rope at most (R₀, its ceiling otherwise, may be that
    // R itself). A loss at the smaller R stops the session.
    bool smaller_tried = false;
    while (ran.value() == Ran::kLostInSpiral) {
      const std::string why =
          "the rope left the left gripper during the spiral (wrap " + std::to_string(n) + ")";
      if (smaller_tried)
        return make_error(ErrorCode::kRopeLost, why + ", again after unwrapping the rope");
      const bool on_drape = r_.wraps_since_unwrap == 0;
      const double R_laid = motion->spiral.spiral.radius_m;
      const double R_less = radius_one_step_smaller(s_.controller, est_.rod.radius_m, R_laid);
      if (on_drape && !(R_less < R_laid - 1e-9)) {
        return make_error(ErrorCode::kRopeLost,
                          why + ", on the initial drape at R " + mm_text(R_laid) +
                              " mm, the smallest R: the active section is too short");
      }
      if (Status st = unwrap(w, why); !st) return st.error();
      if (on_drape) {
        smaller_tried = true;
        r_.feedback.radius_m = R_less;
        const double ceiling = R_laid - planner_options().feasibility.radius_up_step_m;
        motion = plan_again(w, ceiling);
        if (!motion) {
          return make_error(motion.error().code,
                            why + "; on the initial drape no spiral with R from " +
                                mm_text(R_less) + " mm down, or up to " + mm_text(ceiling) +
                                " mm, plans: " + motion.error().message);
        }
        const double R_now = motion->spiral.spiral.radius_m;
        log("wrap " + std::to_string(n) + ": on the initial drape: R " + mm_text(R_laid) + " -> " +
            mm_text(R_now) + " mm, a shorter spiral" +
            (R_now > R_less + 1e-9 ? " (nothing at " + mm_text(R_less) + " mm or below plans)"
                                   : ""));
      } else {
        motion = plan_again(w);
      }
      if (!motion) return motion.error();
      append_note(retry,
                  on_drape ? "the rope left the gripper during the spiral on the initial drape: "
                             "reset, R one step smaller, planned again"
                           : "the rope left the gripper during the spiral: unwrapped, planned "
                             "again");
      ran = run_motion(motion, w, n, retry);
      if (!ran) return ran.error();
    }
    w.radius_m = motion->spiral.spiral.radius_m;
    w.lprime_m = motion->spiral.spiral.lprime_m;
    w.pairs_rejected = static_cast<int>(motion->spiral.rejected.size());
    w.sim_wall_s = 1e-3 * ms_since(sim0);
    w.execution_s = s_.robot->clock_s() - clock0;
    ++r_.wraps_since_unwrap;

    progress(n, "wrap quality");
    auto f = capture(wrap_frame_name(n));
    if (!f) return f.error();
    frame_ = std::move(f).value();
    if (s_.truth) w.truth = s_.truth();
    const auto t0 = std::chrono::steady_clock::now();
    auto q =
        perception::check_wrap(frame_, est_.rod, est_.rope, s_.perception.wrap, nullptr, held());
    if (!q) {
      write_wrap_overlays(n);
      return make_error(ErrorCode::kRopeLost,
                        "wrap " + std::to_string(n) + " failed (" + q.error().brief() + ")");
    }
    w.height_px = q->height_px;
    w.height_m = q->height_m;
    w.q_a = q->q_a;
    w.gap_m = q->gap_m;
    w.crossed = q->crossed;
    w.went_back = q->went_back;
    // the feedback acts on the R the wrap used (the search may have moved it)
    FeedbackState used = on_radius_used(r_.feedback, w.radius_m, est_.rope.diameter_m);
    used.advance_m = w.advance_m;  // and the a it laid
    if (cut) {
      used.advance_reach_m = w.advance_m;
    } else if (reach_short_of(w.advance_m, reach)) {
      used.advance_reach_m.reset();  // laid past it: the arm reaches farther from here
    }
    const FeedbackStep step =
        feedback_step(s_.controller,
                      est_.rod.radius_m,
                      est_.rope.diameter_m,
                      used,
                      {q->height_m, q->q_a, q->crossed, q->went_back, q->gap_m});
    w.feedback_ms = ms_since(t0);
    w.sprung = step.sprung;
    write_wrap_overlays(n);
    w.note = retry;
    append_note(w.note, step.note);
    r_.feedback = step.next;
    r_.wraps.push_back(w);
    std::ostringstream m;
    m.precision(3);
    m << "wrap " << n << ": R " << m_to_mm(w.radius_m) << " mm, L' " << m_to_mm(w.lprime_m)
      << " mm, a " << m_to_mm(w.advance_m) << " mm -> h " << m_to_mm(w.height_m) << " mm, q_a "
      << w.q_a << (w.crossed ? ", crossed" : "") << "; " << step.note;
    log(m.str());
    if (step.converged) {
      r_.finished = true;
      r_.converged = true;
      r_.wraps_to_converge = n;
      r_.stop_reason = "converged";
    } else if (step.saturated) {
      std::ostringstream why;
      why.precision(3);
      why << "advance_saturated: a = " << m_to_mm(w.advance_m) << " mm is "
          << (step.at_reach ? "the farthest a the arm could lay" : "a bound of a") << " and wrap "
          << n << " asks to move a past it (q_a " << w.q_a << (w.crossed ? ", crossed" : "")
          << "): the turns do not come tight within "
          << (step.at_reach ? "the arm's reach" : "a's bounds");
      r_.finished = true;
      r_.stop_reason = why.str();
      log("session stopped: " + r_.stop_reason);
    }
    return true;
  }

  const perception::HeldSection* held() const { return held_ ? &*held_ : nullptr; }

  const SessionSetup& s_;
  SessionRecord r_;
  std::optional<perception::HeldSection> held_;  // where the right arm holds the fixed section
  Estimates est_;
  RgbdFrame frame_;
  std::optional<planning::WrapPlanner> planner_;
};

}  // namespace

SessionRecord run_session(const SessionSetup& setup,
                          SessionRecord start,
                          const std::optional<RgbdFrame>& initial,
                          const std::optional<RgbdFrame>& current) {
  if (!setup.camera || !setup.robot) {
    start.finished = true;
    start.stop_reason = "invalid_argument: the session needs a camera and a robot";
    return start;
  }
  Runner runner(setup, std::move(start));
  return runner.run(initial, current);
}

}  // namespace ropewrap::control
