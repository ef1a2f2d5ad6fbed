#pragma once
// HTML helpers shared by the report pages.

#include <cstddef>
#include <string>
#include <vector>

namespace ropewrap::report {

//! `s` with & < > " escaped.
std::string html_escape(const std::string& s);

//! `v` with `decimals` digits after the point ("18.67"); "" for NaN or infinity (a table's empty
//! cell).
std::string fixed_text(double v, int decimals);

//! `n` and `noun`, the noun plural unless n is 1 ("1 wrap", "3 wraps"); `noun` takes an "s".
std::string count_text(std::size_t n, const std::string& noun);

struct PlotSeries {
  std::string name;
  std::string color;           //!< CSS colour
  std::vector<double> values;  //!< one per x; NaN = no point
};

//! An inline SVG line plot (no scripts): x = 1..n (the wrap index), one polyline and points per
//! series, the y range padded to the data, a legend, axis ticks at the first, middle and last y.
std::string svg_line_plot(const std::string& title,
                          const std::string& y_label,
                          const std::vector<PlotSeries>& series);

}  // namespace ropewrap::report
