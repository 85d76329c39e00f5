// motion_executor: executes a symbolic plan with the motion primitives, as
// the actionlib server ~execute_plan (grab_tamp/ExecutePlan). Each goal
// reads what is known of the objects from the observed graph
// (~graph_service), mirrors the simulator's state (~world_state_service) in
// its collision world, and runs every step on the sim bridge's trajectory
// and gripper actions; feedback names the step, its action and the phase.
// The result names the failing step and why (IK failure, planning timeout,
// collision, grasp lost, precondition not met); a preempted goal stops at
// once; a failed step that another plan may avoid is marked replannable,
// and a goal may resume the robot where the last one left it. The actionlib server ~look (grab_tamp/Look) takes a closer look
// with the head camera: it drives the base to a stand near a point and
// aims the head at it. Before the hand first reaches for an object, the
// executor looks at it (~look_before_grasp): from where the robot stands, or
// where the head cannot aim there, from ~look_distance m; one
// observation through perception's ~look_view (~observe_service, with the
// goal's vocabulary), of which what matches the object (association by
// ~perception's rule) refines the belief and G_O (~update_graph_service);
// the result lists each look and what it changed. Parameters: ~scenes_dir,
// ~domain, ~variant, ~seed (the scene the collision world is built from),
// ~motion_config, ~primitives_config, ~sim_bridge (its namespace),
// ~action_timeout (s of wall time per motion).
#include <actionlib/client/simple_action_client.h>
#include <actionlib/server/simple_action_server.h>
#include <ompl/util/RandomNumbers.h>
#include <ros/ros.h>

#include <grab_tamp/CloseRegion.h>
#include <grab_tamp/ExecutePlanAction.h>
#include <grab_tamp/FollowJointTrajectoryAction.h>
#include <grab_tamp/GetGraph.h>
#include <grab_tamp/GetWorldState.h>
#include <grab_tamp/GripperAction.h>
#include <grab_tamp/InspectRegion.h>
#include <grab_tamp/LookAction.h>
#include <grab_tamp/Observe.h>
#include <grab_tamp/UpdateGraph.h>

#include <cstdio>
#include <memory>
#include <optional>

#include "conversions.h"
#include "grab_tamp/core/evidence.h"
#include "grab_tamp/core/text.h"
#include "grab_tamp/motion/look.h"
#include "grab_tamp/motion/motion_error.h"
#include "grab_tamp/motion/primitives.h"
#include "grab_tamp/perception/association.h"
#include "grab_tamp/perception/perception_settings.h"
#include "grab_tamp/sim/scene.h"

namespace {

using namespace grab_tamp;
using TrajectoryClient = actionlib::SimpleActionClient<FollowJointTrajectoryAction>;
using GripperClient = actionlib::SimpleActionClient<GripperAction>;
using ExecuteServer = actionlib::SimpleActionServer<ExecutePlanAction>;
using LookServer = actionlib::SimpleActionServer<LookAction>;

constexpr double kConnectSeconds = 10.0;
constexpr int kStateAttempts = 3;  // calls of ~world_state before the sim bridge counts as gone
constexpr const char* kWorldFrame = "world";

struct Settings {
  std::string scenes_dir, domain, variant, motion_config, primitives_config, sim_bridge = "/sim_bridge";
  std::string graph_service = "/observed_graph/get";
  int seed = 0;
  double action_timeout = 120.0;
  bool look_before_grasp = true;
  double look_distance = 0.55;
  std::string look_view = "head_camera", observe_service = "/perception/observe", update_graph_service = "/observed_graph/update";
  perception::AssociationSettings association;
};

// The sim bridge's actions and services as the motions' Controller. Every
// wait ends when the goal being served is preempted (MotionCancelled) or on the timeout.
class BridgeController : public motion::Controller {
 public:
  BridgeController(ros::NodeHandle& nh, const Settings& settings, std::function<bool()> preempted)
      : arm_(settings.sim_bridge + "/arm", true), base_(settings.sim_bridge + "/base", true),
        head_(settings.sim_bridge + "/head", true), gripper_(settings.sim_bridge + "/gripper", true),
        inspect_(nh.serviceClient<InspectRegion>(settings.sim_bridge + "/inspect_region")),
        close_(nh.serviceClient<CloseRegion>(settings.sim_bridge + "/close_region")),
        state_(nh.serviceClient<GetWorldState>(settings.sim_bridge + "/world_state")), preempted_(std::move(preempted)),
        timeout_(settings.action_timeout) {}

