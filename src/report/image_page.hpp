#pragma once
// A small self-contained HTML page of images and a table of values (no scripts, no network),
// the page `make demo` opens. Images are referenced by relative path, so the page and its
// folder move together.

#include <string>
#include <utility>
#include <vector>

namespace ropewrap::report {

struct PageImage {
  std::string path;  //!< relative to the page
  std::string caption;
};

struct ImagePage {
  std::string title;
  std::string summary;                                     //!< one paragraph, plain text
  std::vector<std::pair<std::string, std::string>> table;  //!< rows of (quantity, value)
  std::vector<PageImage> images;
};

//! The page as HTML text (all text HTML-escaped).
std::string render_image_page(const ImagePage& page);

}  // namespace ropewrap::report
