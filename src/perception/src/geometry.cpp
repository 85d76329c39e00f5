#include "grab_tamp/perception/geometry.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace grab_tamp::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kLeafGrowth = 1.5f;
constexpr double kElongated = 2.0;     // length over width beyond which the two ends are compared
constexpr double kThickerEnd = 1.5;    // cross-section over the other end's that makes an end the thicker
constexpr size_t kMinEndPoints = 4;    // points an end third needs to be compared
constexpr double kClusterLeaves = 2.5;  // points this many voxels apart still belong to one object
constexpr double kHorizontalTolerance = 5.0 * kPi / 180.0;
constexpr int kSupportIterations = 200;
constexpr size_t kMinSupportPoints = 10;
constexpr double kSpanningShare = 0.8;  // of the box's length and width, for a top that holds few of the points
constexpr size_t kMinCavityPoints = 5;
constexpr double kMinRimRatio = 0.5;  // of a rim's inner radius to its outer one; a vessel's wall is thin
constexpr double kThinArcRatio = 0.85;  // ... of a lip seen alone, at a shallow angle, over its wall
// A rim goes round its opening: seen from one side, at least its far half
// shows. The top of a chair's backrest, a straight bar, spans a narrow arc
// of the circle fitted to it.
constexpr int kRimSectors = 16;
constexpr double kMinRimCoverage = 0.4;     // of the sectors around the circle's centre that hold rim points
constexpr double kSectorShare = 0.01;       // a sector holds rim points when this share of them lies in it
constexpr double kLowestQuantile = 0.05;  // of the points inside a rim: the floor, robust to stray points
constexpr double kBoundsAtStddevs = 2.0;  // a quantity known only within bounds spans them at this many stddevs

using core::Quantity;

struct Circle {
  double x = 0, y = 0, radius = 0;
};

std::vector<cv::Point2f> planar(const Cloud& cloud) {
  std::vector<cv::Point2f> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud) points.emplace_back(p.x, p.y);
  return points;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1) + 0.5));
  std::nth_element(values.begin(), values.begin() + k, values.end());
  return values[k];
}

// Algebraic (Kasa) least-squares circle; it is exact on partial arcs too.
// The share of the sectors around the circle's centre that hold rim points.
double angularCoverage(const std::vector<cv::Point2f>& rim, const Circle& circle) {
  std::vector<size_t> counts(kRimSectors, 0);
  for (const auto& p : rim) {
    const double angle = std::atan2(p.y - circle.y, p.x - circle.x) + kPi;  // [0, 2 pi]
    ++counts[std::min(kRimSectors - 1, static_cast<int>(angle / (2 * kPi) * kRimSectors))];
  }
  const auto held = std::count_if(counts.begin(), counts.end(),
                                  [&](size_t count) { return count > 0 && count >= kSectorShare * rim.size(); });
  return static_cast<double>(held) / kRimSectors;
}

