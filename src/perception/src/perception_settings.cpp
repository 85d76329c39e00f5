#include "grab_tamp/perception/perception_settings.h"

#include <algorithm>

namespace grab_tamp::perception {
namespace {

using core::FieldReader;
using core::numberInRange;
using core::readSection;

int integerInRange(const FieldReader& reader, const std::string& key, int low, int high) {
  return static_cast<int>(numberInRange(reader, key, low, high));
}

std::vector<std::vector<std::string>> labelGroups(const FieldReader& reader) {
  std::vector<std::vector<std::string>> groups;
  const auto& list = reader.array("compatible_labels", true);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = core::indexPath(core::childPath(reader.path(), "compatible_labels"), i);
    if (!list[i].is_array() || list[i].size() < 2) {
      reader.diagnostics().add(path, "must be a list of at least two labels");
      continue;
    }
    std::vector<std::string> group;
    for (const auto& label : list[i]) {
      if (!label.is_string()) reader.diagnostics().add(path, "labels must be strings");
      else group.push_back(label.get<std::string>());
    }
    groups.push_back(group);
  }
  return groups;
}

std::map<std::string, double> probabilities(const FieldReader& reader, const std::string& key) {
  std::map<std::string, double> result;
  const std::string path = core::childPath(reader.path(), key);
  if (!reader.has(key)) return result;  // rosparam drops empty maps
  if (!reader.node().at(key).is_object()) {
    reader.diagnostics().add(path, "must be a map of category to probability");
    return result;
  }
  for (const auto& [category, value] : reader.node().at(key).items()) {
    if (!value.is_number() || value.get<double>() < 0 || value.get<double>() > 1)
      reader.diagnostics().add(core::childPath(path, category), "must be a probability in [0, 1]");
    else result[category] = value.get<double>();
  }
  return result;
}

void readGeometry(const FieldReader& r, GeometrySettings& g) {
  g.voxel_leaf = numberInRange(r, "voxel_leaf", 1e-4, 0.05);
  g.max_points = integerInRange(r, "max_points", 10, 10000000);
  g.outlier_neighbours = integerInRange(r, "outlier_neighbours", 0, 200);
  g.outlier_stddev = numberInRange(r, "outlier_stddev", 0.1, 10);
  g.min_points = integerInRange(r, "min_points", 3, 100000);
  g.max_range = numberInRange(r, "max_range", 0.1, 100);
  g.depth_noise = numberInRange(r, "depth_noise", 0, 0.1);
  g.extent_quantile = numberInRange(r, "extent_quantile", 0, 0.2);
  g.rim_band = numberInRange(r, "rim_band", 1e-3, 0.1);
  g.opening_percentile = numberInRange(r, "opening_percentile", 0, 0.5);
  g.min_cavity_drop = numberInRange(r, "min_cavity_drop", 1e-3, 1);
  g.support_plane_tolerance = numberInRange(r, "support_plane_tolerance", 1e-4, 0.1);
  g.surface_clearance = numberInRange(r, "surface_clearance", 0, 0.05);
  g.min_support_fraction = numberInRange(r, "min_support_fraction", 0, 1);
  g.max_above_top_fraction = numberInRange(r, "max_above_top_fraction", 0, 1);
  g.support_cell = numberInRange(r, "support_cell", 1e-3, 0.5);
  g.cluster_tolerance = numberInRange(r, "cluster_tolerance", 1e-4, 1);
  g.min_cluster_points = integerInRange(r, "min_cluster_points", 1, 1000000);
  g.occlusion_margin = numberInRange(r, "occlusion_margin", 1e-3, 1);
  g.occlusion_step = numberInRange(r, "occlusion_step", 1e-4, 0.1);
  g.max_hidden_extent = numberInRange(r, "max_hidden_extent", 0, 10);
}

void readSimDetector(const FieldReader& r, SimDetectorSettings& s) {
  s.recall = numberInRange(r, "recall", 0, 1);
  s.recall_per_category = probabilities(r, "recall_per_category");
  s.confusion = numberInRange(r, "confusion", 0, 1);
  s.score_mean = numberInRange(r, "score_mean", 0, 1);
  s.score_stddev = numberInRange(r, "score_stddev", 0, 1);
  s.score_min = numberInRange(r, "score_min", 0, 1);
  s.mask_jitter = integerInRange(r, "mask_jitter", 0, 20);
  s.false_positives_per_view = numberInRange(r, "false_positives_per_view", 0, 100);
  s.false_positive_score_mean = numberInRange(r, "false_positive_score_mean", 0, 1);
  s.size_recognition_noise = numberInRange(r, "size_recognition_noise", 0, 0.1);
  s.tip_type_confusion = numberInRange(r, "tip_type_confusion", 0, 1);
}

void readYoloWorld(const FieldReader& r, YoloWorldSettings& y) {
  y.model = r.optionalString("model", "");
  y.classes = r.optionalString("classes", "");
  y.input_size = integerInRange(r, "input_size", 32, 4096);
  if (y.input_size % 32 != 0) r.diagnostics().add(core::childPath(r.path(), "input_size"), "must be a multiple of 32");
  y.score_threshold = numberInRange(r, "score_threshold", 0, 1);
  y.nms_threshold = numberInRange(r, "nms_threshold", 0, 1);
}

}  // namespace

