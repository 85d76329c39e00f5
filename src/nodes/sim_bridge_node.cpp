// sim_bridge: the MuJoCo world as a ROS node. Publishes /clock (sim time),
// /tf (the robot's links from world -> base_link, region_<id> floor frames),
// ~robot_markers (the robot's geometry on its links, latched), /joint_states and,
// per scene camera and the robot's head_camera,
// /camera/<view>/{rgb,depth,segmentation}/image_raw and camera_info, with
// latched /camera/instance_labels for the segmentation (the sim detector's
// input); /camera/<view>/rgb/preview, RGB alone at ~preview_rate and
// ~preview_scale times the camera's size, for rviz and the recorder. A camera is rendered only while
// one of its topics has a subscriber, and at once for a new subscriber.
// With ~pause_when_idle (the default) the physics steps only while something
// moves the robot (a trajectory, the gripper), so what a trial does to the
// world does not depend on how long the other nodes think. The clock goes on
// meanwhile, in wall time, with the state republished, as a robot standing
// still would: ROS timeouts and tf lookups work as ever. Services ~reset, ~inspect_region (open),
// ~close_region, ~world_state (qpos, for the motion executor's collision
// world) and ~goal_status (evaluation only); actions ~arm, ~base and ~head
// (joint trajectories) and ~gripper. Parameters: ~scenes_dir, ~domain,
// ~variant, ~seed, ~image_width/~image_height (0: the domain's),
// ~publish_rate and ~preview_rate (images, Hz of sim time), ~preview_scale, ~real_time_factor (0: as fast as
// possible), ~pause_when_idle, ~process_config, ~depth_noise (stddev in
// metres, seeded by the seed, the camera and the sim time).
#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <grab_tamp/CloseRegion.h>
#include <grab_tamp/FollowJointTrajectoryAction.h>
#include <grab_tamp/GetWorldState.h>
#include <grab_tamp/GoalStatus.h>
#include <grab_tamp/GripperAction.h>
#include <grab_tamp/InspectRegion.h>
#include <grab_tamp/InstanceLabels.h>
#include <grab_tamp/Reset.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "grab_tamp/sim/goal_checker.h"
#include "grab_tamp/sim/joint_trajectory.h"
#include "grab_tamp/sim/robot_links.h"
#include "markers.h"

