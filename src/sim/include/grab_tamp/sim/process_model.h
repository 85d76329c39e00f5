#pragma once
// What physics alone does not track: contents, stirred, fastened, used,
// held. Each changes only when the physical state earns it:
//  - pour: a source holding a substance is tilted past the threshold with
//    its opening above the target's opening; the target gains the substance
//    and is no longer stirred;
//  - stir: a stirrer's lower end comes down inside a vessel's opening to its
//    inner floor (each arrival is one stroke);
//  - fasten: a driver's tip is at the head of a screw that stands in the
//    workpiece's hole and fills it, and tip type and size fit the head.
// The thresholds are in scenes/process.yaml. The evaluator's alone: no
// decision-making code may read it.
#include <map>
#include <set>
#include <string>

#include "grab_tamp/core/document.h"
#include "grab_tamp/sim/sim_world.h"

namespace grab_tamp::sim {

struct ProcessSettings {
  double pour_tilt = 1.4;           // radians from upright before anything flows
  double pour_reach = 0.05;         // m: the source's opening within this of the target's (planar)
  double pour_height = 0.25;        // m: and at most this far above it
  double stir_floor = 0.012;        // m: a stirrer's end this close to the inner floor reaches it
  double tip_reach = 0.01;          // m: a driver's tip this close to the screw head engages it
  double tip_size_tolerance = 0.0005;
  double hole_tolerance = 0.003;    // m: a screw's axis within this of the hole's centre stands in it
  double hole_max_clearance = 0.001;  // m: a shank this much thinner than the hole does not hold
  static ProcessSettings fromDocument(const core::Json& document, const std::string& source);
  static ProcessSettings load(const std::string& path);
};

struct ObjectState {
  std::set<std::string> contents;
  bool stirred = false;
  bool fastened = false;  // screws
  bool used = false;      // drivers that fastened something
  bool held = false;
};

class ProcessModel {
 public:
  // Sources start with the contents their variant gives them.
  ProcessModel(const SimWorld& world, ProcessSettings settings);

  // Applies the rules to the world's current physical state.
  void update(const SimWorld& world);
  void setHeld(const std::string& object, bool held);
  const ObjectState& state(const std::string& object) const { return states_.at(object); }
  const std::map<std::string, ObjectState>& states() const { return states_; }

 private:
  void pour(const SimWorld& world, const ObjectSpec& source);
  void stir(const SimWorld& world, const ObjectSpec& stirrer);
  void fasten(const SimWorld& world, const ObjectSpec& driver);

  ProcessSettings settings_;
  std::map<std::string, ObjectState> states_;
  std::set<std::pair<std::string, std::string>> at_bottom_;  // (stirrer, vessel) pairs touching the floor now
};

// Where things are, in the world frame, from an object's shape and pose.
struct ObjectFrames {
  static mjtNum tilt(const SimWorld& world, const std::string& object);  // radians from upright
  static void point(const SimWorld& world, const std::string& object, const mjtNum local[3], mjtNum world_point[3]);
  static void opening(const SimWorld& world, const ObjectSpec& vessel, mjtNum centre[3]);  // rim centre
  static void lowerEnd(const SimWorld& world, const ObjectSpec& stick, mjtNum end[3]);
};

}  // namespace grab_tamp::sim
