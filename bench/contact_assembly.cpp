// heddle-bench-contact-assembly: cost of contact detection (zones, points, particles) and of contact
// assembly (residual + tangent into the block pattern) per contact element, on a grid of n x n
// crossing rods pressed together (one contact element per crossing). Median of --repeats runs.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "full/contact/contact_term.hpp"
#include "full/model/beam_model.hpp"

using namespace heddle::full;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"heddle-bench-contact-assembly: contact detection and assembly per contact element"};
  int max_n = 40, repeats = 5;
  double mu = 0.1;
  app.add_option("--max-grid", max_n, "largest grid side n (n x n crossings)")
      ->check(CLI::Range(2, 400))
      ->capture_default_str();
  app.add_option("--repeats", repeats, "runs per size (median)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--mu", mu, "friction coefficient (0: symmetric)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::printf("contact detection and assembly on n x n crossing rods (radius 0.5 mm, pitch 5 mm, mu = %g)\n",
              mu);
  std::printf("%6s %10s %10s %16s %16s %14s %14s\n", "n", "elements", "active", "detect ms", "assemble ms",
              "us/el detect", "us/el assemble");
  std::vector<double> log_n, log_t;
  for (int n = 5; n <= max_n; n *= 2) {
    BeamModel model;
    const double R = 0.5e-3, pitch = 5e-3, L = pitch * (n + 1);
    const int p = model.add_property("rod", SectionMoments::circle(R), {.young = 10e9, .poisson = 0.3});
    for (int i = 0; i < n; ++i)
      model.add_straight_beam("x", {0, pitch * (i + 1), 0}, {L, pitch * (i + 1), 0}, {0, 0, 1}, 2 * n + 2, p);
    for (int j = 0; j < n; ++j)
      model.add_straight_beam("y", {pitch * (j + 1) + 1e-4, 0, 1.98 * R},
                              {pitch * (j + 1) + 1e-4, L, 1.98 * R}, {0, 0, 1}, 2 * n + 2, p);
    ContactTerm contact(model, {.friction = mu, .detection = {}});
    const Eigen::VectorXd& x = model.reference();
    contact.newton_begin(x);
    std::vector<double> td, ta;
    Eigen::VectorXd r(model.dof_count());
    for (int k = 0; k < repeats; ++k) {
      auto t0 = std::chrono::steady_clock::now();
      contact.regenerate(x);
      auto t1 = std::chrono::steady_clock::now();
      CouplingGraph graph(model.node_count());
      contact.declare_coupling(graph);
      BlockSparsity pattern(graph);
      BlockMatrix K(pattern);
      TangentScatter scatter(K);
      r.setZero();
      auto t2 = std::chrono::steady_clock::now();
      contact.assemble(x, 1, r, &scatter);
      auto t3 = std::chrono::steady_clock::now();
      td.push_back(std::chrono::duration<double>(t1 - t0).count());
      ta.push_back(std::chrono::duration<double>(t3 - t2).count());
    }
    int active = 0;
    for (const ContactState& c : contact.states(x))
      active += c.normal_force > 0;
    const double d = median(td), a = median(ta);
    const double m = std::max<std::size_t>(1, contact.element_count());
    std::printf("%6d %10zu %10d %16.3f %16.3f %14.2f %14.2f\n", n, contact.element_count(), active, 1e3 * d,
                1e3 * a, 1e6 * d / m, 1e6 * a / m);
    log_n.push_back(std::log(double(contact.element_count())));
    log_t.push_back(std::log(d));
  }
  if (log_n.size() >= 2) {
    const double mx = [&] {
      double s = 0;
      for (double v : log_n)
        s += v;
      return s / log_n.size();
    }();
    const double my = [&] {
      double s = 0;
      for (double v : log_t)
        s += v;
      return s / log_t.size();
    }();
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < log_n.size(); ++i)
      sxy += (log_n[i] - mx) * (log_t[i] - my), sxx += (log_n[i] - mx) * (log_n[i] - mx);
    std::printf("growth exponent of detection time vs contact elements: %.3f\n", sxy / sxx);
  }
  return 0;
}
