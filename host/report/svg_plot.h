// Small SVG charts for the report: axes with ticks and labels, line and point series,
// shaded horizontal bands (state spans). Coordinates are data units; the plot maps them.
#pragma once

#include <string>
#include <vector>

namespace tactus::host::report {

struct Series {
  std::string label;
  std::string colour;  // CSS colour
  std::vector<double> x, y;
  bool points = false;  // dots instead of a polyline
  double width = 1.5;   // line width or dot radius, px
};

struct Band {  // a span of x shaded in a colour, labelled in the legend once per label
  double x0 = 0.0, x1 = 0.0;
  std::string colour, label;
};

class SvgPlot {
 public:
  SvgPlot(std::string title, std::string x_label, std::string y_label, int width = 640,
          int height = 360);
  void Add(Series s) { series_.push_back(std::move(s)); }
  void AddBand(Band b) { bands_.push_back(std::move(b)); }
  // Equal scales on both axes (a top view).
  void SetEqualAspect(bool equal) { equal_aspect_ = equal; }
  std::string Render() const;

 private:
  std::string title_, x_label_, y_label_;
  int width_, height_;
  bool equal_aspect_ = false;
  std::vector<Series> series_;
  std::vector<Band> bands_;
};

// A long series cut down to about `bins` x 2 points for drawing, keeping each bin's lowest
// and highest sample (in their order): the peak drawn is the true peak, which taking every
// n-th sample misses (issue 26). Series of at most 2 x `bins` points are kept whole.
void MinMaxDecimate(const std::vector<double>& x, const std::vector<double>& y, std::size_t bins,
                    std::vector<double>& out_x, std::vector<double>& out_y);

// Ticks at 1, 2 or 5 times a power of ten covering [lo, hi], about `count` of them.
std::vector<double> NiceTicks(double lo, double hi, int count);

// Escapes &, <, >, " for HTML and SVG text.
std::string Escape(const std::string& text);

}  // namespace tactus::host::report
