#pragma once
// Scenes as data. A domain (scenes/<domain>/domain.yaml) names its fixtures
// MJCF, cameras and inspectable regions; a variant
// (scenes/<domain>/variants/<id>.yaml) places objects with real geometry in
// those regions and states its ground truth. One composer turns a variant
// and a seed into a MuJoCo model: no MJCF is written by hand per variant.
#include <map>
#include <string>
#include <vector>

#include "grab_tamp/core/document.h"
#include "grab_tamp/core/region_volume.h"
#include "grab_tamp/sim/mujoco_model.h"

namespace grab_tamp::sim {

// The MuJoCo geom group of the objects' visible geoms; the robot and the
// fixtures (the map) are in group 0.
inline constexpr int kObjectGeomGroup = 1;

// The robot's own camera, on its pan/tilt head: the closer look's sensor,
// with this many times the scene cameras' resolution along each axis.
inline constexpr const char* kHeadCamera = "head_camera";
inline constexpr int kHeadCameraScale = 2;

struct RegionSpec {
  std::string id, kind, site;
  std::string joint;    // the articulation that opens it; empty for open surfaces
  double open = 0.0;    // joint position when open
  double area[2] = {0, 0};  // half extents (x, y) of where objects may stand
  double height = 0.25;     // how far above its floor something still counts as in it
  // The fixture this region is the top of (a workbench), which a detector
  // can see as an object: its category, and the prefix of its geoms' names.
  std::string fixture_category, fixture_geoms;

  // Its volume when the floor site is at `site` (world frame).
  core::RegionVolume volumeAt(const double site[3]) const;
};

struct SceneDomain {
  std::string name, dir, fixtures;
  int width = 640, height = 480;
  std::vector<std::string> cameras;
  std::vector<RegionSpec> regions;

  const RegionSpec* findRegion(const std::string& id) const;
  // Throws core::InputError naming the file and field.
  static SceneDomain load(const std::string& scenes_dir, const std::string& name);
};

struct ObjectSpec {
  std::string id, category, shape, region;
  std::string on;                       // another object it stands on (a table); its region is then that object's
  double x = 0, y = 0, yaw = 0;         // in the region's frame, metres and radians
  std::map<std::string, double> size;   // shape parameters (metres)
  std::string tip;                      // drivers and screws: phillips, flat
  std::vector<std::string> contains;    // what a source holds at the start (coffee, water, soup)
  std::vector<double> rgba{0.8, 0.8, 0.8, 1.0};
};

struct Variant {
  std::string id, domain, source;
  bool feasible = true;
  std::string infeasible_kind;  // absent | incompatible | conflict
  std::string reason;
  // What an infeasible variant's trial must end in, and what its reason must name
  // (role instances, predicates), so that it is refused for its stated cause.
  std::string expected_outcome;
  std::vector<std::string> expected_names;
  double jitter_position = 0.0, jitter_yaw = 0.0;
  std::vector<ObjectSpec> objects;
  core::Json goals;  // the evaluator's goal atoms, over places and people

  const ObjectSpec* findObject(const std::string& id) const;
  static Variant load(const std::string& path, const SceneDomain& domain);
  // A variant from its parsed file; `path` names it in errors and gives its id.
  static Variant fromDocument(const core::Json& document, const std::string& path, const SceneDomain& domain);
};

// A variant's file: `variant` is a path when it names a .yaml file, else the
// stem of one in scenes_dir/domain/variants.
std::string variantPath(const std::string& scenes_dir, const std::string& domain, const std::string& variant);

// The variants of a domain, sorted by id.
std::vector<std::string> variantPaths(const std::string& scenes_dir, const std::string& domain);

struct ComposedScene {
  std::string mjcf;      // the composed main file, for a person to inspect
  ModelPtr model;
};

// Places every object at its region (seeded pose jitter within the variant's
// bounds) and compiles robot + fixtures + objects. Throws SimError.
ComposedScene composeScene(const std::string& scenes_dir, const SceneDomain& domain, const Variant& variant, unsigned seed);

// The size an object is made to fit by, as a fine-grained classifier reads it:
// a screw's shank diameter, a workpiece's hole; 0 for the other shapes.
double nominalSize(const ObjectSpec& object);

// The robot body that holds grasped objects, and each movable object's weld to it.
inline const char* const kHandBody = "wrist_yaw";
std::string graspWeldName(const std::string& object);

// The object a geom belongs to ("cup_1" for geom "cup_1/wall3"), or "".
std::string objectOfGeom(const mjModel* model, int geom);

}  // namespace grab_tamp::sim
