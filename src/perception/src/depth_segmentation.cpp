#include "grab_tamp/perception/depth_segmentation.h"

#include <pcl/search/kdtree.h>

#include <opencv2/imgproc.hpp>

#include <limits>

namespace grab_tamp::perception {
namespace {

constexpr int kSupportIterations = 100;
constexpr double kMinSupportFraction = 0.2;
constexpr int kRingGap = 2, kRingOuter = 6;  // pixels: the ring around a mask that shows its surroundings
constexpr size_t kMinRingPoints = 10;


// Indices of the dominant horizontal plane if it is a large part of the box:
// the counter or table the object stands on.
std::vector<bool> supportPlane(const Cloud::Ptr& cloud, const GeometrySettings& geometry) {
  std::vector<bool> on_plane(cloud->size(), false);
  const std::vector<int> inliers = horizontalPlane(cloud, geometry.support_plane_tolerance, kSupportIterations);
  if (inliers.size() < kMinSupportFraction * cloud->size()) return on_plane;
  for (int i : inliers) on_plane[i] = true;
  return on_plane;
}

}  // namespace

std::optional<double> surroundingSurfaceHeight(const SensorFrame& frame, const cv::Rect& box, const cv::Mat& mask,
                                               double max_range) {
  const cv::Rect around = (box + cv::Size(2 * kRingOuter, 2 * kRingOuter) - cv::Point(kRingOuter, kRingOuter)) &
                          cv::Rect(0, 0, frame.depth.cols, frame.depth.rows);
  cv::Mat local = cv::Mat::zeros(around.size(), CV_8UC1), inner, outer;
  mask.copyTo(local(box - around.tl()));
  cv::dilate(local, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * kRingGap + 1, 2 * kRingGap + 1)));
  cv::dilate(local, outer, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * kRingOuter + 1, 2 * kRingOuter + 1)));
  const Cloud::Ptr ring = maskedCloud(frame, around, outer & ~inner, max_range);
  if (ring->size() < kMinRingPoints) return std::nullopt;
  std::vector<float> heights;
  for (const auto& p : *ring) heights.push_back(p.z);
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 4, heights.end());
  return heights[heights.size() / 4];
}

cv::Mat segmentBox(const SensorFrame& frame, cv::Rect& box, const GeometrySettings& geometry) {
  const int min_points = geometry.min_cluster_points;
  const cv::Rect inside = box & cv::Rect(0, 0, frame.depth.cols, frame.depth.rows);
  box = inside;
  cv::Mat mask = cv::Mat::zeros(inside.size(), CV_8UC1);
  if (inside.empty()) return mask;
  // maskedCloud walks pixels row by row, so point i is the i-th valid pixel.
  std::vector<cv::Point> pixels;
  for (int v = inside.y; v < inside.y + inside.height; ++v)
    for (int u = inside.x; u < inside.x + inside.width; ++u) {
      const float d = frame.depth.at<float>(v, u);
      if (d > 0.0f && d <= geometry.max_range) pixels.emplace_back(u, v);
    }
  const Cloud::Ptr cloud = maskedCloud(frame, inside, cv::Mat(), geometry.max_range);
  if (cloud->size() < static_cast<size_t>(min_points)) return mask;
  const std::vector<bool> support = supportPlane(cloud, geometry);
  auto objects = std::make_shared<Cloud>();
  std::vector<cv::Point> object_pixels;
  for (size_t i = 0; i < cloud->size(); ++i)
    if (!support[i]) {
      objects->push_back((*cloud)[i]);
      object_pixels.push_back(pixels[i]);
    }
  if (objects->size() < static_cast<size_t>(min_points)) return mask;
  const cv::Point2d centre(inside.x + inside.width / 2.0, inside.y + inside.height / 2.0);
  double best_distance = std::numeric_limits<double>::infinity();
  const pcl::PointIndices* best = nullptr;
  const auto found = euclideanClusters(objects, geometry.cluster_tolerance, min_points);
  for (const auto& cluster : found) {
    cv::Point2d mean(0, 0);
    for (int i : cluster.indices) mean += cv::Point2d(object_pixels[i]);
    mean *= 1.0 / static_cast<double>(cluster.indices.size());
    const double distance = cv::norm(mean - centre) / std::sqrt(static_cast<double>(cluster.indices.size()));
    if (distance < best_distance) {
      best_distance = distance;
      best = &cluster;
    }
  }
  if (best)
    for (int i : best->indices) mask.at<uint8_t>(object_pixels[i] - inside.tl()) = 255;
  return mask;
}

}  // namespace grab_tamp::perception
