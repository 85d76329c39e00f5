#pragma once
// The one place where ROS messages and parameters meet core types. Incoming
// messages are turned into the same JSON documents the files use, so that
// they pass the very same validation with field paths.
#include <xmlrpcpp/XmlRpcValue.h>

#include <grab_tamp/GroundingResult.h>
#include <grab_tamp/ObservedGraph.h>
#include <grab_tamp/TaskSpec.h>

#include "grab_tamp/core/grounding_pipeline.h"

namespace grab_tamp::nodes {

core::Json toJson(const XmlRpc::XmlRpcValue& value);

core::TaskSpec fromMsg(const grab_tamp::TaskSpec& msg, const core::PredicateRegistry& predicates);
core::ObservedGraph fromMsg(const grab_tamp::ObservedGraph& msg);

grab_tamp::TaskSpec toMsg(const core::TaskSpec& spec);
grab_tamp::ObservedGraph toMsg(const core::ObservedGraph& graph);
grab_tamp::GroundingResult toMsg(const core::TaskSpec& spec, const core::ObservedGraph& graph,
                                 const core::GroundingOutcome& outcome);

}  // namespace grab_tamp::nodes
