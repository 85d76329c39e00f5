#pragma once
// Detections from the simulator's instance segmentation, degraded the way a
// real open-vocabulary detector errs: missed instances, confused similar
// labels, a score distribution, ragged masks and spurious detections. It
// hands on labels and masks only; all geometry comes from the depth image.
#include <random>

#include "grab_tamp/perception/detector.h"

namespace grab_tamp::perception {

class SimDetector : public Detector {
 public:
  SimDetector(const PerceptionSettings& settings, unsigned seed);
  std::vector<Detection> detect(const SensorFrame& frame, const std::vector<std::string>& vocabulary) override;

 private:
  std::optional<Detection> detectInstance(const SensorFrame& frame, int instance, const cv::Rect& box,
                                          const std::vector<std::string>& vocabulary);
  std::string reportedLabel(const std::string& category, const std::vector<std::string>& vocabulary);
  double score(double mean, double floor);
  cv::Mat raggedMask(const cv::Mat& mask);
  void recogniseTip(const InstanceInfo& info, Detection& detection);
  // `size` with the recognition's noise; none for a size of 0 (nothing to recognise).
  core::MaybeQuantity recognisedSize(double size);
  std::optional<Detection> falsePositive(const SensorFrame& frame, const std::vector<std::string>& vocabulary);

  PerceptionSettings settings_;
  std::mt19937 rng_;
};

}  // namespace grab_tamp::perception
