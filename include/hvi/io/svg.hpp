#pragma once
/// \file
/// A picture of the particles of a 2D solver as an SVG file: one dot per
/// particle, one colour per body, with a frame, millimetre ticks, a legend
/// and a title. For axisymmetric scenes (x[0] = z, x[1] = r) the picture is
/// the cross-section through the axis: every particle is drawn at +r and -r.
/// No dependency; any web browser shows the file.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "hvi/io/atomic_file.hpp"

namespace hvi::io {

/// What `write_svg_cross_section` draws.
struct svg_options {
  std::string title;             ///< text at the top
  bool mirror = true;            ///< draw every particle also at -x[1] (axisymmetric cross-section)
  double width_px = 1200;        ///< picture width [px]; the height follows the aspect ratio
  /// Drawing window [m] (x[0] from lo0 to hi0, x[1] from lo1 to hi1); NaN:
  /// the particles' bounding box (with mirror, symmetric about x[1] = 0).
  double lo0 = std::numeric_limits<double>::quiet_NaN(), hi0 = lo0, lo1 = lo0, hi1 = lo0;
  bool skip_massless = true;     ///< leave out particles of zero mass (frozen by the solver)
};

namespace detail {
/// Escapes &, <, > and quotes for SVG text.
inline std::string svg_escape(const std::string& t) {
  std::string r;
  for (char c : t) {
    if (c == '&') r += "&amp;";
    else if (c == '<') r += "&lt;";
    else if (c == '>') r += "&gt;";
    else if (c == '"') r += "&quot;";
    else r += c;
  }
  return r;
}
}  // namespace detail

/// Writes the particles of a 2D solver (D == 2) as an SVG picture to `path`
/// (atomically). `names[k]` labels body k in the legend (a body without a
/// name gets its index). Particles outside the window are not drawn.
template <class Solver>
void write_svg_cross_section(const std::filesystem::path& path, const Solver& s, const std::vector<std::string>& names,
                             const svg_options& o = {}) {
  static_assert(Solver::D == 2, "write_svg_cross_section draws 2D scenes");
  // Body colours (colour-blind-safe palette of Wong 2011, Nature Methods 8:441).
  static constexpr std::array<const char*, 8> colour{"#D55E00", "#7f7f7f", "#E69F00", "#0072B2",
                                                     "#009E73", "#CC79A7", "#56B4E9", "#000000"};
  struct dot {
    double z, r, size;
    std::size_t body;
  };
  std::vector<dot> d;
  std::size_t n_bodies = 0;
  s.for_each_body([&](const auto& b, std::size_t k) {
    n_bodies = std::max(n_bodies, k + 1);
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (o.skip_massless && !(b.m[i] > 0.0)) continue;
      d.push_back({b.x[i][0], b.x[i][1], b.h[i], k});
    }
  });
  double lo0 = o.lo0, hi0 = o.hi0, lo1 = o.lo1, hi1 = o.hi1;
  if (std::isnan(lo0) || std::isnan(hi0) || std::isnan(lo1) || std::isnan(hi1)) {
    lo0 = lo1 = std::numeric_limits<double>::infinity();
    hi0 = hi1 = -lo0;
    for (const auto& p : d) {
      lo0 = std::min(lo0, p.z);
      hi0 = std::max(hi0, p.z);
      lo1 = std::min(lo1, o.mirror ? -std::abs(p.r) : p.r);
      hi1 = std::max(hi1, o.mirror ? std::abs(p.r) : p.r);
    }
    if (d.empty()) lo0 = lo1 = -1e-3, hi0 = hi1 = 1e-3;
    const double pad = 0.03 * std::max(hi0 - lo0, hi1 - lo1) + 1e-6;
    lo0 -= pad, hi0 += pad, lo1 -= pad, hi1 += pad;
  }
  const double margin = 60, legend = 28.0 * static_cast<double>(n_bodies > 0 ? 1 : 0);
  const double plot_w = o.width_px - 2 * margin;
  const double scale = plot_w / (hi0 - lo0);  // px per m, equal on both axes
  const double plot_h = (hi1 - lo1) * scale;
  const double height = plot_h + 2 * margin + legend;
  auto X = [&](double z) { return margin + (z - lo0) * scale; };
  auto Y = [&](double r) { return margin + legend + (hi1 - r) * scale; };
  write_atomically(path, [&](std::ostream& out) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                  "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"13\">\n",
                  o.width_px, height, o.width_px, height);
    out << buf << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    out << "<text x=\"" << margin << "\" y=\"22\" font-size=\"16\">" << detail::svg_escape(o.title) << "</text>\n";
    // Legend.
    for (std::size_t k = 0; k < n_bodies; ++k) {
      const std::string name = k < names.size() ? names[k] : std::to_string(k);
      const double lx = margin + 170.0 * static_cast<double>(k);
      std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\"/>", lx + 5, 42.0,
                    colour[k % colour.size()]);
      out << buf << "<text x=\"" << lx + 15 << "\" y=\"47\">" << detail::svg_escape(name) << "</text>\n";
    }
    // Frame and millimetre ticks (a step of 1, 2, 5, 10, ... mm giving 5-12 ticks).
    std::snprintf(buf, sizeof buf,
                  "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"black\"/>\n",
                  margin, margin + legend, plot_w, plot_h);
    out << buf;
    auto tick_step = [](double span_mm) {
      for (double step : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0})
        if (span_mm / step <= 12) return step;
      return 1000.0;
    };
    const double st0 = tick_step((hi0 - lo0) * 1e3), st1 = tick_step((hi1 - lo1) * 1e3);
    for (double t = std::ceil(lo0 * 1e3 / st0) * st0; t <= hi0 * 1e3; t += st0) {
      std::snprintf(buf, sizeof buf,
                    "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>"
                    "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%g</text>\n",
                    X(t * 1e-3), margin + legend + plot_h, X(t * 1e-3), margin + legend + plot_h + 5, X(t * 1e-3),
                    margin + legend + plot_h + 20, std::abs(t) < 1e-9 ? 0.0 : t);
      out << buf;
    }
    for (double t = std::ceil(lo1 * 1e3 / st1) * st1; t <= hi1 * 1e3; t += st1) {
      std::snprintf(buf, sizeof buf,
                    "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>"
                    "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n",
                    margin - 5, Y(t * 1e-3), margin, Y(t * 1e-3), margin - 8, Y(t * 1e-3) + 4,
                    std::abs(t) < 1e-9 ? 0.0 : t);
      out << buf;
    }
    std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s [mm]</text>\n",
                  margin + plot_w / 2, height - 8, o.mirror ? "z" : "x[0]");
    out << buf;
    std::snprintf(buf, sizeof buf,
                  "<text x=\"16\" y=\"%.1f\" text-anchor=\"middle\" transform=\"rotate(-90 16 %.1f)\">%s [mm]</text>\n",
                  margin + legend + plot_h / 2, margin + legend + plot_h / 2, o.mirror ? "r" : "x[1]");
    out << buf;
    // Particles, one group per body, clipped to the frame.
    out << "<clipPath id=\"f\"><rect x=\"" << margin << "\" y=\"" << margin + legend << "\" width=\"" << plot_w
        << "\" height=\"" << plot_h << "\"/></clipPath>\n<g clip-path=\"url(#f)\">\n";
    for (std::size_t k = 0; k < n_bodies; ++k) {
      out << "<g fill=\"" << colour[k % colour.size()] << "\">\n";
      for (const auto& p : d) {
        if (p.body != k || p.z < lo0 || p.z > hi0) continue;
        const double rad = std::clamp(0.5 * p.size * scale, 0.6, 6.0);
        for (int side = 0; side < (o.mirror ? 2 : 1); ++side) {
          const double r = side == 0 ? p.r : -p.r;
          if (r < lo1 || r > hi1) continue;
          std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\"/>\n", X(p.z), Y(r), rad);
          out << buf;
        }
      }
      out << "</g>\n";
    }
    out << "</g>\n</svg>\n";
  });
}

}  // namespace hvi::io
