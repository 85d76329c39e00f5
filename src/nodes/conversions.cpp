#include "conversions.h"

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

namespace grab_tamp::nodes {
namespace {

using core::Json;

std::vector<grab_tamp::Param> paramsToMsg(const core::Params& params) {
  std::vector<grab_tamp::Param> list;
  for (const auto& [name, value] : params) {
    grab_tamp::Param param;
    param.name = name;
    param.value = value;
    list.push_back(param);
  }
  return list;
}

Json paramsToJson(const std::vector<grab_tamp::Param>& params) {
  Json object = Json::object();
  for (const auto& param : params) object[param.name] = param.value;
  return object;
}

Json measurementToJson(const grab_tamp::Measurement& m) {
  return m.known ? Json{{"value", m.value}, {"stddev", m.stddev}} : Json(nullptr);
}

grab_tamp::Measurement measurementToMsg(const core::MaybeQuantity& q) {
  grab_tamp::Measurement m;
  m.known = q.has_value();
  if (q) {
    m.value = q->value;
    m.stddev = q->stddev;
  }
  return m;
}

Json evidenceToJson(const grab_tamp::ObjectEvidence& e) {
  Json object{{"id", e.id}, {"label", e.label}, {"score", e.score}, {"region", e.region}, {"views", e.views},
              {"position", {e.pose.position.x, e.pose.position.y, e.pose.position.z}},
              {"yaw", tf2::getYaw(e.pose.orientation)}};
  object["extents"] = {{"length", measurementToJson(e.length)}, {"width", measurementToJson(e.width)},
                       {"height", measurementToJson(e.height)}};
  object["cavity"] = {{"opening", measurementToJson(e.opening)}, {"inner_depth", measurementToJson(e.inner_depth)}};
  object["support"] = {{"height", measurementToJson(e.support_height)}, {"length", measurementToJson(e.support_length)},
                       {"width", measurementToJson(e.support_width)}, {"area", measurementToJson(e.support_area)},
                       {"free_area", measurementToJson(e.free_area)}};
  object["tip"] = {{"type", e.tip_type}, {"size", measurementToJson(e.tip_size)}};
  if (e.tip_read_types.size() != e.tip_read_counts.size())
    throw core::InputError({"ObjectEvidence '" + e.id + "': tip_read_types and tip_read_counts differ in length"});
  for (size_t i = 0; i < e.tip_read_types.size(); ++i) object["tip"]["readings"][e.tip_read_types[i]] = e.tip_read_counts[i];
  object["grasp_width"] = measurementToJson(e.grasp_width);
  object["nominal_size"] = measurementToJson(e.nominal_size);
  if (!e.thin_end.empty()) object["thin_end"] = e.thin_end;
  return object;
}

grab_tamp::ObjectEvidence evidenceToMsg(const core::ObjectEvidence& e) {
  grab_tamp::ObjectEvidence msg;
  msg.id = e.id;
  msg.label = e.label;
  msg.score = static_cast<float>(e.score);
  msg.region = e.region;
  msg.views = e.views;
  msg.pose.position.x = e.position[0];
  msg.pose.position.y = e.position[1];
  msg.pose.position.z = e.position[2];
  tf2::Quaternion yaw;
  yaw.setRPY(0.0, 0.0, e.yaw);
  msg.pose.orientation.x = yaw.x();
  msg.pose.orientation.y = yaw.y();
  msg.pose.orientation.z = yaw.z();
  msg.pose.orientation.w = yaw.w();
  msg.length = measurementToMsg(e.extents.length);
  msg.width = measurementToMsg(e.extents.width);
  msg.height = measurementToMsg(e.extents.height);
  msg.opening = measurementToMsg(e.cavity.opening);
  msg.inner_depth = measurementToMsg(e.cavity.inner_depth);
  msg.support_height = measurementToMsg(e.support.height);
  msg.support_length = measurementToMsg(e.support.length);
  msg.support_width = measurementToMsg(e.support.width);
  msg.support_area = measurementToMsg(e.support.area);
  msg.free_area = measurementToMsg(e.support.free_area);
  msg.tip_type = e.tip.type;
  for (const auto& [type, count] : e.tip.readings) {
    msg.tip_read_types.push_back(type);
    msg.tip_read_counts.push_back(count);
  }
  msg.tip_size = measurementToMsg(e.tip.size);
  msg.grasp_width = measurementToMsg(e.grasp_width);
  msg.nominal_size = measurementToMsg(e.nominal_size);
  if (e.thin_end) msg.thin_end.assign(e.thin_end->begin(), e.thin_end->end());
  return msg;
}

}  // namespace

Json toJson(const XmlRpc::XmlRpcValue& value) {
  XmlRpc::XmlRpcValue copy = value;  // XmlRpcValue's accessors are not const
  switch (copy.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean: return static_cast<bool>(copy);
    case XmlRpc::XmlRpcValue::TypeInt: return static_cast<int>(copy);
    case XmlRpc::XmlRpcValue::TypeDouble: return static_cast<double>(copy);
    case XmlRpc::XmlRpcValue::TypeString: return static_cast<std::string>(copy);
    case XmlRpc::XmlRpcValue::TypeArray: {
      Json array = Json::array();
      for (int i = 0; i < copy.size(); ++i) array.push_back(toJson(copy[i]));
      return array;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      Json object = Json::object();
      for (auto& entry : copy) object[entry.first] = toJson(entry.second);
      return object;
    }
    default: return nullptr;
  }
}

core::TaskSpec fromMsg(const grab_tamp::TaskSpec& msg, const core::PredicateRegistry& predicates) {
  Json roles = Json::array(), relations = Json::array(), constraints = Json::array(), goals = Json::array();
  for (const auto& role : msg.roles) {
    Json unary = Json::array();
    for (const auto& requirement : role.unary) {
      unary.push_back({{"predicate", requirement.predicate}, {"params", paramsToJson(requirement.params)}});
    }
    roles.push_back({{"id", role.id}, {"categories", role.categories}, {"cardinality", role.cardinality}, {"unary", unary}});
  }
  for (const auto& relation : msg.relations) {
    Json object{{"role_a", relation.role_a}, {"role_b", relation.role_b}, {"predicate", relation.predicate},
                {"params", paramsToJson(relation.params)}};
    if (!relation.pairing.empty()) object["pairing"] = relation.pairing;
    relations.push_back(object);
  }
  for (const auto& constraint : msg.constraints) {
    Json object{{"kind", constraint.kind}, {"roles", constraint.roles}};
    if (!constraint.predicate.empty()) object["predicate"] = constraint.predicate;
    if (!constraint.params.empty()) object["params"] = paramsToJson(constraint.params);
    constraints.push_back(object);
  }
  for (const auto& goal : msg.goals) goals.push_back({{"predicate", goal.predicate}, {"args", goal.args}});
  const Json document{{"goal_text", msg.goal_text}, {"roles", roles}, {"relations", relations},
                      {"constraints", constraints}, {"goals", goals}, {"constants", msg.constants},
                      {"vocabulary", msg.vocabulary}, {"region_order", msg.region_order}};
  return core::taskSpecFromJson(document, "TaskSpec message", predicates);
}

core::ObservedGraph fromMsg(const grab_tamp::ObservedGraph& msg) {
  Json objects = Json::array(), regions = Json::array(), relations = Json::array();
  for (const auto& object : msg.objects) objects.push_back(evidenceToJson(object));
  for (const auto& region : msg.regions) {
    regions.push_back({{"id", region.id}, {"kind", region.kind}, {"inspected", static_cast<bool>(region.inspected)},
                       {"contains", region.contains}, {"open", static_cast<bool>(region.open)}});
  }
  for (const auto& relation : msg.relations) {
    relations.push_back({{"predicate", relation.predicate}, {"subject", relation.subject}, {"object", relation.object}});
  }
  return core::graphFromJson({{"step", msg.step}, {"objects", objects}, {"regions", regions}, {"relations", relations}},
                             "ObservedGraph message");
}

grab_tamp::TaskSpec toMsg(const core::TaskSpec& spec) {
  grab_tamp::TaskSpec msg;
  msg.goal_text = spec.goal_text;
  for (const auto& role : spec.roles) {
    grab_tamp::Role r;
    r.id = role.id;
    r.categories = role.categories;
    r.cardinality = static_cast<uint32_t>(role.cardinality);
    for (const auto& requirement : role.requirements) {
      grab_tamp::Requirement q;
      q.predicate = requirement.predicate;
      q.params = paramsToMsg(requirement.params);
      r.unary.push_back(q);
    }
    msg.roles.push_back(r);
  }
  for (const auto& relation : spec.relations) {
    grab_tamp::Relation r;
    r.role_a = relation.role_a;
    r.role_b = relation.role_b;
    r.predicate = relation.predicate;
    r.pairing = relation.pairing == core::Pairing::PerInstance ? r.PER_INSTANCE : r.ALL_INSTANCES;
    r.params = paramsToMsg(relation.params);
    msg.relations.push_back(r);
  }
  for (const auto& constraint : spec.constraints) {
    grab_tamp::AssignmentConstraint c;
    c.kind = core::constraintKindName(constraint.kind);
    c.roles = constraint.roles;
    c.predicate = constraint.predicate;
    c.params = paramsToMsg(constraint.params);
    msg.constraints.push_back(c);
  }
  for (const auto& goal : spec.goals) {
    grab_tamp::GoalAtom g;
    g.predicate = goal.predicate;
    g.args = goal.args;
    msg.goals.push_back(g);
  }
  msg.constants = spec.constants;
  msg.vocabulary = spec.vocabulary;
  msg.region_order = spec.region_order;
  return msg;
}

std::vector<core::ObjectEvidence> fromMsg(const std::vector<grab_tamp::ObjectEvidence>& msgs) {
  Json objects = Json::array();
  for (const auto& object : msgs) objects.push_back(evidenceToJson(object));
  return core::graphFromJson({{"step", 0}, {"objects", objects}, {"regions", Json::array()}, {"relations", Json::array()}},
                             "ObjectEvidence messages")
      .objects();
}

grab_tamp::ObjectEvidence toMsg(const core::ObjectEvidence& evidence) { return evidenceToMsg(evidence); }

grab_tamp::ObservedGraph toMsg(const core::ObservedGraph& graph) {
  grab_tamp::ObservedGraph msg;
  msg.header.frame_id = "world";
  msg.step = static_cast<uint32_t>(graph.step());
  for (const auto& object : graph.objects()) msg.objects.push_back(evidenceToMsg(object));
  for (const auto& region : graph.regions()) {
    grab_tamp::Region r;
    r.id = region.id;
    r.kind = region.kind;
    r.inspected = region.inspected;
    r.open = region.open;
    r.contains = region.contains;
    r.pose.orientation.w = 1.0;
    msg.regions.push_back(r);
  }
  for (const auto& relation : graph.relations()) {
    grab_tamp::ObservedRelation r;
    r.predicate = relation.predicate;
    r.subject = relation.subject;
    r.object = relation.object;
    msg.relations.push_back(r);
  }
  return msg;
}

grab_tamp::CheckRecord toMsg(const core::CheckRecord& check) {
  grab_tamp::CheckRecord record;
  record.predicate = check.predicate;
  record.objects = check.objects;
  record.result = core::truthName(check.result.truth);
  record.margin = check.result.margin;
  record.detail = check.result.detail;
  return record;
}

grab_tamp::GroundingResult toMsg(const core::TaskSpec& spec, const core::ObservedGraph& graph,
                                 const core::GroundingOutcome& outcome) {
  grab_tamp::GroundingResult msg;
  msg.level = core::levelName(outcome.level);
  msg.sufficient = outcome.sufficient;
  for (const auto& [instance, object] : outcome.grounding) {
    grab_tamp::RoleAssignment assignment;
    assignment.role_instance = instance;
    assignment.object_id = object;
    msg.grounding.push_back(assignment);
  }
  msg.score = outcome.selected.score;
  msg.groundings_found = outcome.count;
  msg.groundings_complete = outcome.count_complete;
  for (size_t r = 0; r < spec.roles.size(); ++r) {
    const core::RoleCandidates& role = outcome.verification.roles[r];
    grab_tamp::RoleCandidates candidates;
    candidates.role = spec.roles[r].id;
    for (int o : role.semantic) candidates.semantic.push_back(graph.objects()[o].id);
    for (int o : role.verified) candidates.verified.push_back(graph.objects()[o].id);
    for (const auto& rejection : role.rejections) candidates.rejections.push_back(toMsg(rejection));
    msg.candidates.push_back(candidates);
  }
  for (const auto& relation : outcome.verification.relations) {
    if (relation.checked && relation.satisfied == 0 && relation.closest_failure)
      msg.relation_failures.push_back(toMsg(*relation.closest_failure));
    for (const auto& pair : relation.unknown_pairs) msg.unknown_relations.push_back(toMsg(pair));
  }
  msg.semantic_checks = static_cast<uint32_t>(outcome.checks.semantic);
  msg.unary_checks = static_cast<uint32_t>(outcome.checks.unary);
  msg.binary_checks = static_cast<uint32_t>(outcome.checks.binary);
  msg.set_level_checks = static_cast<uint32_t>(outcome.checks.set_level);
  msg.reason = outcome.reason.text();
  for (const auto& item : outcome.reason.items) {
    grab_tamp::ReasonItem reason;
    reason.kind = core::reasonKindName(item.kind);
    reason.roles = item.roles;
    reason.text = item.text;
    msg.reason_items.push_back(reason);
  }
  return msg;
}

planning::Grounding fromMsg(const std::vector<grab_tamp::RoleAssignment>& grounding) {
  planning::Grounding phi;
  for (const auto& assignment : grounding) phi.emplace_back(assignment.role_instance, assignment.object_id);
  return phi;
}

grab_tamp::Plan toMsg(const std::vector<planning::PlanStep>& plan) {
  grab_tamp::Plan msg;
  for (const auto& step : plan) {
    grab_tamp::PlanStep step_msg;
    step_msg.action = step.action;
    step_msg.args = step.args;
    msg.steps.push_back(step_msg);
  }
  return msg;
}

}  // namespace grab_tamp::nodes