  // Whether the sim bridge's actions and services are up, waiting at most `seconds`.
  bool connect(double seconds) {
    const ros::Duration wait(seconds);
    return arm_.waitForServer(wait) && base_.waitForServer(wait) && head_.waitForServer(wait) && gripper_.waitForServer(wait) &&
           ros::service::waitForService(state_.getService(), static_cast<int>(seconds * 1000));
  }

  void followArm(const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) override {
    follow(arm_, joints, trajectory);
  }
  void followBase(const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) override {
    follow(base_, joints, trajectory);
  }
  void followHead(const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) override {
    follow(head_, joints, trajectory);
  }
  void open(double width) override { grip(width, false); }
  std::string close(double width) override { return grip(width, true).object_id; }

  bool articulate(const std::string& region, bool open, std::string& reason) override {
    std::string message;
    const bool done = open ? callOn<InspectRegion>(inspect_, region, message) : callOn<CloseRegion>(close_, region, message);
    if (!done) reason = "the sim bridge did not " + std::string(open ? "open " : "close ") + region + ": " + message;
    return done;
  }

  std::vector<double> worldState() override { return askWorldState().qpos; }

  // Seconds of physics the simulator has stepped.
  double simTime() { return askWorldState().sim_time; }

  // Wall seconds spent waiting on the simulator to carry out trajectories and grips.
  double motionWallSeconds() const { return motion_wall_seconds_; }

 private:
  GetWorldState::Response askWorldState() {
    // Read-only, so asked again: roscpp can close a call's connection before
    // its response is read (ros/ros_comm#1976).
    for (int attempt = 0; attempt < kStateAttempts; ++attempt) {
      GetWorldState call;
      if (state_.call(call) && call.response.success) return call.response;
      ros::WallDuration(0.05).sleep();
    }
    throw motion::MotionError("the sim bridge's world_state does not answer (asked " + std::to_string(kStateAttempts) + " times)");
  }

  template <typename Service>
  static bool callOn(ros::ServiceClient& client, const std::string& region, std::string& message) {
    Service call;
    call.request.region = region;
    const bool done = client.call(call) && call.response.success;
    message = call.response.message;
    return done;
  }

  template <typename Client, typename Goal>
  void send(Client& client, const Goal& goal, const std::string& what) {
    client.sendGoal(goal);
    const ros::WallTime start = ros::WallTime::now(), deadline = start + ros::WallDuration(timeout_);
    const auto count = [&] { motion_wall_seconds_ += (ros::WallTime::now() - start).toSec(); };
    // Polled in wall time: the sim clock does not count the motion's time alone.
    while (!client.getState().isDone()) {
      ros::WallDuration(0.002).sleep();
      if (preempted_() || !ros::ok()) {
        client.cancelGoal();
        count();
        throw motion::MotionCancelled("preempted during " + what);
      }
      if (ros::WallTime::now() > deadline) {
        client.cancelGoal();
        count();
        throw motion::MotionError(what + " did not finish within " + std::to_string(timeout_) + " s");
      }
    }
    count();
  }

  void follow(TrajectoryClient& client, const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) {
    FollowJointTrajectoryGoal goal;
    goal.trajectory.joint_names = joints;
    for (const auto& point : trajectory) {
      trajectory_msgs::JointTrajectoryPoint msg;
      msg.positions.assign(point.positions.data(), point.positions.data() + point.positions.size());
      msg.time_from_start = ros::Duration(point.time);
      goal.trajectory.points.push_back(msg);
    }
    send(client, goal, "a trajectory of " + joints.front() + "...");
  }

  GripperResult grip(double width, bool grasp) {
    GripperGoal goal;
    goal.width = width;
    goal.grasp = grasp;
    send(gripper_, goal, grasp ? "closing the gripper" : "opening the gripper");
    return *gripper_.getResult();
  }