std::optional<Circle> fitCircle(const std::vector<cv::Point2f>& points) {
  if (points.size() < 5) return std::nullopt;
  Eigen::MatrixXd a(points.size(), 3);
  Eigen::VectorXd b(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    a(i, 0) = points[i].x;
    a(i, 1) = points[i].y;
    a(i, 2) = 1.0;
    b(i) = points[i].x * points[i].x + points[i].y * points[i].y;
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  const double x = c(0) / 2, y = c(1) / 2, r2 = c(2) + x * x + y * y;
  if (!(r2 > 0)) return std::nullopt;
  return Circle{x, y, std::sqrt(r2)};
}

struct Uncertainty {
  double edge;  // of one measured boundary

  // An extent spans two boundaries.
  Quantity extent(double value) const { return {value, std::sqrt(2.0) * edge}; }
};

// The range of `values` between the quantiles q and 1 - q: extremes of a
// noisy cloud overstate its size by a few standard deviations.
std::pair<double, double> robustRange(std::vector<double> values, double q) {
  return {quantile(values, q), quantile(values, 1.0 - q)};
}

// An elongated cloud's coordinates along its major axis (`major`, whose
// positive direction has heading `heading`) and across it (`minor`, whose
// positive direction is `minor_direction`), with the box's centre on each.
struct AxesOfCloud {
  const std::vector<double>& major;
  const std::vector<double>& minor;
  double heading;
  Eigen::Vector2d minor_direction;
  double centre_major, centre_minor;
};

// From the box's centre (`centre`) to the end of the end third whose
// cross-section, height above `bottom` times width, is smaller than the
// other's by kThickerEnd: a screw's shank, a driver's tip. Across, the end
// lies amid its own points, not on the box's centre line: a round handle
// seen from one side shifts the box towards the camera, a thin shaft does
// not. The thick end rests on the support and the part is straight: its
// axis lies half the thick end's width above `bottom` (a top seen from
// above is noisier than a width). nullopt where the ends look alike.
std::optional<std::array<double, 3>> thinEnd(const AxesOfCloud& axes, const std::vector<double>& heights, double bottom,
                                             const std::array<double, 3>& centre, double q) {
  const std::vector<double>& major = axes.major;
  const std::vector<double>& minor = axes.minor;
  const auto [low, high] = robustRange(major, q);
  const double third = (high - low) / 3;
  std::vector<double> minor_at[2], height_at[2];
  for (size_t i = 0; i < major.size(); ++i) {
    const int end = major[i] < low + third ? 0 : major[i] > high - third ? 1 : -1;
    if (end < 0) continue;
    minor_at[end].push_back(minor[i]);
    height_at[end].push_back(heights[i]);
  }
  double section[2], width[2], middle[2];
  for (int end : {0, 1}) {
    if (minor_at[end].size() < kMinEndPoints) return std::nullopt;
    const auto [minor_low, minor_high] = robustRange(minor_at[end], q);
    width[end] = minor_high - minor_low;
    middle[end] = 0.5 * (minor_low + minor_high);
    section[end] = (quantile(height_at[end], 1.0 - q) - bottom) * width[end];
  }
  const int thin = section[1] * kThickerEnd < section[0] ? 1 : section[0] * kThickerEnd < section[1] ? 0 : -1;
  if (thin < 0) return std::nullopt;
  const double along = (thin ? high : low) - axes.centre_major;
  const Eigen::Vector2d planar = along * Eigen::Vector2d(std::cos(axes.heading), std::sin(axes.heading)) +
                                 (middle[thin] - axes.centre_minor) * axes.minor_direction;
  return std::array<double, 3>{planar.x(), planar.y(), bottom + width[1 - thin] / 2 - centre[2]};
}

void measureBox(const Cloud& cloud, std::optional<double> standing_on, const GeometrySettings& s, const Uncertainty& u,
                ObjectGeometry& g) {
  const cv::RotatedRect box = cv::minAreaRect(planar(cloud));
  const double angle = box.angle * kPi / 180.0, c = std::cos(angle), sn = std::sin(angle);
  std::vector<double> along, across, heights;
  for (const auto& p : cloud) {
    along.push_back(c * p.x + sn * p.y);
    across.push_back(-sn * p.x + c * p.y);
    heights.push_back(p.z);
  }
  const auto [a_low, a_high] = robustRange(along, s.extent_quantile);
  const auto [b_low, b_high] = robustRange(across, s.extent_quantile);
  // The top is a quantile too; the lowest point stays: thin legs are few points.
  const double z_low = *std::min_element(heights.begin(), heights.end());
  const double z_high = quantile(heights, 1.0 - s.extent_quantile);
  const double a = a_high - a_low, b = b_high - b_low;
  const double centre_a = 0.5 * (a_low + a_high), centre_b = 0.5 * (b_low + b_high);
  double yaw = angle + (a >= b ? 0.0 : kPi / 2);
  yaw = std::fmod(std::fmod(yaw, kPi) + kPi, kPi);
  const bool on_surface = standing_on && std::abs(*standing_on - z_low) < kMaxHiddenFoot;
  const double bottom = on_surface ? *standing_on : z_low;
  g.position = {c * centre_a - sn * centre_b, sn * centre_a + c * centre_b, 0.5 * (bottom + z_high)};
  g.yaw = yaw;
  g.extents.length = u.extent(std::max(a, b));
  g.extents.width = u.extent(std::min(a, b));
  g.extents.height = Quantity{z_high - bottom, std::sqrt(2.0) * u.edge};
  g.grasp_width = g.extents.width;
  if (std::max(a, b) > kElongated * std::min(a, b))
    g.thin_end = a >= b ? thinEnd({along, across, angle, {-sn, c}, centre_a, centre_b}, heights, bottom, g.position, s.extent_quantile)
                        : thinEnd({across, along, angle + kPi / 2, {c, sn}, centre_b, centre_a}, heights, bottom, g.position,
                                  s.extent_quantile);
}

// A round vessel seen from one side shows a box as deep as half its body,
// centred in front of the body's centre; its rim's circle, fitted on the arc
// in view, spans the whole body around its true centre.
void widenToRim(const Circle& rim, double outer_radius, const Uncertainty& u, ObjectGeometry& g) {
  const double rim_diameter = 2 * outer_radius;
  if (rim_diameter <= g.extents.width->value) return;
  g.extents.width = u.extent(rim_diameter);
  if (rim_diameter > g.extents.length->value) g.extents.length = g.extents.width;
  g.grasp_width = g.extents.width;
  g.position[0] = rim.x;
  g.position[1] = rim.y;
}

// A floor no camera saw: the cavity is at least as deep as the drop seen
// inside the rim and at most as deep as the object is high. The quantity
// spans those bounds, so that only thresholds outside them are decided.
Quantity boundedDepth(double seen_drop, double object_height, const Uncertainty& u) {
  if (object_height <= seen_drop) return {seen_drop, std::sqrt(2.0) * u.edge};
  return {0.5 * (seen_drop + object_height), 0.5 * (object_height - seen_drop) / kBoundsAtStddevs};
}

// Whether some camera's line of sight to `p` crosses the height `top`
// within `radius` of the rim's centre: whether `p` is seen through the
// opening. The near side of a lying handle, whose top band's arc fits a
// rim, is seen from outside that circle.
bool seenThroughOpening(const pcl::PointXYZ& p, const std::vector<Eigen::Vector3d>& viewpoints, const Circle& rim, double top,
                        double radius) {
  return std::any_of(viewpoints.begin(), viewpoints.end(), [&](const Eigen::Vector3d& eye) {
    if (eye.z() <= top) return false;
    const double t = (top - p.z) / (eye.z() - p.z);  // from the point towards the eye
    return std::hypot(p.x + t * (eye.x() - p.x) - rim.x, p.y + t * (eye.y() - p.y) - rim.y) < radius;
  });
}

// An open cavity: a ring of points at the top (the rim) and, inside the
// ring's middle radius, points clearly lower: the inner walls and, if some
// camera looks in steeply enough, the floor. Either some of them were seen
// through the ring, which proves the opening, or the ring is a thin arc:
// at a shallow angle a vessel shows only its near lip over the wall below
// it, while the top band of a lying handle, whose arc may fit a rim too,
// is a broad strip seen from outside the circle. The top of a solid object
// fills its ring's middle at the top instead.
void measureCavity(const Cloud& cloud, const std::vector<Eigen::Vector3d>& viewpoints, const GeometrySettings& s,
                   const Uncertainty& u, ObjectGeometry& g) {
  const double top = g.position[2] + 0.5 * g.extents.height->value;
  std::vector<cv::Point2f> rim;
  for (const auto& p : cloud)
    if (p.z > top - s.rim_band) rim.emplace_back(p.x, p.y);
  const auto circle = fitCircle(rim);
  if (!circle || circle->radius > 0.75 * g.extents.length->value || angularCoverage(rim, *circle) < kMinRimCoverage) return;
  auto radius_of = [&](const pcl::PointXYZ& p) { return std::hypot(p.x - circle->x, p.y - circle->y); };
  std::vector<double> radial;
  for (const auto& p : rim) radial.push_back(std::hypot(p.x - circle->x, p.y - circle->y));
  const double inner_radius = quantile(radial, s.opening_percentile);
  const double outer_radius = quantile(radial, 1.0 - s.opening_percentile);
  const double middle = 0.5 * (inner_radius + outer_radius);
  if (inner_radius <= 0 || inner_radius < kMinRimRatio * outer_radius) return;  // no ring, or a filled top
  size_t top_inside = 0;
  std::vector<double> below_inside;  // inside the ring's middle in plan, below the rim
  std::vector<pcl::PointXYZ> seen_inside;  // of those, the ones some camera saw through the opening
  for (const auto& p : cloud) {
    if (radius_of(p) >= middle) continue;
    if (p.z > top - s.rim_band && radius_of(p) < 0.8 * inner_radius) ++top_inside;
    if (p.z >= top - s.rim_band) continue;
    below_inside.push_back(p.z);
    if (seenThroughOpening(p, viewpoints, *circle, top, middle)) seen_inside.push_back(p);
  }
  const bool looked_in = seen_inside.size() >= kMinCavityPoints;
  const bool opening_seen = looked_in || inner_radius >= kThinArcRatio * outer_radius;
  if (!opening_seen || below_inside.size() < kMinCavityPoints || top_inside > below_inside.size()) return;
  // The floor is seen through the opening alone: a point below the rim seen
  // from outside it, inside the ring in plan where the ring's fit is off, is
  // the outer wall, lower than the floor.
  const double lowest_below = quantile(below_inside, kLowestQuantile);
  if (top - lowest_below < s.min_cavity_drop) return;
  std::vector<double> seen_heights;
  for (const auto& p : seen_inside) seen_heights.push_back(p.z);
  const double lowest = looked_in ? quantile(seen_heights, kLowestQuantile) : lowest_below;
  const double depth = top - lowest;
  const auto floor_points = std::count_if(seen_inside.begin(), seen_inside.end(), [&](const pcl::PointXYZ& p) {
    return radius_of(p) < 0.5 * inner_radius && p.z < lowest + s.rim_band;
  });
  g.cavity.opening = Quantity{2 * inner_radius, std::sqrt(2.0) * u.edge};
  widenToRim(*circle, outer_radius, u, g);
  const bool floor_seen = floor_points >= static_cast<long>(kMinCavityPoints);
  g.cavity.inner_depth = floor_seen ? Quantity{depth, std::sqrt(2.0) * u.edge} : boundedDepth(depth, g.extents.height->value, u);
}

// The largest horizontal plane in the top of the object: a table top, a
// seat, a tray. It must hold a good fraction of the object's points or, for a
// tall or slender table whose legs hold most of them, span the object's box;
// an open vessel's rim spans its box too, and is no top.
void measureSupport(const Cloud& cloud, const GeometrySettings& s, const Uncertainty& u, ObjectGeometry& g) {
  const double object_top = g.position[2] + 0.5 * g.extents.height->value;
  auto slab = std::make_shared<Cloud>();
  for (const auto& p : cloud)
    if (p.z >= object_top - 2 * s.rim_band - s.support_plane_tolerance) slab->push_back(p);
  if (slab->size() < kMinSupportPoints) return;
  const std::vector<int> inliers = horizontalPlane(slab, s.support_plane_tolerance, kSupportIterations);
  if (inliers.size() < kMinSupportPoints) return;
  const bool holds_most = inliers.size() >= static_cast<size_t>(s.min_support_fraction * cloud.size());
  std::vector<cv::Point2f> top;
  double height = 0;
  for (int i : inliers) {
    top.emplace_back((*slab)[i].x, (*slab)[i].y);
    height += (*slab)[i].z;
  }
  height /= static_cast<double>(inliers.size());
  if (height < object_top - 2 * s.rim_band) return;
  const cv::RotatedRect box = cv::minAreaRect(top);
  std::vector<cv::Point2f> hull;
  cv::convexHull(top, hull);
  const double length = std::max(box.size.width, box.size.height) + s.support_cell;
  const double width = std::min(box.size.width, box.size.height) + s.support_cell;
  const bool spans_the_box = !g.cavity.opening && length >= kSpanningShare * g.extents.length->value &&
                             width >= kSpanningShare * g.extents.width->value;
  if (!holds_most && !spans_the_box) return;
  g.support.height = Quantity{height, u.edge};
  g.support.length = u.extent(length);
  g.support.width = u.extent(width);
  const Quantity area = *g.support.length * *g.support.width;
  g.support.area = Quantity{std::max(cv::contourArea(hull), 0.0) + s.support_cell * (length + width), area.stddev};
}

struct PlanarBounds {
  float min_x = INFINITY, max_x = -INFINITY, min_y = INFINITY, max_y = -INFINITY;
  void add(const pcl::PointXYZ& p) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x), min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  bool spans(const PlanarBounds& whole) const {
    return max_x - min_x >= kSpanningShare * (whole.max_x - whole.min_x) &&
           max_y - min_y >= kSpanningShare * (whole.max_y - whole.min_y);
  }
};

