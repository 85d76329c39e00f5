#pragma once
// Open-vocabulary detection behind one interface, chosen by the `detector`
// parameter: `sim` (the simulator's segmentation through a noise model) or
// `yolo_world` (an ONNX export run by OpenCV DNN).
#include <opencv2/core.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/core/evidence.h"
#include "grab_tamp/perception/perception_settings.h"
#include "grab_tamp/perception/sensor_frame.h"

namespace grab_tamp::perception {

struct Detection {
  std::string label;  // one entry of the queried vocabulary
  double score = 0;
  cv::Rect box;       // within the image
  cv::Mat mask;       // CV_8UC1 of the box's size, non-zero on the object
  // Fine-grained recognition, empty when the detector does not recognise it:
  // a drive (driver tip or screw head), and the size a fastener or its seat
  // is made to (a screw's shank, a hole), far below the depth's resolution.
  std::string tip_type;
  core::MaybeQuantity tip_size;
  core::MaybeQuantity nominal_size;
};

class Detector {
 public:
  virtual ~Detector() = default;
  // Detections of the vocabulary's categories in one view. Throws
  // PerceptionError on input it cannot use.
  virtual std::vector<Detection> detect(const SensorFrame& frame, const std::vector<std::string>& vocabulary) = 0;
};

// The detector named by settings.detector. `seed` drives the sim detector's
// noise. Throws PerceptionError when a model cannot be loaded.
std::unique_ptr<Detector> makeDetector(const PerceptionSettings& settings, unsigned seed);

}  // namespace grab_tamp::perception