  TrajectoryClient arm_, base_, head_;
  GripperClient gripper_;
  ros::ServiceClient inspect_, close_, state_;
  std::function<bool()> preempted_;
  double timeout_;
  double motion_wall_seconds_ = 0;
};

// Where one step's time went, from its start to record().
class StepClock {
 public:
  explicit StepClock(BridgeController& controller)
      : controller_(controller), sim_start_(controller.simTime()), wall_start_(ros::WallTime::now()),
        motion_start_(controller.motionWallSeconds()) {}

  StepRecord record(int step, const std::string& action, bool success, int attempts) const {
    StepRecord record;
    record.step = step;
    record.action = action;
    record.success = success;
    record.attempts = attempts;
    record.sim_seconds = controller_.simTime() - sim_start_;
    record.wall_seconds = (ros::WallTime::now() - wall_start_).toSec();
    record.motion_wall_seconds = controller_.motionWallSeconds() - motion_start_;
    return record;
  }

 private:
  BridgeController& controller_;
  double sim_start_;
  ros::WallTime wall_start_;
  double motion_start_;
};

class MotionExecutor {
 public:
  MotionExecutor(ros::NodeHandle& nh, Settings settings)
      : nh_(nh), settings_(std::move(settings)),
        scene_domain_(sim::SceneDomain::load(settings_.scenes_dir, settings_.domain)),
        scene_(sim::composeScene(settings_.scenes_dir, scene_domain_,
                                 sim::Variant::load(sim::variantPath(settings_.scenes_dir, settings_.domain, settings_.variant),
                                                    scene_domain_),
                                 settings_.seed)),
        motion_(motion::MotionSettings::load(settings_.motion_config)),
        primitives_(motion::PrimitiveSettings::load(settings_.primitives_config)),
        server_(nh, "execute_plan", [this](const ExecutePlanGoalConstPtr& goal) { execute(*goal); }, false),
        look_server_(nh, "look", [this](const LookGoalConstPtr& goal) { look(*goal); }, false),
        controller_(nh_, settings_, [this] { return server_.isPreemptRequested() || look_server_.isPreemptRequested(); }),
        graph_(nh_.serviceClient<GetGraph>(settings_.graph_service)),
        observe_(nh_.serviceClient<Observe>(settings_.observe_service)),
        update_graph_(nh_.serviceClient<UpdateGraph>(settings_.update_graph_service)) {
    if (!primitives_.domains.count(settings_.domain))
      throw motion::MotionError(settings_.primitives_config + ": binds no actions for domain '" + settings_.domain + "'");
    server_.start();
    look_server_.start();
  }

 private:
  void execute(const ExecutePlanGoal& goal) {
    ExecutePlanResult result;
    result.failed_step = -1;
    int step = 0;
    try {
      if (!controller_.connect(kConnectSeconds))
        return fail(result, 0, "error: the sim bridge's actions (" + settings_.sim_bridge + ") are not up");
      if (!goal.resume || !session_) startSession();
      else session_->executor->learn(belief());
      motion::Manipulator& manipulator = *session_->manipulator;
      motion::ActionExecutor& executor = *session_->executor;
      vocabulary_ = goal.vocabulary;
      looks_.clear();
      motion::Looker(scene_.model.get(), motion_, manipulator, controller_).faceAhead();  // as the last look left it, in the arm's way
      ExecutePlanFeedback feedback;
      manipulator.onPhase([&](const std::string& phase) {
        feedback.phase = phase;
        server_.publishFeedback(feedback);
      });
      for (; step < static_cast<int>(goal.plan.steps.size()); ++step) {
        const auto& planned = goal.plan.steps[step];
        feedback.step = step;
        feedback.action = planned.action;
        ROS_INFO("motion_executor: step %d/%zu: (%s %s)", step + 1, goal.plan.steps.size(), planned.action.c_str(),
                 core::joined(planned.args, " ").c_str());
        current_step_ = step;
        const size_t recovered = executor.recoveries().size();
        const StepClock clock(controller_);
        const motion::Outcome outcome = executor.execute(planned.action, planned.args);
        for (size_t i = recovered; i < executor.recoveries().size(); ++i) {
          result.recoveries.push_back("step " + std::to_string(step + 1) + " (" + planned.action + "): " + executor.recoveries()[i]);
          ROS_WARN("motion_executor: %s", result.recoveries.back().c_str());
        }
        result.steps.push_back(clock.record(step, planned.action, static_cast<bool>(outcome),
                                            static_cast<int>(executor.recoveries().size() - recovered) + 1));
        ROS_INFO("motion_executor: step %d took %.1f s simulated, %.1f s of wall time (%.1f s of it the simulator moving)", step + 1,
                 result.steps.back().sim_seconds, result.steps.back().wall_seconds, result.steps.back().motion_wall_seconds);
        if (!outcome) {
          result.replannable = outcome.anotherPoseMayDo() && executor.lastStepChangedNothing();
          if (result.replannable) result.unreachable_object = outcome.unreachable_object;
          return fail(result, step, std::string(motion::toString(outcome.failure)) + ": " + outcome.detail);
        }
      }
      result.looks = looks_;
      result.success = true;
      server_.setSucceeded(result);
    } catch (const motion::MotionCancelled& cancelled) {
      result.failed_step = step;
      result.reason = cancelled.what();
      server_.setPreempted(result, result.reason);
    } catch (const std::exception& error) {  // MotionError, core::InputError: a node or a file at fault
      fail(result, step, std::string("error: ") + error.what());
    }
  }

