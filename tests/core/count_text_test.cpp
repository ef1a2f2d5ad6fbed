#include "core/count_text.hpp"

#include <gtest/gtest.h>

namespace ropewrap {
namespace {

TEST(CountText, TheNounIsPluralUnlessTheCountIsOne) {
  EXPECT_EQ(count_text(1, "wrap"), "1 wrap");
  EXPECT_EQ(count_text(0, "wrap"), "0 wraps");
  EXPECT_EQ(count_text(8, "wrap"), "8 wraps");
}

}  // namespace
}  // namespace ropewrap
