#pragma once
// The simulator's renders as perception's sensor frames, the way the sim
// bridge publishes them, for programs that run both in one process (the
// perception benchmark, the manipulation test).
#include "grab_tamp/perception/sensor_frame.h"
#include "grab_tamp/sim/sim_world.h"

namespace grab_tamp::test {

inline perception::SensorFrame sensorFrame(const sim::SimWorld& world, const std::string& camera,
                                           const sim::CameraImages& images) {
  perception::SensorFrame frame;
  frame.view = camera;
  const auto& k = images.intrinsics;
  frame.camera = {k.width, k.height, k.fx, k.fy, k.cx, k.cy};
  const sim::Pose pose = world.opticalFrame(camera);
  frame.world_from_camera = Eigen::Translation3d(pose.position[0], pose.position[1], pose.position[2]) *
                            Eigen::Quaterniond(pose.quaternion[0], pose.quaternion[1], pose.quaternion[2], pose.quaternion[3]);
  frame.rgb = cv::Mat(k.height, k.width, CV_8UC3, const_cast<uint8_t*>(images.rgb.data())).clone();
  frame.depth = cv::Mat(k.height, k.width, CV_32FC1, const_cast<float*>(images.depth.data())).clone();
  frame.instances = cv::Mat(k.height, k.width, CV_32SC1, world.instanceImage(images).data()).clone();
  for (const auto& instance : world.instanceLabels())
    frame.instance_info.push_back({instance.category, instance.tip_type, instance.tip_size, instance.nominal_size});
  return frame;
}

// The three scene views with `depth_noise`.
inline std::vector<perception::SensorFrame> sensorFrames(sim::SimWorld& world, double depth_noise, std::mt19937& rng) {
  std::vector<perception::SensorFrame> frames;
  auto views = world.renderViews();
  for (size_t v = 0; v < views.size(); ++v) {
    sim::addDepthNoise(views[v], depth_noise, rng);
    frames.push_back(sensorFrame(world, world.domain().cameras[v], views[v]));
  }
  return frames;
}

}  // namespace grab_tamp::test
