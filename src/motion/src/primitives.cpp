#include "grab_tamp/motion/primitives.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "grab_tamp/core/text.h"
#include "grab_tamp/motion/motion_error.h"

namespace grab_tamp::motion {
namespace {

using core::FieldReader;
using core::lowerCase;
using core::numberInRange;

constexpr double kBeforeTheFront = 0.1;  // m before a region's front a navigation may stand to reach
constexpr int kDirections = 8;        // headings tried for a pour or a stick's free end
constexpr double kSpotStep = 0.02;    // grid of candidate spots on a region, metres
constexpr double kSpotClearance = 0.02;
constexpr double kHandRadius = 0.07;  // metres round the hand site that the wrist and fingers take as they come down
constexpr double kRoomySpot = 0.05;   // metres from its neighbours at which a spot is as good as any
constexpr size_t kSpotsTried = 3;     // free spots a place tries, best first, while the motion fails for its geometry,
constexpr double kSpotsApart = 0.06;  //   each this far from the others
constexpr double kOnSurface = 0.05;   // metres an object's bottom may be off a surface it stands on
// Radians a stick in a vessel may lean from vertical, towards the hand's
// side or away: a stand that reaches the floor upright may be missing.
const std::vector<double> kVesselLeans{0.0, -0.3, 0.3};
constexpr double kThinnestBottom = 0.005;  // metres between a vessel's base and its inner floor, at least
constexpr double kFloorStddevs = 2.0;      // a vessel's floor lies at most this many stddevs below its measured depth
constexpr double kShownAbove = 0.08;  // metres above where it will work that a held object is looked at: under the head, clear of the hand

Outcome failed(Failure failure, std::string detail) { return {failure, std::move(detail)}; }

Eigen::Vector3d centreOf(const core::ObjectEvidence& object) {
  return {object.position[0], object.position[1], object.position[2]};
}
double heightOf(const core::ObjectEvidence& object) { return object.extents.height ? object.extents.height->value : 0.0; }
double radiusOf(const core::ObjectEvidence& object) {
  return object.extents.length ? object.extents.length->value / 2 : 0.0;
}
Eigen::Vector3d rimOf(const core::ObjectEvidence& object) {
  return centreOf(object) + Eigen::Vector3d(0, 0, heightOf(object) / 2);
}
Eigen::Isometry3d poseAt(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = translation;
  return pose;
}
Eigen::Matrix3d yawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
double headingTo(const Eigen::Vector3d& from, const Eigen::Vector3d& to) { return std::atan2(to.y() - from.y(), to.x() - from.x()); }

// Picks `object` unless the hand holds it already.
Outcome holding(core::ObjectEvidence& object, Manipulator& manipulator) {
  if (!manipulator.held().empty() && manipulator.heldEvidence().id == object.id) return {};
  if (!manipulator.held().empty())
    return failed(Failure::PreconditionNotMet, "the hand holds " + manipulator.held() + ", not " + object.id);
  return manipulator.pick(object);
}

// Holding `object`, and seen in the hand, for work with its free end at `work`.
Outcome holdingToWorkWith(core::ObjectEvidence& object, const Eigen::Vector3d& work, PrimitiveContext& context) {
  Outcome held = holding(object, context.manipulator);
  if (held && context.look_at_held) context.look_at_held(work);
  return held;
}

// The end of the held object that points away from the hand, in the
// object's frame: the thin end of an elongated object whose ends perception
// told apart, else its far end; the bottom otherwise.
Eigen::Vector3d freeEnd(const Manipulator& manipulator) {
  const core::ObjectEvidence& held = manipulator.heldEvidence();
  if (held.thin_end && isElongated(held)) {  // on the box's long axis, which end of it the views told: a view's yaw may differ from the box's a little
    const Eigen::Vector3d offset(held.thin_end->data());
    const double along = std::cos(held.yaw) * offset.x() + std::sin(held.yaw) * offset.y();
    return Eigen::Vector3d(along >= 0 ? offset.head<2>().norm() : -offset.head<2>().norm(), 0, offset.z());
  }
  if (isElongated(held)) {
    const double grasp_offset = manipulator.handInObject().translation().x();
    return Eigen::Vector3d((grasp_offset >= 0 ? -1.0 : 1.0) * held.extents.length->value / 2, 0, 0);
  }
  return Eigen::Vector3d(0, 0, -heightOf(held) / 2);
}

// Object poses whose free end points straight down and sits at each of
// `points`, turned about the vertical so that the hand's approach points
// along `heading`: a hand holding a stick upright from the side. How far the
// approach tilts from level is the grasp's: held near its upper end, leaning
// towards the free end, the hand comes from above. Leaning by `lean` about
// the horizontal square to the heading, the stick's upper end goes along the
// heading (lean > 0, the hand steeper) or back (lean < 0, the hand more level).
std::vector<Eigen::Isometry3d> endDownPoses(const Manipulator& manipulator, const std::vector<Eigen::Vector3d>& points,
                                            double heading, double lean) {
  const Eigen::Vector3d end = freeEnd(manipulator);
  // Along the axis an elongated object lies on (its free end may lie off its box's centre line).
  const Eigen::Vector3d along = isElongated(manipulator.heldEvidence()) ? Eigen::Vector3d(end.x(), 0.0, 0.0) : end;
  const Eigen::Matrix3d down = Eigen::Quaterniond::FromTwoVectors(along.normalized(), -Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d approach = down * manipulator.handInObject().linear().col(0);
  const Eigen::Vector3d square = Eigen::Vector3d::UnitZ().cross(Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0));
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(lean, square).toRotationMatrix() *
                                   yawRotation(heading - std::atan2(approach.y(), approach.x())) * down;
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& point : points) poses.push_back(poseAt(rotation, point - rotation * end));
  return poses;
}

// What a primitive does once the held object's end is over its target, from the poses chosen.
using FromEndDown = std::function<Outcome(const std::vector<Eigen::Isometry3d>& chosen)>;

// Carries the held object's free end to the first point from the first
// heading that reaches every point, the robot's way first, at each of
// `leans` in turn (radians from vertical); then does `then` from there. Where `then` fails
// before anything moved the held object further, the next heading is tried.
Outcome carryEndDown(Manipulator& manipulator, const std::vector<Eigen::Vector3d>& points, const std::vector<double>& leans,
                     const FromEndDown& then) {
  const Eigen::Vector3d from = manipulator.heldPoseAtGrasp().translation();
  const double first = headingTo(from, points.front());
  Outcome outcome = failed(Failure::IkFailure, "no heading reaches the held object's end to its target");
  for (const double lean : leans)
    for (int k = 0; k < kDirections; ++k) {
      const double heading = first + (k % 2 ? 1 : -1) * ((k + 1) / 2) * (2 * M_PI / kDirections);
      const std::vector<Eigen::Isometry3d> chosen = endDownPoses(manipulator, points, heading, lean);
      outcome = manipulator.carry({chosen.front()}, {chosen.begin() + 1, chosen.end()});
      if (outcome) outcome = then(chosen);
      if (outcome || !outcome.anotherPoseMayDo()) return outcome;
    }
  return outcome;
}

// The believed object where the hand let it go: a grasp that settled or a
// base that stopped off its goal leave it a little off the target.
Outcome believeReleased(Outcome put_down, core::ObjectEvidence& object, const Manipulator& manipulator) {
  if (put_down) {
    object.position[0] = manipulator.releasedAt().x();
    object.position[1] = manipulator.releasedAt().y();
  }
  return put_down;
}

// The side of a region's area nearest the robot's side of the room, and
// the way out of it (-x: the counter's, the bench's and the drawers' fronts).
const Eigen::Vector3d kOutOfTheFront = -Eigen::Vector3d::UnitX();
Eigen::Vector3d frontOf(const RegionInfo& region) { return region.floor + region.half_area.x() * kOutOfTheFront; }

class Navigate : public Primitive {
 public:
  Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const override {
    Manipulator& m = context.manipulator;
    // Where the hand would be to put something down there: pointing down, or
    // as it holds what it carries, upright and clear of the top; where that
    // does not fit (in a cabinet, under its top), reaching in level from the
    // robot's side, to the middle or else to the front.
    const Eigen::Vector3d floor = args.region->floor;
    const BasePose base = m.basePose();
    const double heading = headingTo(Eigen::Vector3d(base.x, base.y, 0), floor);
    Eigen::Isometry3d over = Eigen::Isometry3d::Identity(), level = Eigen::Isometry3d::Identity();
    over.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    level.linear() = yawRotation(heading);
    const double clear = context.settings.hover + 0.1;
    const double above = clear + (m.held().empty() ? 0.0 : heightOf(m.heldEvidence()));
    if (!m.held().empty()) over.linear() = m.heldPoseAtGrasp().linear() * m.handInObject().linear();
    over.translation() = floor + Eigen::Vector3d(0, 0, above);
    level.translation() = floor + Eigen::Vector3d(0, 0, clear);
    // Deep in a cabinet the middle may be out of reach, or behind its closed
    // door: a stand reaching just before its front serves, the motions after
    // it choose their own.
    Eigen::Isometry3d front = level;
    front.translation() = frontOf(*args.region) + kBeforeTheFront * kOutOfTheFront + Eigen::Vector3d(0, 0, clear);
    auto stand = m.standingPose({over}, 0.0);
    if (!stand) stand = m.standingPose({level}, heading);
    if (!stand) stand = m.standingPose({front}, heading);
    if (!stand) return m.noStandReaches(args.region->id);
    return m.driveBase(*stand);
  }
};

class Articulate : public Primitive {
 public:
  explicit Articulate(bool open) : open_(open) {}
  Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const override {
    if (!args.region->openable) return failed(Failure::PreconditionNotMet, args.region->id + " has nothing to open or close");
    return context.manipulator.articulate(args.region->id, frontOf(*args.region) + Eigen::Vector3d(0, 0, 0.05), open_);
  }

