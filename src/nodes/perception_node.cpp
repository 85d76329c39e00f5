// perception: the ~observe service. A request subscribes to the cameras of
// the views it asks for (~views, the scene cameras, by default; or of
// ~look_views, the robot's head camera) while it lasts, so that the sim
// bridge renders a camera only then; it waits for a fresh set of each
// (stamped at or after the request), looks up the cameras' poses on tf, and
// runs the detector and the geometry. Parameters: ~perception (config/perception.yaml,
// loaded as rosparams; ~detector overrides its backend), ~views,
// ~look_views, ~seed, ~image_timeout (s, wall), ~world_frame.
#include <pcl/console/print.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>

#include <grab_tamp/InstanceLabels.h>
#include <grab_tamp/Observe.h>

#include <condition_variable>
#include <map>
#include <mutex>

#include "conversions.h"
#include "grab_tamp/core/text.h"
#include "grab_tamp/perception/observation.h"
#include "grab_tamp/perception/perception_error.h"

namespace {

using namespace grab_tamp;

struct Settings {
  std::vector<std::string> views, look_views;
  double image_timeout = 5.0;
  std::string world_frame = "world";
  bool needs_segmentation = false;
};

// The newest messages of one camera, and of the instance labels its
// segmentation indexes.
struct CameraStreams {
  sensor_msgs::ImageConstPtr rgb, depth, segmentation;
  sensor_msgs::CameraInfoConstPtr info;
  InstanceLabelsConstPtr labels;

  bool freshSince(const ros::Time& since, bool needs_segmentation) const {
    auto fresh = [&](const auto& msg) { return msg && msg->header.stamp >= since; };
    return fresh(rgb) && fresh(depth) && fresh(info) && (!needs_segmentation || fresh(segmentation));
  }
};

cv::Mat imageOf(const sensor_msgs::Image& msg, const std::string& encoding, int type, const std::string& what) {
  if (msg.encoding != encoding)
    throw perception::PerceptionError(what + " has encoding '" + msg.encoding + "', expected " + encoding);
  const size_t row_bytes = msg.width * CV_ELEM_SIZE(type);
  if (msg.step < row_bytes || msg.data.size() < static_cast<size_t>(msg.step) * msg.height)
    throw perception::PerceptionError(what + " is smaller than its width, height and step say");
  return cv::Mat(static_cast<int>(msg.height), static_cast<int>(msg.width), type, const_cast<uint8_t*>(msg.data.data()),
                 msg.step)
      .clone();
}

class PerceptionNode {
 public:
  PerceptionNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh, Settings settings,
                 std::unique_ptr<perception::ObservationPipeline> pipeline)
      : nh_(nh), settings_(std::move(settings)), pipeline_(std::move(pipeline)), tf_listener_(tf_buffer_) {
    if (settings_.needs_segmentation)
      labels_sub_ = nh.subscribe<InstanceLabels>("/camera/instance_labels", 1, [this](const auto& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        labels_ = m;
      });
    service_ = private_nh.advertiseService("observe", &PerceptionNode::observe, this);
  }

 private:
  void subscribeTo(const std::string& view, std::vector<ros::Subscriber>& subscribers) {
    const std::string base = "/camera/" + view;
    subscribers.push_back(nh_.subscribe<sensor_msgs::Image>(base + "/rgb/image_raw", 1, [this, view](const auto& m) { store(view, m, &CameraStreams::rgb); }));
    subscribers.push_back(nh_.subscribe<sensor_msgs::Image>(base + "/depth/image_raw", 1, [this, view](const auto& m) { store(view, m, &CameraStreams::depth); }));
    subscribers.push_back(nh_.subscribe<sensor_msgs::CameraInfo>(base + "/camera_info", 1, [this, view](const auto& m) { store(view, m, &CameraStreams::info); }));
    if (settings_.needs_segmentation)
      subscribers.push_back(nh_.subscribe<sensor_msgs::Image>(base + "/segmentation/image_raw", 1, [this, view](const auto& m) { store(view, m, &CameraStreams::segmentation); }));
  }

  bool known(const std::vector<std::string>& views, const std::string& view) const {
    return std::find(views.begin(), views.end(), view) != views.end();
  }

  template <typename Msg>
  void store(const std::string& view, const Msg& msg, Msg CameraStreams::*slot) {
    std::lock_guard<std::mutex> lock(mutex_);
    streams_[view].*slot = msg;
    fresh_.notify_all();
  }

  bool observe(Observe::Request& request, Observe::Response& response) {
    const ros::Time since = ros::Time::now();
    const std::vector<std::string> views = request.views.empty() ? settings_.views : request.views;
    try {
      for (const auto& view : views)
        if (!known(settings_.views, view) && !known(settings_.look_views, view))
          throw perception::PerceptionError("unknown view '" + view + "' (this node knows ~views and ~look_views)");
      int n = 0;
      for (auto& evidence : pipeline_->observe(capture(views, since), request.vocabulary)) {
        evidence.id = "observation_" + std::to_string(++n);
        response.objects.push_back(nodes::toMsg(evidence));
      }
      response.success = true;
      ROS_INFO("perception: %zu objects in %zu views%s", response.objects.size(), views.size(),
               request.region.empty() ? "" : (" (inspecting " + request.region + ")").c_str());
    } catch (const std::exception& error) {  // PerceptionError, tf2 exceptions, OpenCV errors on bad images
      response.message = error.what();
      ROS_WARN("perception: observe failed: %s", error.what());
    }
    return true;
  }