namespace {

using namespace grab_tamp;

constexpr double kControlPeriod = 0.02;  // seconds of sim time per published state
constexpr double kSettleSeconds = 0.4;   // sim time a trajectory holds its last point before it succeeds
constexpr double kGripSeconds = 0.5;     // sim time the fingers take to open or close
constexpr auto kIdlePoll = std::chrono::milliseconds(2);  // wall time between looks at a paused world's requests
constexpr double kIdleStatePeriod = 0.05;  // seconds between the states a paused world republishes

struct Settings {
  std::string scenes_dir, domain, variant, process_config;
  int seed = 0, image_width = 0, image_height = 0;  // 0: the domain's image size
  double publish_rate = 5.0, preview_rate = 1.0, preview_scale = 0.5, real_time_factor = 1.0, seat_reach = 1.0, depth_noise = 0.001;
  bool pause_when_idle = true;
};

geometry_msgs::TransformStamped transformMsg(const std::string& child, const double position[3], const double quaternion[4],
                                             const ros::Time& stamp, const std::string& parent = "world") {
  geometry_msgs::TransformStamped frame;
  frame.header.stamp = stamp;
  frame.header.frame_id = parent;
  frame.child_frame_id = child;
  frame.transform.translation.x = position[0];
  frame.transform.translation.y = position[1];
  frame.transform.translation.z = position[2];
  frame.transform.rotation.w = quaternion[0];
  frame.transform.rotation.x = quaternion[1];
  frame.transform.rotation.y = quaternion[2];
  frame.transform.rotation.z = quaternion[3];
  return frame;
}

// One image of `k`'s size from row-major pixels of `bytes_per_pixel` bytes.
sensor_msgs::Image imageMsg(const void* pixels, int bytes_per_pixel, const std::string& encoding, const sim::Intrinsics& k,
                            const ros::Time& stamp, const std::string& frame) {
  sensor_msgs::Image msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.width = k.width;
  msg.height = k.height;
  msg.encoding = encoding;
  msg.step = msg.width * bytes_per_pixel;
  const auto* bytes = static_cast<const uint8_t*>(pixels);
  msg.data.assign(bytes, bytes + static_cast<size_t>(msg.step) * msg.height);
  return msg;
}

sensor_msgs::Image rgbMsg(const sim::CameraImages& images, const ros::Time& stamp, const std::string& frame) {
  return imageMsg(images.rgb.data(), 3, "rgb8", images.intrinsics, stamp, frame);
}

sensor_msgs::Image depthMsg(const sim::CameraImages& images, const ros::Time& stamp, const std::string& frame) {
  return imageMsg(images.depth.data(), 4, "32FC1", images.intrinsics, stamp, frame);
}

// Instance index per pixel, -1 for background.
sensor_msgs::Image segmentationMsg(const std::vector<int>& instances, const sim::Intrinsics& k, const ros::Time& stamp,
                                   const std::string& frame) {
  return imageMsg(instances.data(), 4, "32SC1", k, stamp, frame);
}

sensor_msgs::CameraInfo cameraInfo(const sim::Intrinsics& k, const ros::Time& stamp, const std::string& frame) {
  sensor_msgs::CameraInfo info;
  info.header.stamp = stamp;
  info.header.frame_id = frame;
  info.width = k.width;
  info.height = k.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  return info;
}

void setPose(geometry_msgs::Pose& pose, const sim::Pose& from) {
  pose.position.x = from.position[0];
  pose.position.y = from.position[1];
  pose.position.z = from.position[2];
  pose.orientation.w = from.quaternion[0];
  pose.orientation.x = from.quaternion[1];
  pose.orientation.y = from.quaternion[2];
  pose.orientation.z = from.quaternion[3];
}

// The robot's geoms as markers locked to its link frames. A capsule is a
// cylinder with a sphere on each end (rviz has no capsule).
visualization_msgs::MarkerArray robotMarkers(const std::vector<sim::LinkShape>& shapes) {
  visualization_msgs::MarkerArray array;
  array.markers.push_back(nodes::deleteAllMarkers());
  int id = 0;
  const auto add = [&](const sim::LinkShape& shape, int type, const double offset_z, const double scale[3]) {
    auto m = nodes::makeMarker(shape.frame, "robot", id++, type);
    m.header.stamp = ros::Time();
    m.frame_locked = true;
    setPose(m.pose, shape.in_link);
    double along_z[3] = {0, 0, offset_z}, offset[3];
    mju_rotVecQuat(offset, along_z, shape.in_link.quaternion);
    m.pose.position.x += offset[0];
    m.pose.position.y += offset[1];
    m.pose.position.z += offset[2];
    m.scale.x = scale[0];
    m.scale.y = scale[1];
    m.scale.z = scale[2];
    m.color = nodes::colour(shape.rgba[0], shape.rgba[1], shape.rgba[2], shape.rgba[3]);
    array.markers.push_back(m);
  };
  using visualization_msgs::Marker;
  for (const auto& shape : shapes) {
    const double* h = shape.half_extents;
    const double box[3] = {2 * h[0], 2 * h[1], 2 * h[2]}, rod[3] = {2 * h[0], 2 * h[0], 2 * h[1]},
                 ball[3] = {2 * h[0], 2 * h[0], 2 * h[0]};
    switch (shape.type) {
      case sim::ShapeType::Box: add(shape, Marker::CUBE, 0, box); break;
      case sim::ShapeType::Cylinder: add(shape, Marker::CYLINDER, 0, rod); break;
      case sim::ShapeType::Sphere: add(shape, Marker::SPHERE, 0, ball); break;
      case sim::ShapeType::Capsule:
        add(shape, Marker::CYLINDER, 0, rod);
        add(shape, Marker::SPHERE, h[1], ball);
        add(shape, Marker::SPHERE, -h[1], ball);
        break;
    }
  }
  return array;
}

class SimBridge {
 public:
  SimBridge(ros::NodeHandle& nh, ros::NodeHandle& private_nh, Settings settings)
      : settings_(std::move(settings)),
        process_settings_(sim::ProcessSettings::load(settings_.process_config)),
        clock_(nh.advertise<rosgraph_msgs::Clock>("/clock", 10)),
        joints_(nh.advertise<sensor_msgs::JointState>("/joint_states", 10)),
        instance_labels_(nh.advertise<InstanceLabels>("/camera/instance_labels", 1, true)),
        robot_markers_(private_nh.advertise<visualization_msgs::MarkerArray>("robot_markers", 1, true)),
        arm_(private_nh, "arm", [this](const auto& goal) { followTrajectory(goal, arm_, "arm"); }, false),
        base_(private_nh, "base", [this](const auto& goal) { followTrajectory(goal, base_, "base"); }, false),
        head_(private_nh, "head", [this](const auto& goal) { followTrajectory(goal, head_, "head"); }, false),
        gripper_(private_nh, "gripper", [this](const auto& goal) { grip(goal); }, false) {
    load(settings_.variant, static_cast<unsigned>(settings_.seed));
    cameras_ = world_->domain().cameras;
    cameras_.push_back(sim::kHeadCamera);
    for (size_t i = 0; i < cameras_.size(); ++i) {
      const std::string base = "/camera/" + cameras_[i];
      const auto images = [this, i](const ros::SingleSubscriberPublisher&) { newListener(i, new_image_listeners_); };
      const auto previews = [this, i](const ros::SingleSubscriberPublisher&) { newListener(i, new_preview_listeners_); };
      outputs_.push_back({nh.advertise<sensor_msgs::Image>(base + "/rgb/image_raw", 2, images),
                          nh.advertise<sensor_msgs::Image>(base + "/depth/image_raw", 2, images),
                          nh.advertise<sensor_msgs::CameraInfo>(base + "/camera_info", 2, images),
                          nh.advertise<sensor_msgs::Image>(base + "/segmentation/image_raw", 2, images),
                          nh.advertise<sensor_msgs::Image>(base + "/rgb/preview", 2, previews)});
    }
    services_.push_back(private_nh.advertiseService("reset", &SimBridge::reset, this));
    services_.push_back(private_nh.advertiseService("inspect_region", &SimBridge::inspect, this));
    services_.push_back(private_nh.advertiseService("close_region", &SimBridge::close, this));
    services_.push_back(private_nh.advertiseService("goal_status", &SimBridge::goalStatus, this));
    services_.push_back(private_nh.advertiseService("world_state", &SimBridge::worldState, this));
    arm_.start();
    base_.start();
    head_.start();
    gripper_.start();
  }

