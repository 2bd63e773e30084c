#include "src/results/report_svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "src/results/plot_math.hpp"

namespace heddle::results {

namespace {

std::string attr(double v) {
  return fmt(v, 6);
}

/// Every k-th label so that labels are at least `min_px` apart on a span of `px` for `count` items.
int label_stride(int count, double px, double min_px) {
  if (count <= 0) return 1;
  return std::max(1, static_cast<int>(std::ceil(min_px * count / std::max(px, 1.0))));
}

struct Frame {  // plot area inside a panel, and the data ranges it maps
  double left, top, width, height, x0, x1, y0, y1;
  double x(double v) const { return left + (v - x0) / (x1 - x0) * width; }
  double y(double v) const { return top + (y1 - v) / (y1 - y0) * height; }
};

std::string effort_panel(const EffortTable& t, const RunSummary& s, int k, const Frame& f, double w, double h,
                         const std::vector<double>& ticks) {
  const int n = t.steps();
  const std::vector<double>& force = t.force[k];
  const double tick_step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  const std::string heddle = std::to_string(t.number[k]);
  std::string o = "<svg class=\"effort-panel\" data-heddle=\"" + heddle + "\" width=\"" + attr(w) +
                  "\" height=\"" + attr(h) + "\" viewBox=\"0 0 " + attr(w) + " " + attr(h) +
                  "\" role=\"img\"><title>Heddle " + heddle + ": force at the top per step</title>\n";
  o += "<rect class=\"plot-area\" x=\"" + attr(f.left) + "\" y=\"" + attr(f.top) + "\" width=\"" +
       attr(f.width) + "\" height=\"" + attr(f.height) + "\"/>\n";
  // Shading where the target is up, by runs of steps.
  for (int i = 0; i < n;) {
    if (t.target[k][i] != 1) {
      ++i;
      continue;
    }
    int j = i;
    while (j + 1 < n && t.target[k][j + 1] == 1)
      ++j;
    const double xa = std::max(f.left, f.x(t.step[i] - 0.5)),
                 xb = std::min(f.left + f.width, f.x(t.step[j] + 0.5));
    o += "<rect class=\"up-band\" x=\"" + attr(xa) + "\" y=\"" + attr(f.top) + "\" width=\"" + attr(xb - xa) +
         "\" height=\"" + attr(f.height) + "\"/>\n";
    i = j + 1;
  }
  for (double v : ticks)
    o += "<line class=\"grid\" x1=\"" + attr(f.left) + "\" x2=\"" + attr(f.left + f.width) + "\" y1=\"" +
         attr(f.y(v)) + "\" y2=\"" + attr(f.y(v)) + "\"/><text class=\"tick\" x=\"" + attr(f.left - 3) +
         "\" y=\"" + attr(f.y(v) + 3) + "\" text-anchor=\"end\">" + fmt_tick(v, tick_step) + "</text>\n";
  // Pick starts, with pick numbers above the plot area where there is room.
  int picks = 0;
  for (int i = 1; i < n; ++i)
    picks += t.pick[i] != t.pick[i - 1];
  const int stride = label_stride(picks + 1, f.width, 16);
  for (int i = 0, seen = 0; i < n; ++i) {
    if (i > 0 && t.pick[i] == t.pick[i - 1]) continue;
    const double x = f.x(t.step[i] - 0.5);
    if (i > 0)
      o += "<line class=\"pick-line\" x1=\"" + attr(x) + "\" x2=\"" + attr(x) + "\" y1=\"" + attr(f.top) +
           "\" y2=\"" + attr(f.top + f.height) + "\"/>\n";
    if (t.pick[i] > 0 && seen++ % stride == 0)
      o += "<text class=\"pick-label\" x=\"" + attr(std::max(x, f.left) + 1) + "\" y=\"" + attr(f.top - 2) +
           "\">" + std::to_string(t.pick[i]) + "</text>\n";
  }
  // The curve, decimated to two points per pixel column at most.
  o += "<polyline class=\"effort\" points=\"";
  for (std::size_t i : decimate_min_max(force, static_cast<std::size_t>(std::max(1.0, f.width))))
    o += attr(f.x(t.step[i])) + "," + attr(f.y(force[i])) + " ";
  o += "\"/>\n";
  const auto peak = std::max_element(force.begin(), force.end()) - force.begin();
  o += "<circle class=\"peak-mark\" cx=\"" + attr(f.x(t.step[peak])) + "\" cy=\"" + attr(f.y(force[peak])) +
       "\" r=\"2.5\"><title>largest force " + fmt(force[peak]) + " N at step " +
       std::to_string(t.step[peak]) + " (pick " + std::to_string(t.pick[peak]) + ")</title></circle>\n";
  for (const PickResult& p : s.per_pick) {
    const HeddleAtPick& hp = p.heddles[k];
    if (hp.reached) continue;
    int last = -1;  // the pick's last recorded step
    for (int i = 0; i < n; ++i)
      if (t.pick[i] == p.pick) last = i;
    if (last < 0) continue;
    const double x = f.x(t.step[last]), y = f.top + f.height;
    o += "<path class=\"blocked-mark\" d=\"M" + attr(x) + "," + attr(y - 7) +
         " l4,7 h-8 z\"><title>blocked at pick " + std::to_string(p.pick) + ": eyelet " +
         fmt(hp.position_error * 1e3, 3) + " mm off</title></path>\n";
  }
  // The step axis: first and last step under the plot area.
  const double below = f.top + f.height + 11;
  o += "<text class=\"tick\" x=\"" + attr(f.left) + "\" y=\"" + attr(below) + "\">step " +
       std::to_string(t.step.front()) + "</text><text class=\"tick\" x=\"" + attr(f.left + f.width) +
       "\" y=\"" + attr(below) + "\" text-anchor=\"end\">" + std::to_string(t.step.back()) + "</text>\n";
  o += "<text class=\"panel-title\" x=\"" + attr(f.left + 3) + "\" y=\"" + attr(f.top + 11) + "\">heddle " +
       heddle + "</text>\n</svg>\n";
  return o;
}

}  // namespace

std::string effort_panels_svg(const EffortTable& t, const RunSummary& s, int columns, int width) {
  const int nh = t.heddles;
  if (nh <= 0 || t.steps() == 0) return "<p class=\"none\">No step recorded: no effort to draw.</p>\n";
  if (columns <= 0) columns = std::min(nh, 4);
  const double w = std::floor(static_cast<double>(width) / columns) - 6, h = 160;
  // A common force axis over the data range, padded by 5 % (and at least 1e-6 N) either side.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& fk : t.force)
    for (double v : fk)
      lo = std::min(lo, v), hi = std::max(hi, v);
  const double pad = std::max(0.05 * (hi - lo), 1e-6);
  lo -= pad, hi += pad;
  const double x0 = t.step.front() - 0.5, x1 = t.step.back() + 0.5;
  const Frame f{
      .left = 42, .top = 14, .width = w - 50, .height = h - 34, .x0 = x0, .x1 = x1, .y0 = lo, .y1 = hi};
  const std::vector<double> ticks = nice_ticks(lo, hi, 4);
  std::string o = "<div class=\"panels\">\n";
  for (int k = 0; k < nh; ++k)
    o += effort_panel(t, s, k, f, w, h, ticks);
  return o + "</div>\n";
}

std::string heat_map_svg(const RunSummary& s) {
  const int np = static_cast<int>(s.per_pick.size()), nh = s.heddles;
  if (np == 0 || nh == 0) return "<p class=\"none\">No pick finished: no open shed to show.</p>\n";
  const double cw = std::clamp(880.0 / np, 8.0, 28.0), ch = std::clamp(560.0 / nh, 8.0, 20.0);
  const double left = 74, top = 34, legend_x = left + np * cw + 24, legend_h = std::max(120.0, nh * ch);
  const double w = legend_x + 150, h = top + std::max(nh * ch, legend_h) + 30;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const PickResult& p : s.per_pick)
    for (const HeddleAtPick& x : p.heddles)
      lo = std::min(lo, x.open_shed_force), hi = std::max(hi, x.open_shed_force);
  std::string o = "<svg id=\"heat-map\" width=\"" + attr(w) + "\" height=\"" + attr(h) + "\" viewBox=\"0 0 " +
                  attr(w) + " " + attr(h) +
                  "\" role=\"img\"><title>Open-shed force per pick and heddle</title>\n";
  o += "<defs><linearGradient id=\"heat-scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (std::size_t i = 0; i < kColourStops.size(); ++i)
    o += "<stop offset=\"" + attr(static_cast<double>(i) / (kColourStops.size() - 1)) + "\" stop-color=\"" +
         to_hex(kColourStops[i]) + "\"/>";
  o += "</linearGradient></defs>\n";
  o += "<text class=\"axis-title\" x=\"" + attr(left) +
       "\" y=\"12\">pick</text><text class=\"axis-title\" x=\"4\" y=\"" + attr(top + 10) +
       "\">heddle</text>\n";
  const int ps = label_stride(np, np * cw, 18), hs = label_stride(nh, nh * ch, 11);
  for (int i = 0; i < np; ++i)
    if (i % ps == 0)
      o += "<text class=\"tick\" x=\"" + attr(left + (i + 0.5) * cw) + "\" y=\"" + attr(top - 4) +
           "\" text-anchor=\"middle\">" + std::to_string(s.per_pick[i].pick) + "</text>\n";
  for (int k = 0; k < nh; ++k)
    if (k % hs == 0)
      o += "<text class=\"tick\" x=\"" + attr(left - 4) + "\" y=\"" + attr(top + (k + 0.5) * ch + 3) +
           "\" text-anchor=\"end\">" + std::to_string(s.per_pick.front().heddles[k].heddle) + "</text>\n";
  for (int i = 0; i < np; ++i)
    for (int k = 0; k < nh; ++k) {
      const HeddleAtPick& x = s.per_pick[i].heddles[k];
      const double cx = left + i * cw, cy = top + k * ch;
      o += "<rect class=\"heat-cell\" data-pick=\"" + std::to_string(s.per_pick[i].pick) +
           "\" data-heddle=\"" + std::to_string(x.heddle) + "\" x=\"" + attr(cx) + "\" y=\"" + attr(cy) +
           "\" width=\"" + attr(cw) + "\" height=\"" + attr(ch) + "\" fill=\"" +
           to_hex(colour_scale(unit_fraction(x.open_shed_force, lo, hi))) + "\"><title>pick " +
           std::to_string(s.per_pick[i].pick) + ", heddle " + std::to_string(x.heddle) + " (" +
           (x.target ? "up" : "down") + "): " + fmt(x.open_shed_force) + " N" +
           (x.reached ? "" : ", blocked") + "</title></rect>\n";
      if (!x.reached)
        o += "<path class=\"heat-blocked\" d=\"M" + attr(cx + 2) + "," + attr(cy + 2) + " L" +
             attr(cx + cw - 2) + "," + attr(cy + ch - 2) + " M" + attr(cx + cw - 2) + "," + attr(cy + 2) +
             " L" + attr(cx + 2) + "," + attr(cy + ch - 2) + "\"/>\n";
    }
  // Scale bar: lo at the bottom, hi at the top, with round ticks.
  o += "<rect class=\"scale-bar\" x=\"" + attr(legend_x) + "\" y=\"" + attr(top) +
       "\" width=\"14\" height=\"" + attr(legend_h) + "\" fill=\"url(#heat-scale)\"/>\n";
  std::vector<double> ticks = hi > lo ? nice_ticks(lo, hi, 5) : std::vector<double>{lo};
  const double tick_step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  for (double v : ticks) {
    const double y = top + (1 - unit_fraction(v, lo, hi)) * legend_h;
    o += "<line class=\"scale-tick\" x1=\"" + attr(legend_x + 14) + "\" x2=\"" + attr(legend_x + 18) +
         "\" y1=\"" + attr(y) + "\" y2=\"" + attr(y) + "\"/><text class=\"tick\" x=\"" + attr(legend_x + 20) +
         "\" y=\"" + attr(y + 3) + "\">" + fmt_tick(v, tick_step) + "</text>\n";
  }
  o += "<text class=\"tick\" x=\"" + attr(legend_x) + "\" y=\"" + attr(top + legend_h + 14) + "\">N; " +
       fmt(lo, 6) + " to " + fmt(hi, 6) + "</text>\n</svg>\n";
  return o;
}

