#pragma once
// SessionRecord: everything a wrapping session has learnt and measured so far — the estimates,
// the controller's state, one WrapRecord per wrap — written atomically after every wrap as
// session.json, so a killed session resumes from its last completed wrap (`ropewrap sim
// --resume`). result.json (DESIGN §3.3) is written from it by src/report.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/feedback.hpp"
#include "core/result.hpp"

namespace ropewrap::control {

//! The simulator's ground truth after a wrap (evaluation only: the session never acts on it).
struct TruthSample {
  std::optional<double> gap_m, gap_at_front_m, sag_m, pitch_m;
  double winding_rad{0};
  bool crossed{false};
};

struct WrapRecord {
  int index{0};  //!< 1-based
  double advance_m{0}, radius_m{0}, lprime_m{0};
  double axial_origin_m{0};  //!< rod-frame y of the spiral's start (the grasped section's)
  double height_px{0}, height_m{0}, q_a{0}, gap_m{0};  //!< measured by perception
  bool crossed{false};
  bool went_back{false};  //!< the last turn lay on the fixed section's side of earlier ones
  bool sprung{false};     //!< the feedback found the turn sprang off its helix
  std::optional<TruthSample> truth;
  double grasp_ms{0}, motion_ms{0}, feedback_ms{0}, sim_wall_s{0};
  //! The robot's time (Robot::clock_s) from the first motion to the last, a lost rope's unwrap
  //! and rerun included [s]; none in the session files of the version before it.
  std::optional<double> execution_s;
  bool unwrapped_before{false};  //!< the rope was reset to its initial drape before this wrap
  int pairs_rejected{0};         //!< (R, L′) pairs the search rejected
  std::string note;              //!< the controller's update, in words
};

struct SessionRecord {
  std::string scenario;
  std::uint64_t seed{0};
  bool finished{false};
  bool converged{false};
  std::optional<int> wraps_to_converge;
  std::string stop_reason;  //!< "converged", "max_wraps", or "<error code>: <message>"
  // estimates (perception's)
  double rod_radius_m{0}, rod_length_m{0};
  Eigen::Vector3d rod_center_m{0, 0, 0}, rod_axis{0, 1, 0};
  double rope_diameter_m{0}, rope_diameter_px{0}, hue_lo{0}, hue_hi{0};
  double rod_ms{0}, rope_ms{0};
  FeedbackState feedback;  //!< the parameters for the next wrap
  std::vector<WrapRecord> wraps;
  int wraps_since_unwrap{0};
  int unwraps{0};
  int captures{0};  //!< frames taken so far (the simulated camera's noise seeds follow it)
};

//! The name of wrap `n`'s frame ("wrap_01"): the session gives frames these names, the output
//! folder holds them as folders of that name, and the report links them.
std::string wrap_frame_name(int n);

std::string session_to_json(const SessionRecord& record);
//! Error: kParseError naming the key that is missing or of the wrong type.
Result<SessionRecord> session_from_json(const std::string& text);

}  // namespace ropewrap::control
