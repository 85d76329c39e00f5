// Perception against the simulator's ground truth (build Release;
// scripts/bench/run-benchmarks.sh). For every variant: open every region,
// render the three views with depth noise, run the configured detector and
// the geometry, and compare each object's evidence with the variant file's
// true sizes. Ground truth is read here only, never by perception.
// Prints Markdown tables: size errors (median, 95th percentile, bias, and
// the share of measurements whose true value lies outside their ±3σ) per
// domain and quantity, then per distance band (from the nearest camera that
// saw the object), detector precision and recall, and the time to process
// one three-view observation.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/perception/observation.h"
#include "grab_tamp/sim/scene.h"
#include "grab_tamp/sim/sim_world.h"
#include "perception/sim_sensor_frames.h"

namespace {

using namespace grab_tamp;

struct Options {
  double depth_noise = 0.001;
  unsigned seed = 1;
  bool list_misses = false;  // each measurement whose true value lies outside its ±3σ, on stderr
};

// True sizes of an object, by shape; absent where the shape has no such quantity.
struct Truth {
  std::optional<double> length, width, height, opening, inner_depth, nominal_size;
};

Truth truthOf(const sim::ObjectSpec& o) {
  auto s = [&](const char* key) { return o.size.at(key); };
  Truth t;
  if (o.shape == "vessel") {
    const double wall = o.size.count("wall") ? s("wall") : 0.004;
    t = {2 * s("radius"), 2 * s("radius"), s("height"), 2 * (s("radius") - wall), s("depth"), {}};
  } else if (o.shape == "stick") {
    t = {s("length"), s("width"), s("thickness"), {}, {}, {}};
  } else if (o.shape == "block" || o.shape == "table" || o.shape == "workpiece") {
    t = {std::max(s("length"), s("width")), std::min(s("length"), s("width")), s("height"), {}, {}, {}};
  } else if (o.shape == "driver") {
    t = {s("length"), 2 * s("handle_radius"), 2 * s("handle_radius"), {}, {}, {}};
  } else if (o.shape == "screw") {
    t = {2 * s("head_radius"), 2 * s("head_radius"), s("length"), {}, {}, {}};
  } else if (o.shape == "seat") {
    t = {s("length"), s("width"), s("height") + 0.5, {}, {}, {}};  // the backrest rises 0.5 above the cushion
  } else if (o.shape == "disc") {
    t = {2 * s("radius"), 2 * s("radius"), s("thickness"), {}, {}, {}};
  }
  if (sim::nominalSize(o) > 0) t.nominal_size = sim::nominalSize(o);
  return t;
}

double quantileOf(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values.empty() ? NAN : values[std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5))];
}

struct Errors {
  std::vector<double> signed_errors, absolute;
  size_t outside_3_sigma = 0;
  void add(const std::optional<double>& truth, const core::MaybeQuantity& measured) {
    if (!truth || !measured) return;
    signed_errors.push_back(measured->value - *truth);
    absolute.push_back(std::abs(measured->value - *truth));
    if (absolute.back() > 3 * measured->stddev) ++outside_3_sigma;
  }
};

// The rows a measurement counts in: its domain and quantity, and all quantities of its distance band.
struct Scores {
  std::map<std::string, Errors> by_quantity, by_band;
  void add(const std::string& domain, const std::string& quantity, const std::string& band, const std::optional<double>& truth,
           const core::MaybeQuantity& measured) {
    by_quantity[domain + " | " + quantity].add(truth, measured);
    by_band[band].add(truth, measured);
  }
};

// Metres from the nearest camera among those that saw the object, in bands.
std::string distanceBand(sim::SimWorld& world, const core::ObjectEvidence& e) {
  double nearest = INFINITY;
  for (const auto& view : e.views) {
    const sim::Pose camera = world.opticalFrame(view);
    nearest = std::min(nearest, std::hypot(camera.position[0] - e.position[0], camera.position[1] - e.position[1],
                                           camera.position[2] - e.position[2]));
  }
  if (nearest < 1.5) return "under 1.5 m";
  if (nearest < 2.5) return "1.5 to 2.5 m";
  return "2.5 m and more";
}

// `keys`: the header of the rows' name columns, e.g. "domain | quantity".
void printTable(const std::string& keys, const std::map<std::string, Errors>& rows) {
  std::string separator = "|---";
  for (const char c : keys) separator += c == '|' ? "|---" : "";
  std::printf("| %s | n | median error (mm) | p95 error (mm) | median bias (mm) | outside ±3σ |\n%s|---|---|---|---|---|\n",
              keys.c_str(), separator.c_str());
  for (const auto& [name, e] : rows)
    if (!e.absolute.empty())
      std::printf("| %s | %zu | %.1f | %.1f | %+.1f | %.1f%% |\n", name.c_str(), e.absolute.size(), 1000 * quantileOf(e.absolute, 0.5),
                  1000 * quantileOf(e.absolute, 0.95), 1000 * quantileOf(e.signed_errors, 0.5),
                  100.0 * e.outside_3_sigma / e.absolute.size());
}

