#include "grab_tamp/sim/goal_checker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace grab_tamp::sim {
namespace {

using core::Json;

constexpr double kStableSpeed = 0.05;  // m/s: slower than this an object rests
constexpr double kStableSpin = 0.5;    // rad/s

const double* positionOf(const SimWorld& world, const std::string& object) {
  return world.data()->xpos + 3 * requireId(world.model(), mjOBJ_BODY, object);
}

// Why `object` does not rest in the region ("" when it does).
std::string whyNotResting(const SimWorld& world, const ObjectSpec& object, const std::string& region_id) {
  const RegionSpec* region = world.domain().findRegion(region_id);
  if (!region) return "there is no region " + region_id;
  const double* site = world.data()->site_xpos + 3 * requireId(world.model(), mjOBJ_SITE, region->site);
  const double* p = positionOf(world, object.id);
  const double* velocity = world.data()->cvel + 6 * requireId(world.model(), mjOBJ_BODY, object.id);  // angular, linear
  if (!region->volumeAt(site).contains({p[0], p[1], p[2]}, 0.03)) {
    char where[64];
    std::snprintf(where, sizeof where, " (it is at %.3f %.3f %.3f)", p[0], p[1], p[2]);
    return "is not in " + region_id + where;
  }
  if (mju_norm3(velocity + 3) >= kStableSpeed || mju_norm3(velocity) >= kStableSpin) return "is still moving in " + region_id;
  return "";
}

double planar(const double* a, const double* b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

// A stick standing in the vessel's opening, narrow enough to pass it: ""
// when there is one, else what the nearest stick misses by.
std::string whyNoFittingUtensil(const SimWorld& world, const ObjectSpec& vessel) {
  mjtNum rim[3];
  ObjectFrames::opening(world, vessel, rim);
  const double opening = 2 * (vessel.size.at("radius") - (vessel.size.count("wall") ? vessel.size.at("wall") : 0.004));
  std::string nearest = "has no fitting utensil in it: there is no stick";
  double nearest_off = INFINITY;
  for (const auto& stick : world.variant().objects) {
    if (stick.shape != "stick") continue;
    mjtNum end[3];
    ObjectFrames::lowerEnd(world, stick, end);
    const double off = planar(end, rim);
    if (off < opening / 2 && end[2] < rim[2] && stick.size.at("width") < opening) return "";
    if (off >= nearest_off) continue;
    nearest_off = off;
    char why[192];
    std::snprintf(why, sizeof why,
                  "has no fitting utensil in it: the nearest stick, %s, has its lower end %.3f m off the opening's centre, "
                  "%.3f m above the rim",
                  stick.id.c_str(), off, end[2] - rim[2]);
    nearest = why;
  }
  return nearest;
}

class Checker {
 public:
  Checker(const SimWorld& world, const ProcessModel& process, double seat_reach)
      : world_(world), process_(process), seat_reach_(seat_reach) {}

  GoalResult check(const Json& goal, size_t index) const {
    GoalResult result;
    result.goal = goal.dump();
    if (goal.contains("fastened_at")) return fastened(goal, result);
    const Json holds = goal.value("holds", Json::object());
    const auto categories = holds.value("category", std::vector<std::string>{});
    std::vector<std::string> misses;
    for (const auto& object : world_.variant().objects) {
      if (std::find(categories.begin(), categories.end(), object.category) == categories.end()) continue;
      std::string why = process_.state(object.id).held ? "is held" : whyNotPlaced(goal, object);
      if (why.empty()) why = whyNotEarned(holds, object);
      if (why.empty()) {
        result.satisfied = true;
        result.detail = object.id + " satisfies it";
        return result;
      }
      misses.push_back(object.id + " " + why);
    }
    if (!goal.contains("at") && !goal.contains("near_seat") && !goal.contains("reachable_from") && !goal.contains("on"))
      throw core::InputError({world_.variant().source + ": " + core::indexPath("goals", index) + ": unknown goal form " + goal.dump()});
    result.detail = "no object of " + Json(categories).dump() + " satisfies it";
    for (size_t i = 0; i < misses.size(); ++i) result.detail += (i ? "; " : ": ") + misses[i];
    return result;
  }

 private:
  std::string whyNotPlaced(const Json& goal, const ObjectSpec& object) const {
    if (goal.contains("at")) return whyNotResting(world_, object, goal["at"]);
    if (goal.contains("on")) return whyNotResting(world_, object, goal["on"]);
    std::vector<std::string> seats = goal.contains("near_seat") ? std::vector<std::string>{goal["near_seat"]}
                                                                : goal["reachable_from"].get<std::vector<std::string>>();
    const double* p = positionOf(world_, object.id);
    if (p[2] <= 0.3) return "is on the floor";
    for (const auto& seat : seats)
      if (planar(p, positionOf(world_, seat)) > seat_reach_) return "is out of reach of " + seat;
    return "";
  }

  std::string whyNotEarned(const Json& holds, const ObjectSpec& object) const {
    const ObjectState& state = process_.state(object.id);
    for (const auto& substance : holds.value("contains", std::vector<std::string>{}))
      if (!state.contents.count(substance)) return "holds no " + substance;
    if (holds.value("stirred", false) && !state.stirred) return "is not stirred";
    if (holds.value("used", false) && !state.used) return "is not used";
    if (holds.value("utensil_that_fits", false)) return whyNoFittingUtensil(world_, object);
    return "";
  }

  GoalResult fastened(const Json&, GoalResult result) const {
    for (const auto& [id, state] : process_.states())
      if (state.fastened) {
        result.satisfied = true;
        result.detail = id + " is fastened in the hole";
        return result;
      }
    result.detail = "no screw is fastened in the hole" + wherePartsAre();
    return result;
  }

  // Each screw's head against each workpiece's hole: off its axis, above its top.
  std::string wherePartsAre() const {
    std::string where;
    for (const auto& screw : world_.variant().objects)
      for (const auto& workpiece : world_.variant().objects) {
        if (screw.shape != "screw" || workpiece.shape != "workpiece") continue;
        const mjtNum head_local[3] = {0, 0, screw.size.at("length")}, hole_local[3] = {0, 0, workpiece.size.at("height")};
        mjtNum head[3], hole[3];
        ObjectFrames::point(world_, screw.id, head_local, head);
        ObjectFrames::point(world_, workpiece.id, hole_local, hole);
        char line[160];
        std::snprintf(line, sizeof line, "%s %s's head is %.1f mm off %s's hole, %.1f mm above its top", where.empty() ? ":" : ";",
                      screw.id.c_str(), 1000 * planar(head, hole), workpiece.id.c_str(), 1000 * (head[2] - hole[2]));
        where += line;
      }
    return where;
  }

  const SimWorld& world_;
  const ProcessModel& process_;
  double seat_reach_;
};

}  // namespace

std::vector<GoalResult> checkGoals(const SimWorld& world, const ProcessModel& process, double seat_reach) {
  const Checker checker(world, process, seat_reach);
  std::vector<GoalResult> results;
  for (size_t i = 0; i < world.variant().goals.size(); ++i) results.push_back(checker.check(world.variant().goals[i], i));
  return results;
}

}  // namespace grab_tamp::sim
