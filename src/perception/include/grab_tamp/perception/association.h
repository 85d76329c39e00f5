#pragma once
// Data association: which new detection is which known object. Used twice,
// with one rule: to merge one object's detections across the views of an
// observation, and to match an observation with the observed graph.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/core/observed_graph.h"
#include "grab_tamp/core/region_volume.h"
#include "grab_tamp/perception/perception_settings.h"

namespace grab_tamp::perception {

struct Track {
  std::string label;
  double x = 0, y = 0;                          // planar centre, world frame
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0;  // planar bounds

  static Track around(const std::string& label, double x, double y, double half_x, double half_y);
  // The footprint of measured evidence: its box at its yaw (its centre alone without extents).
  static Track of(const core::ObjectEvidence& object);
  // The share of the smaller footprint that the two footprints have in common.
  double overlap(const Track& other) const;
};

// One-to-one matches, closest pairs first, among pairs with compatible
// labels whose planar distance is within settings.max_distance or whose
// footprints overlap by settings.min_overlap (one side of an object seen
// from each of two cameras has far apart centres but one footprint).
// Returns, per observed track, the index of its known track or -1.
std::vector<int> associate(const std::vector<Track>& known, const std::vector<Track>& observed,
                           const AssociationSettings& settings);

// Which of `observations` is `known` again, by the same rule; none when
// no observation matches it.
std::optional<size_t> observationOf(const core::ObjectEvidence& known, const std::vector<core::ObjectEvidence>& observations,
                                    const AssociationSettings& settings);

// Gives each observation the id of the graph object it matches, or a new id
// (`<label>_<n>`, spaces as underscores), and the region whose volume holds
// it (kept empty when none does). Then refines the graph with them and, if
// `inspected_region` is given, marks that region inspected. Returns the ids.
std::vector<std::string> updateGraph(core::ObservedGraph& graph, std::vector<core::ObjectEvidence> observations,
                                     const std::vector<core::RegionVolume>& regions, const std::string& inspected_region,
                                     const AssociationSettings& settings);

// The looks that saw nothing where an object of the graph was. A view aimed
// at an object, near enough to see it whole, that none of its observations
// matched saw nothing there: after `looks_to_dismiss` such looks in a row the
// object was a false detection, and is removed.
class LookMisses {
 public:
  explicit LookMisses(int looks_to_dismiss) : looks_to_dismiss_(looks_to_dismiss) {}

  struct Outcome {
    std::vector<std::string> unseen;     // of looked_at: not matched by this look
    std::vector<std::string> dismissed;  // of unseen: removed from the graph
  };
  // `matched` are updateGraph's ids for the look's observations.
  Outcome record(core::ObservedGraph& graph, const std::vector<std::string>& looked_at, const std::vector<std::string>& matched);
  void clear() { misses_.clear(); }

 private:
  int looks_to_dismiss_;
  std::map<std::string, int> misses_;
};

}  // namespace grab_tamp::perception
