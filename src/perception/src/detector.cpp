#include "grab_tamp/perception/detector.h"

#include "grab_tamp/perception/perception_error.h"
#include "grab_tamp/perception/sim_detector.h"
#include "grab_tamp/perception/yolo_world_detector.h"

namespace grab_tamp::perception {

std::unique_ptr<Detector> makeDetector(const PerceptionSettings& settings, unsigned seed) {
  if (settings.detector == "sim") return std::make_unique<SimDetector>(settings, seed);
  if (settings.detector == "yolo_world") return std::make_unique<YoloWorldDetector>(settings);
  throw PerceptionError("detector: unknown backend '" + settings.detector + "' (expected sim or yolo_world)");
}

}  // namespace grab_tamp::perception
