// coordinator: Algorithm 1 of the paper as an explicit state machine over
// the other nodes' services and actions, for one trial:
//
//   PROPOSE_SPEC -> OBSERVE -> VERIFY_AND_GROUND
//                -> ((REOBSERVE | INSPECT_NEXT_REGION) -> VERIFY_AND_GROUND)* -> (PLAN -> EXECUTE)+ -> DONE
//
// REOBSERVE is the closer look (closer_look.h): when the grounding is
// incomplete for evidence that is unknown, or a role is short of candidates
// once every region is inspected, the motion executor stands the robot near
// the object or place and aims its head camera (~look), perception observes
// through it, and the grounding runs again. Each look, and what it
// resolved, goes into the trial record under "views".
//
// A step that fails for its geometry (no stand, no IK, no path) and leaves
// the task's state as it was is excluded, and PLAN runs again from where the
// steps done so far left the world, up to ~replan_budget times. An object
// no motion reached is left out of the graph the grounding sees, and
// VERIFY_AND_GROUND runs again (inspecting further regions if it must) for
// a phi* without it that keeps the roles of the objects steps done used.
// Each replan, and what it avoided, is in the record under "replans".
//
// Terminal outcomes: SUCCESS, GROUNDING_FAILURE (no complete grounding once
// every region is inspected, with the reason), PLANNING_FAILURE (a grounding
// but no plan), EXECUTION_FAILURE (the failing step and why, every failed
// attempt when the trial replanned), ERROR (which
// node, why), and PLANNED when ~until is plan: the trial stops with its plan
// committed but not executed (PGC and NC need no execution). Before PLAN,
// the regions opened only to look into, holding no object of phi*, are
// closed again. Every transition is published on ~state with its evidence;
// every call has a timeout, so a dead or hung node ends the trial as ERROR,
// with the trial's nodes that no longer answer and the last line each logged.
// The plan goes out latched on ~plan; ~markers shows the state, the closer
// looks taken (where the head camera aimed) and the plan,
// with the step being executed, over the scene in rviz.
// The trial record is written to ~output_dir/trial.json, published latched
// on ~result, and the node exits.
// Parameters: ~domain, ~goal_text, ~verification_level (semantic | unary |
// binary), ~inspection_order (fm | fixed), ~until (execute | plan),
// ~reobserve (bool), ~look/{budget, min_distance, max_distance,
// focal_pixels, target_pixels, view_pixels, unmeasured_size, stick_elongation}, ~look_view (perception's view of the head camera),
// ~replan_budget, ~output_dir, ~call_timeout and ~execution_timeout (wall seconds),
// ~await_subscribers (how many listeners of ~state, a recorder, to wait for
// before starting).
#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <tf2_ros/transform_listener.h>

#include <grab_tamp/CloseRegion.h>
#include <grab_tamp/ExecutePlanAction.h>
#include <grab_tamp/GetGraph.h>
#include <grab_tamp/GoalStatus.h>
#include <grab_tamp/Ground.h>
#include <grab_tamp/InspectRegion.h>
#include <grab_tamp/LookAction.h>
#include <grab_tamp/Observe.h>
#include <grab_tamp/PlanTask.h>
#include <grab_tamp/ProposeSpec.h>
#include <grab_tamp/TrialResult.h>
#include <grab_tamp/TrialState.h>
#include <grab_tamp/UpdateGraph.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <nlohmann/json.hpp>

#include "conversions.h"
#include "grab_tamp/coordinator/closer_look.h"
#include "grab_tamp/core/text.h"
#include "grounding_markers.h"
#include "markers.h"
#include "node_pid.h"

namespace {

using namespace grab_tamp;
using Json = nlohmann::ordered_json;
using ExecuteClient = actionlib::SimpleActionClient<ExecutePlanAction>;
using LookClient = actionlib::SimpleActionClient<LookAction>;

constexpr int kMaxLookObservations = 5;  // a look's observations, should the graph never dismiss what it misses

enum class State { ProposeSpec, Observe, VerifyAndGround, Reobserve, InspectNextRegion, Plan, Execute, Done };

const char* toString(State state) {
  switch (state) {
    case State::ProposeSpec: return "PROPOSE_SPEC";
    case State::Observe: return "OBSERVE";
    case State::VerifyAndGround: return "VERIFY_AND_GROUND";
    case State::Reobserve: return "REOBSERVE";
    case State::InspectNextRegion: return "INSPECT_NEXT_REGION";
    case State::Plan: return "PLAN";
    case State::Execute: return "EXECUTE";
    case State::Done: return "DONE";
  }
  return "?";
}

// "(name arg ...)", as PDDL writes an action or an atom.
std::string atomText(const std::string& name, const std::vector<std::string>& args) {
  std::string text = "(" + name;
  for (const auto& arg : args) text += " " + arg;
  return text + ")";
}

struct Settings {
  std::string domain = "kitchen", goal_text, level = "binary", inspection_order = "fm", until = "execute", output_dir;
  bool reobserve = true;
  coordinator::LookSettings look;
  std::string look_view = "head_camera";
  double call_timeout = 60.0, execution_timeout = 1800.0;
  int replan_budget = 2;  // plans made again after a step failed for its geometry
  int await_subscribers = 0;  // on ~state before the trial starts: a recorder that must see it all
};

// A node that did not answer in time, or answered with an error: the trial ends as ERROR.
struct NodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const ros::WallDuration kLivenessCheckPeriod(2.0);  // while an action runs, how often its nodes are pinged

// The nodes whose services and actions a trial calls.
const std::vector<std::string> kTrialNodes{"/sim_bridge", "/fm_spec",       "/perception",     "/observed_graph",
                                           "/grounding",  "/astar_planner", "/motion_executor"};

class Coordinator {
 public:
  Coordinator(ros::NodeHandle& nh, ros::NodeHandle& private_nh, Settings settings)
      : nh_(nh), settings_(std::move(settings)), state_pub_(private_nh.advertise<TrialState>("state", 20, true)),
        result_pub_(private_nh.advertise<TrialResult>("result", 1, true)),
        plan_pub_(private_nh.advertise<Plan>("plan", 1, true)),
        markers_pub_(private_nh.advertise<visualization_msgs::MarkerArray>("markers", 1, true)),
        log_sub_(nh.subscribe("/rosout", 100, &Coordinator::rememberLastLine, this)), tf_listener_(tf_buffer_) {}

