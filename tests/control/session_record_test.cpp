// session.json: what a resumed session reads back is what was written.

#include "control/session_record.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace ropewrap::control {
namespace {

TEST(SessionRecord, RoundTripsThroughJson) {
  SessionRecord r;
  r.scenario = "rod1_rope1";
  r.seed = 7;
  r.rod_radius_m = 0.02099;
  r.rod_center_m = {0.45, -0.04, 0.4};
  r.hue_lo = 175.9;
  r.hue_hi = 4.86;
  r.feedback = {0.0265, 0.0132, 0.164, true, 0.02, -0.0168, -0.025, 0.0212, true};
  r.captures = 4;
  r.unwraps = 1;
  WrapRecord w;
  w.index = 1;
  w.advance_m = 0.02;
  w.height_m = 0.0029;
  w.note = "h 2.9 mm <= t_R";
  w.execution_s = 17.71;
  w.truth = TruthSample{0.0019, 0.0001, 0.0038, 0.009, 9.71, false};
  r.wraps.push_back(w);
  WrapRecord w2 = w;
  w2.index = 2;
  w2.truth.reset();
  w2.sprung = true;  // the next wrap unwraps it: a resumed session must know
  r.wraps.push_back(w2);
  auto back = session_from_json(session_to_json(r));
  ASSERT_TRUE(back.ok()) << back.error().brief();
  EXPECT_EQ(session_to_json(back.value()), session_to_json(r));
  EXPECT_EQ(back->feedback.q_a_prev, 0.164);
  EXPECT_EQ(back->feedback.advance_open_m, 0.02);
  EXPECT_EQ(back->feedback.advance_back_m, -0.0168);
  EXPECT_EQ(back->feedback.advance_reach_m, -0.025);
  EXPECT_EQ(back->feedback.advance_bracket_radius_m, 0.0212);
  EXPECT_TRUE(back->feedback.radius_min_asked);
  EXPECT_EQ(back->wraps[0].execution_s, 17.71);
  EXPECT_TRUE(back->wraps[0].truth.has_value());
  EXPECT_FALSE(back->wraps[1].truth.has_value());
  EXPECT_FALSE(back->wraps[0].sprung);
  EXPECT_TRUE(back->wraps[1].sprung);
}

// The keys added since the first session files: the arm's reach, a wrap's robot time, the R the
// advance's bracket was seen at, whether R's lower bound was asked.
TEST(SessionRecord, AFileWrittenBeforeTheLaterKeysReadsAsNoneOfThem) {
  SessionRecord r;
  r.feedback.advance_reach_m = -0.025;
  r.feedback.advance_bracket_radius_m = 0.0212;
  r.feedback.radius_min_asked = true;
  WrapRecord w;
  w.execution_s = 17.71;
  r.wraps.push_back(w);
  auto j = nlohmann::json::parse(session_to_json(r));
  for (const char* key : {"advance_reach_m", "advance_bracket_radius_m", "radius_min_asked"})
    j["feedback"].erase(key);
  j["wraps"][0].erase("execution_s");
  auto back = session_from_json(j.dump());
  ASSERT_TRUE(back.ok()) << back.error().brief();
  EXPECT_FALSE(back->feedback.advance_reach_m.has_value());
  EXPECT_FALSE(back->feedback.advance_bracket_radius_m.has_value());
  EXPECT_FALSE(back->feedback.radius_min_asked);
  ASSERT_EQ(back->wraps.size(), 1u);
  EXPECT_FALSE(back->wraps[0].execution_s.has_value());
}

TEST(SessionRecord, ACorruptFileIsAParseErrorNamingTheProblem) {
  auto bad = session_from_json("{\"scenario\": \"x\"");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kParseError);
  auto missing = session_from_json("{\"scenario\": \"x\", \"seed\": 1}");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("finished"), std::string::npos) << missing.error().brief();
}

}  // namespace
}  // namespace ropewrap::control