bool AssociationSettings::compatible(const std::string& a, const std::string& b) const {
  if (a == b) return true;
  return std::any_of(compatible_labels.begin(), compatible_labels.end(), [&](const std::vector<std::string>& group) {
    return std::find(group.begin(), group.end(), a) != group.end() && std::find(group.begin(), group.end(), b) != group.end();
  });
}

PerceptionSettings PerceptionSettings::fromDocument(const core::Json& document, const std::string& source) {
  core::Diagnostics diagnostics(source);
  FieldReader root(document, "", diagnostics);
  if (!root.isObject()) diagnostics.add("", "must be a map");
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"detector", "min_mask_pixels", "border_margin", "geometry", "association", "sim_detector", "yolo_world"});
  PerceptionSettings s;
  s.detector = root.requiredString("detector");
  if (s.detector != "sim" && s.detector != "yolo_world" && !s.detector.empty())
    diagnostics.add("detector", "unknown detector '" + s.detector + "' (expected sim or yolo_world)");
  s.min_mask_pixels = integerInRange(root, "min_mask_pixels", 1, 1000000);
  s.border_margin = integerInRange(root, "border_margin", 0, 10000);
  readSection(root, "geometry",
              {"voxel_leaf", "max_points", "outlier_neighbours", "outlier_stddev", "min_points", "max_range", "depth_noise", "extent_quantile", "rim_band",
               "opening_percentile", "min_cavity_drop", "support_plane_tolerance", "surface_clearance", "min_support_fraction", "max_above_top_fraction",
               "support_cell", "cluster_tolerance", "min_cluster_points", "occlusion_margin", "occlusion_step", "max_hidden_extent"},
              [&](const FieldReader& r) { readGeometry(r, s.geometry); });
  readSection(root, "association", {"max_distance", "min_overlap", "looks_to_dismiss", "compatible_labels"}, [&](const FieldReader& r) {
    s.association.max_distance = numberInRange(r, "max_distance", 1e-3, 10);
    s.association.min_overlap = numberInRange(r, "min_overlap", 0, 1);
    s.association.looks_to_dismiss = integerInRange(r, "looks_to_dismiss", 1, 100);
    s.association.compatible_labels = labelGroups(r);
  });
  readSection(root, "sim_detector",
              {"recall", "recall_per_category", "confusion", "score_mean", "score_stddev", "score_min", "mask_jitter",
               "false_positives_per_view", "false_positive_score_mean", "size_recognition_noise", "tip_type_confusion"},
              [&](const FieldReader& r) { readSimDetector(r, s.sim); });
  readSection(root, "yolo_world",
              {"model", "classes", "input_size", "score_threshold", "nms_threshold"},
              [&](const FieldReader& r) { readYoloWorld(r, s.yolo_world); });
  diagnostics.throwIfAny();
  return s;
}

PerceptionSettings PerceptionSettings::load(const std::string& path) { return fromDocument(core::loadDocument(path), path); }

}  // namespace grab_tamp::perception
