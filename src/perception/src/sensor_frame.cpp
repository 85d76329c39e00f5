#include "grab_tamp/perception/sensor_frame.h"

#include <string>

#include "grab_tamp/perception/perception_error.h"

namespace grab_tamp::perception {
namespace {

std::string sizeOf(const cv::Mat& image) { return std::to_string(image.cols) + "x" + std::to_string(image.rows); }

}  // namespace

void validateFrame(const SensorFrame& frame) {
  const std::string where = "view '" + frame.view + "': ";
  const PinholeCamera& k = frame.camera;
  if (k.width <= 0 || k.height <= 0 || k.fx <= 0 || k.fy <= 0)
    throw PerceptionError(where + "camera model has no size or focal length (missing camera_info?)");
  if (frame.depth.empty()) throw PerceptionError(where + "depth image is empty");
  if (frame.depth.type() != CV_32FC1) throw PerceptionError(where + "depth image must be 32-bit float metres");
  if (frame.depth.cols != k.width || frame.depth.rows != k.height)
    throw PerceptionError(where + "depth image is " + sizeOf(frame.depth) + " but camera_info says " +
                          std::to_string(k.width) + "x" + std::to_string(k.height));
  if (!frame.rgb.empty() && (frame.rgb.size() != frame.depth.size() || frame.rgb.type() != CV_8UC3))
    throw PerceptionError(where + "rgb image (" + sizeOf(frame.rgb) + ") does not match depth (" + sizeOf(frame.depth) + ")");
  if (!frame.instances.empty() && (frame.instances.size() != frame.depth.size() || frame.instances.type() != CV_32SC1))
    throw PerceptionError(where + "segmentation image does not match depth (" + sizeOf(frame.depth) + ")");
}

}  // namespace grab_tamp::perception
