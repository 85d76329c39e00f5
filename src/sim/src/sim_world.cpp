#include "grab_tamp/sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace grab_tamp::sim {
namespace {

constexpr double kFingerSpeed = 0.1;  // m/s of each finger
constexpr double kSettleSeconds = 0.5;
constexpr double kOpenSeconds = 0.6;
constexpr double kAtTarget = 0.05;  // an articulation this fraction of its opening from a position stands there

const RegionSpec& requireRegion(const SceneDomain& domain, const std::string& id) {
  const RegionSpec* region = domain.findRegion(id);
  if (!region) throw SimError("there is no region '" + id + "' in " + domain.name);
  return *region;
}

bool stands(const RegionSpec& region, double position, double at) {
  return std::abs(position - at) < kAtTarget * std::abs(region.open);
}

SceneDomain domainWithImageSize(const std::string& scenes_dir, const std::string& name, int width, int height) {
  SceneDomain domain = SceneDomain::load(scenes_dir, name);
  if (width > 0 && height > 0) {
    domain.width = width;
    domain.height = height;
  }
  return domain;
}

}  // namespace

SimWorld::SimWorld(const std::string& scenes_dir, const std::string& domain, const std::string& variant, unsigned seed,
                   int width, int height)
    : domain_(domainWithImageSize(scenes_dir, domain, width, height)),
      variant_(Variant::load(variantPath(scenes_dir, domain, variant), domain_)),
      scene_(composeScene(scenes_dir, domain_, variant_, seed)),
      data_(mj_makeData(scene_.model.get())),
      object_of_geom_(model()->ngeom, -1) {
  labelInstances();
  const int torso = requireId(model(), mjOBJ_BODY, "torso");
  controlled_of_actuator_.assign(model()->nu, -1);
  for (int actuator = 0; actuator < model()->nu; ++actuator) {
    if (model()->actuator_trntype[actuator] != mjTRN_JOINT) continue;
    const int joint = model()->actuator_trnid[2 * actuator];
    ControlledDof controlled;
    controlled.dof = model()->jnt_dofadr[joint];
    for (int body = model()->jnt_bodyid[joint]; body > 0; body = model()->body_parentid[body])
      controlled.gravity_compensated = controlled.gravity_compensated || body == torso;
    controlled_of_actuator_[actuator] = static_cast<int>(controlled_.size());
    controlled_.push_back(controlled);
  }
  goHome(scenes_dir + "/robot/home.yaml");
  mj_forward(model(), data());
  step(kSettleSeconds);
}

void SimWorld::setFingerOpening(double width) {
  finger_goal_ = width / 2;
  if (finger_actuators_[0] < 0) {
    finger_actuators_ = {requireId(model(), mjOBJ_ACTUATOR, "finger_left"), requireId(model(), mjOBJ_ACTUATOR, "finger_right")};
    for (int actuator : finger_actuators_) data_->ctrl[actuator] = jointPosition(mj_id2name(model(), mjOBJ_ACTUATOR, actuator));
  }
}

// A gripper closes at a limited speed: pads that jumped to their target
// would tunnel through a thin wall before its contact could stop them.
void SimWorld::approachFingerOpening(double seconds) {
  if (finger_actuators_[0] < 0) return;
  for (int actuator : finger_actuators_) {
    mjtNum& target = data_->ctrl[actuator];
    const double step = kFingerSpeed * seconds;
    target += std::clamp(finger_goal_ - target, -step, step);
  }
}

void SimWorld::goHome(const std::string& path) {
  const core::Json home = core::loadDocument(path);
  if (!home.is_object()) throw core::InputError({path + ": must map robot joints to positions"});
  std::vector<std::string> joints;
  std::vector<double> positions;
  for (const auto& [joint, position] : home.items()) {
    if (!position.is_number()) throw core::InputError({path + ": " + joint + ": must be a number (radians or metres)"});
    const int id = mj_name2id(model(), mjOBJ_JOINT, joint.c_str());
    if (id < 0) throw core::InputError({path + ": " + joint + ": the robot has no such joint"});
    data_->qpos[model()->jnt_qposadr[id]] = position.get<double>();
    joints.push_back(joint);
    positions.push_back(position.get<double>());
  }
  setJointTargets(joints, positions);
}