 private:
  bool open_;
};

class Pick : public Primitive {
 public:
  Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const override {
    return holding(*args.object, context.manipulator);
  }
};

// A perceived support's top as a region to stand at and put things on: its
// measured plane at the object's centre, the area axis-aligned inside its
// extents (turned by the object's yaw); nullopt without a plane.
std::optional<RegionInfo> supportTopOf(const core::ObjectEvidence& support) {
  const auto& top = support.support;
  const auto& box = support.extents;
  const auto length = top.length ? top.length : box.length, width = top.width ? top.width : box.width;
  if (!top.height || !length || !width) return std::nullopt;
  const double c = std::abs(std::cos(support.yaw)), s = std::abs(std::sin(support.yaw));
  const double along = length->value / 2, across = width->value / 2;
  const bool along_x = c >= s;  // the length runs closer to x than to y
  RegionInfo region{support.id, "surface", centreOf(support), Eigen::Vector2d::Zero(), false};
  region.floor.z() = top.height->value;
  const double hx = along_x ? along : across, hy = along_x ? across : along, off = std::min(c, s);
  region.half_area = Eigen::Vector2d(std::max(0.0, hx - hy * off), std::max(0.0, hy - hx * off));
  return region;
}

// Whether `other` stands on the region's area: its bottom at the floor, its
// centre over the area. By geometry, not by the region it was seen in: an
// object set on a table belongs to the table's top, not to the floor area below.
bool standsOn(const core::ObjectEvidence& other, const RegionInfo& region) {
  const Eigen::Vector3d offset = centreOf(other) - region.floor;
  const double slack = radiusOf(other);
  return std::abs(offset.z() - heightOf(other) / 2) < kOnSurface && std::abs(offset.x()) < region.half_area.x() + slack &&
         std::abs(offset.y()) < region.half_area.y() + slack;
}

// Where `spot` is farther than `within` from the farthest of `toward`: how much.
double beyondReach(const Eigen::Vector2d& spot, const std::vector<Eigen::Vector2d>& toward, double within) {
  double farthest = 0;
  for (const auto& point : toward) farthest = std::max(farthest, (spot - point).norm());
  return std::max(0.0, farthest - within);
}

// What a spot should be near, and where the hand comes down by it.
struct SpotWish {
  Eigen::Vector2d robot;        // the base
  Eigen::Vector2d hand_offset;  // of the hand from the object's centre, horizontally
  std::vector<Eigen::Vector2d> toward;
  double within = 0;
};

// The free spots for `object` on the region's area, best first: within
// reach of the wish's `toward` as far as can be, then keeping kRoomySpot
// between the other objects the belief places there and the object or the
// hand coming down, then nearest the robot (the area fills from its side,
// leaving room for more); only those that clear them by kSpotClearance.
std::vector<Eigen::Vector3d> freeSpots(const RegionInfo& region, const core::ObjectEvidence& object, const Belief& belief,
                                       const SpotWish& wish) {
  const double radius = radiusOf(object);
  std::vector<const core::ObjectEvidence*> neighbours;
  for (const auto& [id, other] : belief.objects)
    if (id != object.id && standsOn(other, region)) neighbours.push_back(&other);
  std::vector<std::pair<double, Eigen::Vector3d>> scored;
  for (double dx = -region.half_area.x() + radius; dx <= region.half_area.x() - radius + 1e-9; dx += kSpotStep)
    for (double dy = -region.half_area.y() + radius; dy <= region.half_area.y() - radius + 1e-9; dy += kSpotStep) {
      const Eigen::Vector3d spot = region.floor + Eigen::Vector3d(dx, dy, 0);
      const Eigen::Vector2d hand = spot.head<2>() + wish.hand_offset;
      double clearance = kRoomySpot;
      for (const core::ObjectEvidence* other : neighbours) {
        const Eigen::Vector2d at = centreOf(*other).head<2>();
        clearance = std::min({clearance, (at - spot.head<2>()).norm() - radiusOf(*other) - radius,
                              (at - hand).norm() - radiusOf(*other) - kHandRadius});
      }
      if (clearance <= kSpotClearance) continue;
      const double score =
          clearance - beyondReach(spot.head<2>(), wish.toward, wish.within) - 1e-3 * (spot.head<2>() - wish.robot).norm();
      scored.emplace_back(score, spot);
    }
  std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<Eigen::Vector3d> spots;
  for (const auto& [score, spot] : scored) spots.push_back(spot);
  return spots;
}

// Where the perceived objects of `categories` stand.
std::vector<Eigen::Vector2d> positionsOf(const std::vector<std::string>& categories, const Belief& belief) {
  std::vector<Eigen::Vector2d> points;
  for (const auto& [id, object] : belief.objects)
    if (std::find(categories.begin(), categories.end(), object.label) != categories.end())
      points.emplace_back(object.position[0], object.position[1]);
  return points;
}

class Place : public Primitive {
 public:
  Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const override {
    Manipulator& m = context.manipulator;
    if (Outcome held = holding(*args.object, m); !held) return held;
    std::optional<RegionInfo> top;
    if (args.target && !(top = supportTopOf(*args.target)))
      return failed(Failure::PreconditionNotMet, args.target->id + " has no support top");
    const RegionInfo& surface = args.target ? *top : *args.region;
    // The hand sits over the grasp point, not necessarily over the object's centre.
    const Eigen::Vector3d grasp_offset = m.heldPoseAtGrasp().linear() * m.handInObject().translation();
    const BasePose base = m.basePose();
    const SpotWish wish{Eigen::Vector2d(base.x, base.y), grasp_offset.head<2>(), positionsOf(args.binding->toward, context.belief),
                        args.binding->within};
    const std::vector<Eigen::Vector3d> spots = freeSpots(surface, *args.object, context.belief, wish);
    if (spots.empty()) return failed(Failure::PreconditionNotMet, surface.id + " has no free spot for " + args.object->id);
    // Where the arm coming down would meet a neighbour, a spot further down
    // the list, and away from those tried, may not.
    std::vector<Eigen::Vector3d> tried;
    Outcome placed;
    for (const Eigen::Vector3d& spot : spots) {
      const bool near_a_tried_one = std::any_of(tried.begin(), tried.end(), [&](const auto& t) { return (t - spot).norm() < kSpotsApart; });
      if (near_a_tried_one) continue;
      tried.push_back(spot);
      placed = m.place(spot + Eigen::Vector3d(grasp_offset.x(), grasp_offset.y(), 0));
      if (placed) {
        args.object->position[2] = spot.z() + heightOf(*args.object) / 2;
        args.object->region = surface.id;
      }
      if (placed || !placed.anotherPoseMayDo() || m.held().empty() || tried.size() == kSpotsTried) break;
    }
    return believeReleased(placed, *args.object, m);
  }
};

class Pour : public Primitive {
 public:
  Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const override {
    Manipulator& m = context.manipulator;
    if (Outcome held = holding(*args.object, m); !held) return held;
    const core::ObjectEvidence& source = m.heldEvidence();
    const double height = heightOf(source);
    const Eigen::Vector3d rim = rimOf(*args.target);
    const Eigen::Matrix3d upright = m.heldPoseAtGrasp().linear();
    // The source tilted by `tilt` towards `towards`, its opening over the
    // target's and its lowest point (of the rim, or of the bottom's edge
    // while that is lower) pour_clearance above the target's rim.
    auto tiltedPose = [&](double tilt, const Eigen::Vector3d& towards) {
      const double drop = radiusOf(source) * std::sin(tilt) + height * std::max(0.0, std::cos(tilt));
      const Eigen::Vector3d opening = rim + Eigen::Vector3d(0, 0, drop + context.settings.pour_clearance);
      const Eigen::Matrix3d tilted = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitZ().cross(towards)).toRotationMatrix() * upright;
      return poseAt(tilted, opening - tilted * Eigen::Vector3d(0, 0, height / 2));
    };
    // Tilting about the hand's approach is a turn of the wrist: try the two
    // directions that makes first, then headings all round.
    Eigen::Vector3d approach = (m.heldPoseAtGrasp() * m.handInObject()).linear().col(0);
    approach.z() = 0;
    const Eigen::Vector3d roll = approach.normalized().cross(Eigen::Vector3d::UnitZ());
    std::vector<double> headings{std::atan2(roll.y(), roll.x()), std::atan2(-roll.y(), -roll.x())};
    for (int k = 1; k < kDirections; k += 2) headings.push_back(headings.front() + M_PI * k / (kDirections / 2));
    Outcome outcome = failed(Failure::IkFailure, "no heading tilts " + source.id + " over " + args.target->id);
    for (size_t k = 0; k < headings.size() && outcome.anotherPoseMayDo(); ++k) {
      const Eigen::Vector3d towards(std::cos(headings[k]), std::sin(headings[k]), 0.0);
      // Held short of pouring over the target, tilted there, and back before
      // it leaves: the stream starts and stops over the target alone.
      const Eigen::Isometry3d ready = tiltedPose(context.settings.pour_ready_tilt, towards);
      outcome = m.carry({ready, tiltedPose(context.settings.pour_tilt, towards), ready});
    }
    if (!outcome) return outcome;
    return believeReleased(m.placeBack(), *args.object, m);
  }
};

