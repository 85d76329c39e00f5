#include "grab_tamp/sim/robot_links.h"

#include <algorithm>

namespace grab_tamp::sim {
namespace {

// Bodies whose chain of parents reaches `root`, in MuJoCo's order (parents first).
std::vector<int> bodiesBelow(const mjModel* model, int root) {
  std::vector<int> bodies;
  for (int body = 0; body < model->nbody; ++body) {
    int ancestor = body;
    while (ancestor != root && ancestor != 0) ancestor = model->body_parentid[ancestor];
    if (ancestor == root) bodies.push_back(body);
  }
  return bodies;
}

std::string frameOf(const mjModel* model, int body, int root) {
  return body == root ? kRobotRootFrame : mj_id2name(model, mjOBJ_BODY, body);
}

}  // namespace

std::vector<RobotLink> robotLinks(const mjModel* model, const mjData* data, const std::string& root_body) {
  const int root = requireId(model, mjOBJ_BODY, root_body);
  std::vector<RobotLink> links;
  for (const int body : bodiesBelow(model, root)) {
    RobotLink link;
    link.frame = frameOf(model, body, root);
    const int parent = model->body_parentid[body];
    if (body == root) {
      link.parent = "world";
      mju_copy3(link.in_parent.position, data->xpos + 3 * body);
      mju_copy4(link.in_parent.quaternion, data->xquat + 4 * body);
    } else {
      link.parent = frameOf(model, parent, root);
      mjtNum world_in_parent_pos[3], world_in_parent_quat[4];
      mju_negPose(world_in_parent_pos, world_in_parent_quat, data->xpos + 3 * parent, data->xquat + 4 * parent);
      mju_mulPose(link.in_parent.position, link.in_parent.quaternion, world_in_parent_pos, world_in_parent_quat,
                  data->xpos + 3 * body, data->xquat + 4 * body);
    }
    links.push_back(link);
  }
  return links;
}

std::vector<LinkShape> robotShapes(const mjModel* model, const std::string& root_body) {
  const int root = requireId(model, mjOBJ_BODY, root_body);
  const std::vector<int> bodies = bodiesBelow(model, root);
  std::vector<LinkShape> shapes;
  for (int geom = 0; geom < model->ngeom; ++geom) {
    const int body = model->geom_bodyid[geom];
    if (std::find(bodies.begin(), bodies.end(), body) == bodies.end()) continue;
    LinkShape shape;
    switch (model->geom_type[geom]) {
      case mjGEOM_BOX: shape.type = ShapeType::Box; break;
      case mjGEOM_CYLINDER: shape.type = ShapeType::Cylinder; break;
      case mjGEOM_SPHERE: shape.type = ShapeType::Sphere; break;
      case mjGEOM_CAPSULE: shape.type = ShapeType::Capsule; break;
      default: continue;
    }
    shape.frame = frameOf(model, body, root);
    mju_copy3(shape.half_extents, model->geom_size + 3 * geom);
    mju_copy3(shape.in_link.position, model->geom_pos + 3 * geom);
    mju_copy4(shape.in_link.quaternion, model->geom_quat + 4 * geom);
    std::copy_n(model->geom_rgba + 4 * geom, 4, shape.rgba);
    shapes.push_back(shape);
  }
  return shapes;
}

}  // namespace grab_tamp::sim