  // Steps the world while it has to (or always), lets the clock run on while
  // it is paused, publishes the state and renders, until shutdown.
  void run() {
    double next_images = 0.0, next_preview = 0.0, next_idle_state = 0.0;
    auto last_turn = std::chrono::steady_clock::now();
    while (ros::ok()) {
      const auto wall_start = std::chrono::steady_clock::now();
      bool stepped = false;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        stepped = !settings_.pause_when_idle || moving();
        if (stepped) {
          applyTrajectories();
          world_->step(kControlPeriod);
          process_->update(*world_);
          publishState();
        } else {
          idle_seconds_ += std::chrono::duration<double>(wall_start - last_turn).count();
          if (now().toSec() >= next_idle_state) {
            publishState();
            next_idle_state = now().toSec() + kIdleStatePeriod;
          }
        }
        const double time = now().toSec();
        if (stepped && time >= next_images) {
          publishImages(allCameras());
          next_images = time + 1.0 / settings_.publish_rate;
        }
        if (stepped && time >= next_preview) {
          publishPreviews(allCameras());
          next_preview = time + 1.0 / settings_.preview_rate;
        }
        publishImages(takeNewListeners(new_image_listeners_));
        publishPreviews(takeNewListeners(new_preview_listeners_));
      }
      last_turn = wall_start;
      if (!stepped)
        std::this_thread::sleep_for(kIdlePoll);
      else if (settings_.real_time_factor > 0)
        std::this_thread::sleep_until(wall_start + std::chrono::duration<double>(kControlPeriod / settings_.real_time_factor));
    }
  }