  // Runs the trial to its outcome; returns it.
  std::string run() {
    awaitSubscribers();
    const auto start = Clock::now();
    State state = State::ProposeSpec;
    try {
      while (state != State::Done) {
        const auto stage_start = Clock::now();
        const State next = step(state);
        stage_seconds_[toString(state)] = stage_seconds_.value(toString(state), 0.0) + secondsSince(stage_start);
        state = next;
      }
    } catch (const NodeError& error) {
      const Json gone = record_["nodes_gone"] = nodesGone();
      finish("ERROR", gone.empty() ? error.what() : describeGone(gone) + "; the trial stopped at: " + error.what());
    }
    record_["wall_seconds"] = secondsSince(start);
    record_["stage_seconds"] = stage_seconds_;
    return publishResult();
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

  void awaitSubscribers() const {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(settings_.call_timeout);
    while (static_cast<int>(state_pub_.getNumSubscribers()) < settings_.await_subscribers && ros::ok()) {
      if (ros::WallTime::now() > deadline) {
        ROS_WARN("coordinator: ~state has %u of %d subscribers after %.0f s; starting anyway", state_pub_.getNumSubscribers(),
                 settings_.await_subscribers, settings_.call_timeout);
        return;
      }
      ros::WallDuration(0.05).sleep();
    }
  }

  // One state of Algorithm 1; returns the next.
  State step(State state) {
    switch (state) {
      case State::ProposeSpec: return proposeSpec();
      case State::Observe: return observe("");
      case State::VerifyAndGround: return verifyAndGround();
      case State::Reobserve: return reobserve();
      case State::InspectNextRegion: return inspectNextRegion();
      case State::Plan: return plan();
      case State::Execute: return execute();
      case State::Done: return State::Done;
    }
    return State::Done;
  }

  State proposeSpec() {
    ProposeSpec::Request request;
    request.domain = settings_.domain;
    request.goal_text = settings_.goal_text;
    request.regions = call<GetGraph>("/observed_graph/get", {}, Repeatable::Yes).graph.regions;
    request.output_dir = settings_.output_dir;
    const auto response = call<ProposeSpec>("/fm_spec/propose_spec", request);
    record_["fm"] = {{"backend", response.backend}, {"calls", response.calls}, {"prompt_tokens", response.prompt_tokens},
                     {"tokens", response.tokens}};
    if (!response.success) throw NodeError("fm_spec: no valid spec (" + response.failure_kind + "): " + response.message);
    spec_ = response.spec;
    publish(State::ProposeSpec, std::to_string(spec_.roles.size()) + " roles, " + std::to_string(spec_.goals.size()) + " goals");
    return State::Observe;
  }

  // Observes the scene (or the region just opened) and adds what it saw to the graph.
  State observe(const std::string& region) {
    const size_t seen = observeThrough({}, region).seen;
    publish(region.empty() ? State::Observe : State::InspectNextRegion,
            std::to_string(seen) + " objects seen" + (region.empty() ? "" : " in " + region), region);
    return State::VerifyAndGround;
  }

  struct Observation {
    size_t seen = 0;                     // objects perception reported
    std::vector<std::string> unseen;     // of looked_at: nothing was seen there
    std::vector<std::string> dismissed;  // of unseen: dismissed as false detections
  };

  // Observes through `views` (perception's default views when empty) and
  // updates the graph; `looked_at` are the objects the views were aimed at.
  Observation observeThrough(const std::vector<std::string>& views, const std::string& region,
                             const std::vector<std::string>& looked_at = {}) {
    Observe::Request request;
    request.vocabulary = spec_.vocabulary;
    request.views = views;
    request.region = region;
    const auto seen = call<Observe>("/perception/observe", request);
    if (!seen.success) throw NodeError("perception: " + seen.message);
    UpdateGraph::Request update;
    update.objects = seen.objects;
    update.inspected_region = region;
    update.looked_at = looked_at;
    const auto updated = updateGraph(update);
    return {seen.objects.size(), updated.unseen, updated.dismissed};
  }

  State verifyAndGround() {
    Ground::Request request;
    request.spec = spec_;
    request.graph = withoutObjects(graph_, avoided_objects_);
    request.level = settings_.level;
    const auto response = call<Ground>("/grounding/ground", request, Repeatable::Yes);
    if (!response.success) throw NodeError("grounding: " + response.message);
    grounding_ = response.result;
    checks_ = grounding_.semantic_checks + grounding_.unary_checks + grounding_.binary_checks + grounding_.set_level_checks;
    if (grounding_.sufficient && !failed_steps_.empty()) return groundedAgain();
    publish(State::VerifyAndGround, grounding_.sufficient ? "functionally sufficient" : grounding_.reason);
    const std::vector<coordinator::RoleState> roles = roleStates();
    if (!looks_.empty() && !views_.back().contains("checks_after"))
      views_.back()["checks_after"] = checksAfterJson(coordinator::checksAfter(looks_.back(), roles));
    if (grounding_.sufficient) return State::Plan;
    if (settings_.reobserve)
      if (auto look = coordinator::nextLook(nodes::fromMsg(graph_), roles, inspectedRegionPoints(), looks_, !nextRegion().empty(),
                                            settings_.look)) {
        looks_.push_back(*look);
        return State::Reobserve;
      }
    if (nextRegion().empty()) {
      if (failed_steps_.empty()) finish("GROUNDING_FAILURE", grounding_.reason);
      else finish("EXECUTION_FAILURE", failedAttemptsText() + "; no phi* does without " + avoidedText() + ": " + grounding_.reason);
      return State::Done;
    }
    return State::InspectNextRegion;
  }

  // The grounding's candidates per role, and which roles its reason names.
  std::vector<coordinator::RoleState> roleStates() const {
    std::vector<coordinator::RoleState> roles;
    for (const auto& candidates : grounding_.candidates) {
      coordinator::RoleState role;
      role.role = candidates.role;
      role.candidates = candidates.semantic;
      for (const auto& check : candidates.rejections)
        if (!check.objects.empty()) addCheck(role, check.objects.front(), check);
      for (const auto* relations : {&grounding_.relation_failures, &grounding_.unknown_relations})
        for (const auto& check : *relations)  // each of its objects that is a candidate of the role
          for (const auto& object : check.objects)
            if (std::find(role.candidates.begin(), role.candidates.end(), object) != role.candidates.end()) addCheck(role, object, check);
      for (const auto& item : grounding_.reason_items)
        for (const auto& named : item.roles)
          if (core::roleOfInstance(named) == role.role) {
            role.in_reason = true;
            role.short_of_candidates |= item.kind == ReasonItem::ASSIGNMENT_CONFLICT || item.kind == ReasonItem::UNARY_CHECK_FAILED;
          }
      roles.push_back(role);
    }
    return roles;
  }

  static void addCheck(coordinator::RoleState& role, const std::string& object, const CheckRecord& check) {
    if (check.result == CheckRecord::SATISFIED) return;
    auto& checks = check.result == CheckRecord::UNKNOWN ? role.unknown : role.violated;
    const bool known = std::any_of(checks.begin(), checks.end(), [&](const coordinator::UnknownCheck& c) {
      return c.object == object && c.predicate == check.predicate;
    });
    if (!known) checks.push_back({object, check.predicate});
  }

  // The checks a look was for, when it found nothing where their object was.
  static Json dismissedChecksJson(const coordinator::Look& look) {
    std::vector<std::pair<std::string, std::string>> dismissed;
    for (const auto& predicate : look.unknown_predicates) dismissed.push_back({predicate, "dismissed"});
    return checksAfterJson(dismissed);
  }

  static Json checksAfterJson(const std::vector<std::pair<std::string, std::string>>& checks) {
    Json after = Json::array();
    for (const auto& [predicate, result] : checks) after.push_back({{"predicate", predicate}, {"result", result}});
    return after;
  }

  // The closer look chosen by verifyAndGround: the robot stands and aims
  // its head camera, perception observes through it. A look the robot
  // cannot take is recorded and the trial goes on without it.
  State reobserve() {
    const coordinator::Look& look = looks_.back();
    publish(State::Reobserve, look.why);
    Json view = {{"kind", look.kind == coordinator::Look::Kind::Object ? "object" : "place"}, {"subject", look.subject},
                 {"role", look.role}, {"why", look.why}, {"target", look.target}, {"distance", look.distance}, {"around", look.around}};
    const LookResult result = lookAt(look);
    view["success"] = bool(result.success);
    view["base_moved"] = bool(result.base_moved);
    view["stand"] = {result.stand.x, result.stand.y, result.stand.theta};
    view["head"] = {result.pan, result.tilt};
    if (result.success) {
      const Observation seen = observeLookingAt(look);
      view["objects_seen"] = seen.seen;
      view["dismissed"] = seen.dismissed;
      if (!seen.dismissed.empty()) view["checks_after"] = dismissedChecksJson(look);
    } else {
      view["reason"] = result.reason;
      view["checks_after"] = Json::array();  // it resolved nothing
      ROS_WARN("coordinator: REOBSERVE: the look at %s failed: %s", look.subject.c_str(), result.reason.c_str());
    }
    views_.push_back(view);
    return State::VerifyAndGround;
  }

  // The look view's observation. One that sees nothing of the object looked
  // at is taken again from where the robot stands until the graph dismisses
  // the object (it does after ~looks_to_dismiss of them in a row): a
  // detector misses a real object now and then.
  Observation observeLookingAt(const coordinator::Look& look) {
    const std::vector<std::string> looked_at = look.whole_in_view ? std::vector<std::string>{look.subject} : std::vector<std::string>{};
    Observation seen = observeThrough({settings_.look_view}, "", looked_at);
    for (int again = 1; again < kMaxLookObservations && !seen.unseen.empty() && seen.dismissed.empty(); ++again) {
      ROS_INFO("coordinator: REOBSERVE: nothing seen of %s; observing again", look.subject.c_str());
      seen = observeThrough({settings_.look_view}, "", looked_at);
    }
    return seen;
  }

  LookResult lookAt(const coordinator::Look& look) {
    LookClient client(nh_, "/motion_executor/look", true);
    if (!serverUpWithin(client, settings_.call_timeout)) throw NodeError("motion_executor: its ~look action is not up");
    LookGoal goal;
    goal.target.header.frame_id = kWorldFrame;
    goal.target.point.x = look.target[0];
    goal.target.point.y = look.target[1];
    goal.target.point.z = look.target[2];
    goal.distance = look.distance;
    goal.around = look.around;
    client.sendGoal(goal);
    if (!finishedWithin(client, settings_.call_timeout, "the look")) {
      client.cancelGoal();
      throw NodeError("motion_executor: the look did not finish within " + std::to_string(settings_.call_timeout) + " s");
    }
    return *client.getResult();
  }

  // pi_R: the FM's region order, or the graph's (fixed), each region once.
  std::vector<const Region*> regionOrder() const {
    std::vector<std::string> order = settings_.inspection_order == "fm" ? spec_.region_order : std::vector<std::string>{};
    for (const auto& region : graph_.regions) order.push_back(region.id);
    std::vector<const Region*> regions;
    for (const auto& id : order)
      for (const auto& region : graph_.regions)
        if (region.id == id && std::find(regions.begin(), regions.end(), &region) == regions.end()) regions.push_back(&region);
    return regions;
  }

  // The first region of pi_R not yet inspected.
  std::string nextRegion() const {
    for (const Region* region : regionOrder())
      if (!region->inspected) return region->id;
    return "";
  }

  // The inspected regions in pi_R's order, at their floors' frames (the domain's map on tf).
  std::vector<coordinator::RegionPoint> inspectedRegionPoints() {
    std::vector<coordinator::RegionPoint> points;
    for (const Region* region : regionOrder()) {
      if (!region->inspected) continue;
      try {
        const auto floor = tf_buffer_.lookupTransform(kWorldFrame, "region_" + region->id, ros::Time(0), ros::Duration(1.0));
        const auto& t = floor.transform.translation;
        points.push_back({region->id, {t.x, t.y, t.z}});
      } catch (const tf2::TransformException& error) {
        ROS_WARN("coordinator: region %s has no floor frame on tf: %s", region->id.c_str(), error.what());
      }
    }
    return points;
  }

  State inspectNextRegion() {
    const std::string region = nextRegion();
    InspectRegion::Request request;
    request.region = region;
    const auto opened = call<InspectRegion>("/sim_bridge/inspect_region", request);
    if (!opened.success) throw NodeError("sim_bridge: cannot open " + region + ": " + opened.message);
    inspected_.push_back(region);
    return observe(region);
  }

  State plan() {
    closeRegionsNotNeeded();
    PlanTask::Request request;
    request.domain = settings_.domain;
    request.spec = spec_;
    request.grounding = grounding_.grounding;
    request.graph = graph_;
    request.output_dir = settings_.output_dir;
    request.done = done_;
    for (const auto& failed : failed_steps_) request.excluded.push_back(failed.step);
    const auto response = call<PlanTask>("/astar_planner/plan", request, Repeatable::Yes);
    if (!response.success) throw NodeError("astar_planner: " + response.message);
    const Json planning = {{"status", response.status}, {"expanded", response.expanded}, {"seconds", response.planning_time}};
    publish(State::Plan, response.solved ? std::to_string(response.plan.steps.size()) + " steps" : response.reason);
    if (failed_steps_.empty()) record_["planning"] = planning;
    else replans_.back()["planning"] = planning;
    if (!response.solved) {
      if (failed_steps_.empty()) finish("PLANNING_FAILURE", response.failure_kind + ": " + response.reason);
      else if (avoid(objectsOfFailedSteps())) return State::VerifyAndGround;
      else finish("EXECUTION_FAILURE", failedAttemptsText() + "; then no plan avoided them: " + response.reason);
      return State::Done;
    }
    plan_ = response.plan;
    if (first_plan_.steps.empty()) first_plan_ = plan_;
    else replans_.back()["plan"] = planJson(plan_);
    plan_pub_.publish(plan_);
    if (settings_.until == "plan") {
      finish("PLANNED", "");
      return State::Done;
    }
    return State::Execute;
  }

  // An open door or drawer takes the arm's workspace; one that holds no
  // object of phi* is closed again, and the graph knows it. One a step
  // done went to stays as that step left it.
  void closeRegionsNotNeeded() {
    UpdateGraph::Request update;
    for (const auto& region : inspected_) {
      if (holdsGroundedObject(region) || !isOpen(region) || usedByStepDone(region)) continue;
      CloseRegion::Request request;
      request.region = region;
      const auto closed = call<CloseRegion>("/sim_bridge/close_region", request);
      if (!closed.success) throw NodeError("sim_bridge: cannot close " + region + ": " + closed.message);
      update.closed_regions.push_back(region);
    }
    if (!record_.contains("regions_closed")) record_["regions_closed"] = Json::array();
    for (const auto& region : update.closed_regions) record_["regions_closed"].push_back(region);
    if (update.closed_regions.empty()) return;
    updateGraph(update);
  }

  // Numbered, an update is applied once however often it is called.
  UpdateGraph::Response updateGraph(UpdateGraph::Request update) {
    update.sequence = ++graph_updates_;
    auto updated = call<UpdateGraph>("/observed_graph/update", update, Repeatable::Yes);
    if (!updated.success) throw NodeError("observed_graph: " + updated.message);
    graph_ = updated.graph;
    return updated;
  }

  bool isOpen(const std::string& region) const {
    return std::any_of(graph_.regions.begin(), graph_.regions.end(), [&](const Region& r) { return r.id == region && r.open; });
  }

  bool usedByStepDone(const std::string& name) const {
    return std::any_of(done_.begin(), done_.end(),
                       [&](const PlanStep& step) { return std::count(step.args.begin(), step.args.end(), name) > 0; });
  }

  bool holdsGroundedObject(const std::string& region) const {
    for (const auto& assignment : grounding_.grounding)
      for (const auto& object : graph_.objects)
        if (object.id == assignment.object_id && object.region == region) return true;
    return false;
  }

  State execute() {
    ExecuteClient client(nh_, "/motion_executor/execute_plan", true);
    if (!serverUpWithin(client, settings_.call_timeout)) throw NodeError("motion_executor: its action is not up");
    ExecutePlanGoal goal;
    goal.plan = plan_;
    goal.resume = !done_.empty() || !failed_steps_.empty();
    goal.vocabulary = spec_.vocabulary;
    const int steps_before = static_cast<int>(step_records_.size());  // run under earlier plans, the failed ones too
    client.sendGoal(goal, ExecuteClient::SimpleDoneCallback(), ExecuteClient::SimpleActiveCallback(),
                    [this, steps_before](const ExecutePlanFeedbackConstPtr& feedback) {
                      executing_step_ = static_cast<int>(feedback->step);
                      publish(State::Execute, "step " + std::to_string(steps_before + feedback->step + 1) + " (" + feedback->action +
                                                  "): " + feedback->phase);
                    });
    if (!finishedWithin(client, settings_.execution_timeout, "the plan's execution")) {
      client.cancelGoal();
      throw NodeError("motion_executor: the plan did not finish within " + std::to_string(settings_.execution_timeout) + " s");
    }
    const auto result = client.getResult();
    for (const auto& recovery : result->recoveries) recoveries_.push_back(recovery);
    record_["recoveries"] = recoveries_;
    for (const auto& look : result->looks) looks_before_grasps_.push_back(look);
    record_["looks_before_grasps"] = looks_before_grasps_;
    graph_ = call<GetGraph>("/observed_graph/get", {}, Repeatable::Yes).graph;  // with what those looks saw
    recordSteps(result->steps, steps_before);
    const int failed = result->success ? static_cast<int>(plan_.steps.size()) : std::clamp<int>(result->failed_step, 0, plan_.steps.size() - 1);
    rememberStepsDone(failed);
    if (!result->success) {
      failed_steps_.push_back({steps_before + failed + 1, plan_.steps[failed], result->reason, result->unreachable_object});
      if (result->replannable && static_cast<int>(replans_.size()) < settings_.replan_budget) return replan();
    }
    record_["goals_in_simulator"] = goalsInSimulator();
    if (result->success) finish("SUCCESS", "");
    else finish("EXECUTION_FAILURE", failedAttemptsText() + (result->replannable ? "; the replanning budget is spent" : ""));
    return State::Done;
  }

  // The plan's first `count` steps, carried out, and the roles their objects had.
  void rememberStepsDone(int count) {
    for (auto step = plan_.steps.begin(); step != plan_.steps.begin() + count; ++step) {
      done_.push_back(*step);
      for (const auto& arg : step->args)
        if (const std::string role = roleIn(grounding_, arg); !role.empty()) roles_used_.emplace(arg, role);
    }
  }

  // The failed step is excluded and the task planned again from where the
  // steps done left the world; an object the robot could not reach is
  // replaced in phi* first, when another object can take its role.
  State replan() {
    const FailedStep& failed = failed_steps_.back();
    replans_.push_back({{"after_step", failed.number}, {"excluded", atomText(failed.step.action, failed.step.args)},
                        {"reason", failed.reason}, {"steps_done", done_.size()}});
    publish(State::Execute, "replan " + std::to_string(replans_.size()) + " of " + std::to_string(settings_.replan_budget) +
                                ": without " + atomText(failed.step.action, failed.step.args));
    if (!failed.unreachable_object.empty() && avoid({failed.unreachable_object})) return State::VerifyAndGround;
    return State::Plan;
  }

  // Grounds again, from PLAN on, without `objects`: those of phi* that no
  // step done has used and that are not avoided yet. False when none is left.
  bool avoid(const std::vector<std::string>& objects) {
    std::vector<std::string> avoided;
    for (const auto& object : objects)
      if (!roleIn(grounding_, object).empty() && !roles_used_.count(object) && avoided_objects_.insert(object).second)
        avoided.push_back(object);
    if (avoided.empty()) return false;
    if (!first_grounding_) first_grounding_ = grounding_;
    replans_.back()["ground_without"] = avoided;
    return true;
  }

  // The objects of the failed steps: the one each could not reach, or all it was for.
  std::vector<std::string> objectsOfFailedSteps() const {
    std::vector<std::string> objects;
    for (const auto& failed : failed_steps_) {
      if (!failed.unreachable_object.empty()) objects.push_back(failed.unreachable_object);
      else objects.insert(objects.end(), failed.step.args.begin(), failed.step.args.end());
    }
    return objects;
  }

  // A new phi* after a failed step: it must keep the roles of the objects
  // the steps done have used, for the plan goes on from them.
  State groundedAgain() {
    for (const auto& [object, role] : roles_used_)
      if (roleIn(grounding_, object) != role) {
        finish("EXECUTION_FAILURE", failedAttemptsText() + "; the only phi* without " + avoidedText() + " gives " + object +
                                        ", which a step done used as " + role + ", another role");
        return State::Done;
      }
    replans_.back()["phi_star"] = groundingJson(grounding_);
    publish(State::VerifyAndGround, "functionally sufficient without " + avoidedText());
    return State::Plan;
  }

  std::string avoidedText() const { return core::joined({avoided_objects_.begin(), avoided_objects_.end()}); }

  static std::string roleIn(const GroundingResult& grounding, const std::string& object) {
    for (const auto& assignment : grounding.grounding)
      if (assignment.object_id == object) return assignment.role_instance;
    return "";
  }

  static ObservedGraph withoutObjects(ObservedGraph graph, const std::set<std::string>& objects) {
    const auto avoided = [&](const std::string& id) { return objects.count(id) > 0; };
    graph.objects.erase(std::remove_if(graph.objects.begin(), graph.objects.end(),
                                       [&](const ObjectEvidence& object) { return avoided(object.id); }),
                        graph.objects.end());
    graph.relations.erase(std::remove_if(graph.relations.begin(), graph.relations.end(),
                                         [&](const ObservedRelation& relation) { return avoided(relation.subject) || avoided(relation.object); }),
                          graph.relations.end());
    for (auto& region : graph.regions) region.contains.erase(std::remove_if(region.contains.begin(), region.contains.end(), avoided), region.contains.end());
    return graph;
  }

  static Json groundingJson(const GroundingResult& grounding) {
    Json assignments = Json::array();
    for (const auto& assignment : grounding.grounding)
      assignments.push_back({{"role", assignment.role_instance}, {"object", assignment.object_id}});
    return assignments;
  }

  struct FailedStep {
    int number;  // in the order the trial ran its steps, from 1
    PlanStep step;
    std::string reason, unreachable_object;
  };

  // "step 3 (take-out mug_1 C1 countertop): IK failure: ...; step 3 (...): ..."
  std::string failedAttemptsText() const {
    std::vector<std::string> attempts;
    for (const auto& failed : failed_steps_)
      attempts.push_back("step " + std::to_string(failed.number) + " " + atomText(failed.step.action, failed.step.args) + ": " + failed.reason);
    return core::joined(attempts, "; ");
  }

  static Json planJson(const Plan& plan) {
    Json steps = Json::array();
    for (const auto& step : plan.steps) steps.push_back(atomText(step.action, step.args));
    return steps;
  }

  // Each step's attempts and times, numbered in the order the trial ran
  // them (`steps_before` ran under earlier plans), and where EXECUTE's wall time went.
  void recordSteps(const std::vector<StepRecord>& steps, int steps_before) {
    for (const auto& step : steps)
      step_records_.push_back({{"step", steps_before + step.step + 1}, {"action", step.action}, {"success", static_cast<bool>(step.success)},
                               {"attempts", step.attempts}, {"sim_seconds", step.sim_seconds}, {"wall_seconds", step.wall_seconds},
                               {"motion_wall_seconds", step.motion_wall_seconds}});
    double sim = 0, wall = 0, moving = 0;
    for (const auto& step : step_records_) {
      sim += step["sim_seconds"].get<double>();
      wall += step["wall_seconds"].get<double>();
      moving += step["motion_wall_seconds"].get<double>();
    }
    record_["steps"] = step_records_;
    record_["execution_seconds"] = {{"simulated", sim}, {"wall", wall}, {"wall_simulator_moving", moving},
                                    {"wall_choosing_motions", wall - moving}};
  }

  // actionlib's waits count ROS time, which is the simulator's clock here:
  // a stalled or dead simulator would never time out. These wait in wall seconds.
  template <typename Client>
  static bool serverUpWithin(Client& client, double seconds) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    while (!client.isServerConnected()) {
      if (ros::WallTime::now() > deadline || !ros::ok()) return false;
      ros::WallDuration(0.05).sleep();
    }
    return true;
  }