  // A plan's robot: what it holds and what it knows of the objects it moved,
  // kept for the goals that resume it (a plan made again after a failed step).
  struct Session {
    std::unique_ptr<motion::Manipulator> manipulator;
    std::unique_ptr<motion::ActionExecutor> executor;
  };

  void startSession() {
    session_.reset();
    Session session;
    session.manipulator = std::make_unique<motion::Manipulator>(scene_.model.get(), motion_, controller_, static_cast<unsigned>(settings_.seed));
    session.executor = std::make_unique<motion::ActionExecutor>(*session.manipulator, belief(), primitives_, settings_.domain);
    if (settings_.look_before_grasp) {
      session.executor->lookBeforeGrasping([this](core::ObjectEvidence& object) { lookBeforeGrasp(object); });
      session.executor->lookingAtHeld([this](const core::ObjectEvidence& held) { return lookAtHeld(held); });
    }
    session_ = std::move(session);
  }

  // One look at `object` with the head camera; what of the view matches it
  // refines the belief and G_O. A look that fails, or sees nothing of it,
  // leaves the grasp to what was seen before.
  void lookBeforeGrasp(core::ObjectEvidence& object) {
    const std::string what = "step " + std::to_string(current_step_ + 1) + ": " + object.id;
    motion::Looker looker(scene_.model.get(), motion_, *session_->manipulator, controller_);
    const Eigen::Vector3d centre(object.position[0], object.position[1], object.position[2]);
    // From where the robot stands when the head can aim there, else from a stand nearer.
    motion::LookOutcome looked = looker.aimFromHere(centre);
    if (!looked.outcome) looked = looker.look(centre, settings_.look_distance);
    const std::optional<core::ObjectEvidence> seen = looked.outcome ? observedAgain(object) : std::nullopt;
    looker.faceAhead();
    if (!looked.outcome) return noteLook(what + ": no look (" + looked.outcome.detail + "); grasped as seen before");
    if (!seen) return noteLook(what + ": not seen from the look; grasped as seen before");
    const std::string before = extentsText(object);
    core::refineEvidence(object, *seen);
    UpdateGraph update;
    update.request.objects = {nodes::toMsg(*seen)};
    if (!update_graph_.call(update) || !update.response.success)
      ROS_WARN("motion_executor: the observed graph (%s) took no look", settings_.update_graph_service.c_str());
    noteLook(what + ": seen again, " + before + " -> " + extentsText(object) + (object.thin_end ? ", thin end told" : ""));
  }

  // The held object, from where the robot stands, before its free end goes to work.
  std::optional<core::ObjectEvidence> lookAtHeld(const core::ObjectEvidence& held) {
    const std::string what = "step " + std::to_string(current_step_ + 1) + ": " + held.id + " in the hand";
    motion::Looker looker(scene_.model.get(), motion_, *session_->manipulator, controller_);
    const motion::LookOutcome looked =
        looker.aimFromHere(Eigen::Vector3d(held.position[0], held.position[1], held.position[2]), true);
    const std::optional<core::ObjectEvidence> seen = looked.outcome ? observedAgain(held) : std::nullopt;
    looker.faceAhead();
    if (!looked.outcome) noteLook(what + ": no look (" + looked.outcome.detail + ")");
    else if (!seen) noteLook(what + ": not seen from here");
    else noteLook(what + ": seen " + extentsText(*seen) + (seen->thin_end ? ", thin end told" : ""));
    return seen;
  }

