// Inline SVG charts for the report: line charts with labelled axes, grouped bars, and a stacked
// bar; no script, no external file, readable in grey (lines differ in dash as well as colour).
#pragma once

#include <string>
#include <vector>

namespace romie::sim::svg {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::string colour = "#1f4fbf";
  std::string dash;  // "" solid, "6 4" dashed
};

// x and y axes with round ticks, the series as polylines, a legend when there are several
std::string line_chart(const std::string& title, const std::string& x_label, const std::string& y_label, const std::vector<Series>& series,
                       int width = 720, int height = 260);

// a pair of bars per category (a: solid, b: hatched-light), e.g. planned and driven per leg
std::string paired_bars(const std::string& title, const std::string& y_label, const std::vector<std::string>& categories,
                        const std::vector<double>& a, const std::vector<double>& b, const std::string& a_name, const std::string& b_name,
                        int width = 720, int height = 260);

// one horizontal bar split into parts (name, value), with each part's share written beside it
std::string stacked_bar(const std::string& title, const std::vector<std::pair<std::string, double>>& parts, const std::string& unit,
                        int width = 720);

// a box per group (label, values): the box from the lower to the upper quartile with the median,
// whiskers to the least and greatest value, each value's count under its label
std::string box_plot(const std::string& title, const std::string& y_label, const std::vector<std::pair<std::string, std::vector<double>>>& groups,
                     int width = 720, int height = 260);

// the q-quantile (0..1) of sorted values, linearly interpolated (NaN when there are none)
double quantile(const std::vector<double>& sorted, double q);

// text safe in HTML and SVG
std::string escape(const std::string& text);

}  // namespace romie::sim::svg
