// heddle-bench-contact: cost of the contact broad phase (full/contact/broad_phase.hpp) on harness-like
// arrangements of warp yarns and heddles, and how it grows with the number of segments.
//
// For n beams: n / 2 warp yarns along x (1 m, 40 segments, radius 0.5 mm) in columns 2 mm apart in y
// and 4 layers 1 mm apart in z, and n - n / 2 heddles along z (0.3 m, 30 segments, radius 0.3 mm)
// crossing the yarn sheet, each at a random depth x and next to its yarn's column in y.
// Timed per n (median of --repeats runs, std::chrono::steady_clock):
//   build+query  find_candidate_pairs from scratch;
//   refit+query  SegmentTree::refit on a moved state, then SegmentTree::self_pairs.
// The growth exponent is the least-squares slope of log(time) against log(segments), over all sizes
// and over the two largest (1 for linear cost, about 1.1 for n log n at these sizes).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "full/contact/broad_phase.hpp"

using heddle::full::AxisSegment;
using heddle::full::BroadPhaseSettings;
using heddle::full::SegmentPair;
using heddle::full::SegmentTree;

namespace {

constexpr int kYarnSegments = 40, kHeddleSegments = 30, kLayers = 4;
constexpr double kYarnLength = 1.0, kYarnRadius = 0.5e-3, kColumnPitch = 2e-3, kLayerPitch = 1e-3;
constexpr double kHeddleLength = 0.3, kHeddleRadius = 0.3e-3;

struct Options {
  int max_beams = 10000;
  int repeats = 5;
  bool json = false;
};

struct Row {
  int beams = 0;
  int segments = 0;
  std::size_t pairs = 0;
  double build_ms = 0;      ///< median build+query time [ms]
  double refit_ms = 0;      ///< median refit+query time [ms]
  bool consistent = false;  ///< every build+query found `pairs` pairs, and refit+query found the
                            ///< pairs of a rebuild on the moved state
};

void usage(std::FILE* to) {
  std::fprintf(
      to,
      "usage: heddle-bench-contact [--max-beams N] [--repeats R] [--json] [--help]\n"
      "  --max-beams N  largest arrangement, in beams, <= 100000 (default 10000; runs 10, 100, ... up to N)\n"
      "  --repeats R    timed runs per figure, <= 1000, the median is reported (default 5)\n"
      "  --json         print one JSON object instead of the table\n");
}

int parse_positive(const char* text, const char* name, long most) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 1 || v > most) {
    std::fprintf(stderr, "heddle-bench-contact: %s needs a whole number in [1, %ld], got '%s'\n", name, most,
                 text);
    std::exit(2);
  }
  return static_cast<int>(v);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      usage(stdout);
      std::exit(0);
    } else if (arg == "--json") {
      o.json = true;
    } else if ((arg == "--max-beams" || arg == "--repeats") && i + 1 < argc) {
      const bool repeats = arg == "--repeats";
      (repeats ? o.repeats : o.max_beams) = parse_positive(argv[++i], arg.c_str(), repeats ? 1000 : 100000);
    } else {
      std::fprintf(stderr, "heddle-bench-contact: unknown or incomplete argument '%s'\n", arg.c_str());
      usage(stderr);
      std::exit(2);
    }
  }
  return o;
}

/// The harness: yarns are beams 0 .. n/2 - 1, heddles the rest. `phase` shifts a smooth transverse
/// wave of amplitude `wave` [m] through every beam (phase and wave 0: the rest state).
std::vector<AxisSegment> harness(int beams, double wave, double phase) {
  std::mt19937 g(20261214);  // the same layout for every call; only the wave differs
  std::uniform_real_distribution<double> unit(0, 1);
  const int yarns = std::max(1, beams / 2), heddles = beams - yarns;
  const int layers = std::min(kLayers, yarns);
  std::vector<AxisSegment> out;
  out.reserve(static_cast<std::size_t>(yarns) * kYarnSegments +
              static_cast<std::size_t>(heddles) * kHeddleSegments);

  const auto yarn_point = [&](int column, int layer, double x) {
    const double z0 = (layer - 0.5 * (layers - 1)) * kLayerPitch;
    const double sag = wave * std::sin(2 * std::numbers::pi * x + phase + 0.37 * column + 1.1 * layer);
    return Eigen::Vector3d(x, column * kColumnPitch, z0 + sag);
  };
  for (int k = 0; k < yarns; ++k)
    for (int s = 0; s < kYarnSegments; ++s) {
      const double x0 = kYarnLength * s / kYarnSegments, x1 = kYarnLength * (s + 1) / kYarnSegments;
      out.push_back({yarn_point(k / layers, k % layers, x0), yarn_point(k / layers, k % layers, x1),
                     kYarnRadius, k, s});
    }

  for (int h = 0; h < heddles; ++h) {
    const int column = (h % yarns) / layers;
    const double x = 0.05 + 0.9 * unit(g);                                // depth in the harness
    const double y = column * kColumnPitch + 0.8e-3 * (2 * unit(g) - 1);  // beside its yarn column
    const double lean = 0.02 * (2 * unit(g) - 1);                         // slight tilt in x
    const auto heddle_point = [&](double z) {
      const double sway = wave * std::sin(2 * std::numbers::pi * z / kHeddleLength + phase + 0.5 * h);
      return Eigen::Vector3d(x + lean * z + sway, y, z);
    };
    for (int s = 0; s < kHeddleSegments; ++s) {
      const double z0 = kHeddleLength * (double(s) / kHeddleSegments - 0.5);
      const double z1 = kHeddleLength * (double(s + 1) / kHeddleSegments - 0.5);
      out.push_back({heddle_point(z0), heddle_point(z1), kHeddleRadius, yarns + h, s});
    }
  }
  return out;
}

