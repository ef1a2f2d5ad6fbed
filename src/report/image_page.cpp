#include "report/image_page.hpp"

#include <sstream>

#include "report/html.hpp"

namespace ropewrap::report {

std::string render_image_page(const ImagePage& page) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
    << html_escape(page.title)
    << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1400px}"
       "table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:4px "
       "10px;text-align:left}"
       "figure{display:inline-block;margin:0 1em 1em 0}img{max-width:640px;border:1px solid #ccc}"
       "figcaption{font-size:90%;color:#333}</style></head><body>\n";
  h << "<h1>" << html_escape(page.title) << "</h1>\n<p>" << html_escape(page.summary) << "</p>\n";
  if (!page.table.empty()) {
    h << "<table>\n";
    for (const auto& [k, v] : page.table)
      h << "<tr><th>" << html_escape(k) << "</th><td>" << html_escape(v) << "</td></tr>\n";
    h << "</table>\n";
  }
  for (const PageImage& img : page.images) {
    h << "<figure><img src=\"" << html_escape(img.path) << "\" alt=\"" << html_escape(img.caption)
      << "\"><figcaption>" << html_escape(img.caption) << "</figcaption></figure>\n";
  }
  h << "</body></html>\n";
  return h.str();
}

}  // namespace ropewrap::report