  // An action's end, waited for no longer than the trial's nodes all answer:
  // an action whose server, or the simulator under it, died would otherwise
  // run to its timeout.
  template <typename Client>
  bool finishedWithin(Client& client, double seconds, const std::string& what) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(seconds);
    ros::WallTime next_check = ros::WallTime::now() + kLivenessCheckPeriod;
    while (!client.getState().isDone()) {
      if (ros::WallTime::now() > deadline || !ros::ok()) return false;
      if (ros::WallTime::now() > next_check) {
        if (!nodesGone().empty()) throw NodeError("a node died during " + what);
        next_check = ros::WallTime::now() + kLivenessCheckPeriod;
      }
      ros::WallDuration(0.05).sleep();
    }
    return true;
  }

  // E2E: the evaluator's goal checker on the simulator (never used to decide).
  Json goalsInSimulator() {
    const auto status = call<GoalStatus>("/sim_bridge/goal_status", {}, Repeatable::Yes);
    Json goals = Json::array();
    for (size_t i = 0; i < status.goals.size(); ++i) goals.push_back({{"goal", status.goals[i]}, {"holds", bool(status.holds[i])}});
    return goals;
  }

  // A call that only reads, computes from its request alone or is applied
  // once per sequence number may be made again: roscpp 1.15 can close a
  // call's connection before its response is read (ros/ros_comm#1976),
  // which looks like a dead node.
  enum class Repeatable { No, Yes };

