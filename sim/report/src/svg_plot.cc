#include "sim/report/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace romie::sim::svg {

namespace {

// round tick steps (1, 2, 5 x 10^k) giving about `n` ticks over [lo, hi]
double tick_step(double lo, double hi, int n = 6) {
  const double raw = std::max(1e-12, (hi - lo) / n), decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

std::string num(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", v);
  return s;
}

std::string tick_label(double v) {
  char s[32];
  if (std::abs(v) >= 1e4 || (std::abs(v) < 1e-3 && v != 0)) std::snprintf(s, sizeof s, "%.3g", v);
  else std::snprintf(s, sizeof s, "%g", std::round(v * 1000) / 1000);
  return s;
}

const char* kColours[] = {"#1f4fbf", "#d9531e", "#1a8a3a", "#7a3ea1", "#555555", "#b8860b"};

}  // namespace

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string line_chart(const std::string& title, const std::string& x_label, const std::string& y_label, const std::vector<Series>& series,
                       int width, int height) {
  double x0 = 1e300, x1 = -1e300, y0 = 0, y1 = -1e300;
  for (const Series& s : series)
    for (std::size_t k = 0; k < s.x.size(); ++k) x0 = std::min(x0, s.x[k]), x1 = std::max(x1, s.x[k]), y0 = std::min(y0, s.y[k]), y1 = std::max(y1, s.y[k]);
  if (x0 > x1) x0 = 0, x1 = 1;
  if (y1 <= y0) y1 = y0 + 1;
  if (x1 <= x0) x1 = x0 + 1;
  const double ys = tick_step(y0, y1), xs = tick_step(x0, x1);
  y1 = std::ceil(y1 / ys) * ys;
  const int left = 64, right = 16, top = 28, bottom = 44, pw = width - left - right, ph = height - top - bottom;
  const auto X = [&](double v) { return left + (v - x0) / (x1 - x0) * pw; };
  const auto Y = [&](double v) { return top + ph - (v - y0) / (y1 - y0) * ph; };
  std::ostringstream o;
  o << "<svg width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " " << height
    << "\" role=\"img\" aria-label=\"" << escape(title) << "\" font-family=\"sans-serif\" font-size=\"12\">";
  o << "<text x=\"" << left << "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" << escape(title) << "</text>";
  for (double v = std::ceil(y0 / ys) * ys; v <= y1 + ys * 1e-9; v += ys)
    o << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << num(Y(v)) << "\" y2=\"" << num(Y(v)) << "\" stroke=\"#ddd\"/><text x=\""
      << left - 6 << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">" << tick_label(v) << "</text>";
  for (double v = std::ceil(x0 / xs) * xs; v <= x1 + xs * 1e-9; v += xs)
    o << "<line x1=\"" << num(X(v)) << "\" x2=\"" << num(X(v)) << "\" y1=\"" << top + ph << "\" y2=\"" << top + ph + 4 << "\" stroke=\"#333\"/><text x=\""
      << num(X(v)) << "\" y=\"" << top + ph + 17 << "\" text-anchor=\"middle\">" << tick_label(v) << "</text>";
  o << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << top + ph << "\" y2=\"" << top + ph << "\" stroke=\"#333\"/>";
  o << "<line x1=\"" << left << "\" x2=\"" << left << "\" y1=\"" << top << "\" y2=\"" << top + ph << "\" stroke=\"#333\"/>";
  o << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 8 << "\" text-anchor=\"middle\">" << escape(x_label) << "</text>";
  o << "<text transform=\"translate(14," << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << escape(y_label) << "</text>";
  for (const Series& s : series) {
    o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"1.6\"" << (s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"")
      << " points=\"";
    for (std::size_t k = 0; k < s.x.size(); ++k) o << num(X(s.x[k])) << "," << num(Y(s.y[k])) << " ";
    o << "\"/>";
  }
  if (series.size() > 1)
    for (std::size_t k = 0; k < series.size(); ++k) {
      const int lx = left + pw - 170, ly = top + 8 + static_cast<int>(k) * 16;
      o << "<line x1=\"" << lx << "\" x2=\"" << lx + 24 << "\" y1=\"" << ly << "\" y2=\"" << ly << "\" stroke=\"" << series[k].colour
        << "\" stroke-width=\"2\"" << (series[k].dash.empty() ? "" : " stroke-dasharray=\"" + series[k].dash + "\"") << "/><text x=\"" << lx + 30
        << "\" y=\"" << ly + 4 << "\">" << escape(series[k].name) << "</text>";
    }
  o << "</svg>";
  return o.str();
}

std::string paired_bars(const std::string& title, const std::string& y_label, const std::vector<std::string>& cats, const std::vector<double>& a,
                        const std::vector<double>& b, const std::string& a_name, const std::string& b_name, int width, int height) {
  double y1 = 1;
  for (double v : a) y1 = std::max(y1, v);
  for (double v : b) y1 = std::max(y1, v);
  const double ys = tick_step(0, y1);
  y1 = std::ceil(y1 / ys) * ys;
  const int left = 64, right = 16, top = 44, bottom = 44, pw = width - left - right, ph = height - top - bottom;
  const double slot = cats.empty() ? pw : static_cast<double>(pw) / cats.size(), bw = std::max(1.0, slot * 0.38);
  const auto Y = [&](double v) { return top + ph - v / y1 * ph; };
  std::ostringstream o;
  o << "<svg width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " " << height
    << "\" role=\"img\" aria-label=\"" << escape(title) << "\" font-family=\"sans-serif\" font-size=\"12\">";
  o << "<text x=\"" << left << "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" << escape(title) << "</text>";
  o << "<rect x=\"" << left << "\" y=\"26\" width=\"12\" height=\"10\" fill=\"" << kColours[0] << "\"/><text x=\"" << left + 16 << "\" y=\"35\">"
    << escape(a_name) << "</text>";
  const int bx = left + 40 + 7 * static_cast<int>(a_name.size());  // past the first entry's text (about 7 px a character)
  o << "<rect x=\"" << bx << "\" y=\"26\" width=\"12\" height=\"10\" fill=\"#f3b38f\" stroke=\"" << kColours[1] << "\"/><text x=\"" << bx + 16
    << "\" y=\"35\">" << escape(b_name) << "</text>";
  for (double v = 0; v <= y1 + ys * 1e-9; v += ys)
    o << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << num(Y(v)) << "\" y2=\"" << num(Y(v)) << "\" stroke=\"#ddd\"/><text x=\""
      << left - 6 << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">" << tick_label(v) << "</text>";
  const std::size_t label_every = std::max<std::size_t>(1, cats.size() / 25);
  for (std::size_t k = 0; k < cats.size(); ++k) {
    const double x = left + k * slot + slot / 2;
    o << "<rect x=\"" << num(x - bw) << "\" y=\"" << num(Y(a[k])) << "\" width=\"" << num(bw) << "\" height=\"" << num(top + ph - Y(a[k]))
      << "\" fill=\"" << kColours[0] << "\"/>";
    o << "<rect x=\"" << num(x) << "\" y=\"" << num(Y(b[k])) << "\" width=\"" << num(bw) << "\" height=\"" << num(top + ph - Y(b[k]))
      << "\" fill=\"#f3b38f\" stroke=\"" << kColours[1] << "\"/>";
    if (k % label_every == 0)
      o << "<text x=\"" << num(x) << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">" << escape(cats[k]) << "</text>";
  }
  o << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << top + ph << "\" y2=\"" << top + ph << "\" stroke=\"#333\"/>";
  o << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 8 << "\" text-anchor=\"middle\">leg</text>";
  o << "<text transform=\"translate(14," << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << escape(y_label) << "</text></svg>";
  return o.str();
}

std::string stacked_bar(const std::string& title, const std::vector<std::pair<std::string, double>>& parts, const std::string& unit, int width) {
  double total = 0;
  for (const auto& p : parts) total += std::max(0.0, p.second);
  const int left = 16, bar_w = width - 2 * left, height = 60 + 18 * static_cast<int>(parts.size());
  std::ostringstream o;
  o << "<svg width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " " << height
    << "\" role=\"img\" aria-label=\"" << escape(title) << "\" font-family=\"sans-serif\" font-size=\"12\">";
  o << "<text x=\"" << left << "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" << escape(title) << "</text>";
  double x = left;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const double w = total > 0 ? std::max(0.0, parts[k].second) / total * bar_w : 0;
    o << "<rect x=\"" << num(x) << "\" y=\"28\" width=\"" << num(w) << "\" height=\"18\" fill=\"" << kColours[k % 6] << "\" opacity=\""
      << (k % 2 ? "0.55" : "1") << "\"/>";
    x += w;
    char share[96];
    std::snprintf(share, sizeof share, "%.0f %s (%.1f %%)", parts[k].second, unit.c_str(), total > 0 ? 100 * parts[k].second / total : 0.0);
    const int ly = 64 + 18 * static_cast<int>(k);
    o << "<rect x=\"" << left << "\" y=\"" << ly - 10 << "\" width=\"12\" height=\"12\" fill=\"" << kColours[k % 6] << "\" opacity=\""
      << (k % 2 ? "0.55" : "1") << "\"/><text x=\"" << left + 18 << "\" y=\"" << ly << "\">" << escape(parts[k].first) << ": " << share << "</text>";
  }
  o << "</svg>";
  return o.str();
}