// How far below its rim a vessel's inner floor may lie: as deep as the
// measured depth's uncertainty allows, short of the bottom. A stroke that
// stops above the true floor stirs nothing; one sent deeper meets the floor
// and stops there. A depth fused from views that saw no floor is short by
// more than its stddev.
double floorDepth(const core::ObjectEvidence& vessel) {
  if (!vessel.cavity.inner_depth) return heightOf(vessel) * 0.8;
  const core::Quantity& depth = *vessel.cavity.inner_depth;
  return std::min(depth.value + kFloorStddevs * depth.stddev, heightOf(vessel) - kThinnestBottom);
}

// What the robot believes of a part it let go into a hole, thin end first:
// it stands upright in it, its thick end (a screw's head) at the hole's top.
// Its long axis is now its height, and it is as wide as its thick end was
// high lying down.
void standInHole(core::ObjectEvidence& part, const Eigen::Vector3d& top) {
  core::Extents& e = part.extents;
  part.position = {top.x(), top.y(), top.z()};
  if (!e.length || !e.width || !e.height) return;
  const core::Quantity length = *e.length, thickest = e.height->value > e.width->value ? *e.height : *e.width;
  e = {thickest, thickest, length};
  part.position[2] -= length.value / 2;
  part.thin_end = std::array<double, 3>{0.0, 0.0, -length.value / 3};
}

