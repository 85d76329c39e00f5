#pragma once
// One trial's MuJoCo world: a composed variant, its physics state, the
// regions' articulations and the scene cameras.
#include <array>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "grab_tamp/sim/offscreen_renderer.h"
#include "grab_tamp/sim/scene.h"

namespace grab_tamp::sim {

struct Pose {
  double position[3] = {0, 0, 0};
  double quaternion[4] = {1, 0, 0, 0};  // w, x, y, z
};

// Gaussian noise of `stddev` metres on every pixel that measured depth.
void addDepthNoise(CameraImages& images, double stddev, std::mt19937& rng);

// What a segmented instance is, as a detector would recognise it.
struct InstanceLabel {
  std::string category;
  std::string tip_type;  // a driver's or screw's drive, "" for none
  double tip_size = 0;   // metres, 0 for none
  double nominal_size = 0;  // see nominalSize(), 0 for none
};

class SimWorld {
 public:
  // Composes and loads the variant, then lets it settle. Images are the
  // domain's size unless `width` and `height` are given. Throws SimError or core::InputError.
  SimWorld(const std::string& scenes_dir, const std::string& domain, const std::string& variant, unsigned seed,
           int width = 0, int height = 0);

  const SceneDomain& domain() const { return domain_; }
  const Variant& variant() const { return variant_; }
  const mjModel* model() const { return scene_.model.get(); }
  mjData* data() { return data_.get(); }
  const mjData* data() const { return data_.get(); }
  const std::string& mjcf() const { return scene_.mjcf; }

  void step(double seconds);
  bool isOpen(const std::string& region) const;
  // Drives the region's articulation open, or closed as the scene began. A
  // drawer carries what stands in it; afterwards the scene settles. Throws
  // SimError for an unknown region.
  void openRegion(const std::string& region);
  void closeRegion(const std::string& region);
  // The domain's scene cameras, in its order.
  std::vector<CameraImages> renderViews();
  // One camera of the model: a scene camera at the domain's image size, the
  // robot's head camera at kHeadCameraScale times it.
  CameraImages render(const std::string& camera);
  // Its colour image alone, `scale` (0, 1] times the size render() gives.
  CameraImages preview(const std::string& camera, double scale);
  // A camera's REP-103 optical frame in the world (z forward, x right, y down).
  Pose opticalFrame(const std::string& camera) const;
  // Per pixel of a render, the index of its instance in instanceLabels(), or -1:
  // the variant's objects in their order, then the fixtures a region names.
  std::vector<int> instanceImage(const CameraImages& images) const;
  const std::vector<InstanceLabel>& instanceLabels() const { return instance_labels_; }

  // Position targets for named robot joints (each has an actuator of its
  // name), and the velocities they move at: the controller feeds those
  // forward against the joints' damping, so that a moving joint does not lag
  // its target. No velocities: the targets are held at rest.
  void setJointTargets(const std::vector<std::string>& joints, const std::vector<double>& positions,
                       const std::vector<double>& velocities = {});
  double jointPosition(const std::string& joint) const;
  // Drives the fingers towards an opening of `width` metres, at a gripper's speed.
  void setFingerOpening(double width);
  // The free object touching both finger pads, or "".
  std::string objectBetweenFingers() const;
  // Welds the object to the hand where it is now; detach() releases it.
  void attach(const std::string& object);
  void detach();
  // Opens the fingers to `width` and lets the held object go once neither
  // pad touches it: a weld released while a pad still presses leaves that
  // pad to fling or spin a light object out of the hand. detach() lets it
  // go in any case, at the end of the gripper's motion.
  void release(double width);
  const std::string& held() const { return held_; }

 private:
  void labelInstances();
  void driveRegion(const std::string& region, bool open);
  std::vector<int> objectsIn(const RegionSpec& region);
  // Puts the robot's joints named in the file at their positions, and holds them there.
  void goHome(const std::string& path);
  void approachFingerOpening(double seconds);
  std::map<std::string, int> padContacts() const;
  OffscreenRenderer& renderer();  // made on the first render: a world that is never looked at needs no GL
  std::pair<int, int> imageSize(const std::string& camera) const;  // render()'s width and height

  SceneDomain domain_;
  Variant variant_;
  ComposedScene scene_;
  DataPtr data_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::string held_;
  int held_body_ = -1;
  std::array<int, 2> finger_actuators_{-1, -1};  // set by the first setFingerOpening
  double finger_goal_ = 0;
  bool releasing_ = false;
  std::vector<int> object_of_geom_;  // index into instance_labels_, -1 for the robot and unnamed fixtures
  std::vector<InstanceLabel> instance_labels_;
  struct ControlledDof {
    int dof = -1;
    bool gravity_compensated = false;  // above the torso: head, arm, fingers
    double feedforward = 0;            // newtons or newton-metres against the joint's damping
  };
  std::vector<ControlledDof> controlled_;  // every actuated joint's
  std::vector<int> controlled_of_actuator_;
};

}  // namespace grab_tamp::sim
