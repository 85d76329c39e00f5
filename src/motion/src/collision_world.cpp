#include "grab_tamp/motion/collision_world.h"

#include <algorithm>

#include "grab_tamp/motion/motion_error.h"

namespace grab_tamp::motion {
namespace {

using Shape = std::shared_ptr<fcl::CollisionGeometryd>;

Shape meshShape(const mjModel* m, int mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices;
  std::vector<fcl::Triangle> triangles;
  for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
    const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
    vertices.emplace_back(p[0], p[1], p[2]);
  }
  for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
    const int* t = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + f);
    triangles.emplace_back(t[0], t[1], t[2]);
  }
  bvh->beginModel();
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  return bvh;
}

// The FCL shape of a geom, grown by `margin`; nullptr for planes (the floor
// is below everything the robot moves) and types FCL has no shape for.
Shape shapeOf(const mjModel* m, int geom, double margin) {
  const mjtNum* size = m->geom_size + 3 * geom;
  switch (m->geom_type[geom]) {
    case mjGEOM_BOX: return std::make_shared<fcl::Boxd>(2 * (size[0] + margin), 2 * (size[1] + margin), 2 * (size[2] + margin));
    case mjGEOM_SPHERE: return std::make_shared<fcl::Sphered>(size[0] + margin);
    case mjGEOM_CAPSULE: return std::make_shared<fcl::Capsuled>(size[0] + margin, 2 * size[1]);
    case mjGEOM_CYLINDER: return std::make_shared<fcl::Cylinderd>(size[0] + margin, 2 * (size[1] + margin));
    case mjGEOM_ELLIPSOID: return std::make_shared<fcl::Sphered>(std::max({size[0], size[1], size[2]}) + margin);
    case mjGEOM_MESH: return meshShape(m, m->geom_dataid[geom]);
    default: return nullptr;
  }
}

bool inSubtree(const mjModel* m, int body, int root) {
  for (; body > 0; body = m->body_parentid[body])
    if (body == root) return true;
  return body == root;
}

fcl::Transform3d poseOf(const mjData* d, int geom) { return poseFromMujoco(d->geom_xpos + 3 * geom, d->geom_xmat + 9 * geom); }

fcl::Transform3d bodyPose(const mjData* d, int body) { return poseFromMujoco(d->xpos + 3 * body, d->xmat + 9 * body); }

int geomOf(const void* user_data) { return static_cast<int>(reinterpret_cast<intptr_t>(user_data)) - 1; }

struct ContactSearch {
  const std::vector<char>* allowed = nullptr;  // per geom: contacts with it do not count
  bool found = false;
  const void* first = nullptr;
  const void* second = nullptr;
};

bool stopAtFirstContact(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* context) {
  auto* search = static_cast<ContactSearch*>(context);
  const bool allowed = search->allowed && ((*search->allowed)[geomOf(a->getUserData())] || (*search->allowed)[geomOf(b->getUserData())]);
  if (!allowed && !a->isFree() && !b->isFree() && a->getUserData() != b->getUserData()) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(a, b, request, result) > 0) {
      search->found = true;
      search->first = a->getUserData();
      search->second = b->getUserData();
    }
  }
  return search->found;
}

}  // namespace