 private:
  using TrajectoryServer = actionlib::SimpleActionServer<FollowJointTrajectoryAction>;
  using GripperServer = actionlib::SimpleActionServer<GripperAction>;

  void load(const std::string& variant, unsigned seed) {
    world_ = std::make_unique<sim::SimWorld>(settings_.scenes_dir, settings_.domain, variant, seed, settings_.image_width,
                                             settings_.image_height);
    process_ = std::make_unique<sim::ProcessModel>(*world_, process_settings_);
    seed_ = seed;
    active_.clear();
    grip_until_ = 0;
    publishCameraFrames();
    publishInstanceLabels();
    robot_markers_.publish(robotMarkers(sim::robotShapes(world_->model())));
    ROS_INFO("sim_bridge: %s/%s, seed %u: %d bodies, %d actuators", settings_.domain.c_str(), variant.c_str(), seed,
             world_->model()->nbody, world_->model()->nu);
  }

  // ROS time: the simulated time, and the wall time the world stood paused.
  ros::Time now() const { return ros::Time(world_->data()->time + idle_seconds_); }

  // world -> <camera>_optical_frame for the fixed scene cameras (REP-103
  // optical axes: z forward, x right, y down; a MuJoCo camera looks along
  // its -z with y up, a half turn about x away).
  void publishCameraFrames() {
    std::vector<geometry_msgs::TransformStamped> frames;
    for (const auto& camera : world_->domain().cameras) frames.push_back(cameraFrame(camera));
    static_tf_.sendTransform(frames);
  }

  geometry_msgs::TransformStamped cameraFrame(const std::string& camera) const {
    const sim::Pose pose = world_->opticalFrame(camera);
    return transformMsg(camera + "_optical_frame", pose.position, pose.quaternion, now());
  }

  // The floor of each region (a site that moves with its drawer or shelf).
  std::vector<geometry_msgs::TransformStamped> regionFrames() const {
    std::vector<geometry_msgs::TransformStamped> frames;
    const double level[4] = {1, 0, 0, 0};
    for (const auto& region : world_->domain().regions) {
      const int site = sim::requireId(world_->model(), mjOBJ_SITE, region.site);
      frames.push_back(transformMsg("region_" + region.id, world_->data()->site_xpos + 3 * site, level, now()));
    }
    return frames;
  }

  void publishInstanceLabels() {
    InstanceLabels labels;
    labels.header.stamp = now();
    for (const auto& instance : world_->instanceLabels()) {
      labels.categories.push_back(instance.category);
      labels.tip_types.push_back(instance.tip_type);
      labels.tip_sizes.push_back(instance.tip_size);
      labels.nominal_sizes.push_back(instance.nominal_size);
    }
    instance_labels_.publish(labels);
  }

  void publishState() {
    clock_.publish(clockMsg());
    joints_.publish(jointStateMsg());
    tf_.sendTransform(robotAndRegionFrames());
  }

  rosgraph_msgs::Clock clockMsg() const {
    rosgraph_msgs::Clock clock;
    clock.clock = now();
    return clock;
  }