// What stands on a table bleeds a few points into the table's mask, above
// its top, and they would raise its box over the top and hide the plane: a
// horizontal plane that holds a good part of the cloud and spans all of it,
// with only a few points above it, is the top, and the points above it are
// dropped. (A driver's shaft holds many points too, but its handle, above
// it, is wider than the shaft's plane.)
Cloud withoutWhatStandsOnTop(const Cloud& cloud, const GeometrySettings& s) {
  const auto shared = std::make_shared<Cloud>(cloud);
  const std::vector<int> inliers = horizontalPlane(shared, s.support_plane_tolerance, kSupportIterations);
  if (inliers.size() < static_cast<size_t>(s.min_support_fraction * cloud.size()) || inliers.size() < kMinSupportPoints) return cloud;
  double height = 0;
  PlanarBounds plane, whole;
  for (int i : inliers) {
    height += cloud[i].z;
    plane.add(cloud[i]);
  }
  for (const auto& p : cloud) whole.add(p);
  if (!plane.spans(whole)) return cloud;
  height /= static_cast<double>(inliers.size());
  Cloud below;
  for (const auto& p : cloud)
    if (p.z <= height + s.support_plane_tolerance) below.push_back(p);
  const size_t above = cloud.size() - below.size();
  if (above == 0 || above > s.max_above_top_fraction * cloud.size()) return cloud;
  return below;
}

}  // namespace