CollisionWorld::CollisionWorld(KinematicModel& kinematics, double margin)
    : kinematics_(kinematics), world_manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()), margin_(margin) {
  const mjModel* m = kinematics.model();
  const int root = mj_name2id(m, mjOBJ_BODY, kinematics.robot().root_body.c_str());
  if (root < 0) throw MotionError("the model has no body '" + kinematics.robot().root_body + "'");
  hand_body_ = m->site_bodyid[mj_name2id(m, mjOBJ_SITE, kinematics.robot().hand_site.c_str())];
  const std::vector<std::string>& arm_joints = kinematics.robot().arm_joints;
  const int first_arm_joint = arm_joints.empty() ? -1 : mj_name2id(m, mjOBJ_JOINT, arm_joints.front().c_str());
  if (first_arm_joint < 0) throw MotionError("the model has no arm joint '" + (arm_joints.empty() ? "" : arm_joints.front()) + "'");
  arm_body_ = m->jnt_bodyid[first_arm_joint];
  finger_contacts_allowed_.assign(m->ngeom, 0);
  kinematics_.forward();
  for (int geom = 0; geom < m->ngeom; ++geom) {
    const bool robot = inSubtree(m, m->geom_bodyid[geom], root);
    Shape shape = shapeOf(m, geom, robot ? margin : 0.0);
    if (!shape) continue;
    Part part{geom, m->geom_bodyid[geom], std::make_shared<fcl::CollisionObjectd>(shape, poseOf(kinematics_.data(), geom))};
    part.object->setUserData(reinterpret_cast<void*>(static_cast<intptr_t>(geom + 1)));
    (robot ? robot_ : world_).push_back(part);
  }
  for (const auto& part : world_) world_manager_->registerObject(part.object.get());
  world_manager_->setup();
  // Self-collision pairs: not one body, not parent and child or grandchild, not siblings, not touching at rest.
  const Eigen::VectorXd arm = kinematics_.arm();
  kinematics_.setArm(kinematics_.restPosture());
  placeRobot();
  for (size_t a = 0; a < robot_.size(); ++a)
    for (size_t b = a + 1; b < robot_.size(); ++b) {
      const int ba = robot_[a].body, bb = robot_[b].body;
      const int pa = m->body_parentid[ba], pb = m->body_parentid[bb];
      const bool related = ba == bb || pa == bb || pb == ba || pa == pb ||  // siblings: the two fingers
                           m->body_parentid[pa] == bb || m->body_parentid[pb] == ba;  // across one short link
      if (related) continue;
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      if (fcl::collide(robot_[a].object.get(), robot_[b].object.get(), request, result) == 0) self_pairs_.emplace_back(a, b);
    }
  kinematics_.setArm(arm);
}

void CollisionWorld::refreshWorld() {
  kinematics_.forward();
  for (auto& part : world_) {
    part.object->setTransform(poseOf(kinematics_.data(), part.geom));
    part.object->computeAABB();
  }
  world_manager_->update();
}

void CollisionWorld::placeRobot() {
  kinematics_.forward();
  const mjData* d = kinematics_.data();
  for (auto& part : robot_) {
    part.object->setTransform(poseOf(d, part.geom));
    part.object->computeAABB();
  }
  if (held_body_ < 0) return;
  const fcl::Transform3d hand = bodyPose(d, hand_body_);
  for (auto& part : held_parts_) {
    part.inflated.object->setTransform(hand * hand_to_held_ * part.offset);
    part.inflated.object->computeAABB();
  }
}

bool CollisionWorld::armInCollision(const Eigen::VectorXd& q) {
  kinematics_.setArm(q);
  return inCollision();
}

bool CollisionWorld::inCollision() { return collides(nullptr); }

std::pair<std::string, std::string> CollisionWorld::firstContact() {
  std::pair<int, int> contact{-1, -1};
  return collides(&contact) ? namesOf(contact) : std::pair<std::string, std::string>{};
}

std::pair<std::string, std::string> CollisionWorld::armLinkContact(const Eigen::VectorXd& q) {
  kinematics_.setArm(q);
  placeRobot();
  std::pair<int, int> contact{-1, -1};
  return touchesWorld(&contact, false) || touchesItself(&contact) ? namesOf(contact) : std::pair<std::string, std::string>{};
}

std::pair<std::string, std::string> CollisionWorld::namesOf(const std::pair<int, int>& contact) const {
  auto name = [&](int geom) {
    const char* text = mj_id2name(kinematics_.model(), mjOBJ_GEOM, geom);
    return text ? std::string(text) : "geom " + std::to_string(geom);
  };
  return {name(contact.first), name(contact.second)};
}

bool CollisionWorld::armTouchesItself(const Eigen::VectorXd& q) {
  kinematics_.setArm(q);
  placeRobot();
  return touchesItself(nullptr);
}

bool CollisionWorld::touchesItself(std::pair<int, int>* contact) const {
  for (const auto& [a, b] : self_pairs_) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    if (fcl::collide(robot_[a].object.get(), robot_[b].object.get(), request, result) > 0) {
      if (contact) *contact = {robot_[a].geom, robot_[b].geom};
      return true;
    }
  }
  return false;
}