  sensor_msgs::JointState jointStateMsg() const {
    sensor_msgs::JointState state;
    state.header.stamp = now();
    const mjModel* model = world_->model();
    for (int j = 0; j < model->njnt; ++j) {
      if (model->jnt_type[j] == mjJNT_FREE || mj_name2id(model, mjOBJ_ACTUATOR, mj_id2name(model, mjOBJ_JOINT, j)) < 0) continue;
      state.name.push_back(mj_id2name(model, mjOBJ_JOINT, j));
      state.position.push_back(world_->data()->qpos[model->jnt_qposadr[j]]);
      state.velocity.push_back(world_->data()->qvel[model->jnt_dofadr[j]]);
    }
    return state;
  }

  // The robot's links, the head camera and the regions' floors.
  std::vector<geometry_msgs::TransformStamped> robotAndRegionFrames() const {
    const mjModel* model = world_->model();
    auto frames = regionFrames();
    for (const auto& link : sim::robotLinks(model, world_->data()))
      frames.push_back(transformMsg(link.frame, link.in_parent.position, link.in_parent.quaternion, now(), link.parent));
    frames.push_back(cameraFrame(sim::kHeadCamera));
    return frames;
  }

  // Whether anything moves the robot: a trajectory not yet held for its
  // settling time, the fingers opening or closing. Called with mutex_ held.
  bool moving() const {
    const bool tracking = std::any_of(active_.begin(), active_.end(), [](const auto& entry) { return !entry.second.done; });
    return tracking || world_->data()->time < grip_until_;
  }

  std::set<size_t> allCameras() const {
    std::set<size_t> all;
    for (size_t i = 0; i < cameras_.size(); ++i) all.insert(i);
    return all;
  }

  // Called on a new subscriber of one of camera i's topics: it is rendered
  // for them at the next turn of the loop, moving or not.
  void newListener(size_t camera, std::set<size_t>& listeners) {
    std::lock_guard<std::mutex> lock(listeners_mutex_);
    listeners.insert(camera);
  }

  std::set<size_t> takeNewListeners(std::set<size_t>& listeners) {
    std::lock_guard<std::mutex> lock(listeners_mutex_);
    return std::exchange(listeners, {});
  }

  // A camera's view, with the depth sensor's noise: the same for the same
  // seed, camera and sim time, however often it is rendered.
  sim::CameraImages sensedView(size_t camera) {
    auto view = world_->render(cameras_[camera]);
    std::seed_seq seeds{seed_, static_cast<unsigned>(camera),
                        static_cast<unsigned>(std::llround(world_->data()->time / world_->model()->opt.timestep))};
    std::mt19937 noise(seeds);
    sim::addDepthNoise(view, settings_.depth_noise, noise);
    return view;
  }

  // Of `cameras`, every one someone listens to; the others are not rendered.
  void publishImages(const std::set<size_t>& cameras) {
    for (size_t i : cameras) {
      CameraOutputs& out = outputs_[i];
      if (!out.listened()) continue;
      const auto view = sensedView(i);
      const std::string frame = cameras_[i] + "_optical_frame";
      out.rgb.publish(rgbMsg(view, now(), frame));
      out.depth.publish(depthMsg(view, now(), frame));
      out.info.publish(cameraInfo(view.intrinsics, now(), frame));
      if (out.segmentation.getNumSubscribers() > 0)
        out.segmentation.publish(segmentationMsg(world_->instanceImage(view), view.intrinsics, now(), frame));
    }
  }

  void publishPreviews(const std::set<size_t>& cameras) {
    for (size_t i : cameras) {
      if (outputs_[i].preview.getNumSubscribers() == 0) continue;
      outputs_[i].preview.publish(rgbMsg(world_->preview(cameras_[i], settings_.preview_scale), now(), cameras_[i] + "_optical_frame"));
    }
  }

