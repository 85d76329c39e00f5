#pragma once
// One camera's images at one instant, in the form every detector and the
// geometry read: RGB, metric depth along the optical axis, the pinhole model
// and the camera's pose in the world (REP-103 optical frame: z forward,
// x right, y down).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace grab_tamp::perception {

struct PinholeCamera {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

// What a simulator knows about each segmented instance. Only the `sim`
// detector reads it, and only through its noise model.
struct InstanceInfo {
  std::string category;
  std::string tip_type;  // drive type of a driver or screw head, "" if none
  double tip_size = 0;   // metres, 0 if none
  double nominal_size = 0;  // a screw's shank or a hole, metres; 0 if none
};

struct SensorFrame {
  std::string view;
  PinholeCamera camera;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  cv::Mat rgb;        // CV_8UC3, RGB order
  cv::Mat depth;      // CV_32FC1, metres; 0 or NaN where nothing was measured
  cv::Mat instances;  // CV_32SC1 instance index into `instance_info`, -1 for background; empty without a simulator
  std::vector<InstanceInfo> instance_info;
};

// Throws PerceptionError naming the view and the problem: empty or
// mismatched images, a camera model that does not fit them.
void validateFrame(const SensorFrame& frame);

}  // namespace grab_tamp::perception