Cloud::Ptr maskedCloud(const SensorFrame& frame, const cv::Rect& box, const cv::Mat& mask, double max_range) {
  auto cloud = std::make_shared<Cloud>();
  const PinholeCamera& k = frame.camera;
  const Eigen::Isometry3f pose = frame.world_from_camera.cast<float>();
  for (int v = box.y; v < box.y + box.height; ++v) {
    const uint8_t* row = mask.empty() ? nullptr : mask.ptr<uint8_t>(v - box.y);
    const float* depth = frame.depth.ptr<float>(v);
    for (int u = box.x; u < box.x + box.width; ++u) {
      const float d = depth[u];
      if ((row && !row[u - box.x]) || !(d > 0.0f) || d > max_range) continue;
      const Eigen::Vector3f p = pose * Eigen::Vector3f((u - k.cx) * d / k.fx, (v - k.cy) * d / k.fy, d);
      cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  return cloud;
}

std::vector<pcl::PointIndices> euclideanClusters(const Cloud::Ptr& cloud, double tolerance, int min_points) {
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(tolerance);
  extraction.setMinClusterSize(min_points);
  extraction.setMaxClusterSize(std::numeric_limits<int>::max());
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(cloud);
  std::vector<pcl::PointIndices> found;
  extraction.extract(found);
  return found;
}

namespace {

// A mask that bleeds over a depth edge (a dilated border, a door panel in
// front of the object) brings points of something else, apart from the
// object's own: only the largest cluster is the object.
Cloud::Ptr largestCluster(const Cloud::Ptr& cloud, double tolerance) {
  const auto found = euclideanClusters(cloud, tolerance, 1);
  if (found.size() <= 1) return cloud;
  const auto largest = std::max_element(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.indices.size() < b.indices.size();
  });
  auto kept = std::make_shared<Cloud>();
  for (int i : largest->indices) kept->push_back((*cloud)[i]);
  return kept;
}

struct Voxels {
  Cloud::Ptr cloud;
  double cluster_tolerance;  // grows with the leaf: coarser voxels lie further apart
};

Voxels voxelized(const Cloud& cloud, const GeometrySettings& settings) {
  auto input = std::make_shared<Cloud>(cloud);
  auto voxels = std::make_shared<Cloud>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(input);
  // Large objects (tables, seats) get coarser voxels: their sizes need no
  // millimetres, and outlier removal costs per point.
  float leaf = static_cast<float>(settings.voxel_leaf);
  for (;; leaf *= kLeafGrowth) {
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(*voxels);
    if (voxels->size() <= static_cast<size_t>(settings.max_points)) break;
  }
  return {voxels, std::max(settings.cluster_tolerance, kClusterLeaves * leaf)};
}

}  // namespace

Cloud::Ptr filteredCloud(const Cloud& cloud, const GeometrySettings& settings) {
  const Voxels voxels = voxelized(cloud, settings);
  if (settings.outlier_neighbours == 0 || voxels.cloud->size() <= static_cast<size_t>(settings.outlier_neighbours))
    return largestCluster(voxels.cloud, voxels.cluster_tolerance);
  auto inliers = std::make_shared<Cloud>();
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> outliers;
  outliers.setInputCloud(voxels.cloud);
  outliers.setMeanK(settings.outlier_neighbours);
  outliers.setStddevMulThresh(settings.outlier_stddev);
  outliers.filter(*inliers);
  return largestCluster(inliers, voxels.cluster_tolerance);
}

std::optional<float> lowestObjectPoint(const Cloud& cloud, const GeometrySettings& settings) {
  if (cloud.empty()) return std::nullopt;
  // Background lies a depth edge away, far beyond the clustering tolerance:
  // voxels of half of it tell it apart at a fraction of the points.
  GeometrySettings coarse = settings;
  coarse.voxel_leaf = std::max(settings.voxel_leaf, settings.cluster_tolerance / 2);
  const Voxels voxels = voxelized(cloud, coarse);
  const Cloud::Ptr object = largestCluster(voxels.cloud, voxels.cluster_tolerance);
  float lowest = INFINITY;
  for (const auto& p : *object) lowest = std::min(lowest, p.z);
  return lowest;
}

double pixelFootprint(const SensorFrame& frame, const Cloud& cloud) {
  if (cloud.empty()) return 0;
  const Eigen::Vector3d eye = frame.world_from_camera.translation();
  double range = 0;
  for (const auto& p : cloud) range += (Eigen::Vector3d(p.x, p.y, p.z) - eye).norm();
  return range / static_cast<double>(cloud.size()) / frame.camera.fx;
}

std::vector<int> horizontalPlane(const Cloud::ConstPtr& cloud, double tolerance, int iterations) {
  pcl::SACSegmentation<pcl::PointXYZ> ransac;
  ransac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  ransac.setMethodType(pcl::SAC_RANSAC);
  ransac.setAxis(Eigen::Vector3f::UnitZ());
  ransac.setEpsAngle(kHorizontalTolerance);
  ransac.setDistanceThreshold(tolerance);
  ransac.setMaxIterations(iterations);
  ransac.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  ransac.segment(inliers, plane);
  return inliers.indices;
}

Cloud::Ptr abovePlane(const Cloud& cloud, double surface_height, double clearance) {
  auto above = std::make_shared<Cloud>();
  for (const auto& p : cloud)
    if (p.z > surface_height + clearance) above->push_back(p);
  return above;
}

namespace {

// What a view shows where a point past an object's end lies: something
// else nearer than the point (or the point is outside the image), the
// object's own mask at about the point's depth (its points there fell to the
// filters: a stick a pixel wide), or the point free: what lies behind it,
// or the object's own surface in front of it (a vessel's near wall before
// its far side), which the measurement already models.
enum class Sight { Hidden, Object, Free };

bool withinBox(const ObjectGeometry& g, const Eigen::Vector3d& point, double margin) {
  const double dx = point.x() - g.position[0], dy = point.y() - g.position[1];
  const double along = std::cos(g.yaw) * dx + std::sin(g.yaw) * dy, across = -std::sin(g.yaw) * dx + std::cos(g.yaw) * dy;
  return std::abs(along) <= 0.5 * g.extents.length->value + margin && std::abs(across) <= 0.5 * g.extents.width->value + margin &&
         std::abs(point.z() - g.position[2]) <= 0.5 * g.extents.height->value + margin;
}

Sight sightOf(const ViewOfObject& view, const ObjectGeometry& object, const Eigen::Vector3d& point, MaskPastEnd mask_past_end,
              const GeometrySettings& s) {
  const SensorFrame& frame = *view.frame;
  const Eigen::Vector3d p = frame.world_from_camera.inverse() * point;
  if (p.z() <= 0) return Sight::Hidden;
  const PinholeCamera& k = frame.camera;
  const int u = static_cast<int>(std::lround(k.fx * p.x() / p.z() + k.cx));
  const int v = static_cast<int>(std::lround(k.fy * p.y() / p.z() + k.cy));
  if (u < 0 || v < 0 || u >= frame.depth.cols || v >= frame.depth.rows) return Sight::Hidden;
  const float depth = frame.depth.at<float>(v, u);
  if (!(depth > 0.0f)) return Sight::Free;
  if (depth < p.z() - s.occlusion_margin) {
    const Eigen::Vector3d shown = frame.world_from_camera * (p * (depth / p.z()));
    return withinBox(object, shown, s.occlusion_step) ? Sight::Free : Sight::Hidden;
  }
  const double behind = s.occlusion_step + p.z() / k.fx;  // the point rounded to its pixel
  const bool in_mask = view.box.contains({u, v}) && (view.mask.empty() || view.mask.at<uint8_t>(v - view.box.y, u - view.box.x));
  return mask_past_end == MaskPastEnd::MayBeObject && in_mask && depth <= p.z() + behind ? Sight::Object : Sight::Free;
}

Quantity bounded(const Quantity& seen, double hidden) {
  if (hidden <= 0) return seen;
  return {seen.value + 0.5 * hidden, std::max(seen.stddev, 0.5 * hidden / kBoundsAtStddevs)};
}

}  // namespace

double hiddenExtension(const ObjectGeometry& object, const Eigen::Vector3d& end, const Eigen::Vector3d& direction,
                       const std::vector<ViewOfObject>& views, MaskPastEnd mask_past_end, const GeometrySettings& s) {
  double hidden = 0;
  for (double ahead = s.occlusion_step; ahead <= s.max_hidden_extent + 1e-9; ahead += s.occlusion_step) {
    const Eigen::Vector3d point = end + ahead * direction;
    const bool seen_free = std::any_of(views.begin(), views.end(),
                                       [&](const ViewOfObject& view) { return sightOf(view, object, point, mask_past_end, s) == Sight::Free; });
    if (seen_free) break;
    hidden = ahead;
  }
  return hidden;
}

void boundOccludedExtents(ObjectGeometry& g, const std::vector<ViewOfObject>& views, const GeometrySettings& s) {
  if (views.empty() || !g.extents.length || !g.extents.width || !g.extents.height) return;
  const Eigen::Vector3d centre(g.position[0], g.position[1], g.position[2]);
  const Eigen::Vector3d along(std::cos(g.yaw), std::sin(g.yaw), 0), across(-std::sin(g.yaw), std::cos(g.yaw), 0);
  const auto hiddenBeyondEnds = [&](const Eigen::Vector3d& axis, double extent, MaskPastEnd mask_past_end) {
    return hiddenExtension(g, centre + 0.5 * extent * axis, axis, views, mask_past_end, s) +
           hiddenExtension(g, centre - 0.5 * extent * axis, -axis, views, mask_past_end, s);
  };
  const double hidden_length = hiddenBeyondEnds(along, g.extents.length->value, MaskPastEnd::MayBeObject);
  const double hidden_width = hiddenBeyondEnds(across, g.extents.width->value, MaskPastEnd::IsItsEdge);
  g.extents.length = bounded(*g.extents.length, hidden_length);
  g.extents.width = bounded(*g.extents.width, hidden_width);
  if (hidden_width > 0) g.grasp_width = g.extents.width;
}

std::optional<ObjectGeometry> measureGeometry(const Cloud& cloud, const std::vector<Eigen::Vector3d>& viewpoints, double pixel_size,
                                              std::optional<double> standing_on, const GeometrySettings& settings) {
  if (cloud.size() < static_cast<size_t>(std::max(settings.min_points, 3))) return std::nullopt;
  const Cloud object = withoutWhatStandsOnTop(cloud, settings);
  ObjectGeometry g;
  g.points = object.size();
  const double edge = std::sqrt(settings.depth_noise * settings.depth_noise + pixel_size * pixel_size / 12.0 +
                                settings.voxel_leaf * settings.voxel_leaf / 12.0) /
                      std::sqrt(std::max<double>(viewpoints.size(), 1));
  const Uncertainty uncertainty{edge};
  measureBox(object, standing_on, settings, uncertainty, g);
  measureCavity(object, viewpoints, settings, uncertainty, g);
  measureSupport(object, settings, uncertainty, g);
  return g;
}

}  // namespace grab_tamp::perception
