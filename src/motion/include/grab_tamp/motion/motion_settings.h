#pragma once
// Every tunable number of motion, from config/motion.yaml.
#include <string>
#include <vector>

#include "grab_tamp/core/document.h"

namespace grab_tamp::motion {

struct RobotSettings {
  std::string root_body = "base";
  std::vector<std::string> arm_joints, base_joints;
  std::string hand_site = "grasp_site";
  std::vector<double> rest_posture;
};

struct IkSettings {
  int max_iterations = 150;
  double damping = 0.05;
  double position_tolerance = 0.003, orientation_tolerance = 0.03;
  int restarts = 8;
  double posture_weight = 0.02;
};

struct PlanningSettings {
  std::string planner = "RRTConnect";
  double timeout = 1.0, resolution = 0.01;
  // Validity checks one motion may spend; 0: none. Unlike the timeout, it
  // ends a search at the same point however loaded the machine is.
  long max_checks = 0;
  double path_check_step = 0.01;  // radians of the fastest joint between checks of a solution
  bool simplify = true;
  double collision_margin = 0.005;
};

struct LimitSettings {
  double max_velocity = 1.0, max_acceleration = 2.0;
  double base_velocity = 0.5, base_acceleration = 1.0;
};

// The closer look: the head's joints and camera, and how the robot stands
// to look. The head turns `side_pan` off the base's heading, so that the
// arm's driving posture, ahead of the base, stays out of the image.
struct LookSettings {
  std::vector<std::string> head_joints{"head_pan", "head_tilt"};  // pan about z, then tilt about y
  std::string camera = "head_camera";
  double side_pan = 1.2;      // rad
  // Steeper, the lower part of the image sees the robot's own base: a
  // stand for a low target is farther away than asked.
  double max_tilt = 1.1;      // rad below the horizontal
  int headings = 12;          // directions around the target a stand is sought from, nearest the robot first
  std::vector<int> occluder_groups{0};  // geom groups that can hide the target: the robot and the map, not the objects
  double sight_margin = 0.05;  // m: a hit this much short of the target hides it
  int attempts = 4;           // stands driven to before the look fails
  double head_velocity = 1.0, head_acceleration = 2.0;  // rad/s, rad/s^2
};

struct MotionSettings {
  RobotSettings robot;
  IkSettings ik;
  PlanningSettings planning;
  LimitSettings limits;
  LookSettings look;

  // Throws core::InputError naming the file and field.
  static MotionSettings fromDocument(const core::Json& document, const std::string& source);
  static MotionSettings load(const std::string& path);
};

// The planners the `planning.planner` field may name.
const std::vector<std::string>& knownPlanners();

}  // namespace grab_tamp::motion
