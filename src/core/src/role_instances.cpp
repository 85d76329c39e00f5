#include "grab_tamp/core/role_instances.h"

#include <algorithm>

namespace grab_tamp::core {

int ExpandedTask::findInstance(const std::string& id) const {
  for (size_t i = 0; i < instances.size(); ++i) {
    if (instances[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::vector<int>> instancesByRole(const TaskSpec& spec, const ExpandedTask& task) {
  std::vector<std::vector<int>> by_role(spec.roles.size());
  for (size_t i = 0; i < task.instances.size(); ++i) by_role[task.instances[i].role].push_back(static_cast<int>(i));
  return by_role;
}

namespace {

// Number of aligned tuples for a list of roles: the common cardinality of
// those above 1 (validated to be equal), or 1.
int alignedCount(const TaskSpec& spec, const std::vector<int>& roles) {
  int count = 1;
  for (int r : roles) count = std::max(count, spec.roles[r].cardinality);
  return count;
}

// The instance of `role` in aligned tuple `k` (roles of cardinality 1 broadcast).
int alignedInstance(const std::vector<std::vector<int>>& by_role, int role, int k) {
  const auto& instances = by_role[role];
  return instances.size() == 1 ? instances[0] : instances[k];
}

void applyShareRule(ExpandedTask& task, const std::vector<int>& instances, ShareRule rule) {
  for (int a : instances) {
    for (int b : instances) {
      if (a != b) task.share[a][b] = rule;
    }
  }
}

std::vector<int> instancesOf(const TaskSpec& spec, const std::vector<std::vector<int>>& by_role,
                             const std::vector<std::string>& role_ids) {
  std::vector<int> instances;
  for (const auto& id : role_ids) {
    const auto& of_role = by_role[spec.roleIndex(id)];
    instances.insert(instances.end(), of_role.begin(), of_role.end());
  }
  return instances;
}

void expandGoal(const TaskSpec& spec, const std::vector<std::vector<int>>& by_role, const GoalAtom& goal,
                ExpandedTask& task) {
  std::vector<int> roles;
  for (const auto& arg : goal.args) {
    const int r = spec.roleIndex(arg);
    if (r >= 0) roles.push_back(r);
  }
  const int count = alignedCount(spec, roles);
  for (int k = 0; k < count; ++k) {
    GoalAtom atom{goal.predicate, {}};
    for (const auto& arg : goal.args) {
      const int r = spec.roleIndex(arg);
      atom.args.push_back(r < 0 ? arg : task.instances[alignedInstance(by_role, r, k)].id);
    }
    task.goals.push_back(std::move(atom));
  }
}

}  // namespace

ExpandedTask expandRoles(const TaskSpec& spec) {
  ExpandedTask task;
  for (size_t r = 0; r < spec.roles.size(); ++r) {
    const Role& role = spec.roles[r];
    for (int k = 1; k <= role.cardinality; ++k) {
      task.instances.push_back({instanceId(role.id, k, role.cardinality), static_cast<int>(r), k});
    }
  }
  const auto by_role = instancesByRole(spec, task);
  const size_t n = task.instances.size();
  task.share.assign(n, std::vector<ShareRule>(n, ShareRule::Distinct));

  for (size_t i = 0; i < spec.relations.size(); ++i) {
    const Relation& relation = spec.relations[i];
    const int ra = spec.roleIndex(relation.role_a), rb = spec.roleIndex(relation.role_b);
    if (relation.pairing == Pairing::AllInstances) {
      for (int a : by_role[ra]) {
        for (int b : by_role[rb]) task.relations.push_back({a, b, static_cast<int>(i)});
      }
      continue;
    }
    const int count = alignedCount(spec, {ra, rb});
    for (int k = 0; k < count; ++k) {
      task.relations.push_back({alignedInstance(by_role, ra, k), alignedInstance(by_role, rb, k), static_cast<int>(i)});
    }
  }

  // Sharing rules first, so an explicit reuse outranks a may_share; distinct is the default.
  for (ConstraintKind kind : {ConstraintKind::MayShare, ConstraintKind::Reuse}) {
    for (const auto& constraint : spec.constraints) {
      if (constraint.kind != kind) continue;
      applyShareRule(task, instancesOf(spec, by_role, constraint.roles),
                     kind == ConstraintKind::Reuse ? ShareRule::MustShare : ShareRule::MayShare);
    }
  }

  for (size_t c = 0; c < spec.constraints.size(); ++c) {
    const auto& constraint = spec.constraints[c];
    if (constraint.kind != ConstraintKind::SetLevel) continue;
    std::vector<int> roles;
    for (const auto& id : constraint.roles) roles.push_back(spec.roleIndex(id));
    // One support takes every item instance; several supports pair with the items instance by instance.
    if (spec.roles[roles.front()].cardinality == 1) {
      task.set_constraints.push_back({static_cast<int>(c), instancesOf(spec, by_role, constraint.roles)});
      continue;
    }
    const int count = alignedCount(spec, roles);
    for (int k = 0; k < count; ++k) {
      InstanceSetConstraint set{static_cast<int>(c), {}};
      for (int r : roles) set.instances.push_back(alignedInstance(by_role, r, k));
      task.set_constraints.push_back(std::move(set));
    }
  }

  for (const auto& goal : spec.goals) expandGoal(spec, by_role, goal, task);
  return task;
}

}  // namespace grab_tamp::core
