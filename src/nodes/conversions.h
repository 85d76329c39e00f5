#pragma once
// The one place where ROS messages and parameters meet core types. Incoming
// messages are turned into the same JSON documents the files use, so that
// they pass the very same validation with field paths.
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <grab_tamp/GroundingResult.h>
#include <grab_tamp/ObjectEvidence.h>
#include <grab_tamp/ObservedGraph.h>
#include <grab_tamp/Plan.h>
#include <grab_tamp/RoleAssignment.h>
#include <grab_tamp/TaskSpec.h>

#include <optional>

#include "grab_tamp/core/grounding_pipeline.h"
#include "grab_tamp/planning/problem_builder.h"

namespace grab_tamp::nodes {

core::Json toJson(const XmlRpc::XmlRpcValue& value);

// Reads a config (a YAML file loaded as rosparams under `name`) with the
// same parser as the file; logs a fatal message naming the parameter and
// the problem when it is missing or invalid.
template <typename Config, typename Parse>  // Parse: Config(const core::Json&, const std::string& source)
std::optional<Config> loadConfigParam(const ros::NodeHandle& private_nh, const std::string& name,
                                      const std::string& config_file, Parse parse) {
  XmlRpc::XmlRpcValue value;
  const std::string key = private_nh.resolveName(name);
  if (!private_nh.getParam(name, value)) {
    ROS_FATAL("parameter %s is not set (load %s into it)", key.c_str(), config_file.c_str());
    return std::nullopt;
  }
  try {
    return parse(toJson(value), key);
  } catch (const core::InputError& error) {
    ROS_FATAL("invalid parameters:\n%s", error.what());
    return std::nullopt;
  }
}

core::TaskSpec fromMsg(const grab_tamp::TaskSpec& msg, const core::PredicateRegistry& predicates);
core::ObservedGraph fromMsg(const grab_tamp::ObservedGraph& msg);

// Object evidence in messages, validated like a graph file's objects.
std::vector<core::ObjectEvidence> fromMsg(const std::vector<grab_tamp::ObjectEvidence>& msgs);
grab_tamp::ObjectEvidence toMsg(const core::ObjectEvidence& evidence);

grab_tamp::TaskSpec toMsg(const core::TaskSpec& spec);
grab_tamp::ObservedGraph toMsg(const core::ObservedGraph& graph);
grab_tamp::CheckRecord toMsg(const core::CheckRecord& check);
grab_tamp::GroundingResult toMsg(const core::TaskSpec& spec, const core::ObservedGraph& graph,
                                 const core::GroundingOutcome& outcome);

planning::Grounding fromMsg(const std::vector<grab_tamp::RoleAssignment>& grounding);
grab_tamp::Plan toMsg(const std::vector<planning::PlanStep>& plan);

}  // namespace grab_tamp::nodes
