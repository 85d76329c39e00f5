#pragma once
// Every tunable number of perception, from config/perception.yaml.
#include <map>
#include <string>
#include <vector>

#include "grab_tamp/core/document.h"

namespace grab_tamp::perception {

struct GeometrySettings {
  double voxel_leaf = 0.002;
  int max_points = 3000;
  int outlier_neighbours = 10;
  double outlier_stddev = 2.5;
  int min_points = 12;
  double max_range = 4.0;
  double depth_noise = 0.001;
  double extent_quantile = 0.01;
  double rim_band = 0.008;
  double opening_percentile = 0.08;
  double min_cavity_drop = 0.02;
  double support_plane_tolerance = 0.006;
  double surface_clearance = 0.003;
  double min_support_fraction = 0.25;
  double max_above_top_fraction = 0.1;
  double support_cell = 0.01;
  double cluster_tolerance = 0.012;
  int min_cluster_points = 20;
  // An extent's end is hidden where every view shows something nearer than
  // it by this much; the extent is then bounded by how far the hidden space
  // goes, probed in steps, up to a limit.
  double occlusion_margin = 0.02;
  double occlusion_step = 0.005;
  double max_hidden_extent = 0.3;
};

struct AssociationSettings {
  double max_distance = 0.06;
  double min_overlap = 0.3;
  // A detector misses a real object now and then (its recall is below 1):
  // only this many looks in a row that see nothing where it was dismiss it.
  int looks_to_dismiss = 2;
  std::vector<std::vector<std::string>> compatible_labels;

  // Same label, or both in one group of compatible labels.
  bool compatible(const std::string& a, const std::string& b) const;
};

struct SimDetectorSettings {
  double recall = 0.97;
  std::map<std::string, double> recall_per_category;
  double confusion = 0.02;
  double score_mean = 0.85, score_stddev = 0.06, score_min = 0.35;
  int mask_jitter = 1;
  double false_positives_per_view = 0.05;
  double false_positive_score_mean = 0.32;
  double size_recognition_noise = 0.0001;
  double tip_type_confusion = 0.01;
};

struct YoloWorldSettings {
  std::string model, classes;
  int input_size = 640;
  double score_threshold = 0.25, nms_threshold = 0.45;
};

struct PerceptionSettings {
  std::string detector = "sim";
  int min_mask_pixels = 12;
  // A detection whose box comes this close to the image's edge is cut by
  // it: its extents there are only bounds, so that view does not measure it.
  int border_margin = 2;
  GeometrySettings geometry;
  AssociationSettings association;
  SimDetectorSettings sim;
  YoloWorldSettings yolo_world;

  // Throws core::InputError naming the file and field.
  static PerceptionSettings fromDocument(const core::Json& document, const std::string& source);
  static PerceptionSettings load(const std::string& path);
};

}  // namespace grab_tamp::perception
