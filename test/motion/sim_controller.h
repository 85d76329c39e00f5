#pragma once
// The simulator as the motion layer's Controller, for programs that run the
// motions and MuJoCo in one process (the manipulation tests, the plan
// benchmark): trajectories become targets of the position actuators stepped
// in simulated time, the process model sees every step, and the belief the
// motions start from comes from perception of the rendered views.
#include <ompl/util/RandomNumbers.h>

#include "grab_tamp/motion/primitives.h"
#include "grab_tamp/perception/association.h"
#include "grab_tamp/perception/observation.h"
#include "grab_tamp/sim/joint_trajectory.h"
#include "grab_tamp/sim/process_model.h"
#include "perception/sim_sensor_frames.h"

namespace grab_tamp::test {

class SimController : public motion::Controller {
 public:
  SimController(sim::SimWorld& world, sim::ProcessModel* process = nullptr) : world_(world), process_(process) {}

  void followArm(const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) override {
    follow(joints, trajectory);
  }
  void followBase(const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) override {
    follow(joints, trajectory);
  }
  void followHead(const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) override {
    follow(joints, trajectory);
  }
  void open(double width) override {
    world_.release(width);
    step(kFingerTime);
    world_.detach();
    markHeld();
  }
  std::string close(double width) override {
    fingers(width);
    const std::string object = world_.objectBetweenFingers();
    if (!object.empty()) world_.attach(object);
    markHeld();
    return world_.held();
  }
  bool articulate(const std::string& region, bool open, std::string&) override {
    if (open) world_.openRegion(region);
    else world_.closeRegion(region);
    return true;
  }
  std::vector<double> worldState() override { return {world_.data()->qpos, world_.data()->qpos + world_.model()->nq}; }

 private:
  void markHeld() {
    if (!process_) return;
    for (const auto& object : world_.variant().objects) process_->setHeld(object.id, object.id == world_.held());
  }
  void step(double seconds) {
    const double until = world_.data()->time + seconds;
    while (world_.data()->time < until) {
      world_.step(world_.model()->opt.timestep);
      if (process_) process_->update(world_);
    }
  }
  void fingers(double width) {
    world_.setFingerOpening(width);
    step(kFingerTime);
  }
  void follow(const std::vector<std::string>& joints, const std::vector<motion::TimedPoint>& trajectory) {
    std::vector<double> from;
    for (const auto& joint : joints) from.push_back(world_.jointPosition(joint));
    std::vector<sim::Waypoint> waypoints;
    for (const auto& point : trajectory)
      waypoints.push_back({point.time, {point.positions.data(), point.positions.data() + point.positions.size()}});
    const double start = world_.data()->time, end = waypoints.empty() ? 0.0 : waypoints.back().time;
    for (double t = 0; t < end + kSettle; t = world_.data()->time - start) {  // as the sim bridge does, every control period
      const sim::JointTargets targets = sim::trajectoryAt(from, waypoints, t);
      world_.setJointTargets(joints, targets.positions, targets.velocities);
      step(kControlPeriod);
    }
  }

  static constexpr double kSettle = 0.4, kFingerTime = 0.5, kControlPeriod = 0.02;
  sim::SimWorld& world_;
  sim::ProcessModel* process_;
};

// The regions' geometry: the scene's map, where the sim bridge's region frames are.
inline std::map<std::string, motion::RegionInfo> regionsOf(const sim::SimWorld& world) {
  std::map<std::string, motion::RegionInfo> regions;
  for (const auto& spec : world.domain().regions) {
    const double* site = world.data()->site_xpos + 3 * sim::requireId(world.model(), mjOBJ_SITE, spec.site);
    regions[spec.id] = {spec.id, spec.kind, Eigen::Vector3d(site[0], site[1], site[2]),
                        Eigen::Vector2d(spec.area[0], spec.area[1]), !spec.joint.empty()};
  }
  return regions;
}

struct PerceivedScene {
  core::ObservedGraph graph;  // what the observed-graph server would hold
  motion::Belief belief;      // the same objects, with the regions' geometry
};

// What perception makes of the three views now. Open surfaces and the
// regions named in `inspected` count as inspected.
inline PerceivedScene perceiveScene(sim::SimWorld& world, const std::vector<std::string>& labels, unsigned seed,
                                    const std::vector<std::string>& inspected = {}) {
  const auto settings = perception::PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  perception::ObservationPipeline pipeline(settings, perception::makeDetector(settings, seed));
  std::mt19937 noise(seed);
  PerceivedScene scene;
  std::vector<core::RegionVolume> volumes;
  for (const auto& spec : world.domain().regions) {
    volumes.push_back(spec.volumeAt(world.data()->site_xpos + 3 * sim::requireId(world.model(), mjOBJ_SITE, spec.site)));
    const bool seen = spec.joint.empty() || std::find(inspected.begin(), inspected.end(), spec.id) != inspected.end();
    scene.graph.addRegion({spec.id, spec.kind, seen, {}, seen});
  }
  perception::updateGraph(scene.graph, pipeline.observe(sensorFrames(world, 0.001, noise), labels), volumes, "",
                          settings.association);
  for (const auto& object : scene.graph.objects()) scene.belief.objects[object.id] = object;
  scene.belief.regions = regionsOf(world);
  return scene;
}

inline motion::Belief perceivedBelief(sim::SimWorld& world, const std::vector<std::string>& labels, unsigned seed) {
  return perceiveScene(world, labels, seed).belief;
}

}  // namespace grab_tamp::test