  std::optional<core::ObjectEvidence> observedAgain(const core::ObjectEvidence& object) {
    Observe observe;
    observe.request.vocabulary = vocabulary_;
    observe.request.views = {settings_.look_view};
    if (!observe_.call(observe) || !observe.response.success) {
      ROS_WARN("motion_executor: perception (%s) did not observe: %s", settings_.observe_service.c_str(),
               observe.response.message.c_str());
      return std::nullopt;
    }
    const std::vector<core::ObjectEvidence> observations = nodes::fromMsg(observe.response.objects);
    const auto match = perception::observationOf(object, observations, settings_.association);
    if (!match) return std::nullopt;
    core::ObjectEvidence seen = observations[*match];
    seen.id = object.id;
    return seen;
  }

  static std::string extentsText(const core::ObjectEvidence& object) {
    if (!object.extents.length || !object.extents.width) return "unmeasured";
    char text[96];
    std::snprintf(text, sizeof text, "%.3f x %.3f m at (%.3f, %.3f)", object.extents.length->value, object.extents.width->value,
                  object.position[0], object.position[1]);
    return text;
  }

  void noteLook(const std::string& look) {
    ROS_INFO("motion_executor: look before grasping, %s", look.c_str());
    looks_.push_back(look);
  }

  void look(const LookGoal& goal) {
    LookResult result;
    try {
      if (goal.target.header.frame_id != kWorldFrame)
        return failLook(result, "the target must be in the " + std::string(kWorldFrame) + " frame, not '" + goal.target.header.frame_id + "'");
      if (!(goal.distance > 0)) return failLook(result, "the distance must be > 0 m");
      if (!controller_.connect(kConnectSeconds))
        return failLook(result, "error: the sim bridge's actions (" + settings_.sim_bridge + ") are not up");
      motion::Manipulator manipulator(scene_.model.get(), motion_, controller_, static_cast<unsigned>(settings_.seed));
      LookFeedback feedback;
      manipulator.onPhase([&](const std::string& phase) {
        feedback.phase = phase;
        look_server_.publishFeedback(feedback);
      });
      motion::Looker looker(scene_.model.get(), motion_, manipulator, controller_);
      const auto& p = goal.target.point;
      const motion::LookOutcome outcome = looker.look(Eigen::Vector3d(p.x, p.y, p.z), goal.distance, goal.around);
      result.stand.x = outcome.stand.x;
      result.stand.y = outcome.stand.y;
      result.stand.theta = outcome.stand.yaw;
      result.pan = outcome.head.pan;
      result.tilt = outcome.head.tilt;
      result.base_moved = outcome.base_moved;
      if (!outcome.outcome)
        return failLook(result, std::string(motion::toString(outcome.outcome.failure)) + ": " + outcome.outcome.detail);
      result.success = true;
      look_server_.setSucceeded(result);
    } catch (const motion::MotionCancelled& cancelled) {
      result.reason = cancelled.what();
      look_server_.setPreempted(result, result.reason);
    } catch (const std::exception& error) {
      failLook(result, std::string("error: ") + error.what());
    }
  }

  void failLook(LookResult& result, const std::string& reason) {
    result.reason = reason;
    ROS_WARN("motion_executor: look failed: %s", reason.c_str());
    look_server_.setAborted(result, reason);
  }

  void fail(ExecutePlanResult& result, int step, const std::string& reason) {
    result.looks = looks_;
    result.failed_step = step;
    result.reason = reason;
    ROS_WARN("motion_executor: step %d failed: %s", step + 1, reason.c_str());
    server_.setAborted(result, reason);
  }

