// astar_planner: BuildSymbolicProblem and the A* planner as a service
// (~plan). Settings are ROS parameters (~planner_config from
// config/planner.yaml, ~predicate_config to validate specs); task domains
// are the bindings in ~domains_dir (config/domains).
#include <ros/ros.h>

#include <grab_tamp/PlanTask.h>

#include <fstream>

#include "conversions.h"
#include "grab_tamp/core/text.h"
#include "grab_tamp/planning/planner.h"

namespace {

using namespace grab_tamp;

class PlannerNode {
 public:
  PlannerNode(core::PredicateRegistry predicates, planning::PlannerSettings settings, std::string domains_dir)
      : predicates_(std::move(predicates)), settings_(std::move(settings)), domains_dir_(std::move(domains_dir)) {}

  bool plan(PlanTask::Request& request, PlanTask::Response& response) {
    try {
      const planning::DomainBinding binding = planning::DomainBinding::load(bindingPath(request.domain));
      const planning::Domain domain = planning::loadDomain(binding.domain_path);
      const core::TaskSpec spec = nodes::fromMsg(request.spec, predicates_);
      const core::ObservedGraph graph = nodes::fromMsg(request.graph);
      const std::string replan = request.excluded.empty() ? "" : "-replan" + std::to_string(request.excluded.size());
      const std::string name = domain.name + "-step" + std::to_string(graph.step()) + replan;
      const planning::SymbolicProblem problem =
          planning::buildSymbolicProblem(domain, binding, graph, spec, nodes::fromMsg(request.grounding), name);
      if (!request.output_dir.empty())
        response.problem_path = write(request.output_dir + "/" + name + ".pddl", replanHeader(request) + problem.text);
      const planning::Problem from_now = planning::progressed(domain, problem.problem, pddlSteps(request.done));
      const planning::PlanOutcome outcome = planning::solve(domain, from_now, settings_, pddlSteps(request.excluded));
      fill(outcome, problem, response);
      if (outcome.status == planning::SearchStatus::Solved && !request.output_dir.empty())
        write(request.output_dir + "/" + name + ".plan", planning::formatPlan(outcome.plan));
      ROS_INFO("astar_planner: %s: %s, %zu steps, %lu expanded in %.1f ms", name.c_str(), response.status.c_str(),
               outcome.plan.size(), static_cast<unsigned long>(outcome.stats.expanded), response.planning_time * 1e3);
      response.success = true;
    } catch (const core::InputError& error) {
      response.success = false;
      response.message = error.what();
      ROS_WARN("astar_planner: rejected request:\n%s", error.what());
    }
    return true;
  }

 private:
  std::string bindingPath(const std::string& domain) const {
    if (domain.empty()) throw core::InputError({"PlanTask request: domain: is empty (expected a task domain such as kitchen)"});
    const std::string extension = ".yaml";
    const bool is_file = domain.find('/') != std::string::npos ||
                         (domain.size() > extension.size() && core::endsWith(domain, extension));
    return is_file ? domain : domains_dir_ + "/" + domain + extension;
  }

  // PDDL names are lower case; the request speaks the observed graph's ids.
  static std::vector<planning::PlanStep> pddlSteps(const std::vector<PlanStep>& steps) {
    std::vector<planning::PlanStep> named;
    for (const auto& step : steps) {
      named.push_back({core::lowerCase(step.action), {}});
      for (const auto& arg : step.args) named.back().args.push_back(core::lowerCase(arg));
    }
    return named;
  }

  // A replan's problem file: which steps its plan follows and which it avoids.
  static std::string replanHeader(const PlanTask::Request& request) {
    std::string header;
    for (const auto& step : request.done) header += "; done: " + planning::toString(planning::PlanStep{step.action, step.args}) + "\n";
    for (const auto& step : request.excluded)
      header += "; excluded: " + planning::toString(planning::PlanStep{step.action, step.args}) + "\n";
    return header;
  }

  static std::string write(const std::string& path, const std::string& text) {
    std::ofstream out(path);
    out << text;
    if (!out) throw core::InputError({"PlanTask request: output_dir: cannot write " + path});
    return path;
  }

  static void fill(const planning::PlanOutcome& outcome, const planning::SymbolicProblem& problem,
                   PlanTask::Response& response) {
    response.solved = outcome.status == planning::SearchStatus::Solved;
    response.status = planning::toString(outcome.status);
    response.plan = nodes::toMsg(planning::withOriginalNames(outcome.plan, problem));
    response.plan.header.stamp = ros::Time::now();
    if (outcome.reason) {
      response.failure_kind = planning::toString(outcome.reason->kind);
      response.reason = outcome.reason->text;
    }
    response.expanded = outcome.stats.expanded;
    response.generated = outcome.stats.generated;
    response.planning_time = outcome.ground_seconds + outcome.stats.seconds;
  }

  core::PredicateRegistry predicates_;
  planning::PlannerSettings settings_;
  std::string domains_dir_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "astar_planner");
  ros::NodeHandle private_nh("~");
  auto predicates = nodes::loadConfigParam<core::PredicateRegistry>(
      private_nh, "predicate_config", "config/predicates.yaml", &core::PredicateRegistry::fromDocument);
  auto settings = nodes::loadConfigParam<planning::PlannerSettings>(private_nh, "planner_config", "config/planner.yaml",
                                                                    &planning::PlannerSettings::fromDocument);
  std::string domains_dir;
  if (!private_nh.getParam("domains_dir", domains_dir))
    ROS_FATAL("astar_planner: parameter %s is not set (the folder of the task domains, config/domains)",
              private_nh.resolveName("domains_dir").c_str());
  if (!predicates || !settings || domains_dir.empty()) return 1;

  PlannerNode node(std::move(*predicates), std::move(*settings), domains_dir);
  ros::ServiceServer service = private_nh.advertiseService("plan", &PlannerNode::plan, &node);
  ROS_INFO("astar_planner: ready on %s (%s + %s)", service.getService().c_str(), planning::toString(settings->algorithm),
           settings->heuristic.c_str());
  ros::spin();
  return 0;
}