bool CollisionWorld::collides(std::pair<int, int>* contact) {
  placeRobot();
  return touchesWorld(contact, true) || touchesItself(contact);
}

bool CollisionWorld::touchesWorld(std::pair<int, int>* contact, bool hand_too) {
  const auto touches = [&](const Part& part) {
    ContactSearch search;
    if (isFinger(part) || part.body == held_body_) search.allowed = &finger_contacts_allowed_;
    world_manager_->collide(part.object.get(), &search, stopAtFirstContact);
    if (search.found && contact) {
      const int a = geomOf(search.first), b = geomOf(search.second);
      *contact = {part.geom, a == part.geom ? b : a};
    }
    return search.found;
  };
  const mjModel* m = kinematics_.model();
  for (const auto& part : robot_)
    if ((hand_too || (inSubtree(m, part.body, arm_body_) && !inSubtree(m, part.body, hand_body_))) && touches(part)) return true;
  if (!hand_too) return false;
  for (const auto& part : held_parts_)  // what the hand carries moves with the robot
    if (touches(part.inflated)) return true;
  return false;
}

void CollisionWorld::ignoreObjectsIn(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents) {
  const mjModel* m = kinematics_.model();
  const mjData* d = kinematics_.data();
  restoreIgnored();
  std::vector<int> bodies;
  for (int body = 1; body < m->nbody; ++body) {
    const bool free = m->body_jntnum[body] == 1 && m->jnt_type[m->body_jntadr[body]] == mjJNT_FREE;
    const Eigen::Vector3d offset = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) - centre;
    // Not the held object: it moves with the hand, out of the world manager already.
    if (free && body != held_body_ && (offset.cwiseAbs().array() <= half_extents.array()).all()) bodies.push_back(body);
  }
  for (size_t i = 0; i < world_.size(); ++i)
    if (std::find(bodies.begin(), bodies.end(), world_[i].body) != bodies.end()) {
      ignored_parts_.push_back(i);
      world_manager_->unregisterObject(world_[i].object.get());
    }
  world_manager_->update();
  const fcl::AABBd zone(centre - half_extents, centre + half_extents);
  for (const auto& part : world_) finger_contacts_allowed_[part.geom] = part.object->getAABB().overlap(zone);
}

void CollisionWorld::restoreIgnored() {
  for (size_t index : ignored_parts_) world_manager_->registerObject(world_[index].object.get());
  if (!ignored_parts_.empty()) world_manager_->update();
  ignored_parts_.clear();
  std::fill(finger_contacts_allowed_.begin(), finger_contacts_allowed_.end(), 0);
}

bool CollisionWorld::isFinger(const Part& part) const {
  return kinematics_.model()->body_parentid[part.body] == hand_body_;
}

void CollisionWorld::attach(const std::string& object) {
  const mjModel* m = kinematics_.model();
  const int body = mj_name2id(m, mjOBJ_BODY, object.c_str());
  if (body < 0) throw MotionError("the model has no object '" + object + "' to attach");
  restoreIgnored();
  kinematics_.forward();
  const mjData* d = kinematics_.data();
  const fcl::Transform3d held = bodyPose(d, body);
  hand_to_held_ = bodyPose(d, hand_body_).inverse() * held;
  held_parts_.clear();
  for (size_t i = 0; i < world_.size(); ++i)
    if (world_[i].body == body) {
      const Part& part = world_[i];
      Part inflated{part.geom, part.body, std::make_shared<fcl::CollisionObjectd>(shapeOf(m, part.geom, margin_))};
      inflated.object->setUserData(part.object->getUserData());
      held_parts_.push_back({i, inflated, held.inverse() * poseOf(d, part.geom)});
      world_manager_->unregisterObject(part.object.get());  // it moves with the hand, not with the world
    }
  world_manager_->update();
  held_body_ = body;
  held_name_ = object;
}

void CollisionWorld::detach() {
  restoreIgnored();
  for (const auto& part : held_parts_) world_manager_->registerObject(world_[part.index].object.get());
  held_body_ = -1;
  held_name_.clear();
  held_parts_.clear();
  refreshWorld();
}

}  // namespace grab_tamp::motion
