#pragma once
// Object masks from depth alone, for detectors that only give boxes.
#include <opencv2/core.hpp>

#include "grab_tamp/perception/geometry.h"

namespace grab_tamp::perception {

// The height of the surface an object stands on, from the depth just around
// its mask: the lower quartile of the surrounding points' heights. nullopt
// when the surroundings have no depth.
std::optional<double> surroundingSurfaceHeight(const SensorFrame& frame, const cv::Rect& box, const cv::Mat& mask,
                                               double max_range);

// The object inside `box`: the box's depth points without the support plane
// they stand on, clustered; the cluster centred nearest the box centre
// wins, distances scaled down for larger clusters. The mask has the size of
// the box clipped to the image, which is what `box` becomes. An empty mask when nothing in the box has depth.
cv::Mat segmentBox(const SensorFrame& frame, cv::Rect& box, const GeometrySettings& geometry);

}  // namespace grab_tamp::perception
