#include "report/image_page.hpp"

#include <gtest/gtest.h>

namespace ropewrap::report {
namespace {

TEST(ImagePage, ListsImagesAndEscapesText) {
  ImagePage page;
  page.title = "wrap <1>";
  page.table = {{"gap", "1.5 mm & rising"}};
  page.images = {{"after/color.png", "after \"release\""}};
  const std::string html = render_image_page(page);
  EXPECT_NE(html.find("<title>wrap &lt;1&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"after/color.png\""), std::string::npos);
  EXPECT_NE(html.find("1.5 mm &amp; rising"), std::string::npos);
  EXPECT_NE(html.find("after &quot;release&quot;"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // opens with no network
}

}  // namespace
}  // namespace ropewrap::report
