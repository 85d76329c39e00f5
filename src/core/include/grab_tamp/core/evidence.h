#pragma once
// Object-level evidence measured by perception (REP-103: metres, radians,
// world frame). Every geometric quantity carries its standard deviation so
// predicates can tell "unknown" (absent or too uncertain) from "violated".
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace grab_tamp::core {

struct Quantity {
  double value = 0.0;
  double stddev = 0.0;
};

// Arithmetic on independent measurements, propagating the standard deviation.
Quantity operator+(const Quantity& a, const Quantity& b);
Quantity operator-(const Quantity& a, const Quantity& b);
Quantity operator*(const Quantity& a, const Quantity& b);
Quantity operator/(const Quantity& a, const Quantity& b);
Quantity operator*(double scale, const Quantity& q);

using MaybeQuantity = std::optional<Quantity>;

// Inverse-variance fusion of two measurements of one quantity; an exact
// measurement (stddev 0) wins over an uncertain one.
MaybeQuantity fuse(const MaybeQuantity& a, const MaybeQuantity& b);

struct Extents {          // oriented bounding box, length >= width (horizontal), height vertical
  MaybeQuantity length;
  MaybeQuantity width;
  MaybeQuantity height;
};

struct Cavity {           // open container: rim opening diameter, depth inside the rim
  MaybeQuantity opening;
  MaybeQuantity inner_depth;
};

struct SupportTop {       // planar top surface found by plane fitting
  MaybeQuantity height;   // z of the plane in the world frame
  MaybeQuantity length;   // extent of the plane, length >= width
  MaybeQuantity width;
  MaybeQuantity area;
  MaybeQuantity free_area;
};

struct Tip {              // drive feature: a driver's tip, or a fastener's head
  std::string type;       // e.g. "phillips", "flat"; empty when unknown
  MaybeQuantity size;     // characteristic size in metres
  // How often each type was read. Recognition now and then reads another
  // type than there is: the type read most often stands, and none while two
  // are read equally often. Empty where `type` was read once.
  std::map<std::string, int> readings;
};

// Adds readings of the type to `tip` and settles its type on them.
void addTipReadings(Tip& tip, const std::map<std::string, int>& readings);
// Whether the tip's type is read more often than any other by a margin that
// one misreading cannot undo.
bool tipTypeSettled(const Tip& tip);

struct ObjectEvidence {
  std::string id;
  std::string label;      // detector class name
  double score = 0.0;     // detector confidence in [0, 1]
  std::string region;     // region the object was observed in
  std::vector<std::string> views;
  std::array<double, 3> position{0.0, 0.0, 0.0};
  double yaw = 0.0;
  Extents extents;
  Cavity cavity;
  SupportTop support;
  Tip tip;
  MaybeQuantity grasp_width;  // narrowest width across a graspable part
  // The size a fastener or its seat is made to (a screw's shank diameter, a
  // hole's width), read by fine-grained recognition: depth cannot resolve it.
  MaybeQuantity nominal_size;
  // Of an elongated object whose ends differ (a screw's head, a driver's
  // handle): from its centre to the middle of its thinner end, on its axis
  // (metres, world frame).
  std::optional<std::array<double, 3>> thin_end;
};

// Merges a newer observation of the same object into `known`: measurements
// that agree are fused by precision; of sizes that disagree beyond their
// uncertainty, the larger (a view hides, it does not add), and the pose and
// top of the view that saw the larger footprint and area.
void refineEvidence(ObjectEvidence& known, const ObjectEvidence& observation);

}  // namespace grab_tamp::core