  // The observed objects, and the regions' floors where the simulator's state puts them now.
  motion::Belief belief() {
    GetGraph call;
    if (!graph_.call(call)) throw motion::MotionError("the observed graph (" + settings_.graph_service + ") does not answer");
    motion::Belief belief;
    const core::ObservedGraph graph = nodes::fromMsg(call.response.graph);
    for (const auto& object : graph.objects()) belief.objects[object.id] = object;
    const std::vector<double> qpos = controller_.worldState();
    const mjModel* model = scene_.model.get();
    if (static_cast<int>(qpos.size()) != model->nq)
      throw motion::MotionError("the simulator's state has " + std::to_string(qpos.size()) + " coordinates, the executor's scene " +
                                std::to_string(model->nq) + ": are ~variant and ~seed those of the sim bridge?");
    sim::DataPtr data(mj_makeData(model));
    std::copy(qpos.begin(), qpos.end(), data->qpos);
    mj_kinematics(model, data.get());
    for (const auto& spec : scene_domain_.regions) {
      const double* site = data->site_xpos + 3 * sim::requireId(model, mjOBJ_SITE, spec.site);
      belief.regions[spec.id] = {spec.id, spec.kind, Eigen::Vector3d(site[0], site[1], site[2]),
                                 Eigen::Vector2d(spec.area[0], spec.area[1]), !spec.joint.empty()};
    }
    return belief;
  }

  ros::NodeHandle& nh_;
  Settings settings_;
  sim::SceneDomain scene_domain_;
  sim::ComposedScene scene_;
  motion::MotionSettings motion_;
  motion::PrimitiveSettings primitives_;
  ExecuteServer server_;
  LookServer look_server_;
  BridgeController controller_;
  ros::ServiceClient graph_, observe_, update_graph_;
  std::optional<Session> session_;
  std::vector<std::string> vocabulary_;  // the goal's, for the looks before grasps
  std::vector<std::string> looks_;
  int current_step_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "motion_executor");
  ros::NodeHandle private_nh("~");
  Settings settings;
  const bool complete = private_nh.getParam("scenes_dir", settings.scenes_dir) && private_nh.getParam("domain", settings.domain) &&
                        private_nh.getParam("variant", settings.variant) &&
                        private_nh.getParam("motion_config", settings.motion_config) &&
                        private_nh.getParam("primitives_config", settings.primitives_config);
  if (!complete) {
    ROS_FATAL("motion_executor: ~scenes_dir, ~domain, ~variant, ~motion_config and ~primitives_config are required");
    return 1;
  }
  settings.seed = private_nh.param("seed", 0);
  settings.sim_bridge = private_nh.param("sim_bridge", settings.sim_bridge);
  settings.graph_service = private_nh.param("graph_service", settings.graph_service);
  settings.action_timeout = private_nh.param("action_timeout", settings.action_timeout);
  settings.look_before_grasp = private_nh.param("look_before_grasp", settings.look_before_grasp);
  settings.look_distance = private_nh.param("look_distance", settings.look_distance);
  settings.look_view = private_nh.param("look_view", settings.look_view);
  settings.observe_service = private_nh.param("observe_service", settings.observe_service);
  settings.update_graph_service = private_nh.param("update_graph_service", settings.update_graph_service);
  if (settings.look_before_grasp) {
    const auto perception = nodes::loadConfigParam<perception::PerceptionSettings>(
        private_nh, "perception", "config/perception.yaml", perception::PerceptionSettings::fromDocument);
    if (!perception) return 1;
    settings.association = perception->association;
  }
  if (!(settings.look_distance > 0)) {
    ROS_FATAL("motion_executor: ~look_distance must be > 0 (metres)");
    return 1;
  }
  if (settings.action_timeout <= 0) {
    ROS_FATAL("motion_executor: ~action_timeout must be > 0 (seconds)");
    return 1;
  }
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(settings.seed) + 1);  // the same motions for the same trial
  try {
    ros::AsyncSpinner spinner(2);
    spinner.start();
    MotionExecutor executor(private_nh, settings);
    ROS_INFO("motion_executor: ready for %s/%s", settings.domain.c_str(), settings.variant.c_str());
    ros::waitForShutdown();
  } catch (const std::exception& error) {
    ROS_FATAL("motion_executor: cannot start: %s", error.what());
    return 1;
  }
  return 0;
}