// Strokes (stir) or a single insertion (insert) of the held object's free
// end into the target vessel, down to its inner floor.
class IntoVessel : public Primitive {
 public:
  explicit IntoVessel(bool stir) : stir_(stir) {}
  Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const override {
    Manipulator& m = context.manipulator;
    if (Outcome held = holdingToWorkWith(*args.object, rimOf(*args.target), context); !held) return held;
    const core::ObjectEvidence& vessel = *args.target;
    const Eigen::Vector3d rim = rimOf(vessel);
    const double depth = floorDepth(vessel);
    const Eigen::Vector3d above = rim + Eigen::Vector3d(0, 0, context.settings.hover);
    const Eigen::Vector3d floor = rim - Eigen::Vector3d(0, 0, depth - context.settings.stir_above_floor);
    // A stir must reach the floor; an insertion goes as deep as the arm
    // clears the rim, and at least insert_depth: let go, the end drops to the
    // floor. Over a target with no opening measured, a hole at the middle of its
    // top (a workpiece's, countersunk), the end stops hole_entry below the top
    // (above it, if negative) and is let go: pressed on, it would tilt in the hand.
    const bool into_hole = !stir_ && !vessel.cavity.opening;
    const double insertion = into_hole ? context.settings.hole_entry : std::min(depth, context.settings.insert_depth);
    const Eigen::Vector3d deep_enough = stir_ ? floor : rim - Eigen::Vector3d(0, 0, insertion);
    const Eigen::Vector3d stroke_end = into_hole ? deep_enough : floor;
    // A stir goes all the way down: the stand and the arm's configuration
    // were chosen with the arm's links clear at the floor.
    const Manipulator::Way way = stir_ ? Manipulator::Way::Unchecked : Manipulator::Way::UntilBlocked;
    Eigen::Isometry3d hover, bottom;
    const auto firstStroke = [&](const std::vector<Eigen::Isometry3d>& chosen) {
      hover = chosen.front();
      bottom = poseAt(hover.linear(), stroke_end - hover.linear() * freeEnd(m));
      // Planned to the hover, the arm may stand where the way down touches: from another configuration there.
      const Outcome ready = m.readyForStroke(hover, bottom);
      return ready ? m.stroke(bottom, way) : ready;
    };
    if (Outcome in = carryEndDown(m, {above, deep_enough}, kVesselLeans, firstStroke); !in) return in;
    // Up the way it went down: at the floor, the contact may have pushed the arm off the stroke.
    for (int stroke = 0; stir_ && stroke < context.settings.stir_strokes; ++stroke) {
      if (Outcome up = m.retraceStroke(); !up) return up;
      if (stroke + 1 == context.settings.stir_strokes) break;
      if (Outcome down = m.stroke(bottom, way); !down) return down;
    }
    if (stir_) return believeReleased(m.placeBack(), *args.object, m);
    const Outcome released = m.release(context.settings.hover);
    if (released && into_hole) standInHole(*args.object, rim);
    else if (released) args.object->position = {rim.x(), rim.y(), rim.z()};
    if (released) args.object->region = "in " + vessel.id;  // travels with the vessel, on no region's surface
    return released;
  }