std::string time_split_svg(const RunSummary& s, int width) {
  const double other =
      std::max(0.0, s.seconds - s.assembly_seconds - s.contact_seconds - s.linear_solver_seconds);
  const struct {
    const char* name;
    double seconds;
    const char* colour;
  } parts[] = {{"assembly", s.assembly_seconds, "#4c78a8"},
               {"contact", s.contact_seconds, "#f58518"},
               {"linear solver", s.linear_solver_seconds, "#54a24b"},
               {"other", other, "#bab0ac"}};
  double total = 0;
  for (const auto& p : parts)
    total += std::max(0.0, p.seconds);
  const double bar = width - 10;
  std::string o = "<svg id=\"time-split\" width=\"" + std::to_string(width) +
                  "\" height=\"52\" viewBox=\"0 0 " + std::to_string(width) +
                  " 52\" role=\"img\"><title>Wall time split</title>\n";
  double x = 5, lx = 5;
  for (const auto& p : parts) {
    const double pw = total > 0 ? std::max(0.0, p.seconds) / total * bar : bar / 4;
    o += "<rect class=\"time-part\" x=\"" + attr(x) + "\" y=\"4\" width=\"" + attr(pw) +
         "\" height=\"20\" fill=\"" + p.colour + "\"><title>" + p.name + ": " + fmt(p.seconds, 3) +
         " s</title></rect>\n";
    const std::string label = std::string(p.name) + " " + fmt(p.seconds, 3) + " s (" +
                              fmt(total > 0 ? 100 * p.seconds / total : 0, 3) + " %)";
    o += "<rect x=\"" + attr(lx) + "\" y=\"34\" width=\"10\" height=\"10\" fill=\"" + p.colour +
         "\"/><text class=\"tick\" x=\"" + attr(lx + 14) + "\" y=\"43\">" + label + "</text>\n";
    x += pw, lx += 14 + 6.0 * static_cast<double>(label.size()) + 18;  // about 6 px a character
  }
  return o + "</svg>\n";
}

}  // namespace heddle::results
