#include "grab_tamp/perception/sim_detector.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

#include "grab_tamp/perception/depth_segmentation.h"
#include "grab_tamp/perception/perception_error.h"

namespace grab_tamp::perception {
namespace {

constexpr int kFalsePositiveMinSide = 24, kFalsePositiveMaxSide = 96;
constexpr double kIndirectMatchScore = 0.8;  // a label of the same group scores lower than the instance's own

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

}  // namespace

SimDetector::SimDetector(const PerceptionSettings& settings, unsigned seed) : settings_(settings), rng_(seed) {}

std::vector<Detection> SimDetector::detect(const SensorFrame& frame, const std::vector<std::string>& vocabulary) {
  validateFrame(frame);
  if (frame.instances.empty())
    throw PerceptionError("view '" + frame.view + "': the sim detector needs the simulator's segmentation image");
  std::vector<cv::Rect> boxes(frame.instance_info.size());
  for (int v = 0; v < frame.instances.rows; ++v) {
    const int* row = frame.instances.ptr<int>(v);
    for (int u = 0; u < frame.instances.cols; ++u) {
      if (row[u] < 0) continue;
      if (static_cast<size_t>(row[u]) >= boxes.size())
        throw PerceptionError("view '" + frame.view + "': segmentation instance " + std::to_string(row[u]) +
                              " has no label (" + std::to_string(boxes.size()) + " labelled instances)");
      boxes[row[u]] |= cv::Rect(u, v, 1, 1);
    }
  }
  std::vector<Detection> detections;
  for (size_t i = 0; i < boxes.size(); ++i) {
    if (boxes[i].empty()) continue;
    if (auto detection = detectInstance(frame, static_cast<int>(i), boxes[i], vocabulary))
      detections.push_back(std::move(*detection));
  }
  std::poisson_distribution<int> false_positives(settings_.sim.false_positives_per_view);
  for (int n = false_positives(rng_); n > 0; --n)
    if (auto detection = falsePositive(frame, vocabulary)) detections.push_back(std::move(*detection));
  return detections;
}

std::optional<Detection> SimDetector::detectInstance(const SensorFrame& frame, int instance, const cv::Rect& box,
                                                     const std::vector<std::string>& vocabulary) {
  const InstanceInfo& info = frame.instance_info[instance];
  const auto recall_override = settings_.sim.recall_per_category.find(info.category);
  const double recall =
      recall_override == settings_.sim.recall_per_category.end() ? settings_.sim.recall : recall_override->second;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::string label = reportedLabel(info.category, vocabulary);
  if (label.empty() || unit(rng_) >= recall) return std::nullopt;
  Detection detection;
  detection.label = label;
  // Room for a dilated mask around the instance's pixels.
  const int margin = settings_.sim.mask_jitter;
  detection.box = (box + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin)) &
                  cv::Rect(0, 0, frame.instances.cols, frame.instances.rows);
  detection.mask = raggedMask(frame.instances(detection.box) == instance);
  if (cv::countNonZero(detection.mask) < settings_.min_mask_pixels) return std::nullopt;
  detection.score = score(settings_.sim.score_mean, settings_.sim.score_min) * (label == info.category ? 1.0 : kIndirectMatchScore);
  recogniseTip(info, detection);
  detection.nominal_size = recognisedSize(info.nominal_size);
  return detection;
}

// The instance's own category when it is queried, sometimes confused with
// another queried label of its group; a queried label of its group when
// its own is not; "" when nothing queried matches it.
std::string SimDetector::reportedLabel(const std::string& category, const std::vector<std::string>& vocabulary) {
  std::vector<std::string> similar;
  for (const auto& label : vocabulary)
    if (label != category && settings_.association.compatible(label, category)) similar.push_back(label);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool queried = contains(vocabulary, category);
  if (queried && (similar.empty() || unit(rng_) >= settings_.sim.confusion)) return category;
  if (similar.empty()) return "";
  return similar[std::uniform_int_distribution<size_t>(0, similar.size() - 1)(rng_)];
}

double SimDetector::score(double mean, double floor) {
  std::normal_distribution<double> noise(mean, settings_.sim.score_stddev);
  return std::clamp(noise(rng_), floor, 0.99);
}

cv::Mat SimDetector::raggedMask(const cv::Mat& mask) {
  const int change = std::uniform_int_distribution<int>(-settings_.sim.mask_jitter, settings_.sim.mask_jitter)(rng_);
  if (change == 0) return mask;
  cv::Mat ragged;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * std::abs(change) + 1, 2 * std::abs(change) + 1));
  if (change < 0) cv::erode(mask, ragged, kernel);
  else cv::dilate(mask, ragged, kernel);
  return ragged;
}

void SimDetector::recogniseTip(const InstanceInfo& info, Detection& detection) {
  if (info.tip_type.empty()) return;
  static const std::vector<std::string> kDriveTypes = {"phillips", "flat", "torx", "hex"};
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  detection.tip_type = info.tip_type;
  if (unit(rng_) < settings_.sim.tip_type_confusion) {
    std::vector<std::string> others;
    for (const auto& type : kDriveTypes)
      if (type != info.tip_type) others.push_back(type);
    detection.tip_type = others[std::uniform_int_distribution<size_t>(0, others.size() - 1)(rng_)];
  }
  detection.tip_size = recognisedSize(info.tip_size);
}

core::MaybeQuantity SimDetector::recognisedSize(double size) {
  if (size <= 0) return std::nullopt;
  std::normal_distribution<double> noise(0.0, settings_.sim.size_recognition_noise);
  return core::Quantity{size + noise(rng_), settings_.sim.size_recognition_noise};
}

// A box somewhere in the image with a queried label and a low score; its
// mask is whatever the depth inside the box segments into.
std::optional<Detection> SimDetector::falsePositive(const SensorFrame& frame, const std::vector<std::string>& vocabulary) {
  if (vocabulary.empty()) return std::nullopt;
  std::uniform_int_distribution<int> side(kFalsePositiveMinSide, kFalsePositiveMaxSide);
  const int w = std::min(side(rng_), frame.depth.cols), h = std::min(side(rng_), frame.depth.rows);
  const cv::Rect box(std::uniform_int_distribution<int>(0, frame.depth.cols - w)(rng_),
                     std::uniform_int_distribution<int>(0, frame.depth.rows - h)(rng_), w, h);
  Detection detection;
  detection.label = vocabulary[std::uniform_int_distribution<size_t>(0, vocabulary.size() - 1)(rng_)];
  detection.score = score(settings_.sim.false_positive_score_mean, 0.01);
  detection.box = box;
  detection.mask = segmentBox(frame, detection.box, settings_.geometry);
  if (cv::countNonZero(detection.mask) < settings_.min_mask_pixels) return std::nullopt;
  return detection;
}

}  // namespace grab_tamp::perception