 private:
  bool stir_;
};

class Fasten : public Primitive {
 public:
  Outcome run(const PrimitiveArgs& args, PrimitiveContext& context) const override {
    Manipulator& m = context.manipulator;
    const Eigen::Vector3d head = rimOf(*args.target);
    if (Outcome held = holdingToWorkWith(*args.object, head, context); !held) return held;
    Eigen::Isometry3d on;
    const auto ontoTheHead = [&](const std::vector<Eigen::Isometry3d>& chosen) {
      on = poseAt(chosen.front().linear(), head - chosen.front().linear() * freeEnd(m));
      return m.stroke(on);
    };
    if (Outcome down = carryEndDown(m, {head + Eigen::Vector3d(0, 0, context.settings.hover), head}, {0.0}, ontoTheHead); !down)
      return down;
    // Clockwise; where the whole turn would bring the forearm into the hand, half of it.
    Outcome turn;
    Eigen::Matrix3d turned;
    for (const double angle : {context.settings.fasten_turn, context.settings.fasten_turn / 2}) {
      turned = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitZ()).toRotationMatrix() * on.linear();
      if ((turn = m.stroke(poseAt(turned, head - turned * freeEnd(m)))) || !turn.anotherPoseMayDo()) break;
    }
    if (!turn) return turn;
    return m.stroke(poseAt(turned, head + Eigen::Vector3d(0, 0, context.settings.hover) - turned * freeEnd(m)));
  }
};