double planarDistance(const double* a, const std::array<double, 3>& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--depth-noise") options.depth_noise = std::stod(argv[i + 1]);
    else if (flag == "--seed") options.seed = static_cast<unsigned>(std::stoul(argv[i + 1]));
    else if (flag == "--list-misses") options.list_misses = std::string(argv[i + 1]) == "true";
    else {
      std::fprintf(stderr, "usage: bench_perception [--depth-noise METRES] [--seed N] [--list-misses true|false]\n");
      return 2;
    }
  }
  const auto settings = perception::PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  Scores scores;
  Errors every;  // all quantities of all domains
  std::vector<double> observe_ms;
  size_t visible = 0, matched_truth = 0, reported = 0, correct = 0;
  std::mt19937 noise(options.seed);
  for (const std::string domain : {"kitchen", "living_room", "workshop"}) {
    for (const auto& path : sim::variantPaths(GRAB_TAMP_SCENES_DIR, domain)) {
      const std::string variant = path.substr(path.rfind('/') + 1, path.rfind('.') - path.rfind('/') - 1);
      sim::SimWorld world(GRAB_TAMP_SCENES_DIR, domain, variant, options.seed);
      for (const auto& region : world.domain().regions) world.openRegion(region.id);
      std::vector<perception::SensorFrame> frames;
      std::vector<std::string> vocabulary;
      for (const auto& object : world.variant().objects)
        if (std::find(vocabulary.begin(), vocabulary.end(), object.category) == vocabulary.end())
          vocabulary.push_back(object.category);
      std::vector<bool> seen(world.variant().objects.size(), false);
      frames = test::sensorFrames(world, options.depth_noise, noise);
      for (const auto& frame : frames) {
        std::map<int, int> pixels;
        for (auto id = frame.instances.begin<int>(); id != frame.instances.end<int>(); ++id)
          if (*id >= 0) ++pixels[*id];
        for (const auto& [id, count] : pixels)  // fixtures (ids past the objects) are not scored here
          if (count >= settings.min_mask_pixels && id < static_cast<int>(seen.size())) seen[id] = true;
      }
      perception::ObservationPipeline pipeline(settings, perception::makeDetector(settings, options.seed));
      const auto start = std::chrono::steady_clock::now();
      const auto evidence = pipeline.observe(frames, vocabulary);
      observe_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      visible += std::count(seen.begin(), seen.end(), true);
      reported += evidence.size();
      std::vector<bool> used(world.variant().objects.size(), false);
      for (const auto& e : evidence) {
        int best = -1;
        double best_distance = settings.association.max_distance;
        for (size_t i = 0; i < world.variant().objects.size(); ++i) {
          const auto& object = world.variant().objects[i];
          const double* p = world.data()->xpos + 3 * mj_name2id(world.model(), mjOBJ_BODY, object.id.c_str());
          const double d = planarDistance(p, e.position);
          if (!used[i] && d < best_distance && settings.association.compatible(object.category, e.label)) {
            best = static_cast<int>(i);
            best_distance = d;
          }
        }
        if (best < 0) continue;
        used[best] = true;
        ++correct;
        const Truth t = truthOf(world.variant().objects[best]);
        const std::string& shape = world.variant().objects[best].shape;
        const std::string band = distanceBand(world, e);
        const std::pair<std::string, std::pair<std::optional<double>, core::MaybeQuantity>> measured[] = {
            {"length (" + shape + ")", {t.length, e.extents.length}}, {"width (" + shape + ")", {t.width, e.extents.width}},
            {"height (" + shape + ")", {t.height, e.extents.height}}, {"opening", {t.opening, e.cavity.opening}},
            {"inner depth", {t.inner_depth, e.cavity.inner_depth}}, {"nominal size", {t.nominal_size, e.nominal_size}}};
        for (const auto& [quantity, truth_and_measured] : measured) {
          const auto& [truth, value] = truth_and_measured;
          scores.add(domain, quantity, band, truth, value);
          every.add(truth, value);
          if (options.list_misses && truth && value && std::abs(value->value - *truth) > 3 * value->stddev)
            std::fprintf(stderr, "miss: %s/%s %s %s: true %.4f, measured %.4f ± %.4f m (%s)\n", domain.c_str(), variant.c_str(),
                         world.variant().objects[best].id.c_str(), quantity.c_str(), *truth, value->value, value->stddev,
                         band.c_str());
        }
      }
      const auto found = std::count(used.begin(), used.end(), true);
      matched_truth += found;
      std::fprintf(stderr, "%s/%s: %zu objects reported, %ld of %ld visible found, %.1f ms\n", domain.c_str(),
                   variant.c_str(), evidence.size(), found, std::count(seen.begin(), seen.end(), true), observe_ms.back());
    }
  }
  std::printf("\nPerception vs ground truth: %zu variants, depth noise %.1f mm, detector '%s', seed %u\n\n",
              observe_ms.size(), 1000 * options.depth_noise, settings.detector.c_str(), options.seed);
  scores.by_band["all"] = every;
  printTable("domain | quantity", scores.by_quantity);
  std::printf("\n");
  printTable("distance from the nearest camera (all quantities)", scores.by_band);
  std::printf("\n| detector | value |\n|---|---|\n| precision | %.3f (%zu of %zu reported) |\n| recall | %.3f (%zu of %zu visible) |\n",
              reported ? static_cast<double>(correct) / reported : 0.0, correct, reported,
              visible ? static_cast<double>(matched_truth) / visible : 0.0, matched_truth, visible);
  std::printf("\n| one observation (3 views) | median ms | p95 ms |\n|---|---|---|\n| detect + geometry | %.1f | %.1f |\n",
              quantileOf(observe_ms, 0.5), quantileOf(observe_ms, 0.95));
  return 0;
}
