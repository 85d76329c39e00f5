// rostest: the real sim_bridge node (Kitchen k02) behind a real master.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <functional>

#include <grab_tamp/FollowJointTrajectoryAction.h>
#include <grab_tamp/GoalStatus.h>
#include <grab_tamp/CloseRegion.h>
#include <grab_tamp/InspectRegion.h>
#include <grab_tamp/Reset.h>

#include "service_call.h"

namespace {

using namespace grab_tamp;

// The first message on a topic. Waits are in wall time: with real_time_factor 0
// the sim clock can pass any sim-time timeout before a subscription connects.
template <typename Msg>
class FirstMessage {
 public:
  explicit FirstMessage(const std::string& topic)
      : subscriber_(ros::NodeHandle().subscribe<Msg>(topic, 1, [this](const typename Msg::ConstPtr& message) {
          if (!message_) message_ = message;
        })) {}
  const typename Msg::ConstPtr& message() const { return message_; }

 private:
  typename Msg::ConstPtr message_;
  ros::Subscriber subscriber_;
};

bool spinUntil(const std::function<bool()>& done, double wall_seconds = 30.0) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (!done() && ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
  }
  return done();
}

template <typename Msg>
typename Msg::ConstPtr waitFor(const std::string& topic) {
  const FirstMessage<Msg> first(topic);
  spinUntil([&] { return first.message() != nullptr; });
  return first.message();
}

double jointPosition(const sensor_msgs::JointState& state, const std::string& joint) {
  for (size_t i = 0; i < state.name.size(); ++i)
    if (state.name[i] == joint) return state.position[i];
  return NAN;
}

TEST(SimBridge, PublishesSimTimeJointsAndThreeCameraStreams) {
  const auto first = waitFor<rosgraph_msgs::Clock>("/clock");
  ASSERT_TRUE(first);
  const auto state = waitFor<sensor_msgs::JointState>("/joint_states");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->name.size(), 14U);
  for (const std::string view : {"front", "left", "right"}) {
    const FirstMessage<sensor_msgs::Image> rgb_message("/camera/" + view + "/rgb/image_raw");
    const FirstMessage<sensor_msgs::Image> depth_message("/camera/" + view + "/depth/image_raw");
    const FirstMessage<sensor_msgs::CameraInfo> info_message("/camera/" + view + "/camera_info");
    spinUntil([&] { return rgb_message.message() && depth_message.message() && info_message.message(); });
    const auto &rgb = rgb_message.message(), &depth = depth_message.message();
    const auto& info = info_message.message();
    ASSERT_TRUE(rgb && depth && info) << view;
    EXPECT_EQ(rgb->encoding, "rgb8");
    EXPECT_EQ(depth->encoding, "32FC1");
    EXPECT_EQ(rgb->width, 640U);
    EXPECT_EQ(info->K[2], 319.5);  // ROS convention: pixel centres at integers
    EXPECT_EQ(info->header.frame_id, view + "_optical_frame");
  }
}

// Nothing moves the robot: the physics stands still while the clock goes
// on, and a camera looked through now is rendered at once, depth noise and
// all the same as for any listener before.
TEST(SimBridge, AWorldNothingMovesIsPausedAndRenderedTheSameForEachNewListener) {
  const auto before = waitFor<rosgraph_msgs::Clock>("/clock");
  ASSERT_TRUE(before);
  const auto depth = waitFor<sensor_msgs::Image>("/camera/left/depth/image_raw");
  ros::WallDuration(0.5).sleep();
  const auto again = waitFor<sensor_msgs::Image>("/camera/left/depth/image_raw");
  ASSERT_TRUE(depth && again);
  EXPECT_GE(depth->header.stamp, before->clock);
  EXPECT_GT((again->header.stamp - depth->header.stamp).toSec(), 0.4) << "the clock stood still";
  EXPECT_TRUE(depth->data == again->data) << "the physics stepped, or the depth noise was drawn anew";
}

