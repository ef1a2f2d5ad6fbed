#include "core/result.hpp"

#include <gtest/gtest.h>

namespace ropewrap {
namespace {

Result<int> half(int v) {
  if (v % 2)
    return make_error(ErrorCode::kInvalidArgument,
                      "value " + std::to_string(v) + " is odd, expected even");
  return v / 2;
}

TEST(Result, HoldsValueOnSuccess) {
  const auto r = half(8);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value(), 4);
}

TEST(Result, HoldsErrorWithCodeAndMessage) {
  const auto r = half(7);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::kInvalidArgument);
  EXPECT_EQ(r.error().brief(), "invalid_argument: value 7 is odd, expected even");
}

TEST(Result, StatusDefaultsToSuccess) {
  const Status s;
  EXPECT_TRUE(s.ok());
  const Status bad = make_error(ErrorCode::kIoError, "disk full");
  EXPECT_FALSE(bad.ok());
  EXPECT_STREQ(to_string(bad.error().code), "io_error");
}

TEST(ResultDeathTest, ValueOfAnErrorAborts) {
  EXPECT_DEATH((void)half(3).value(),
               "Result::value\\(\\) on an error: invalid_argument: value 3 is odd");
}

}  // namespace
}  // namespace ropewrap