template <class F>
double median_ms(int repeats, F&& run) {
  std::vector<double> ms;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    run(r);
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
}

Row measure(int beams, int repeats, const BroadPhaseSettings& settings) {
  const auto rest = harness(beams, 0, 0);
  // Two moved states (a 0.2 mm wave, half a period apart) that the refit alternates between.
  const std::vector<AxisSegment> moved[2] = {harness(beams, 0.2e-3, 0),
                                             harness(beams, 0.2e-3, std::numbers::pi)};

  Row row;
  row.beams = beams;
  row.segments = static_cast<int>(rest.size());
  row.pairs = heddle::full::find_candidate_pairs(rest, settings).size();
  bool same_count = true;
  row.build_ms = median_ms(repeats, [&](int) {
    same_count = same_count && heddle::full::find_candidate_pairs(rest, settings).size() == row.pairs;
  });

  SegmentTree tree;
  tree.build(rest, settings.margin);
  std::vector<SegmentPair> last;
  int last_state = 0;
  row.refit_ms = median_ms(repeats, [&](int r) {
    last_state = r % 2;
    tree.refit(moved[last_state]);
    last = tree.self_pairs(moved[last_state], settings);
  });
  row.consistent = same_count && last == heddle::full::find_candidate_pairs(moved[last_state], settings);
  return row;
}

/// Least-squares slope of log(y) against log(x).
double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 2) return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double lx = std::log(x[k]), ly = std::log(y[k]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  BroadPhaseSettings settings;
  settings.margin = 0.1e-3;
  settings.self_contact = false;

  std::vector<int> sizes;
  for (int n = 10; n <= options.max_beams; n *= 10)
    sizes.push_back(n);
  if (sizes.empty() || sizes.back() != options.max_beams) sizes.push_back(options.max_beams);

  std::vector<Row> rows;
  std::vector<double> segs, build_t, refit_t;
  for (int n : sizes) {
    rows.push_back(measure(n, options.repeats, settings));
    segs.push_back(rows.back().segments);
    build_t.push_back(std::max(rows.back().build_ms, 1e-6));
    refit_t.push_back(std::max(rows.back().refit_ms, 1e-6));
  }
  const double build_exp = log_slope(segs, build_t), refit_exp = log_slope(segs, refit_t);
  // The same slope over the two largest sizes only, where caches and allocation no longer flatter.
  const auto last_two = [](const std::vector<double>& v) {
    return v.size() < 2 ? v : std::vector<double>(v.end() - 2, v.end());
  };
  const double build_tail = log_slope(last_two(segs), last_two(build_t));
  const double refit_tail = log_slope(last_two(segs), last_two(refit_t));
  const bool all_match = std::all_of(rows.begin(), rows.end(), [](const Row& r) { return r.consistent; });

  if (options.json) {
    nlohmann::json j;
    j["margin_m"] = settings.margin;
    j["repeats"] = options.repeats;
    j["rows"] = nlohmann::json::array();
    for (const Row& r : rows)
      j["rows"].push_back({{"beams", r.beams},
                           {"segments", r.segments},
                           {"candidate_pairs", r.pairs},
                           {"build_query_ms", r.build_ms},
                           {"refit_query_ms", r.refit_ms},
                           {"us_per_segment_build", 1e3 * r.build_ms / r.segments},
                           {"us_per_segment_refit", 1e3 * r.refit_ms / r.segments},
                           {"consistent", r.consistent}});
    j["exponent_build_query"] = build_exp;
    j["exponent_refit_query"] = refit_exp;
    j["exponent_build_query_two_largest"] = build_tail;
    j["exponent_refit_query_two_largest"] = refit_tail;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("contact broad phase on harness-like arrangements (margin %.2f mm, median of %d runs)\n",
                1e3 * settings.margin, options.repeats);
    std::printf("%8s %10s %12s %16s %16s %14s %14s\n", "beams", "segments", "cand. pairs", "build+query ms",
                "refit+query ms", "us/seg build", "us/seg refit");
    for (const Row& r : rows)
      std::printf("%8d %10d %12zu %16.3f %16.3f %14.3f %14.3f\n", r.beams, r.segments, r.pairs, r.build_ms,
                  r.refit_ms, 1e3 * r.build_ms / r.segments, 1e3 * r.refit_ms / r.segments);
    std::printf(
        "growth exponent (least-squares slope of log time vs log segments): build+query %.3f, "
        "refit+query %.3f\n",
        build_exp, refit_exp);
    std::printf(
        "                           over the two largest sizes only: build+query %.3f, refit+query %.3f\n",
        build_tail, refit_tail);
    std::printf("consistent (repeated passes agree, refit+query equals a rebuild): %s\n",
                all_match ? "yes" : "NO");
  }
  return all_match ? 0 : 1;
}