struct Requirement {
  bool object = false, target = false, region = false;
};

Requirement requirementOf(const std::string& primitive) {
  if (primitive == "navigate" || primitive == "open_region" || primitive == "close_region") return {false, false, true};
  if (primitive == "pick") return {true, false, false};
  if (primitive == "place") return {true, false, false};  // and a target or a region
  return {true, true, false};
}

ActionBinding readBinding(const FieldReader& r, const std::string& path) {
  ActionBinding binding;
  r.rejectUnknownKeys({"primitive", "object", "target", "region", "toward", "within"});
  binding.primitive = r.requiredString("primitive");
  const auto& known = knownPrimitives();
  if (!binding.primitive.empty() && std::find(known.begin(), known.end(), binding.primitive) == known.end())
    r.diagnostics().add(core::childPath(path, "primitive"),
                        "unknown primitive '" + binding.primitive + "' (expected " + core::joined(known) + ")");
  const auto position = [&](const std::string& key) {
    const auto value = r.optionalInteger(key);
    if (value && (*value < 0 || *value > 16)) r.diagnostics().add(core::childPath(path, key), "must be an argument position 0-16");
    return value ? static_cast<int>(*value) : -1;
  };
  binding.object = position("object");
  binding.target = position("target");
  binding.region = position("region");
  binding.toward = r.stringList("toward", false);
  if (!binding.toward.empty() && binding.primitive != "place")
    r.diagnostics().add(core::childPath(path, "toward"), "only a place chooses its spot toward something");
  if (!binding.toward.empty()) binding.within = numberInRange(r, "within", 0.0, 5.0);
  const Requirement needs = requirementOf(binding.primitive);
  if (needs.object && binding.object < 0) r.diagnostics().add(path, "primitive " + binding.primitive + " needs an object position");
  if (needs.target && binding.target < 0) r.diagnostics().add(path, "primitive " + binding.primitive + " needs a target position");
  if (needs.region && binding.region < 0) r.diagnostics().add(path, "primitive " + binding.primitive + " needs a region position");
  if (binding.primitive == "place" && binding.target < 0 && binding.region < 0)
    r.diagnostics().add(path, "primitive place needs a target or a region position");
  return binding;
}

}  // namespace

core::ObjectEvidence* Belief::object(const std::string& name) {
  for (auto& [id, evidence] : objects)
    if (lowerCase(id) == lowerCase(name)) return &evidence;
  return nullptr;
}

const RegionInfo* Belief::region(const std::string& name) const {
  for (const auto& [id, info] : regions)
    if (lowerCase(id) == lowerCase(name)) return &info;
  return nullptr;
}