double quantile(const std::vector<double>& v, double q) {
  if (v.empty()) return std::nan("");
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

std::string box_plot(const std::string& title, const std::string& y_label, const std::vector<std::pair<std::string, std::vector<double>>>& groups,
                     int width, int height) {
  double y0 = 1e300, y1 = -1e300;
  for (const auto& g : groups)
    for (double v : g.second) y0 = std::min(y0, v), y1 = std::max(y1, v);
  if (y0 > y1) y0 = 0, y1 = 1;
  if (y1 - y0 < 1e-9) y0 -= 1, y1 += 1;
  const double ys = tick_step(y0, y1);
  y0 = std::floor(y0 / ys) * ys, y1 = std::ceil(y1 / ys) * ys;
  const double left = 70, right = 20, top = 30, bottom = 56, pw = width - left - right, ph = height - top - bottom;
  const auto Y = [&](double v) { return top + ph * (1 - (v - y0) / (y1 - y0)); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " " << height
    << "\" role=\"img\" aria-label=\"" << escape(title) << "\" font-family=\"sans-serif\" font-size=\"12\">";
  o << "<text x=\"" << left << "\" y=\"18\" font-weight=\"bold\">" << escape(title) << "</text>";
  for (double v = y0; v <= y1 + ys / 2; v += ys)
    o << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << num(Y(v)) << "\" y2=\"" << num(Y(v)) << "\" stroke=\"#ddd\"/><text x=\""
      << left - 6 << "\" y=\"" << num(Y(v) + 4) << "\" text-anchor=\"end\">" << tick_label(v) << "</text>";
  o << "<text transform=\"translate(14," << num(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\">" << escape(y_label) << "</text>";
  const double slot = pw / std::max<std::size_t>(1, groups.size()), bw = std::min(60.0, slot * 0.5);
  for (std::size_t k = 0; k < groups.size(); ++k) {
    std::vector<double> v = groups[k].second;
    std::sort(v.begin(), v.end());
    const double cx = left + slot * (static_cast<double>(k) + 0.5);
    o << "<text x=\"" << num(cx) << "\" y=\"" << num(top + ph + 18) << "\" text-anchor=\"middle\">" << escape(groups[k].first) << "</text>";
    o << "<text x=\"" << num(cx) << "\" y=\"" << num(top + ph + 34) << "\" text-anchor=\"middle\" fill=\"#555\">n = " << v.size() << "</text>";
    if (v.empty()) continue;
    const double q1 = Y(quantile(v, 0.25)), med = Y(quantile(v, 0.5)), q3 = Y(quantile(v, 0.75));
    o << "<line x1=\"" << num(cx) << "\" x2=\"" << num(cx) << "\" y1=\"" << num(Y(v.front())) << "\" y2=\"" << num(Y(v.back()))
      << "\" stroke=\"#333\"/>";
    for (double w : {v.front(), v.back()})
      o << "<line x1=\"" << num(cx - bw / 4) << "\" x2=\"" << num(cx + bw / 4) << "\" y1=\"" << num(Y(w)) << "\" y2=\"" << num(Y(w)) << "\" stroke=\"#333\"/>";
    o << "<rect x=\"" << num(cx - bw / 2) << "\" y=\"" << num(q3) << "\" width=\"" << num(bw) << "\" height=\"" << num(std::max(1.0, q1 - q3))
      << "\" fill=\"#c9d6f2\" stroke=\"#1f4fbf\"/><line x1=\"" << num(cx - bw / 2) << "\" x2=\"" << num(cx + bw / 2) << "\" y1=\"" << num(med)
      << "\" y2=\"" << num(med) << "\" stroke=\"#000\" stroke-width=\"3\"/>";
  }
  o << "</svg>";
  return o.str();
}

}  // namespace romie::sim::svg
