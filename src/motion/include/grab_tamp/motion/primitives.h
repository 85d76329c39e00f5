#pragma once
// The plan's symbolic actions as motions. Each PDDL action of a domain is
// bound (config/primitives.yaml) to one Primitive, chosen by name, and says
// which of its arguments are the primitive's object, target and region:
//   navigate  drive to where the region is in reach
//   open_region, close_region  work a region's articulation from its front
//   pick, place  (place: on a free spot of a region or of a target's support top)
//   pour      tilt the object (a source) with its opening over the target's
//   stir      strokes of the object's free end to the target's inner floor
//   insert    lower the object's free end into the target and let go
//   fasten    the object's (a tool's) free end onto the target's top, turned
// A region argument names a region of the map or a perceived object with a
// support top (a table the grounding chose).
// An action that holds nothing at its start picks its object first; pour and
// stir put the object back where it came from. What the executor knows of
// the scene is its Belief: the perceived objects, updated as it moves them,
// and the regions' geometry.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "grab_tamp/core/document.h"
#include "grab_tamp/motion/manipulator.h"

namespace grab_tamp::motion {

struct RegionInfo {
  std::string id, kind;
  Eigen::Vector3d floor = Eigen::Vector3d::Zero();  // centre of its floor or top, world frame
  Eigen::Vector2d half_area = Eigen::Vector2d::Zero();  // half extents along x and y for placements
  bool openable = false;
};

struct Belief {
  std::map<std::string, core::ObjectEvidence> objects;
  std::map<std::string, RegionInfo> regions;
  // Case-insensitive lookups: PDDL names are lower case. nullptr when unknown.
  core::ObjectEvidence* object(const std::string& name);
  const RegionInfo* region(const std::string& name) const;
};

struct ActionBinding {
  std::string primitive;
  int object = -1, target = -1, region = -1;  // argument positions, -1 when unused
  // place: the categories of perceived objects every one of which the spot
  // should lie `within` metres of (seats whose people reach it), as far as
  // the surface allows.
  std::vector<std::string> toward;
  double within = 0;
};

struct PrimitiveSettings {
  double pour_tilt = 1.5;         // radians the source is tilted from upright
  double pour_ready_tilt = 1.2;   // and held at over the target before and after, short of pouring
  double pour_clearance = 0.03;   // its lowest point this far above the target's rim
  int stir_strokes = 2;
  double stir_above_floor = 0.004;  // the stirrer's end comes this close to the inner floor
  double hover = 0.05;            // a free end waits this far above a rim before it goes in
  double insert_depth = 0.03;     // an inserted end goes at least this far below the rim, on to the floor where the arm clears the rim
  double hole_entry = -0.003;     // over a hole (a target with no opening), the end is let go this far below its top (negative: above)
  double fasten_turn = 1.5;       // radians the wrist turns a tool's tip on the screw head
  int step_attempts = 3;          // runs of a step whose motion failed (IK, planning, collision) before it put anything down; see execute()
  std::map<std::string, std::map<std::string, ActionBinding>> domains;  // domain -> action -> binding

  static PrimitiveSettings fromDocument(const core::Json& document, const std::string& source);
  static PrimitiveSettings load(const std::string& path);
};

// What a primitive works with: the motions, the belief it reads and updates,
// and a look at the held object before its free end is put to work at a
// point (none: empty).
struct PrimitiveContext {
  Manipulator& manipulator;
  Belief& belief;
  const PrimitiveSettings& settings;
  std::function<void(const Eigen::Vector3d& work)> look_at_held;
};

struct PrimitiveArgs {
  core::ObjectEvidence* object = nullptr;
  core::ObjectEvidence* target = nullptr;
  const RegionInfo* region = nullptr;
  const ActionBinding* binding = nullptr;  // its toward and within
};

class Primitive {
 public:
  virtual ~Primitive() = default;
  virtual Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const = 0;
};

const std::vector<std::string>& knownPrimitives();
// Throws MotionError for an unknown name.
std::unique_ptr<Primitive> makePrimitive(const std::string& name);

// Runs a domain's actions on the manipulator.
class ActionExecutor {
 public:
  // Throws MotionError when the settings bind no actions for `domain`.
  ActionExecutor(Manipulator& manipulator, Belief belief, const PrimitiveSettings& settings, const std::string& domain);

  // A precondition failure names an unbound action, a missing argument or
  // an object or region the belief does not know. A motion failure that
  // another pose may avoid, met before the step put anything down, is
  // recovered from and the step run again, up to step_attempts runs in all.
  Outcome execute(const std::string& action, const std::vector<std::string>& args);
  // Whether the last step, failed, left what the task planner knows as it
  // found it: the hand holds what it held, and nothing was put down. A task
  // plan may then go on from the state before that step.
  bool lastStepChangedNothing() const { return last_step_changed_nothing_; }
  const Belief& belief() const { return belief_; }
  // What was learnt since the belief was made (regions inspected, objects
  // seen): the objects it does not know yet, and every region as it is now.
  // What it knows of the objects the robot moved stays.
  void learn(const Belief& newer);
  // Why each step was run again, in order: "attempt 2 of 3 after IK failure: ...".
  const std::vector<std::string>& recoveries() const { return recoveries_; }
  // Looks at an object before the hand first reaches for it, and refines
  // what the belief knows of it: where it lies now (pushed since it was
  // seen?) and the parts the views before could not show. Called once per
  // object, before the step that picks it; an object the robot moved itself
  // is known from its own motions.
  using LookBeforeGrasp = std::function<void(core::ObjectEvidence& object)>;
  void lookBeforeGrasping(LookBeforeGrasp look) { look_before_grasp_ = std::move(look); }
  // Looks at the held object, at its pose now (`held_now`), before its free
  // end first goes to work (a stir, an insertion, a fastening): the
  // observation of it, if the view saw it, which refines what the hand
  // knows of its length and its thin end. Once per held object, and only
  // for a compact one: its free end would be its bottom, which for a tool
  // seen end-on before (a driver in a cabinet) is wrong. It is first held
  // up, level and across the view, over where it will work.
  using LookAtHeld = std::function<std::optional<core::ObjectEvidence>(const core::ObjectEvidence& held_now)>;
  void lookingAtHeld(LookAtHeld look) { look_at_held_ = std::move(look); }

 private:
  void lookBeforeFirstGrasp(core::ObjectEvidence* object);
  void lookAtHeldOnce(const Eigen::Vector3d& work);

  Outcome runRecovering(const Primitive& primitive, const PrimitiveArgs& args);

  Manipulator& manipulator_;
  Belief belief_;
  const PrimitiveSettings& settings_;
  std::map<std::string, std::pair<ActionBinding, std::unique_ptr<Primitive>>> actions_;
  std::vector<std::string> recoveries_;
  bool last_step_changed_nothing_ = true;
  LookBeforeGrasp look_before_grasp_;
  LookAtHeld look_at_held_;
  std::set<std::string> looked_at_or_held_, seen_in_hand_;
};

}  // namespace grab_tamp::motion