const std::vector<std::string>& knownPrimitives() {
  static const std::vector<std::string> kPrimitives{"navigate", "open_region", "close_region", "pick", "place",
                                                    "pour",     "stir",        "insert",       "fasten"};
  return kPrimitives;
}

std::unique_ptr<Primitive> makePrimitive(const std::string& name) {
  if (name == "navigate") return std::make_unique<Navigate>();
  if (name == "open_region") return std::make_unique<Articulate>(true);
  if (name == "close_region") return std::make_unique<Articulate>(false);
  if (name == "pick") return std::make_unique<Pick>();
  if (name == "place") return std::make_unique<Place>();
  if (name == "pour") return std::make_unique<Pour>();
  if (name == "stir") return std::make_unique<IntoVessel>(true);
  if (name == "insert") return std::make_unique<IntoVessel>(false);
  if (name == "fasten") return std::make_unique<Fasten>();
  throw MotionError("unknown primitive '" + name + "' (expected " + core::joined(knownPrimitives()) + ")");
}

PrimitiveSettings PrimitiveSettings::fromDocument(const core::Json& document, const std::string& source) {
  core::Diagnostics diagnostics(source);
  FieldReader root(document, "", diagnostics);
  if (!root.isObject()) diagnostics.add("", "must be a map");
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"motion", "domains"});
  PrimitiveSettings s;
  core::readSection(root, "motion", {"pour_tilt", "pour_ready_tilt", "pour_clearance", "stir_strokes", "stir_above_floor", "hover",
                                     "insert_depth", "hole_entry", "fasten_turn", "step_attempts"},
                    [&](const FieldReader& r) {
                      s.pour_tilt = numberInRange(r, "pour_tilt", 0.5, 3.0);
                      s.pour_ready_tilt = numberInRange(r, "pour_ready_tilt", 0, s.pour_tilt);
                      s.pour_clearance = numberInRange(r, "pour_clearance", 0, 0.2);
                      s.stir_strokes = static_cast<int>(numberInRange(r, "stir_strokes", 1, 20));
                      s.stir_above_floor = numberInRange(r, "stir_above_floor", 0, 0.05);
                      s.hover = numberInRange(r, "hover", 0.01, 0.3);
                      s.insert_depth = numberInRange(r, "insert_depth", 0.005, 0.2);
                      s.hole_entry = numberInRange(r, "hole_entry", -0.02, 0.02);
                      s.fasten_turn = numberInRange(r, "fasten_turn", 0, 6.3);
                      s.step_attempts = static_cast<int>(numberInRange(r, "step_attempts", 1, 10));
                    });
  const core::Json* domains = document.contains("domains") ? &document["domains"] : nullptr;
  if (!domains || !domains->is_object() || domains->empty()) diagnostics.add("domains", "must map each domain to its actions' bindings");
  else
    for (const auto& [domain, actions] : domains->items()) {
      const std::string domain_path = core::childPath("domains", domain);
      if (!actions.is_object()) {
        diagnostics.add(domain_path, "must map action names to bindings");
        continue;
      }
      for (const auto& [action, binding] : actions.items()) {
        const std::string path = core::childPath(domain_path, action);
        FieldReader reader(binding, path, diagnostics);
        if (!reader.isObject()) diagnostics.add(path, "must be a map with a primitive and argument positions");
        else s.domains[domain][action] = readBinding(reader, path);
      }
    }
  diagnostics.throwIfAny();
  return s;
}

PrimitiveSettings PrimitiveSettings::load(const std::string& path) { return fromDocument(core::loadDocument(path), path); }

ActionExecutor::ActionExecutor(Manipulator& manipulator, Belief belief, const PrimitiveSettings& settings,
                               const std::string& domain)
    : manipulator_(manipulator), belief_(std::move(belief)), settings_(settings) {
  const auto found = settings.domains.find(domain);
  if (found == settings.domains.end()) throw MotionError("the primitives bind no actions for domain '" + domain + "'");
  for (const auto& [action, binding] : found->second) actions_[lowerCase(action)] = {binding, makePrimitive(binding.primitive)};
}

