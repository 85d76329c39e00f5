#pragma once
// YOLO-World exported to ONNX with a fixed vocabulary, run by OpenCV DNN.
// Input `images` 1x3xSxS (RGB, [0, 1], letterboxed); output `output0`
// 1x(4+C)xN: box centre x, y, width, height in input pixels, then one score
// per class (no objectness). Boxes are decoded, thresholded and suppressed
// per class; each kept box gets a mask by depth segmentation inside it.
#include <opencv2/dnn.hpp>

#include "grab_tamp/perception/detector.h"

namespace grab_tamp::perception {

// How an image was scaled and padded into the network's square input.
struct Letterbox {
  double scale = 1;
  int pad_x = 0, pad_y = 0;
};

// The 1x3xSxS float blob of an RGB image, aspect ratio kept, padded grey.
cv::Mat letterboxBlob(const cv::Mat& rgb, int size, Letterbox& letterbox);

struct BoxDetection {
  int class_id = 0;
  float score = 0;
  cv::Rect box;  // in the original image, clipped to it
};

// Decodes a 1x(4+C)xN output: per anchor the best class, score threshold,
// then non-maximum suppression within each class. Throws PerceptionError
// when the output's shape does not fit `classes`.
std::vector<BoxDetection> decodeYoloOutput(const cv::Mat& output, size_t classes, double score_threshold,
                                           double nms_threshold, const Letterbox& letterbox, cv::Size image);

class YoloWorldDetector : public Detector {
 public:
  // Throws PerceptionError naming the file when the model or the class
  // list cannot be read.
  explicit YoloWorldDetector(const PerceptionSettings& settings);
  std::vector<Detection> detect(const SensorFrame& frame, const std::vector<std::string>& vocabulary) override;

  const std::vector<std::string>& classes() const { return classes_; }

 private:
  PerceptionSettings settings_;
  cv::dnn::Net net_;
  std::vector<std::string> classes_;
};

}  // namespace grab_tamp::perception
