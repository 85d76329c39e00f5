#include "grab_tamp/motion/motion_settings.h"

#include <mujoco/mujoco.h>

#include <algorithm>

#include "grab_tamp/core/text.h"

namespace grab_tamp::motion {
namespace {

using core::FieldReader;
using core::numberInRange;
using core::readSection;

std::vector<double> numbers(const FieldReader& reader, const std::string& key, size_t count) {
  std::vector<double> values;
  const auto& list = reader.array(key, true);
  for (const auto& value : list)
    if (value.is_number()) values.push_back(value.get<double>());
  if (values.size() != list.size() || values.size() != count)
    reader.diagnostics().add(core::childPath(reader.path(), key),
                             "must be a list of " + std::to_string(count) + " numbers, one per arm joint");
  return values;
}

}  // namespace

const std::vector<std::string>& knownPlanners() {
  static const std::vector<std::string> kPlanners{"RRTConnect", "RRT", "PRM", "KPIECE1", "BKPIECE1", "LBKPIECE1"};
  return kPlanners;
}

MotionSettings MotionSettings::fromDocument(const core::Json& document, const std::string& source) {
  core::Diagnostics diagnostics(source);
  FieldReader root(document, "", diagnostics);
  if (!root.isObject()) diagnostics.add("", "must be a map");
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"robot", "ik", "planning", "limits", "look"});
  MotionSettings s;
  readSection(root, "robot", {"root_body", "arm_joints", "base_joints", "hand_site", "rest_posture"}, [&](const FieldReader& r) {
    s.robot.root_body = r.requiredString("root_body");
    s.robot.arm_joints = r.stringList("arm_joints", true);
    s.robot.base_joints = r.stringList("base_joints", true);
    if (s.robot.base_joints.size() != 3)
      diagnostics.add("robot.base_joints", "must name the x, y and yaw joints of the base");
    s.robot.hand_site = r.requiredString("hand_site");
    s.robot.rest_posture = numbers(r, "rest_posture", s.robot.arm_joints.size());
  });
  readSection(root, "ik", {"max_iterations", "damping", "position_tolerance", "orientation_tolerance", "restarts", "posture_weight"},
              [&](const FieldReader& r) {
                s.ik.max_iterations = static_cast<int>(numberInRange(r, "max_iterations", 1, 100000));
                s.ik.damping = numberInRange(r, "damping", 1e-6, 10);
                s.ik.position_tolerance = numberInRange(r, "position_tolerance", 1e-6, 0.1);
                s.ik.orientation_tolerance = numberInRange(r, "orientation_tolerance", 1e-6, 1);
                s.ik.restarts = static_cast<int>(numberInRange(r, "restarts", 0, 1000));
                s.ik.posture_weight = numberInRange(r, "posture_weight", 0, 1);
              });
  readSection(root, "planning", {"planner", "timeout", "max_checks", "resolution", "path_check_step", "simplify", "collision_margin"},
              [&](const FieldReader& r) {
    s.planning.planner = r.requiredString("planner");
    const auto& known = knownPlanners();
    if (std::find(known.begin(), known.end(), s.planning.planner) == known.end())
      diagnostics.add("planning.planner", "unknown planner '" + s.planning.planner + "' (expected " + core::joined(known) + ")");
    s.planning.timeout = numberInRange(r, "timeout", 1e-3, 600);
    s.planning.max_checks = static_cast<long>(numberInRange(r, "max_checks", 0, 1e9));
    s.planning.resolution = numberInRange(r, "resolution", 1e-4, 0.5);
    s.planning.path_check_step = numberInRange(r, "path_check_step", 1e-4, 0.5);
    s.planning.simplify = r.optionalBool("simplify", true);
    s.planning.collision_margin = numberInRange(r, "collision_margin", 0, 0.1);
  });
  readSection(root, "limits", {"max_velocity", "max_acceleration", "base_velocity", "base_acceleration"}, [&](const FieldReader& r) {
    s.limits.max_velocity = numberInRange(r, "max_velocity", 1e-3, 100);
    s.limits.max_acceleration = numberInRange(r, "max_acceleration", 1e-3, 1000);
    s.limits.base_velocity = numberInRange(r, "base_velocity", 1e-3, 100);
    s.limits.base_acceleration = numberInRange(r, "base_acceleration", 1e-3, 1000);
  });
  readSection(root, "look", {"head_joints", "camera", "side_pan", "max_tilt", "headings", "occluder_groups", "sight_margin", "attempts", "head_velocity", "head_acceleration"},
              [&](const FieldReader& r) {
    s.look.head_joints = r.stringList("head_joints", true);
    if (s.look.head_joints.size() != 2) diagnostics.add("look.head_joints", "must name the pan and the tilt joint");
    s.look.camera = r.requiredString("camera");
    s.look.side_pan = numberInRange(r, "side_pan", 0, 3.2);
    s.look.max_tilt = numberInRange(r, "max_tilt", 0, 1.6);
    s.look.headings = static_cast<int>(numberInRange(r, "headings", 1, 360));
    s.look.occluder_groups.clear();
    for (const auto& group : r.array("occluder_groups", true)) {
      if (!group.is_number_integer() || group.get<int>() < 0 || group.get<int>() >= mjNGROUP)
        diagnostics.add("look.occluder_groups", "must list geom groups, integers 0 to " + std::to_string(mjNGROUP - 1));
      else s.look.occluder_groups.push_back(group.get<int>());
    }
    s.look.sight_margin = numberInRange(r, "sight_margin", 0, 1);
    s.look.attempts = static_cast<int>(numberInRange(r, "attempts", 1, 100));
    s.look.head_velocity = numberInRange(r, "head_velocity", 1e-3, 100);
    s.look.head_acceleration = numberInRange(r, "head_acceleration", 1e-3, 1000);
  });
  diagnostics.throwIfAny();
  return s;
}

MotionSettings MotionSettings::load(const std::string& path) { return fromDocument(core::loadDocument(path), path); }

}  // namespace grab_tamp::motion