  bool reset(Reset::Request& request, Reset::Response& response) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      load(request.variant.empty() ? settings_.variant : request.variant, request.seed);
      for (const auto& region : world_->domain().regions) response.regions.push_back(region.id);
      response.success = true;
    } catch (const std::exception& error) {  // core::InputError and sim::SimError: bad variant files
      response.message = error.what();
      ROS_WARN("sim_bridge: reset failed: %s", error.what());
    }
    return true;
  }

  bool inspect(InspectRegion::Request& request, InspectRegion::Response& response) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      world_->openRegion(request.region);
      response.success = true;
    } catch (const sim::SimError& error) {
      response.message = error.what();
    }
    return true;
  }

  bool close(CloseRegion::Request& request, CloseRegion::Response& response) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      world_->closeRegion(request.region);
      response.success = true;
    } catch (const sim::SimError& error) {
      response.message = error.what();
    }
    return true;
  }

  bool worldState(GetWorldState::Request&, GetWorldState::Response& response) {
    std::lock_guard<std::mutex> lock(mutex_);
    response.qpos.assign(world_->data()->qpos, world_->data()->qpos + world_->model()->nq);
    response.sim_time = world_->data()->time;
    response.variant = world_->variant().id;
    response.seed = seed_;
    response.success = true;
    return true;
  }

  bool goalStatus(GoalStatus::Request&, GoalStatus::Response& response) {
    std::lock_guard<std::mutex> lock(mutex_);
    try {
      for (const auto& result : sim::checkGoals(*world_, *process_, settings_.seat_reach)) {
        response.goals.push_back(result.goal + ": " + result.detail);
        response.holds.push_back(result.satisfied);
      }
      response.success = true;
    } catch (const core::InputError& error) {
      response.message = error.what();
    }
    return true;
  }

  // Registers the trajectory with the stepping loop, which sets the
  // interpolated targets every control period (so that tracking does not
  // depend on how fast this thread is scheduled), and waits for its end.
  void followTrajectory(const FollowJointTrajectoryGoalConstPtr& goal, TrajectoryServer& server, const std::string& name) {
    const auto& trajectory = goal->trajectory;
    FollowJointTrajectoryResult result;
    ActiveTrajectory active;
    active.joints = trajectory.joint_names;
    for (const auto& point : trajectory.points) {
      if (point.positions.size() != trajectory.joint_names.size()) {
        result.message = "a trajectory point has " + std::to_string(point.positions.size()) + " positions for " +
                         std::to_string(trajectory.joint_names.size()) + " joints";
        server.setAborted(result, result.message);
        return;
      }
      active.waypoints.push_back({point.time_from_start.toSec(), point.positions});
    }
    try {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& joint : active.joints) active.from.push_back(world_->jointPosition(joint));
      active.start = world_->data()->time;
      active_[name] = active;
    } catch (const sim::SimError& error) {
      result.message = error.what();
      server.setAborted(result, result.message);
      return;
    }
    while (ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (server.isPreemptRequested()) {
          const ActiveTrajectory& active = active_[name];  // the joints stop at the targets they had
          const double t = world_->data()->time - active.start;
          world_->setJointTargets(active.joints, sim::trajectoryAt(active.from, active.waypoints, t).positions);
          active_.erase(name);
          result.message = "preempted";
          server.setPreempted(result);
          return;
        }
        if (active_[name].done) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      active_.erase(name);
    }
    result.success = true;
    server.setSucceeded(result);
  }

  // Every active trajectory's targets at the world's time; done once its
  // last point has been held for the settling time. Called with mutex_ held.
  void applyTrajectories() {
    const double now = world_->data()->time;
    for (auto& [name, active] : active_) {
      const double t = now - active.start;
      const sim::JointTargets targets = sim::trajectoryAt(active.from, active.waypoints, t);
      world_->setJointTargets(active.joints, targets.positions, targets.velocities);
      active.done = t >= (active.waypoints.empty() ? 0.0 : active.waypoints.back().time) + kSettleSeconds;
    }
  }

  // Opens or closes the fingers; an object between the closed pads is welded to the hand.
  void grip(const GripperGoalConstPtr& goal) {
    GripperResult result;
    double until = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (goal->grasp) world_->setFingerOpening(goal->width);
      else world_->release(goal->width);
      until = grip_until_ = world_->data()->time + kGripSeconds;
    }
    while (ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (world_->data()->time >= until) {
          if (!goal->grasp) world_->detach();
          const std::string object = world_->objectBetweenFingers();
          if (!object.empty() && goal->grasp) world_->attach(object);
          for (const auto& [id, state] : process_->states()) process_->setHeld(id, id == world_->held());
          result.reached = true;
          result.grasped = !world_->held().empty();
          result.object_id = world_->held();
          break;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    gripper_.setSucceeded(result);
  }

  Settings settings_;
  sim::ProcessSettings process_settings_;
  std::mutex mutex_;
  std::unique_ptr<sim::SimWorld> world_;
  std::unique_ptr<sim::ProcessModel> process_;
  unsigned seed_ = 0;
  struct ActiveTrajectory {
    std::vector<std::string> joints;
    std::vector<double> from;  // the joints' positions when it started
    std::vector<sim::Waypoint> waypoints;
    double start = 0;
    bool done = false;
  };
  std::map<std::string, ActiveTrajectory> active_;  // by action: arm, base, head
  ros::Publisher clock_, joints_, instance_labels_, robot_markers_;
  struct CameraOutputs {
    ros::Publisher rgb, depth, info, segmentation, preview;
    bool listened() const {  // at publish_rate; the preview apart
      return rgb.getNumSubscribers() + depth.getNumSubscribers() + info.getNumSubscribers() + segmentation.getNumSubscribers() > 0;
    }
  };
  std::vector<std::string> cameras_;  // the scene's, then the head camera
  std::vector<CameraOutputs> outputs_;  // one per camera
  double grip_until_ = 0;  // sim time at which the fingers have opened or closed
  double idle_seconds_ = 0;  // wall time the world stood paused, on the clock
  std::mutex listeners_mutex_;
  std::set<size_t> new_image_listeners_, new_preview_listeners_;  // cameras with a new subscriber
  std::vector<ros::ServiceServer> services_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  TrajectoryServer arm_, base_, head_;
  GripperServer gripper_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_bridge");
  ros::NodeHandle nh, private_nh("~");
  Settings settings;
  const bool complete = private_nh.getParam("scenes_dir", settings.scenes_dir) && private_nh.getParam("domain", settings.domain) &&
                        private_nh.getParam("variant", settings.variant) &&
                        private_nh.getParam("process_config", settings.process_config);
  if (!complete) {
    ROS_FATAL("sim_bridge: ~scenes_dir, ~domain, ~variant and ~process_config are required");
    return 1;
  }
  settings.seed = private_nh.param("seed", 0);
  settings.publish_rate = private_nh.param("publish_rate", 5.0);
  settings.preview_rate = private_nh.param("preview_rate", 1.0);
  settings.preview_scale = private_nh.param("preview_scale", 0.5);
  settings.real_time_factor = private_nh.param("real_time_factor", 1.0);
  settings.seat_reach = private_nh.param("seat_reach", 1.0);
  settings.image_width = private_nh.param("image_width", 0);
  settings.image_height = private_nh.param("image_height", 0);
  settings.depth_noise = private_nh.param("depth_noise", 0.001);
  settings.pause_when_idle = private_nh.param("pause_when_idle", true);
  if (settings.publish_rate <= 0 || settings.preview_rate <= 0 || !(settings.preview_scale > 0 && settings.preview_scale <= 1) ||
      settings.real_time_factor < 0 || settings.depth_noise < 0) {
    ROS_FATAL("sim_bridge: ~publish_rate and ~preview_rate must be > 0, ~preview_scale in (0, 1], ~real_time_factor and ~depth_noise >= 0");
    return 1;
  }
  try {
    SimBridge bridge(nh, private_nh, settings);
    ros::AsyncSpinner spinner(4);  // services and action goals while the world steps
    spinner.start();
    bridge.run();
  } catch (const std::exception& error) {
    ROS_FATAL("sim_bridge: cannot start %s/%s: %s", settings.domain.c_str(), settings.variant.c_str(), error.what());
    return 1;
  }
  return 0;
}