void SimWorld::step(double seconds) {
  const int steps = static_cast<int>(std::ceil(seconds / model()->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    // The arm's controller compensates gravity, as a real one does: the
    // position actuators then track instead of sagging under the links' weight.
    for (const auto& controlled : controlled_)
      data_->qfrc_applied[controlled.dof] =
          (controlled.gravity_compensated ? data_->qfrc_bias[controlled.dof] : 0.0) + controlled.feedforward;
    approachFingerOpening(model()->opt.timestep);
    if (releasing_ && !padContacts().count(held_)) detach();
    // It knows its payload too: a held object's weight is carried, not left to sag the arm.
    if (held_body_ >= 0) data_->xfrc_applied[6 * held_body_ + 2] = -model()->body_mass[held_body_] * model()->opt.gravity[2];
    mj_step(model(), data());
  }
}

double SimWorld::jointPosition(const std::string& joint) const {
  return data_->qpos[model()->jnt_qposadr[requireId(model(), mjOBJ_JOINT, joint)]];
}

bool SimWorld::isOpen(const std::string& id) const {
  const RegionSpec& region = requireRegion(domain_, id);
  return region.joint.empty() || stands(region, jointPosition(region.joint), region.open);
}

// The free objects whose centre is above the region's floor, within its area.
std::vector<int> SimWorld::objectsIn(const RegionSpec& region) {
  const double* site = data_->site_xpos + 3 * requireId(model(), mjOBJ_SITE, region.site);
  std::vector<int> bodies;
  for (const auto& object : variant_.objects) {
    const int body = requireId(model(), mjOBJ_BODY, object.id);
    const double* p = data_->xpos + 3 * body;
    const bool inside = region.volumeAt(site).contains({p[0], p[1], p[2]}, 0.05);
    if (inside && model()->body_jntnum[body] == 1 && model()->jnt_type[model()->body_jntadr[body]] == mjJNT_FREE)
      bodies.push_back(body);
  }
  return bodies;
}

void SimWorld::openRegion(const std::string& id) { driveRegion(id, true); }

void SimWorld::closeRegion(const std::string& id) { driveRegion(id, false); }

void SimWorld::driveRegion(const std::string& id, bool open) {
  const RegionSpec& region = requireRegion(domain_, id);
  if (region.joint.empty()) return;
  const int joint = requireId(model(), mjOBJ_JOINT, region.joint);
  const int address = model()->jnt_qposadr[joint];
  const double target = open ? region.open : model()->qpos0[address];
  if (stands(region, data_->qpos[address], target)) return;
  const bool slides = model()->jnt_type[joint] == mjJNT_SLIDE;
  const std::vector<int> carried = slides ? objectsIn(region) : std::vector<int>{};
  const double* axis = data_->xaxis + 3 * joint;  // world frame
  const double world_axis[3] = {axis[0], axis[1], axis[2]};
  const int steps = static_cast<int>(kOpenSeconds / model()->opt.timestep);
  const double start = data_->qpos[address], delta = (target - start) / steps;
  for (int i = 0; i < steps; ++i) {
    data_->qpos[address] += delta;
    data_->qvel[model()->jnt_dofadr[joint]] = 0;
    for (int body : carried) {  // a drawer's contents move with it, as if by friction
      const int free = model()->jnt_qposadr[model()->body_jntadr[body]];
      for (int k = 0; k < 3; ++k) data_->qpos[free + k] += delta * world_axis[k];
    }
    mj_step(model(), data());
  }
  // At rest where it was driven: a door that arrives moving bounces off its frame.
  data_->qpos[address] = target;
  data_->qvel[model()->jnt_dofadr[joint]] = 0;
  scene_.model->qpos_spring[address] = target;  // the articulation's spring now holds it there
  step(kSettleSeconds);
}

void SimWorld::setJointTargets(const std::vector<std::string>& joints, const std::vector<double>& positions,
                               const std::vector<double>& velocities) {
  if (joints.size() != positions.size())
    throw SimError(std::to_string(joints.size()) + " joint names but " + std::to_string(positions.size()) + " positions");
  if (!velocities.empty() && velocities.size() != joints.size())
    throw SimError(std::to_string(joints.size()) + " joint names but " + std::to_string(velocities.size()) + " velocities");
  for (size_t i = 0; i < joints.size(); ++i) {
    const int actuator = requireId(model(), mjOBJ_ACTUATOR, joints[i]);
    data_->ctrl[actuator] = positions[i];
    if (const int controlled = controlled_of_actuator_[actuator]; controlled >= 0) {
      ControlledDof& dof = controlled_[controlled];
      dof.feedforward = velocities.empty() ? 0.0 : model()->dof_damping[dof.dof] * velocities[i];
    }
  }
}

// Free objects touching the finger pads: bit 1 the left pad, bit 2 the right one.
std::map<std::string, int> SimWorld::padContacts() const {
  const int left = requireId(model(), mjOBJ_GEOM, "finger_left_pad"), right = requireId(model(), mjOBJ_GEOM, "finger_right_pad");
  std::map<std::string, int> touching;
  for (int c = 0; c < data_->ncon; ++c) {
    const mjContact& contact = data_->contact[c];
    for (const auto& [pad, other] : {std::pair{contact.geom1, contact.geom2}, std::pair{contact.geom2, contact.geom1}}) {
      const int side = pad == left ? 1 : pad == right ? 2 : 0;
      const std::string object = objectOfGeom(model(), other);
      const bool graspable = !object.empty() && mj_name2id(model(), mjOBJ_EQUALITY, graspWeldName(object).c_str()) >= 0;
      if (side && graspable) touching[object] |= side;  // not the table the pads press on
    }
  }
  return touching;
}

std::string SimWorld::objectBetweenFingers() const {
  for (const auto& [object, sides] : padContacts())
    if (sides == 3) return object;
  return "";
}

void SimWorld::attach(const std::string& object) {
  detach();
  const int weld = requireId(model(), mjOBJ_EQUALITY, graspWeldName(object));
  const int hand = requireId(model(), mjOBJ_BODY, kHandBody), body = requireId(model(), mjOBJ_BODY, object);
  // MuJoCo 2.2 has no mjData.eq_active: the weld's relative pose goes into
  // eq_data (anchor 0-2, relpos 3-5, relquat 6-9) and the model switches it on.
  mjtNum* relpose = scene_.model->eq_data + mjNEQDATA * weld;
  mjtNum offset[3], hand_inverse[4];
  mju_sub3(offset, data_->xpos + 3 * body, data_->xpos + 3 * hand);
  mju_negQuat(hand_inverse, data_->xquat + 4 * hand);
  mju_rotVecQuat(relpose + 3, offset, hand_inverse);
  mju_mulQuat(relpose + 6, hand_inverse, data_->xquat + 4 * body);
  mju_zero3(relpose);
  scene_.model->eq_active[weld] = 1;
  held_ = object;
  held_body_ = body;
}

void SimWorld::release(double width) {
  setFingerOpening(width);
  releasing_ = !held_.empty();
}

void SimWorld::detach() {
  releasing_ = false;
  if (held_.empty()) return;
  scene_.model->eq_active[requireId(model(), mjOBJ_EQUALITY, graspWeldName(held_))] = 0;
  mju_zero(data_->xfrc_applied + 6 * held_body_, 6);
  held_.clear();
  held_body_ = -1;
}

std::vector<CameraImages> SimWorld::renderViews() {
  std::vector<CameraImages> views;
  for (const auto& camera : domain_.cameras) views.push_back(render(camera));
  return views;
}

OffscreenRenderer& SimWorld::renderer() {
  if (!renderer_)
    renderer_ = std::make_unique<OffscreenRenderer>(model(), kHeadCameraScale * domain_.width, kHeadCameraScale * domain_.height);
  return *renderer_;
}

std::pair<int, int> SimWorld::imageSize(const std::string& camera) const {
  const int scale = camera == kHeadCamera ? kHeadCameraScale : 1;
  return {scale * domain_.width, scale * domain_.height};
}

CameraImages SimWorld::render(const std::string& camera) {
  const auto [width, height] = imageSize(camera);
  return renderer().render(data(), camera, width, height);
}

CameraImages SimWorld::preview(const std::string& camera, double scale) {
  const auto [width, height] = imageSize(camera);
  return renderer().renderColour(data(), camera, static_cast<int>(std::lround(scale * width)),
                                 static_cast<int>(std::lround(scale * height)));
}

Pose SimWorld::opticalFrame(const std::string& camera) const {
  const int id = requireId(model(), mjOBJ_CAMERA, camera);
  Pose pose;
  mjtNum mujoco_quat[4];
  mju_mat2Quat(mujoco_quat, data_->cam_xmat + 9 * id);
  // A MuJoCo camera looks along its -z with y up: a half turn about x away.
  const mjtNum half_turn_about_x[4] = {0, 1, 0, 0};
  mju_mulQuat(pose.quaternion, mujoco_quat, half_turn_about_x);
  mju_copy3(pose.position, data_->cam_xpos + 3 * id);
  return pose;
}

void SimWorld::labelInstances() {
  for (const auto& object : variant_.objects) {
    const auto tip = object.size.find("tip_size");
    instance_labels_.push_back({object.category, object.tip, tip == object.size.end() ? 0.0 : tip->second, nominalSize(object)});
  }
  for (int geom = 0; geom < model()->ngeom; ++geom) {
    const std::string object = objectOfGeom(model(), geom);
    for (size_t i = 0; i < variant_.objects.size() && !object.empty(); ++i)
      if (variant_.objects[i].id == object) object_of_geom_[geom] = static_cast<int>(i);
  }
  for (const auto& region : domain_.regions) {
    if (region.fixture_category.empty()) continue;
    const int instance = static_cast<int>(instance_labels_.size());
    instance_labels_.push_back({region.fixture_category, "", 0.0, 0.0});
    for (int geom = 0; geom < model()->ngeom; ++geom) {
      const char* name = mj_id2name(model(), mjOBJ_GEOM, geom);
      if (name && std::string(name).rfind(region.fixture_geoms, 0) == 0) object_of_geom_[geom] = instance;
    }
  }
}

std::vector<int> SimWorld::instanceImage(const CameraImages& images) const {
  std::vector<int> instances(images.geom.size(), -1);
  for (size_t i = 0; i < images.geom.size(); ++i)
    if (images.geom[i] >= 0) instances[i] = object_of_geom_[images.geom[i]];
  return instances;
}

void addDepthNoise(CameraImages& images, double stddev, std::mt19937& rng) {
  if (stddev <= 0) return;
  std::normal_distribution<float> noise(0.0f, static_cast<float>(stddev));
  for (float& depth : images.depth)
    if (depth > 0.0f) depth += noise(rng);
}

}  // namespace grab_tamp::sim
