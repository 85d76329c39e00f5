#pragma once
// Object-level geometry from segmented depth (Section IV-C of the paper):
// masked depth pixels become a world-frame point cloud, which is filtered and
// measured. Every quantity carries a standard deviation from the sensor
// model (depth noise, pixel footprint, voxel size) and from how completely
// the object was seen, so the predicates can tell unknown from violated.
#include <pcl/point_cloud.h>
#include <pcl/PointIndices.h>
#include <pcl/point_types.h>

#include <opencv2/core.hpp>

#include "grab_tamp/core/evidence.h"
#include "grab_tamp/perception/perception_settings.h"
#include "grab_tamp/perception/sensor_frame.h"

namespace grab_tamp::perception {

// Lowest points this far above a surface still stand on it: the view hides the foot.
inline constexpr double kMaxHiddenFoot = 0.03;

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// The pixels of `box` (within the image) where `mask` (CV_8UC1 of the box's
// size; empty for the whole box) is non-zero and depth is valid, back-
// projected and transformed into the world frame, row by row.
Cloud::Ptr maskedCloud(const SensorFrame& frame, const cv::Rect& box, const cv::Mat& mask, double max_range);

// Voxel-filtered (coarser until at most max_points), outliers removed, and
// only the largest Euclidean cluster kept.
Cloud::Ptr filteredCloud(const Cloud& cloud, const GeometrySettings& settings);
// The lowest point of the largest Euclidean cluster of a masked cloud (a
// voxel centroid, within half the clustering tolerance): the object's foot,
// not the background its mask bled onto past a depth edge (the floor seen
// beyond a counter). nullopt for an empty cloud.
std::optional<float> lowestObjectPoint(const Cloud& cloud, const GeometrySettings& settings);
// Clusters of at least `min_points` whose points lie within `tolerance` of a neighbour.
std::vector<pcl::PointIndices> euclideanClusters(const Cloud::Ptr& cloud, double tolerance, int min_points);

struct ObjectGeometry {
  std::array<double, 3> position{0, 0, 0};  // centre of the oriented box
  double yaw = 0;                           // of the box's long side, in [0, pi)
  core::Extents extents;
  core::Cavity cavity;
  core::SupportTop support;                 // without free_area: that needs the other objects
  core::MaybeQuantity grasp_width;
  std::optional<std::array<double, 3>> thin_end;  // see core::ObjectEvidence::thin_end
  size_t points = 0;
};

// Measures a filtered world-frame cloud seen from cameras at `viewpoints`
// (world frame) whose coarsest pixel footprint at the object was
// `pixel_size` metres. The height of the surface it stands on, when known
// and just below its lowest points, is its bottom: the lowest points of a
// side wall are often hidden. Returns nullopt when fewer than
// settings.min_points remain.
std::optional<ObjectGeometry> measureGeometry(const Cloud& cloud, const std::vector<Eigen::Vector3d>& viewpoints, double pixel_size,
                                              std::optional<double> standing_on, const GeometrySettings& settings);

// One view an object was seen in: the frame and the object's mask there
// (CV_8UC1 of the box's size).
struct ViewOfObject {
  const SensorFrame* frame = nullptr;
  cv::Rect box;
  cv::Mat mask;
};

// What the object's own mask past a measured end shows: along a stick's
// length, more of the stick, whose points a pixel wide fell to the filters;
// across an object, the mask's ragged edge over what lies behind.
enum class MaskPastEnd { MayBeObject, IsItsEdge };

// How far past `end`, along the unit `direction`, the measured `object`
// could go on: as long as every view shows, at each point, something nearer
// than it by more than settings.occlusion_margin that is not the object's
// own box (or has the point outside its image), or, if `mask_past_end` says
// it may be, the object's own mask at about the point's depth, up to
// settings.max_hidden_extent. 0 when some view sees past the end.
double hiddenExtension(const ObjectGeometry& object, const Eigen::Vector3d& end, const Eigen::Vector3d& direction,
                       const std::vector<ViewOfObject>& views, MaskPastEnd mask_past_end, const GeometrySettings& settings);

// A length or width whose ends the views saw only up to an occluder (a
// bin's wall, another object), or a length whose mask reaches past its
// measured points, is known only to lie between what was measured and what the
// hidden space allows: it spans those bounds, like a floor no camera saw,
// and so does the grasp width for a hidden width.
void boundOccludedExtents(ObjectGeometry& geometry, const std::vector<ViewOfObject>& views, const GeometrySettings& settings);

// The cloud without the points of the surface at `surface_height` (what a
// mask spills onto around the object's foot).
Cloud::Ptr abovePlane(const Cloud& cloud, double surface_height, double clearance);

// The inliers of the largest plane within 5 degrees of horizontal (RANSAC).
std::vector<int> horizontalPlane(const Cloud::ConstPtr& cloud, double tolerance, int iterations);

// The footprint of one pixel at the cloud's mean range from the camera.
double pixelFootprint(const SensorFrame& frame, const Cloud& cloud);

}  // namespace grab_tamp::perception