  // Calls a service within the call timeout, from a thread, so that a node
  // that hangs in its callback cannot hang the trial.
  template <typename Service>
  typename Service::Response call(const std::string& name, typename Service::Request request,
                                  Repeatable repeatable = Repeatable::No) {
    const std::string node = name.substr(1, name.find('/', 1) - 1);
    auto service = std::make_shared<Service>();
    service->request = std::move(request);
    for (int attempt = 1;; ++attempt) {
      ros::ServiceClient client = nh_.serviceClient<Service>(name);
      if (!client.waitForExistence(ros::Duration(settings_.call_timeout))) throw NodeError(node + ": " + name + " is not up");
      auto answered = std::async(std::launch::async, [client, service]() mutable { return client.call(*service); });
      if (answered.wait_for(std::chrono::duration<double>(settings_.call_timeout)) != std::future_status::ready) {
        pending_.push_back(std::move(answered));  // abandoned: its thread ends when the call does
        throw NodeError(node + ": " + name + " did not answer within " + std::to_string(settings_.call_timeout) + " s");
      }
      if (answered.get()) return service->response;
      if (repeatable == Repeatable::No || attempt == 2) throw NodeError(node + ": calling " + name + " failed: its connection closed, or the node died");
      ROS_WARN("coordinator: calling %s failed; it may be repeated, so it is called once more", name.c_str());
    }
  }

