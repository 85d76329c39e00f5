#pragma once
// G_F and phi* drawn over the scene for rviz: the role instances on a ring
// above the observed objects, the functional relations between them, and a
// line from each role to its objects coloured by the verification result.
#include <visualization_msgs/MarkerArray.h>

#include <grab_tamp/GroundingResult.h>
#include <grab_tamp/ObservedGraph.h>

#include "grab_tamp/core/task_spec.h"

namespace grab_tamp::nodes {

// Line colours, by what verification said of a (role, object) pair.
struct VerificationColours {
  static std_msgs::ColorRGBA assigned();  // in phi*
  static std_msgs::ColorRGBA verified();  // a verified candidate left out of phi*
  static std_msgs::ColorRGBA violated();
  static std_msgs::ColorRGBA unknown();
};

// Where the observed objects lie (their centres), in the graph's frame: the
// horizontal bounds and the median height (not fooled by one stray object);
// all zero but a 1 m level for an empty graph.
struct SceneExtent {
  double min_x = 0, max_x = 0, min_y = 0, max_y = 0, level = 1.0;
};
SceneExtent extentOf(const ObservedGraph& graph);
// The point `height` metres above the objects' median height, over their middle.
geometry_msgs::Point pointOver(const SceneExtent& extent, double height);

visualization_msgs::MarkerArray groundingMarkers(const core::TaskSpec& spec, const ObservedGraph& graph,
                                                 const GroundingResult& result, const std::string& frame);

}  // namespace grab_tamp::nodes