Outcome ActionExecutor::execute(const std::string& action, const std::vector<std::string>& args) {
  last_step_changed_nothing_ = true;
  const auto found = actions_.find(lowerCase(action));
  if (found == actions_.end()) return failed(Failure::PreconditionNotMet, "no primitive executes action '" + action + "'");
  const ActionBinding& binding = found->second.first;
  std::string missing;
  // The argument at `position` looked up with `find`; a missing one is recorded.
  const auto resolve = [&](int position, auto find, const std::string& what, const std::string& unknown) {
    if (position < 0) return decltype(find(std::string())){};
    if (position >= static_cast<int>(args.size())) {
      missing = "argument " + std::to_string(position) + " is missing";
      return decltype(find(std::string())){};
    }
    const auto found_one = find(args[position]);
    if (!found_one) missing = what + " " + args[position] + unknown;
    return found_one;
  };
  const auto object = [&](const std::string& name) { return belief_.object(name); };
  std::optional<RegionInfo> support_top;  // a location that is a perceived support, not a region of the map
  const auto region = [&](const std::string& name) -> const RegionInfo* {
    if (const RegionInfo* known = belief_.region(name)) return known;
    const core::ObjectEvidence* support = belief_.object(name);
    if (support && (support_top = supportTopOf(*support))) return &*support_top;
    return nullptr;
  };
  PrimitiveArgs resolved;
  resolved.binding = &binding;
  resolved.object = resolve(binding.object, object, "object", " is not in the belief");
  resolved.target = resolve(binding.target, object, "object", " is not in the belief");
  resolved.region = resolve(binding.region, region, "location", " is neither a region nor a perceived support");
  if (!missing.empty()) return failed(Failure::PreconditionNotMet, action + ": " + missing);
  const std::string held = manipulator_.held();
  const int put_downs = manipulator_.putDowns();
  lookBeforeFirstGrasp(resolved.object);
  const Outcome outcome = runRecovering(*found->second.second, resolved);
  if (!manipulator_.held().empty()) looked_at_or_held_.insert(manipulator_.heldEvidence().id);
  last_step_changed_nothing_ = manipulator_.held() == held && manipulator_.putDowns() == put_downs;
  return outcome;
}

void ActionExecutor::lookAtHeldOnce(const Eigen::Vector3d& work) {
  if (!look_at_held_ || manipulator_.held().empty()) return;
  const std::string id = manipulator_.heldEvidence().id;
  // An elongated object's free end is known; a compact one's is its bottom,
  // unless a view in the hand shows it is a tool seen end-on before.
  if (isElongated(manipulator_.heldEvidence()) || !seen_in_hand_.insert(id).second) return;
  manipulator_.holdUpAcrossTheView(work + Eigen::Vector3d(0, 0, kShownAbove));  // or, where it cannot, looked at as it is
  core::ObjectEvidence now = manipulator_.heldEvidence();
  const Eigen::Isometry3d pose = manipulator_.heldPoseNow();
  for (int axis = 0; axis < 3; ++axis) now.position[axis] = pose.translation()[axis];
  const Eigen::Vector3d along = pose.linear().col(0);
  now.yaw = std::atan2(along.y(), along.x());
  const std::optional<core::ObjectEvidence> seen = look_at_held_(now);
  if (!seen || !manipulator_.refineHeld(*seen)) return;
  if (core::ObjectEvidence* known = belief_.object(id)) {
    known->extents.length = manipulator_.heldEvidence().extents.length;
    known->thin_end = manipulator_.heldEvidence().thin_end;
  }
}

// A step whose object the hand does not hold picks it first.
void ActionExecutor::lookBeforeFirstGrasp(core::ObjectEvidence* object) {
  if (!look_before_grasp_ || !object || !manipulator_.held().empty()) return;
  if (!looked_at_or_held_.insert(object->id).second) return;
  look_before_grasp_(*object);
}

void ActionExecutor::learn(const Belief& newer) {
  for (const auto& [id, object] : newer.objects) belief_.objects.emplace(id, object);
  belief_.regions = newer.regions;
}

// Once the hand put down the step's object, part of the step is done where
// it is: running it again would undo that.
Outcome ActionExecutor::runRecovering(const Primitive& primitive, const PrimitiveArgs& args) {
  PrimitiveContext context{manipulator_, belief_, settings_, [this](const Eigen::Vector3d& work) { lookAtHeldOnce(work); }};
  const int put_downs = manipulator_.putDowns();
  const auto nothingPutDown = [&] {
    const bool holds_it = args.object && !manipulator_.held().empty() && manipulator_.heldEvidence().id == args.object->id;
    return holds_it || manipulator_.putDowns() == put_downs;
  };
  Outcome outcome = primitive.run(args, context);
  for (int attempt = 2; attempt <= settings_.step_attempts && outcome.anotherPoseMayDo() && nothingPutDown(); ++attempt) {
    recoveries_.push_back("attempt " + std::to_string(attempt) + " of " + std::to_string(settings_.step_attempts) + " after " +
                          toString(outcome.failure) + ": " + outcome.detail);
    manipulator_.recover(recoveries_.back());
    outcome = primitive.run(args, context);
  }
  return outcome;
}

}  // namespace grab_tamp::motion