TEST(SimBridge, CameraFramesAreOnTf) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  for (const std::string frame : {"front_optical_frame", "left_optical_frame", "right_optical_frame", "base_link"}) {
    std::string error;
    EXPECT_TRUE(buffer.canTransform("world", frame, ros::Time(0), ros::Duration(20.0), &error)) << frame << ": " << error;
  }
  // The front camera looks along +x and down: its optical z axis has a positive x and a negative z.
  const auto front = buffer.lookupTransform("world", "front_optical_frame", ros::Time(0)).transform.rotation;
  const double zx = 2 * (front.x * front.z + front.w * front.y), zz = 1 - 2 * (front.x * front.x + front.y * front.y);
  EXPECT_GT(zx, 0.5);
  EXPECT_LT(zz, -0.3);
}

TEST(SimBridge, InspectingARegionOpensIt) {
  InspectRegion::Request request;
  request.region = "D2";
  InspectRegion::Response response = test::callService<InspectRegion>("/sim_bridge/inspect_region", request);
  ASSERT_TRUE(response.success) << response.message;
  request.region = "D7";
  response = test::callService<InspectRegion>("/sim_bridge/inspect_region", request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("there is no region 'D7' in kitchen"), std::string::npos) << response.message;
}

TEST(SimBridge, ARegionClosesAgain) {
  CloseRegion::Request request;
  request.region = "C1";
  EXPECT_TRUE(test::callService<CloseRegion>("/sim_bridge/close_region", request).success);  // closed already: nothing to do
  InspectRegion::Request open;
  open.region = "C1";
  ASSERT_TRUE(test::callService<InspectRegion>("/sim_bridge/inspect_region", open).success);
  const CloseRegion::Response closed = test::callService<CloseRegion>("/sim_bridge/close_region", request);
  EXPECT_TRUE(closed.success) << closed.message;
  request.region = "D7";
  const CloseRegion::Response unknown = test::callService<CloseRegion>("/sim_bridge/close_region", request);
  EXPECT_FALSE(unknown.success);
  EXPECT_NE(unknown.message.find("there is no region 'D7' in kitchen"), std::string::npos) << unknown.message;
}

TEST(SimBridge, TheArmFollowsATrajectory) {
  actionlib::SimpleActionClient<FollowJointTrajectoryAction> arm("/sim_bridge/arm", true);
  ASSERT_TRUE(spinUntil([&] { return arm.isServerConnected(); }));
  FollowJointTrajectoryGoal goal;
  goal.trajectory.joint_names = {"arm_4"};
  trajectory_msgs::JointTrajectoryPoint point;
  point.positions = {0.8};
  point.time_from_start = ros::Duration(1.0);
  goal.trajectory.points = {point};
  ASSERT_TRUE(arm.sendGoalAndWait(goal, ros::Duration(60.0)).state_ == actionlib::SimpleClientGoalState::SUCCEEDED);
  EXPECT_TRUE(arm.getResult()->success);
  // Held for the settling time before it succeeds, then paused there.
  EXPECT_NEAR(jointPosition(*waitFor<sensor_msgs::JointState>("/joint_states"), "arm_4"), 0.8, 0.05);
}

TEST(SimBridge, GoalStatusAndResetAnswerAndBadVariantsAreRefused) {
  const GoalStatus::Response status = test::callService<GoalStatus>("/sim_bridge/goal_status", {});
  ASSERT_TRUE(status.success) << status.message;
  EXPECT_EQ(status.holds, (std::vector<uint8_t>{0, 0, 0, 0}));
  Reset::Request request;
  request.variant = "k99_missing";
  Reset::Response response = test::callService<Reset>("/sim_bridge/reset", request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("k99_missing.yaml: cannot open file"), std::string::npos) << response.message;
  request.variant = "k03_spread_out";
  request.seed = 5;
  response = test::callService<Reset>("/sim_bridge/reset", request);
  ASSERT_TRUE(response.success) << response.message;
  EXPECT_EQ(response.regions.size(), 8U);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_bridge_node");
  return RUN_ALL_TESTS();
}
