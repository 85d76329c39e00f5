#pragma once
// The evaluator's goal checker: a variant's goal atoms, stated over places
// and people rather than particular objects, checked on the simulator's
// ground truth (poses and the process model). No decision-making code may
// read it.
#include <string>
#include <vector>

#include "grab_tamp/sim/process_model.h"

namespace grab_tamp::sim {

struct GoalResult {
  std::string goal;    // the atom as written in the variant
  bool satisfied = false;
  std::string detail;  // which object satisfied it, or what is missing
};

// An object rests in a region when it stands within its area and is still.
// Goal forms:
//   {at: REGION, holds: {category: [..], contains: [..], stirred: true, utensil_that_fits: true}}
//   {near_seat: SEAT, holds: {category: [..]}}              within reach (seat_reach) of the seat
//   {reachable_from: [SEAT, ..], holds: {category: [..]}}  within reach of every seat
//   {fastened_at: WORKPIECE/hole}                          a screw fastened in it
//   {on: REGION, holds: {category: [..], used: true}}
// Throws core::InputError for a goal of no known form.
std::vector<GoalResult> checkGoals(const SimWorld& world, const ProcessModel& process, double seat_reach);

}  // namespace grab_tamp::sim