  void publish(State state, const std::string& detail, const std::string& region = "") {
    TrialState msg;
    msg.header.stamp = ros::Time::now();
    msg.state = toString(state);
    msg.detail = detail;
    msg.inspection_step = inspected_.size();
    msg.graph_objects = graph_.objects.size();
    msg.candidates = grounding_.candidates.size();
    msg.checks = checks_;
    msg.region = region;
    state_pub_.publish(msg);
    markers_pub_.publish(trialMarkers(msg));
    ROS_INFO("coordinator: %s: %s", msg.state.c_str(), detail.c_str());
  }

  // The state over the scene and, beside it, the plan with the step being executed marked.
  visualization_msgs::MarkerArray trialMarkers(const TrialState& state) const {
    visualization_msgs::MarkerArray array;
    const nodes::SceneExtent extent = nodes::extentOf(graph_);
    auto status = nodes::makeMarker(kWorldFrame, "trial_state", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
    status.pose.position = nodes::pointOver(extent, kStateHeight);
    status.scale.z = 0.07;
    status.color = nodes::colour(1, 1, 1);
    status.text = state.state + ": " + state.detail.substr(0, 80);
    array.markers.push_back(status);
    addLookMarkers(array);
    if (plan_.steps.empty()) return array;
    auto plan = nodes::makeMarker(kWorldFrame, "plan", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
    plan.pose.position = nodes::pointOver(extent, kPlanHeight);
    plan.pose.position.y = extent.min_y - kPlanBeside;  // on the right, seen from behind the robot
    plan.scale.z = 0.04;
    plan.color = nodes::colour(1.0f, 1.0f, 0.6f);
    for (size_t i = 0; i < plan_.steps.size(); ++i)
      plan.text += (static_cast<int>(i) == executing_step_ ? "> " : "  ") + std::to_string(i + 1) + " " +
                   atomText(plan_.steps[i].action, plan_.steps[i].args) + "\n";
    array.markers.push_back(plan);
    return array;
  }

  // Each closer look: a sphere where the head camera aimed, the look's number and subject over it.
  void addLookMarkers(visualization_msgs::MarkerArray& array) const {
    for (size_t i = 0; i < looks_.size(); ++i) {
      const auto& target = looks_[i].target;
      auto aim = nodes::makeMarker(kWorldFrame, "looks", static_cast<int>(2 * i), visualization_msgs::Marker::SPHERE);
      aim.pose.position.x = target[0];
      aim.pose.position.y = target[1];
      aim.pose.position.z = target[2];
      aim.scale.x = aim.scale.y = aim.scale.z = kLookMarkerSize;
      aim.color = nodes::colour(0.3f, 0.8f, 1.0f, 0.6f);
      auto label = nodes::makeMarker(kWorldFrame, "looks", static_cast<int>(2 * i + 1), visualization_msgs::Marker::TEXT_VIEW_FACING);
      label.pose = aim.pose;
      label.pose.position.z += kLookMarkerSize;
      label.scale.z = 0.04;
      label.color = aim.color;
      label.text = "look " + std::to_string(i + 1) + ": " + looks_[i].subject;
      array.markers.push_back(aim);
      array.markers.push_back(label);
    }
  }

  void rememberLastLine(const rosgraph_msgs::Log& line) {
    std::lock_guard<std::mutex> lock(last_lines_mutex_);
    last_lines_[line.name] = line.msg;
  }

  // The trial's nodes that no longer answer, each with the last line it
  // logged: the call that failed may be to a node that waited on one of them.
  Json nodesGone() {
    std::vector<std::string> silent;
    for (const auto& node : kTrialNodes)
      if (nodes::pidOf(node) <= 0) silent.push_back(node);
    Json gone = Json::array();
    std::lock_guard<std::mutex> lock(last_lines_mutex_);
    for (const auto& node : silent) {
      const auto line = last_lines_.find(node);
      gone.push_back({{"node", node.substr(1)}, {"last_log", line == last_lines_.end() ? "" : line->second}});
    }
    return gone;
  }

  static std::string describeGone(const Json& gone) {
    std::string text;
    for (const auto& node : gone) {
      const std::string last = node["last_log"];
      text += (text.empty() ? "" : "; ") + node["node"].get<std::string>() + " is gone" +
              (last.empty() ? "" : " (it last logged: " + last + ")");
    }
    return text;
  }

  void finish(const std::string& outcome, const std::string& reason) {
    record_["outcome"] = outcome;
    record_["reason"] = reason;
  }

  std::string publishResult() {
    const Json grounding = groundingJson(first_grounding_ ? *first_grounding_ : grounding_);
    const Json plan = planJson(first_plan_);
    Json goals = Json::array();
    for (const auto& goal : spec_.goals) goals.push_back(atomText(goal.predicate, goal.args));
    Json record = {{"outcome", record_.value("outcome", "ERROR")}, {"reason", record_.value("reason", "")},
                   {"domain", settings_.domain}, {"verification_level", settings_.level},
                   {"inspection_order", settings_.inspection_order}, {"phi_star", grounding},
                   {"plan", plan}, {"plan_goals", first_plan_.steps.empty() ? Json::array() : goals}, {"replans", replans_},
                   {"regions_inspected", inspected_}, {"reobserve", settings_.reobserve}, {"views", views_},
                   {"checks", checks_},
                   {"observed_graph", Json::parse(core::graphToJson(nodes::fromMsg(graph_)).dump())}};
    for (const auto& [key, value] : record_.items())
      if (!record.contains(key)) record[key] = value;
    const std::string text = record.dump(2);
    if (!settings_.output_dir.empty()) {
      std::ofstream(settings_.output_dir + "/trial.json") << text << "\n";
    }
    TrialResult msg;
    msg.header.stamp = ros::Time::now();
    msg.outcome = record["outcome"];
    msg.reason = record["reason"];
    msg.result_json = text;
    result_pub_.publish(msg);
    return msg.outcome + (msg.reason.empty() ? "" : ": " + msg.reason);
  }

  ros::NodeHandle& nh_;
  Settings settings_;
  static constexpr const char* kWorldFrame = "world";
  static constexpr double kStateHeight = 1.75, kPlanHeight = 1.0, kPlanBeside = 0.9, kLookMarkerSize = 0.06;  // metres
  ros::Publisher state_pub_, result_pub_, plan_pub_, markers_pub_;
  ros::Subscriber log_sub_;
  std::mutex last_lines_mutex_;
  std::map<std::string, std::string> last_lines_;  // node -> the last line it logged on /rosout
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  int executing_step_ = -1;
  TaskSpec spec_;
  ObservedGraph graph_;
  uint32_t graph_updates_ = 0;
  GroundingResult grounding_;
  std::optional<GroundingResult> first_grounding_;  // when the trial grounded again after a failed step
  Plan first_plan_, plan_;                // the plan phi* led to; the one being executed
  std::vector<PlanStep> done_;            // the steps carried out, under every plan
  std::vector<FailedStep> failed_steps_;  // each excluded when the task was planned again
  std::set<std::string> avoided_objects_;  // left out of grounding since steps that were for them failed
  std::map<std::string, std::string> roles_used_;  // object -> the role instance a step done used it as
  Json replans_ = Json::array(), step_records_ = Json::array();
  std::vector<std::string> recoveries_;
  std::vector<std::string> looks_before_grasps_;  // the executor's, as its results listed them
  std::vector<std::string> inspected_;
  std::vector<coordinator::Look> looks_;  // the closer looks taken, in order
  Json views_ = Json::array();            // and their records
  uint32_t checks_ = 0;
  Json record_ = Json::object(), stage_seconds_ = Json::object();
  std::vector<std::future<bool>> pending_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "coordinator");
  ros::NodeHandle nh, private_nh("~");
  Settings settings;
  settings.domain = private_nh.param("domain", settings.domain);
  settings.goal_text = private_nh.param("goal_text", settings.goal_text);
  settings.level = private_nh.param("verification_level", settings.level);
  settings.inspection_order = private_nh.param("inspection_order", settings.inspection_order);
  settings.until = private_nh.param("until", settings.until);
  settings.reobserve = private_nh.param("reobserve", settings.reobserve);
  settings.look_view = private_nh.param("look_view", settings.look_view);
  settings.look.budget = private_nh.param("look/budget", settings.look.budget);
  settings.look.min_distance = private_nh.param("look/min_distance", settings.look.min_distance);
  settings.look.max_distance = private_nh.param("look/max_distance", settings.look.max_distance);
  settings.look.focal_pixels = private_nh.param("look/focal_pixels", settings.look.focal_pixels);
  settings.look.target_pixels = private_nh.param("look/target_pixels", settings.look.target_pixels);
  settings.look.view_pixels = private_nh.param("look/view_pixels", settings.look.view_pixels);
  settings.look.unmeasured_size = private_nh.param("look/unmeasured_size", settings.look.unmeasured_size);
  settings.look.stick_elongation = private_nh.param("look/stick_elongation", settings.look.stick_elongation);
  settings.output_dir = private_nh.param("output_dir", settings.output_dir);
  settings.call_timeout = private_nh.param("call_timeout", settings.call_timeout);
  settings.execution_timeout = private_nh.param("execution_timeout", settings.execution_timeout);
  settings.await_subscribers = private_nh.param("await_subscribers", settings.await_subscribers);
  settings.replan_budget = private_nh.param("replan_budget", settings.replan_budget);
  if (settings.replan_budget < 0) {
    ROS_FATAL("coordinator: ~replan_budget must be >= 0 (plans made again after a failed step)");
    return 2;
  }
  if (settings.level != "semantic" && settings.level != "unary" && settings.level != "binary") {
    ROS_FATAL("coordinator: ~verification_level: '%s' is not semantic, unary or binary", settings.level.c_str());
    return 2;
  }
  if (settings.inspection_order != "fm" && settings.inspection_order != "fixed") {
    ROS_FATAL("coordinator: ~inspection_order: '%s' is not fm or fixed", settings.inspection_order.c_str());
    return 2;
  }
  if (settings.until != "execute" && settings.until != "plan") {
    ROS_FATAL("coordinator: ~until: '%s' is not execute or plan", settings.until.c_str());
    return 2;
  }
  const auto& look = settings.look;
  if (look.budget < 0 || !(look.min_distance > 0) || !(look.max_distance >= look.min_distance) || !(look.focal_pixels > 0) ||
      !(look.target_pixels > 0) || !(look.unmeasured_size > 0) || !(look.stick_elongation >= 1)) {
    ROS_FATAL("coordinator: ~look: budget must be >= 0, 0 < min_distance <= max_distance, focal_pixels, target_pixels "
              "and unmeasured_size > 0, stick_elongation >= 1");
    return 2;
  }
  if (settings.call_timeout <= 0 || settings.execution_timeout <= 0) {
    ROS_FATAL("coordinator: ~call_timeout and ~execution_timeout must be > 0 (seconds)");
    return 2;
  }
  if (!settings.output_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(settings.output_dir, error);
    if (error) {
      ROS_FATAL("coordinator: ~output_dir: cannot create %s: %s", settings.output_dir.c_str(), error.message().c_str());
      return 2;
    }
  }
  ros::AsyncSpinner spinner(1);
  spinner.start();
  Coordinator coordinator(nh, private_nh, settings);
  const std::string outcome = coordinator.run();
  std::printf("outcome: %s\n", outcome.c_str());
  std::fflush(stdout);
  ros::WallDuration(0.5).sleep();  // let the latched result go out (in wall time: the simulator may be gone)
  ros::shutdown();
  const bool reached_its_end = outcome.rfind(settings.until == "plan" ? "PLANNED" : "SUCCESS", 0) == 0;
  return reached_its_end ? 0 : 1;
}
