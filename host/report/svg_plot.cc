#include "host/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

namespace tactus::host::report {
namespace {

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string Label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return b;
}

}  // namespace

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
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

void MinMaxDecimate(const std::vector<double>& x, const std::vector<double>& y, std::size_t bins,
                    std::vector<double>& out_x, std::vector<double>& out_y) {
  out_x.clear();
  out_y.clear();
  const std::size_t n = std::min(x.size(), y.size());
  if (bins == 0 || n <= 2 * bins) {
    out_x.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
    out_y.assign(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n));
    return;
  }
  const std::size_t per = (n + bins - 1) / bins;
  for (std::size_t begin = 0; begin < n; begin += per) {
    const std::size_t end = std::min(n, begin + per);
    std::size_t lo = begin, hi = begin;
    for (std::size_t i = begin + 1; i < end; ++i) {
      if (y[i] < y[lo]) lo = i;
      if (y[i] > y[hi]) hi = i;
    }
    const std::size_t first = std::min(lo, hi), second = std::max(lo, hi);
    out_x.push_back(x[first]);
    out_y.push_back(y[first]);
    if (second != first) {
      out_x.push_back(x[second]);
      out_y.push_back(y[second]);
    }
  }
}

std::vector<double> NiceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || count < 1) return ticks;
  const double raw = (hi - lo) / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  const double first = std::ceil(lo / step);
  for (int k = 0; k < 1000; ++k) {
    const double t = (first + k) * step;
    if (t > hi + 1e-9 * step) break;
    ticks.push_back(t);
  }
  return ticks;
}

SvgPlot::SvgPlot(std::string title, std::string x_label, std::string y_label, int width, int height)
    : title_(std::move(title)),
      x_label_(std::move(x_label)),
      y_label_(std::move(y_label)),
      width_(width),
      height_(height) {}

std::string SvgPlot::Render() const {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const Series& s : series_) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  }
  if (!(x1 >= x0)) x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double pad_x = 0.04 * (x1 - x0), pad_y = 0.06 * (y1 - y0);
  x0 -= pad_x, x1 += pad_x, y0 -= pad_y, y1 += pad_y;
  const double left = 64, right = 16, top = 30, bottom = 46;
  const double pw = width_ - left - right, ph = height_ - top - bottom;
  if (equal_aspect_) {  // widen the narrower range so one unit is as long on both axes
    const double scale = std::max((x1 - x0) / pw, (y1 - y0) / ph);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * scale * pw, x1 = cx + 0.5 * scale * pw;
    y0 = cy - 0.5 * scale * ph, y1 = cy + 0.5 * scale * ph;
  }
  auto px = [&](double x) { return left + (x - x0) / (x1 - x0) * pw; };
  auto py = [&](double y) { return top + (1.0 - (y - y0) / (y1 - y0)) * ph; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\"" << height_
    << "\" viewBox=\"0 0 " << width_ << ' ' << height_
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << Num(left) << "\" y=\"18\" font-size=\"13\" font-weight=\"bold\">"
    << Escape(title_) << "</text>\n";
  for (const Band& b : bands_) {
    const double a = std::max(px(b.x0), left), c = std::min(px(b.x1), left + pw);
    if (c <= a) continue;
    o << "<rect x=\"" << Num(a) << "\" y=\"" << Num(top) << "\" width=\"" << Num(c - a)
      << "\" height=\"" << Num(ph) << "\" fill=\"" << b.colour << "\" opacity=\"0.25\"/>\n";
  }
  o << "<g stroke=\"#ddd\" stroke-width=\"1\">\n";
  for (double t : NiceTicks(x0, x1, 8)) {
    o << "<line x1=\"" << Num(px(t)) << "\" y1=\"" << Num(top) << "\" x2=\"" << Num(px(t))
      << "\" y2=\"" << Num(top + ph) << "\"/>\n";
  }
  for (double t : NiceTicks(y0, y1, 6)) {
    o << "<line x1=\"" << Num(left) << "\" y1=\"" << Num(py(t)) << "\" x2=\"" << Num(left + pw)
      << "\" y2=\"" << Num(py(t)) << "\"/>\n";
  }
  o << "</g>\n<g fill=\"#333\">\n";
  for (double t : NiceTicks(x0, x1, 8)) {
    o << "<text x=\"" << Num(px(t)) << "\" y=\"" << Num(top + ph + 14)
      << "\" text-anchor=\"middle\">" << Label(t) << "</text>\n";
  }
  for (double t : NiceTicks(y0, y1, 6)) {
    o << "<text x=\"" << Num(left - 6) << "\" y=\"" << Num(py(t) + 4) << "\" text-anchor=\"end\">"
      << Label(t) << "</text>\n";
  }
  o << "<text x=\"" << Num(left + pw / 2) << "\" y=\"" << Num(height_ - 8.0)
    << "\" text-anchor=\"middle\">" << Escape(x_label_) << "</text>\n"
    << "<text transform=\"translate(14," << Num(top + ph / 2) << ") rotate(-90)\" "
    << "text-anchor=\"middle\">" << Escape(y_label_) << "</text>\n</g>\n"
    << "<rect x=\"" << Num(left) << "\" y=\"" << Num(top) << "\" width=\"" << Num(pw)
    << "\" height=\"" << Num(ph) << "\" fill=\"none\" stroke=\"#888\"/>\n";
  for (const Series& s : series_) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.points) {
      o << "<g fill=\"" << s.colour << "\">";
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        o << "<circle cx=\"" << Num(px(s.x[i])) << "\" cy=\"" << Num(py(s.y[i])) << "\" r=\""
          << Num(s.width) << "\"/>";
      }
      o << "</g>\n";
    } else {
      o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"" << Num(s.width)
        << "\" points=\"";
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        o << Num(px(s.x[i])) << ',' << Num(py(s.y[i])) << ' ';
      }
      o << "\"/>\n";
    }
  }
  // Legend: the series, then each band label once.
  double ly = top + 12;
  std::set<std::string> seen;
  auto legend = [&](const std::string& colour, const std::string& label) {
    o << "<rect x=\"" << Num(left + pw - 150) << "\" y=\"" << Num(ly - 8)
      << "\" width=\"10\" height=\"10\" fill=\"" << colour << "\"/><text x=\""
      << Num(left + pw - 136) << "\" y=\"" << Num(ly + 1) << "\">" << Escape(label) << "</text>\n";
    ly += 14;
  };
  for (const Series& s : series_) {
    if (!s.label.empty()) legend(s.colour, s.label);
  }
  for (const Band& b : bands_) {
    if (!b.label.empty() && seen.insert(b.label).second) legend(b.colour, b.label);
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace tactus::host::report