  // Subscribed to the views' cameras until their fresh images are in.
  std::vector<perception::SensorFrame> capture(const std::vector<std::string>& views, const ros::Time& since) {
    std::vector<ros::Subscriber> subscribers;
    for (const auto& view : views) subscribeTo(view, subscribers);
    std::vector<perception::SensorFrame> frames;
    for (const auto& [view, streams] : waitForImages(views, since)) frames.push_back(frameOf(view, streams));
    return frames;
  }

  std::vector<std::pair<std::string, CameraStreams>> waitForImages(const std::vector<std::string>& views, const ros::Time& since) {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto ready = [&] {
      if (settings_.needs_segmentation && !labels_) return false;
      return std::all_of(views.begin(), views.end(), [&](const std::string& v) {
        return streams_[v].freshSince(since, settings_.needs_segmentation);
      });
    };
    if (!fresh_.wait_for(lock, std::chrono::duration<double>(settings_.image_timeout), ready)) {
      std::string missing;
      for (const auto& v : views)
        if (!streams_[v].freshSince(since, settings_.needs_segmentation)) missing += (missing.empty() ? "" : ", ") + v;
      if (missing.empty()) missing = "/camera/instance_labels";
      throw perception::PerceptionError("no fresh images (rgb, depth, camera_info" +
                                        std::string(settings_.needs_segmentation ? ", segmentation" : "") + ") within " +
                                        std::to_string(settings_.image_timeout) + " s from: " + missing);
    }
    std::vector<std::pair<std::string, CameraStreams>> images;
    for (const auto& view : views) {
      images.emplace_back(view, streams_[view]);
      images.back().second.labels = labels_;
    }
    return images;
  }

  perception::SensorFrame frameOf(const std::string& view, const CameraStreams& streams) {
    perception::SensorFrame frame;
    frame.view = view;
    const auto& k = streams.info->K;
    frame.camera = {static_cast<int>(streams.info->width), static_cast<int>(streams.info->height), k[0], k[4], k[2], k[5]};
    frame.rgb = imageOf(*streams.rgb, "rgb8", CV_8UC3, view + " rgb image");
    frame.depth = imageOf(*streams.depth, "32FC1", CV_32FC1, view + " depth image");
    const auto pose = tf_buffer_.lookupTransform(settings_.world_frame, streams.depth->header.frame_id,
                                                 streams.depth->header.stamp, ros::Duration(1.0));
    frame.world_from_camera = tf2::transformToEigen(pose);
    if (settings_.needs_segmentation) {
      frame.instances = imageOf(*streams.segmentation, "32SC1", CV_32SC1, view + " segmentation image");
      const InstanceLabels& labels = *streams.labels;
      const size_t count = labels.categories.size();
      if (labels.tip_types.size() != count || labels.tip_sizes.size() != count || labels.nominal_sizes.size() != count)
        throw perception::PerceptionError("/camera/instance_labels: its arrays differ in length");
      for (size_t i = 0; i < count; ++i)
        frame.instance_info.push_back({labels.categories[i], labels.tip_types[i], labels.tip_sizes[i], labels.nominal_sizes[i]});
    }
    perception::validateFrame(frame);
    return frame;
  }

  ros::NodeHandle& nh_;
  Settings settings_;
  std::unique_ptr<perception::ObservationPipeline> pipeline_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber labels_sub_;
  ros::ServiceServer service_;
  std::mutex mutex_;
  std::condition_variable fresh_;
  std::map<std::string, CameraStreams> streams_;
  InstanceLabelsConstPtr labels_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "perception");
  ros::NodeHandle nh, private_nh("~");
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // RANSAC finding no plane in a cup is no error
  auto perception_settings = nodes::loadConfigParam<perception::PerceptionSettings>(
      private_nh, "perception", "config/perception.yaml", perception::PerceptionSettings::fromDocument);
  if (!perception_settings) return 1;
  perception_settings->detector = private_nh.param("detector", perception_settings->detector);
  Settings settings;
  settings.views = private_nh.param("views", std::vector<std::string>{"front", "left", "right"});
  settings.look_views = private_nh.param("look_views", std::vector<std::string>{"head_camera"});
  settings.image_timeout = private_nh.param("image_timeout", 5.0);
  settings.world_frame = private_nh.param("world_frame", std::string("world"));
  settings.needs_segmentation = perception_settings->detector == "sim";
  const int seed = private_nh.param("seed", 0);
  std::unique_ptr<perception::ObservationPipeline> pipeline;
  try {
    pipeline = std::make_unique<perception::ObservationPipeline>(
        *perception_settings, perception::makeDetector(*perception_settings, static_cast<unsigned>(seed)));
  } catch (const perception::PerceptionError& error) {
    ROS_FATAL("perception: %s", error.what());
    return 1;
  }
  PerceptionNode node(nh, private_nh, settings, std::move(pipeline));
  ROS_INFO("perception: detector '%s' on views %s", perception_settings->detector.c_str(),
           core::joined(settings.views, ", ").c_str());
  ros::AsyncSpinner spinner(2);  // images keep arriving while ~observe waits for them
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
