#pragma once
// HTML helpers shared by the report pages.

#include <string>
#include <vector>

namespace ropewrap::report {

//! `s` with & < > " escaped.
std::string html_escape(const std::string& s);

//! `v` with `decimals` digits after the point ("18.67"); "" for NaN or infinity (a table's empty
//! cell).
std::string fixed_text(double v, int decimals);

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
