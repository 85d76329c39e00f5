#include "grab_tamp/sim/process_model.h"

#include <cmath>

namespace grab_tamp::sim {
namespace {

bool isVessel(const ObjectSpec& object) { return object.shape == "vessel"; }

double planarDistance(const mjtNum a[3], const mjtNum b[3]) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

int bodyOf(const SimWorld& world, const std::string& object) { return requireId(world.model(), mjOBJ_BODY, object); }

}  // namespace

ProcessSettings ProcessSettings::fromDocument(const core::Json& document, const std::string& source) {
  core::Diagnostics diagnostics(source);
  core::FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"pour_tilt", "pour_reach", "pour_height", "stir_floor", "tip_reach", "tip_size_tolerance",
                          "hole_tolerance", "hole_max_clearance"});
  ProcessSettings s;
  const auto read = [&](const char* key, double& value) {
    const auto number = root.optionalNumber(key);
    if (!number) diagnostics.add(key, "required threshold is missing");
    else if (*number <= 0) diagnostics.add(key, "must be > 0");
    else value = *number;
  };
  read("pour_tilt", s.pour_tilt);
  read("pour_reach", s.pour_reach);
  read("pour_height", s.pour_height);
  read("stir_floor", s.stir_floor);
  read("tip_reach", s.tip_reach);
  read("tip_size_tolerance", s.tip_size_tolerance);
  read("hole_tolerance", s.hole_tolerance);
  read("hole_max_clearance", s.hole_max_clearance);
  diagnostics.throwIfAny();
  return s;
}

ProcessSettings ProcessSettings::load(const std::string& path) { return fromDocument(core::loadDocument(path), path); }

mjtNum ObjectFrames::tilt(const SimWorld& world, const std::string& object) {
  const mjtNum* rotation = world.data()->xmat + 9 * bodyOf(world, object);
  return std::acos(std::clamp<mjtNum>(rotation[8], -1, 1));  // the body z axis against world z
}

void ObjectFrames::point(const SimWorld& world, const std::string& object, const mjtNum local[3], mjtNum out[3]) {
  const int body = bodyOf(world, object);
  mju_rotVecMat(out, local, world.data()->xmat + 9 * body);
  mju_addTo3(out, world.data()->xpos + 3 * body);
}

void ObjectFrames::opening(const SimWorld& world, const ObjectSpec& vessel, mjtNum centre[3]) {
  const mjtNum rim[3] = {0, 0, vessel.size.at("height")};
  point(world, vessel.id, rim, centre);
}

void ObjectFrames::lowerEnd(const SimWorld& world, const ObjectSpec& stick, mjtNum end[3]) {
  const double half = stick.size.at("length") / 2, z = stick.size.at("thickness") / 2;
  const mjtNum a_local[3] = {-half, 0, z}, b_local[3] = {half, 0, z};
  mjtNum a[3], b[3];
  point(world, stick.id, a_local, a);
  point(world, stick.id, b_local, b);
  mju_copy3(end, a[2] < b[2] ? a : b);
}

ProcessModel::ProcessModel(const SimWorld& world, ProcessSettings settings) : settings_(settings) {
  for (const auto& object : world.variant().objects) {
    ObjectState& state = states_[object.id];
    state.contents.insert(object.contains.begin(), object.contains.end());
  }
}

void ProcessModel::setHeld(const std::string& object, bool held) { states_.at(object).held = held; }

void ProcessModel::update(const SimWorld& world) {
  for (const auto& object : world.variant().objects) {
    if (isVessel(object) && !states_[object.id].contents.empty()) pour(world, object);
    if (object.shape == "stick") stir(world, object);
    if (object.shape == "driver") fasten(world, object);
  }
}

void ProcessModel::pour(const SimWorld& world, const ObjectSpec& source) {
  if (ObjectFrames::tilt(world, source.id) < settings_.pour_tilt) return;
  mjtNum spout[3];
  ObjectFrames::opening(world, source, spout);
  for (const auto& target : world.variant().objects) {
    if (target.id == source.id || !isVessel(target)) continue;
    mjtNum rim[3];
    ObjectFrames::opening(world, target, rim);
    const double above = spout[2] - rim[2];
    const double reach = std::max(settings_.pour_reach, target.size.at("radius") - 0.004);
    if (planarDistance(spout, rim) > reach || above < 0 || above > settings_.pour_height) continue;
    ObjectState& state = states_[target.id];
    for (const auto& substance : states_[source.id].contents) state.contents.insert(substance);
    state.stirred = false;
  }
}

void ProcessModel::stir(const SimWorld& world, const ObjectSpec& stirrer) {
  mjtNum end[3];
  ObjectFrames::lowerEnd(world, stirrer, end);
  for (const auto& vessel : world.variant().objects) {
    if (!isVessel(vessel) || ObjectFrames::tilt(world, vessel.id) > 0.3) continue;
    mjtNum rim[3], floor_local[3] = {0, 0, vessel.size.at("height") - vessel.size.at("depth")}, floor[3];
    ObjectFrames::opening(world, vessel, rim);
    ObjectFrames::point(world, vessel.id, floor_local, floor);
    const double inner_radius = vessel.size.at("radius") - (vessel.size.count("wall") ? vessel.size.at("wall") : 0.004);
    const bool inside = planarDistance(end, rim) < inner_radius && end[2] < rim[2];
    const bool at_bottom = inside && end[2] - floor[2] <= settings_.stir_floor;
    const bool arrived = at_bottom && at_bottom_.insert({stirrer.id, vessel.id}).second;
    if (!at_bottom) at_bottom_.erase({stirrer.id, vessel.id});
    if (arrived) states_[vessel.id].stirred = true;  // a stroke to the bottom, not merely standing there
  }
}

void ProcessModel::fasten(const SimWorld& world, const ObjectSpec& driver) {
  const mjtNum tip_local[3] = {driver.size.at("length"), 0, driver.size.at("handle_radius")};
  mjtNum tip[3];
  ObjectFrames::point(world, driver.id, tip_local, tip);
  for (const auto& screw : world.variant().objects) {
    if (screw.shape != "screw") continue;
    const mjtNum head_local[3] = {0, 0, screw.size.at("length")};
    mjtNum head[3];
    ObjectFrames::point(world, screw.id, head_local, head);
    if (mju_dist3(tip, head) > settings_.tip_reach) continue;
    const bool fits = driver.tip == screw.tip &&
                      std::abs(driver.size.at("tip_size") - screw.size.at("tip_size")) <= settings_.tip_size_tolerance;
    if (!fits) continue;
    for (const auto& workpiece : world.variant().objects) {
      if (workpiece.shape != "workpiece") continue;
      const mjtNum hole_local[3] = {0, 0, workpiece.size.at("height")};
      mjtNum hole[3];
      ObjectFrames::point(world, workpiece.id, hole_local, hole);
      const double shank = nominalSize(screw), hole_width = nominalSize(workpiece);
      const bool snug = shank <= hole_width && shank >= hole_width - settings_.hole_max_clearance;
      const bool in_hole = planarDistance(head, hole) <= settings_.hole_tolerance && snug &&
                           head[2] >= hole[2] - 0.005 && head[2] <= hole[2] + screw.size.at("length");
      if (!in_hole) continue;
      states_[screw.id].fastened = true;
      states_[driver.id].used = true;
    }
  }
}

}  // namespace grab_tamp::sim
