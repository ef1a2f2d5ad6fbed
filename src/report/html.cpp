#include "report/html.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ropewrap::report {

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string fixed_text(double v, int decimals) {
  if (!std::isfinite(v)) return "";
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(decimals);
  o << v;
  return o.str();
}

std::string svg_line_plot(const std::string& title,
                          const std::string& y_label,
                          const std::vector<PlotSeries>& series) {
  const double W = 360, H = 220, left = 52, right = 10, top = 28, bottom = 34;
  std::size_t n = 0;
  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : series) {
    n = std::max(n, s.values.size());
    for (double v : s.values) {
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) lo -= 1, hi += 1;
  const double pad = 0.08 * (hi - lo);
  lo -= pad, hi += pad;
  const auto X = [&](std::size_t i) {
    return left + (n > 1 ? (W - left - right) * i / (n - 1.0) : 0.5 * (W - left - right));
  };
  const auto Y = [&](double v) { return top + (H - top - bottom) * (hi - v) / (hi - lo); };
  std::ostringstream o;
  o.precision(4);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"11\">";
  o << "<text x=\"" << left << "\" y=\"16\" font-size=\"13\">" << html_escape(title) << "</text>";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right
    << "\" height=\"" << H - top - bottom << "\" fill=\"none\" stroke=\"#999\"/>";
  for (double v : {lo + pad, 0.5 * (lo + hi), hi - pad}) {
    o << "<text x=\"" << left - 4 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">" << v
      << "</text>";
    o << "<line x1=\"" << left << "\" x2=\"" << W - right << "\" y1=\"" << Y(v) << "\" y2=\""
      << Y(v) << "\" stroke=\"#eee\"/>";
  }
  for (std::size_t i = 0; i < n; ++i) {
    o << "<text x=\"" << X(i) << "\" y=\"" << H - bottom + 14 << "\" text-anchor=\"middle\">"
      << i + 1 << "</text>";
  }
  o << "<text x=\"" << 0.5 * (W + left) << "\" y=\"" << H - 4
    << "\" text-anchor=\"middle\">wrap</text>";
  o << "<text x=\"12\" y=\"" << 0.5 * H << "\" transform=\"rotate(-90 12 " << 0.5 * H
    << ")\" text-anchor=\"middle\">" << html_escape(y_label) << "</text>";
  double legend_x = W - right - 4;
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    o << "<text x=\"" << legend_x << "\" y=\"" << top + 12 << "\" text-anchor=\"end\" fill=\""
      << it->color << "\">" << html_escape(it->name) << "</text>";
    legend_x -= 8.0 * static_cast<double>(it->name.size()) + 14;
  }
  for (const PlotSeries& s : series) {
    std::ostringstream pts;
    pts.precision(5);
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      if (!std::isfinite(s.values[i])) continue;
      pts << X(i) << "," << Y(s.values[i]) << " ";
      o << "<circle cx=\"" << X(i) << "\" cy=\"" << Y(s.values[i]) << "\" r=\"3\" fill=\""
        << s.color << "\"/>";
    }
    o << "<polyline points=\"" << pts.str() << "\" fill=\"none\" stroke=\"" << s.color
      << "\" stroke-width=\"1.5\"/>";
  }
  o << "</svg>";
  return o.str();
}

}  // namespace ropewrap::report
