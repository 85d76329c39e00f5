#pragma once
// The closer look (REOBSERVE): when the grounding is incomplete, which
// object or region to look at again with the head camera, and from how far.
// Chosen from G_O's evidence and the grounding's reason alone:
//  - a candidate of a role in the reason with an *unknown* unary or
//    relation check, the one whose evidence is least certain first: the
//    object, from near enough that its largest extent spans
//    `target_pixels` (before inspecting another region: the evidence is
//    what is missing, not the object), and a stick from across its length;
//  - once no region is left to inspect, a role short of candidates (its
//    instances conflict, or some have none) whose candidates were seen: the
//    place they stand, from afar, for the ones they hide;
//  - then, for such a role or one with no candidate at all, the inspected
//    regions from near and above, for what is too small or too hidden for
//    the scene cameras: those where fewer objects were seen first (nothing
//    seen in an inspected region is the likeliest miss), then in the
//    inspection order.
// Each object or place is looked at once; `budget` looks per trial.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/core/observed_graph.h"

namespace grab_tamp::coordinator {

struct UnknownCheck {
  std::string object, predicate;
};

// One role as the last grounding left it.
struct RoleState {
  std::string role;
  std::vector<std::string> candidates;       // its semantic candidates' object ids
  std::vector<UnknownCheck> unknown;         // its candidates' unary and relation checks that are unknown
  std::vector<UnknownCheck> violated;
  bool in_reason = false;                    // the reason for the incomplete grounding names it
  bool short_of_candidates = false;          // its instances cannot all be filled
};

// An inspected region and the centre of its floor (the domain's map).
struct RegionPoint {
  std::string id;
  std::array<double, 3> floor{0, 0, 0};
};

struct LookSettings {
  int budget = 3;
  double min_distance = 0.5, max_distance = 0.9;  // m, horizontally from the target
  double focal_pixels = 433;   // the head camera's focal length
  double target_pixels = 150;  // what the largest extent of a looked-at object should span
  double view_pixels = 480;    // the head image's shorter side: an object spanning less is seen whole
  double unmeasured_size = 0.1;  // m, for an object whose extents are unknown
  double stick_elongation = 3.0;  // length / width from which an object is looked at across its length
};

struct Look {
  enum class Kind { Object, Place } kind = Kind::Object;
  std::string subject;  // the object's id, or the region (or object) the place is named by
  std::string role, why;
  std::vector<std::string> unknown_predicates;  // of the object, before the look
  std::array<double, 3> target{0, 0, 0};
  double distance = 0;
  // Directions from the target (radians) to stand in first: across a
  // stick, whose two ends a view along it would see one behind the other.
  std::vector<double> around;
  // An object look from near enough to see the object whole: if the view
  // then shows nothing there, it was a false detection.
  bool whole_in_view = false;
};

// The next look, or none: the budget is spent or nothing is left to look at.
// `inspected` holds the inspected regions in the order they were inspected.
std::optional<Look> nextLook(const core::ObservedGraph& graph, const std::vector<RoleState>& roles,
                             const std::vector<RegionPoint>& inspected, const std::vector<Look>& taken, bool regions_left,
                             const LookSettings& settings);

// What became of each check the look was for, as the grounding after it
// found it: satisfied, violated or still unknown.
std::vector<std::pair<std::string, std::string>> checksAfter(const Look& look, const std::vector<RoleState>& roles);

}  // namespace grab_tamp::coordinator
