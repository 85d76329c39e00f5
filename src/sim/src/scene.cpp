#include "grab_tamp/sim/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>

#include "grab_tamp/core/text.h"

namespace grab_tamp::sim {
namespace {

using core::Diagnostics;
using core::FieldReader;
using core::Json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kCountersink = 0.008;  // a workpiece's hole widens by this much each side at the top, over as much depth

// The size parameters each shape needs (and the optional ones with defaults).
const std::map<std::string, std::vector<std::string>>& shapeParameters() {
  static const std::map<std::string, std::vector<std::string>> parameters = {
      {"vessel", {"radius", "height", "depth"}},    {"stick", {"length", "width", "thickness"}},
      {"block", {"length", "width", "height"}},     {"disc", {"radius", "thickness"}},
      {"table", {"length", "width", "height"}},     {"seat", {"length", "width", "height"}},
      {"driver", {"length", "handle_radius", "shaft_radius", "tip_size"}},
      {"screw", {"length", "shank_radius", "head_radius", "tip_size"}},
      {"workpiece", {"length", "width", "height", "hole"}}};
  return parameters;
}

std::string fmt(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

std::string vec(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : " ") + fmt(v);
  return text;
}

// MJCF for one object's geoms, in the object's frame (z = 0 is where it
// stands). Their visible geoms are in group 1 (kObjectGeomGroup), apart from
// the robot and the fixtures in group 0: the map a robot is given.
class ShapeWriter {
 public:
  explicit ShapeWriter(const ObjectSpec& object) : object_(object), rgba_(rgbaOf(object)) {}

  std::string geoms() {
    const std::string& shape = object_.shape;
    if (shape == "vessel") vessel();
    else if (shape == "stick") box(s("length") / 2, s("width") / 2, s("thickness") / 2, 0, 0, s("thickness") / 2);
    else if (shape == "block") box(s("length") / 2, s("width") / 2, s("height") / 2, 0, 0, s("height") / 2);
    else if (shape == "disc") flatCylinder(s("radius"), s("thickness") / 2, s("thickness") / 2);
    else if (shape == "table") table();
    else if (shape == "seat") seat();
    else if (shape == "driver") driver();
    else if (shape == "screw") screw();
    else if (shape == "workpiece") workpiece();
    return text_;
  }

 private:
  double s(const std::string& key) const { return object_.size.at(key); }
  double s(const std::string& key, double fallback) const {
    const auto found = object_.size.find(key);
    return found == object_.size.end() ? fallback : found->second;
  }
  static std::string rgbaOf(const ObjectSpec& object) {
    std::string text;
    for (double c : object.rgba) text += (text.empty() ? "" : " ") + fmt(c);
    return text;
  }
  std::string name() { return object_.id + "/" + std::to_string(parts_++); }
  inline static const std::string kGroup = " group=\"" + std::to_string(kObjectGeomGroup) + "\"";

  void box(double hx, double hy, double hz, double x, double y, double z, double yaw = 0) {
    tilted(hx, hy, hz, x, y, z, "0 0 " + fmt(yaw));
  }
  void tilted(double hx, double hy, double hz, double x, double y, double z, const std::string& euler) {
    text_ += "<geom name=\"" + name() + "\" type=\"box\" size=\"" + vec({hx, hy, hz}) + "\" pos=\"" + vec({x, y, z}) +
             "\" euler=\"" + euler + "\"" + contact_ + kGroup + " rgba=\"" + rgba_ + "\"/>";
  }
  void cylinder(double radius, double half_height, double x, double y, double z, const std::string& euler = "0 0 0") {
    round("cylinder", radius, half_height, x, y, z, euler);
  }

  // `half_length` of the straight part, between the two hemispherical ends.
  void capsule(double radius, double half_length, double x, double y, double z, const std::string& euler) {
    round("capsule", radius, half_length, x, y, z, euler);
  }

  // With rolling and torsional friction (condim 6), as real parts have: an
  // ideal round part lying on a flat floor rolls on for ever.
  void round(const char* type, double radius, double half_length, double x, double y, double z, const std::string& euler) {
    text_ += "<geom name=\"" + name() + "\" type=\"" + type + "\" size=\"" + vec({radius, half_length}) + "\" pos=\"" +
             vec({x, y, z}) + "\" euler=\"" + euler + "\" condim=\"6\" friction=\"1 0.005 0.001\"" + kGroup + " rgba=\"" +
             rgba_ + "\"/>";
  }

  // Thin cylinders sink into boxes under MuJoCo's convex collision, so a flat
  // disc is drawn as a cylinder and collides as the box inscribed in it
  // (in geom group 3, which is not rendered).
  void flatCylinder(double radius, double half_height, double z) {
    text_ += "<geom name=\"" + name() + "\" type=\"cylinder\" size=\"" + vec({radius, half_height}) + "\" pos=\"" +
             vec({0, 0, z}) + "\" contype=\"0\" conaffinity=\"0\"" + kGroup + " rgba=\"" + rgba_ + "\"/>";
    text_ += "<geom name=\"" + name() + "\" type=\"box\" group=\"3\" size=\"" + vec({0.7 * radius, 0.7 * radius, half_height}) +
             "\" pos=\"" + vec({0, 0, z}) + "\" rgba=\"0 0 0 0\"/>";
  }

  // A true cavity: a solid bottom and a ring of wall segments around the opening.
  void vessel() {
    const double radius = s("radius"), height = s("height"), depth = s("depth"), wall = s("wall", 0.004);
    const double bottom = height - depth;
    flatCylinder(radius, bottom / 2, bottom / 2);
    constexpr int kSegments = 16;
    const double half_chord = radius * std::sin(kPi / kSegments) * 1.08;
    for (int i = 0; i < kSegments; ++i) {
      const double angle = 2 * kPi * i / kSegments;
      const double r = radius - wall / 2;
      box(wall / 2, half_chord, depth / 2, r * std::cos(angle), r * std::sin(angle), bottom + depth / 2, angle);
    }
  }

  void table() {
    const double length = s("length"), width = s("width"), height = s("height"), top = 0.02, leg = 0.025;
    box(length / 2, width / 2, top / 2, 0, 0, height - top / 2);
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        box(leg, leg, (height - top) / 2, sx * (length / 2 - leg), sy * (width / 2 - leg), (height - top) / 2);
  }

  void seat() {
    const double length = s("length"), width = s("width"), height = s("height");
    box(length / 2, width / 2, height / 2, 0, 0, height / 2);
    box(0.05, width / 2, 0.25, -length / 2 + 0.05, 0, height + 0.25);  // the backrest, at -x
  }

  // Lying along +x: handle, shaft, and the tip at the far end. Capsules, as
  // handles are rounded: a lying cylinder's single convex contact jitters and
  // the driver creeps across (and off) a bench over a minute of simulation.
  void driver() {
    const double length = s("length"), handle = s("handle_radius"), shaft = s("shaft_radius");
    const double handle_length = 0.45 * length, shaft_length = length - handle_length;
    capsule(handle, handle_length / 2 - handle, handle_length / 2, 0, handle, "0 1.5708 0");
    capsule(shaft, shaft_length / 2 - shaft, handle_length + shaft_length / 2, 0, handle, "0 1.5708 0");
  }

  // Standing: the shank below, the head (with its recess type in `tip`) on top.
  void screw() {
    const double length = s("length"), shank = s("shank_radius"), head = s("head_radius"), head_height = 0.003;
    cylinder(shank, (length - head_height) / 2, 0, 0, (length - head_height) / 2);
    cylinder(head, head_height / 2, 0, 0, length - head_height / 2);
  }

  // A block with a square hole through its top (the marked fastening
  // target), countersunk: four faces at 45 degrees lead a shank that comes
  // down off the hole's centre by up to kCountersink into it. The faces are
  // smooth metal (a screw's tip slides down a 45-degree face only with a
  // friction below 1), and its contacts stiff: under MuJoCo's default soft
  // contact a screw head that lands at half a metre per second sinks through
  // a few millimetres of countersink into the hole. Thick slabs keep the way
  // out of a contact through their face, not through their far side.
  void workpiece() {
    const double height = s("height"), hole = s("hole"), sink = kCountersink;
    contact_ = " priority=\"1\" friction=\"0.2 0.005 0.0001\" solref=\"0.004 1\"";
    around(hole, 0, height - sink);
    around(hole + 2 * sink, height - sink, height);
    // Each face a slab whose inner side runs from the hole's edge `sink` below
    // the top out to `sink` beyond it at the top; the slabs overlap in the corners.
    const double half_thickness = sink, half_slope = sink / std::sqrt(2.0);
    const double across = hole / 2 + sink, out = hole / 2 + sink / 2 + half_thickness / std::sqrt(2.0);
    const double z = height - sink / 2 - half_thickness / std::sqrt(2.0);
    for (double side : {-1.0, 1.0}) {
      tilted(half_thickness, across, half_slope, side * out, 0, z, "0 " + fmt(side * kPi / 4) + " 0");
      tilted(across, half_thickness, half_slope, 0, side * out, z, fmt(-side * kPi / 4) + " 0 0");
    }
  }

  // Four boxes round a square opening `side` wide through the object's footprint, from z0 to z1.
  void around(double side, double z0, double z1) {
    const double length = s("length"), width = s("width"), half_z = (z1 - z0) / 2, z = (z0 + z1) / 2;
    const double side_x = (length - side) / 4, side_y = (width - side) / 4;
    for (double sign : {-1.0, 1.0}) {
      box(side_x, width / 2, half_z, sign * (side / 2 + side_x), 0, z);
      box(side / 2, side_y, half_z, 0, sign * (side / 2 + side_y), z);
    }
  }

  const ObjectSpec& object_;
  std::string rgba_, text_;
  std::string contact_;  // the boxes' contact attributes, where an object's differ from MuJoCo's defaults
  int parts_ = 0;
};

bool movable(const ObjectSpec& object) { return object.shape != "table" && object.shape != "seat" && object.shape != "workpiece"; }

std::string readDomainFile(const SceneDomain& domain, const std::string& file) { return core::readTextFile(domain.dir + "/" + file); }

// The scene before objects: robot and fixtures, to find the regions' sites.
std::string mainFile(const SceneDomain& domain, const std::string& objects, const std::string& equality = "") {
  return "<mujoco model=\"" + domain.name + "\">\n"
         "  <compiler angle=\"radian\" autolimits=\"true\" boundinertia=\"1e-7\"/>\n"
         "  <option timestep=\"0.002\" cone=\"elliptic\"/>\n"
         "  <visual><global offwidth=\"" + std::to_string(kHeadCameraScale * domain.width) + "\" offheight=\"" +
         std::to_string(kHeadCameraScale * domain.height) +
         "\"/><quality offsamples=\"0\"/><map znear=\"0.01\"/></visual>\n"
         "  <worldbody>\n    <include file=\"robot.xml\"/>\n    <include file=\"fixtures.xml\"/>\n" + objects +
         "  </worldbody>\n  <actuator><include file=\"robot_actuators.xml\"/></actuator>\n" +
         (equality.empty() ? "" : "  <equality>\n" + equality + "  </equality>\n") + "</mujoco>\n";
}

}  // namespace

core::RegionVolume RegionSpec::volumeAt(const double site[3]) const {
  return {id, {site[0], site[1], site[2]}, area[0], area[1], height, fixture_category};
}

const RegionSpec* SceneDomain::findRegion(const std::string& id) const {
  for (const auto& region : regions)
    if (region.id == id) return &region;
  return nullptr;
}

SceneDomain SceneDomain::load(const std::string& scenes_dir, const std::string& name) {
  const std::string path = scenes_dir + "/" + name + "/domain.yaml";
  const Json document = core::loadDocument(path);
  Diagnostics diagnostics(path);
  FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"name", "fixtures", "image", "cameras", "regions"});
  SceneDomain domain;
  domain.name = root.requiredString("name");
  domain.dir = scenes_dir + "/" + name;
  domain.fixtures = root.requiredString("fixtures");
  domain.cameras = root.stringList("cameras", true);
  if (root.has("image")) {
    FieldReader image(document.at("image"), "image", diagnostics);
    image.rejectUnknownKeys({"width", "height"});
    domain.width = static_cast<int>(image.optionalInteger("width").value_or(640));
    domain.height = static_cast<int>(image.optionalInteger("height").value_or(480));
  }
  const Json* regions = root.has("regions") ? &document.at("regions") : nullptr;
  if (!regions || !regions->is_object()) diagnostics.add("regions", "must map region ids to {kind, site, area, height, joint, open, fixture}");
  diagnostics.throwIfAny();
  for (auto it = regions->begin(); it != regions->end(); ++it) {
    FieldReader entry(it.value(), core::childPath("regions", it.key()), diagnostics);
    entry.rejectUnknownKeys({"kind", "site", "area", "height", "joint", "open", "fixture"});
    RegionSpec region;
    region.id = it.key();
    region.kind = entry.requiredString("kind");
    region.site = entry.requiredString("site");
    region.joint = entry.optionalString("joint", "");
    region.open = entry.optionalNumber("open", 0.0);
    region.height = entry.optionalNumber("height", region.height);
    if (entry.has("fixture"))
      core::readSection(entry, "fixture", {"category", "geoms"}, [&](const FieldReader& fixture) {
        region.fixture_category = fixture.requiredString("category");
        region.fixture_geoms = fixture.requiredString("geoms");
      });
    const Json& area = entry.array("area", true);
    if (area.size() == 2 && area[0].is_number() && area[1].is_number()) {
      region.area[0] = area[0];
      region.area[1] = area[1];
    } else {
      diagnostics.add(core::childPath(entry.path(), "area"), "must be [half_x, half_y] in metres");
    }
    domain.regions.push_back(region);
  }
  diagnostics.throwIfAny();
  return domain;
}

const ObjectSpec* Variant::findObject(const std::string& id) const {
  for (const auto& object : objects)
    if (object.id == id) return &object;
  return nullptr;
}

namespace {

// [r, g, b, a], each in [0, 1]; `fallback` where the value is not.
std::vector<double> colourOf(const Json& value, const std::string& field, Diagnostics& diagnostics,
                             const std::vector<double>& fallback) {
  const auto unit = [](const Json& c) { return c.is_number() && c.get<double>() >= 0 && c.get<double>() <= 1; };
  if (value.is_array() && value.size() == 4 && std::all_of(value.begin(), value.end(), unit)) return value.get<std::vector<double>>();
  diagnostics.add(field, "must be [r, g, b, a], each in [0, 1]");
  return fallback;
}

}  // namespace

std::string variantPath(const std::string& scenes_dir, const std::string& domain, const std::string& variant) {
  const std::string extension = ".yaml";
  const bool is_file = variant.size() > extension.size() && core::endsWith(variant, extension);
  return is_file ? variant : scenes_dir + "/" + domain + "/variants/" + variant + extension;
}

Variant Variant::load(const std::string& path, const SceneDomain& domain) {
  return fromDocument(core::loadDocument(path), path, domain);
}

Variant Variant::fromDocument(const Json& document, const std::string& path, const SceneDomain& domain) {
  Diagnostics diagnostics(path);
  FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"domain", "description", "feasible", "infeasible", "jitter", "objects", "goals"});
  Variant variant;
  variant.source = path;
  variant.id = std::filesystem::path(path).stem().string();
  variant.domain = root.requiredString("domain");
  if (variant.domain != domain.name) diagnostics.add("domain", "is '" + variant.domain + "', not '" + domain.name + "'");
  variant.feasible = root.optionalBool("feasible", true);
  if (root.has("infeasible")) {
    FieldReader infeasible(document.at("infeasible"), "infeasible", diagnostics);
    infeasible.rejectUnknownKeys({"kind", "reason", "expect"});
    variant.infeasible_kind = infeasible.requiredString("kind");
    variant.reason = infeasible.requiredString("reason");
    const std::vector<std::string> kinds{"absent", "incompatible", "conflict"};
    if (std::find(kinds.begin(), kinds.end(), variant.infeasible_kind) == kinds.end())
      diagnostics.add("infeasible.kind", "must be absent, incompatible or conflict");
    core::readSection(infeasible, "expect", {"outcome", "names"}, [&](const FieldReader& expect) {
      variant.expected_outcome = expect.requiredString("outcome");
      variant.expected_names = expect.stringList("names", true);
      if (variant.expected_outcome != "GROUNDING_FAILURE" && variant.expected_outcome != "PLANNING_FAILURE")
        diagnostics.add("infeasible.expect.outcome", "must be GROUNDING_FAILURE or PLANNING_FAILURE");
    });
  }
  if (variant.feasible == root.has("infeasible"))
    diagnostics.add("infeasible", variant.feasible ? "given for a feasible variant" : "is required when feasible is false");
  if (root.has("jitter")) {
    FieldReader jitter(document.at("jitter"), "jitter", diagnostics);
    jitter.rejectUnknownKeys({"position", "yaw"});
    variant.jitter_position = jitter.optionalNumber("position", 0.0);
    variant.jitter_yaw = jitter.optionalNumber("yaw", 0.0);
  }
  const Json& objects = root.array("objects", true);
  for (size_t i = 0; i < objects.size(); ++i) {
    const std::string field = core::indexPath("objects", i);
    FieldReader entry(objects[i], field, diagnostics);
    entry.rejectUnknownKeys({"id", "category", "shape", "region", "on", "at", "yaw", "size", "tip", "contains", "rgba"});
    ObjectSpec object;
    object.id = entry.requiredString("id");
    object.category = entry.requiredString("category");
    object.shape = entry.requiredString("shape");
    object.on = entry.optionalString("on", "");
    if (object.on.empty()) {
      object.region = entry.requiredString("region");
    } else if (const ObjectSpec* support = variant.findObject(object.on); support && support->shape == "table") {
      object.region = support->region;
    } else {
      diagnostics.add(core::childPath(field, "on"), "'" + object.on + "' is not a table listed before " + object.id);
    }
    object.yaw = entry.optionalNumber("yaw", 0.0);
    object.tip = entry.optionalString("tip", "");
    object.contains = entry.stringList("contains", false);
    if (!object.region.empty() && !domain.findRegion(object.region))
      diagnostics.add(core::childPath(field, "region"), "region '" + object.region + "' does not exist in " + domain.name);
    const Json& at = entry.array("at", false);
    if (at.size() == 2 && at[0].is_number() && at[1].is_number()) {
      object.x = at[0];
      object.y = at[1];
    } else if (!at.empty()) {
      diagnostics.add(core::childPath(field, "at"), "must be [x, y] in the region's frame");
    }
    if (entry.has("rgba")) object.rgba = colourOf(objects[i].at("rgba"), core::childPath(field, "rgba"), diagnostics, object.rgba);
    const auto shape = shapeParameters().find(object.shape);
    if (shape == shapeParameters().end()) {
      diagnostics.add(core::childPath(field, "shape"), "unknown shape '" + object.shape + "'");
    } else if (entry.has("size") && objects[i].at("size").is_object()) {
      for (auto it = objects[i].at("size").begin(); it != objects[i].at("size").end(); ++it) {
        if (it.value().is_number() && it.value().get<double>() > 0) object.size[it.key()] = it.value();
        else diagnostics.add(core::childPath(field, "size." + it.key()), "must be a positive length in metres");
      }
      for (const auto& needed : shape->second)
        if (!object.size.count(needed)) diagnostics.add(core::childPath(field, "size." + needed), "is required for a " + object.shape);
    } else {
      diagnostics.add(core::childPath(field, "size"), "is required: a map of the shape's dimensions");
    }
    if (variant.findObject(object.id)) diagnostics.add(core::childPath(field, "id"), "duplicate object id '" + object.id + "'");
    variant.objects.push_back(object);
  }
  variant.goals = root.has("goals") ? document.at("goals") : Json::array();
  diagnostics.throwIfAny();
  return variant;
}

std::vector<std::string> variantPaths(const std::string& scenes_dir, const std::string& domain) {
  std::vector<std::string> paths;
  const std::filesystem::path folder = std::filesystem::path(scenes_dir) / domain / "variants";
  if (std::filesystem::is_directory(folder))
    for (const auto& entry : std::filesystem::directory_iterator(folder))
      if (entry.path().extension() == ".yaml") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

ComposedScene composeScene(const std::string& scenes_dir, const SceneDomain& domain, const Variant& variant, unsigned seed) {
  std::map<std::string, std::string> files{{"robot.xml", core::readTextFile(scenes_dir + "/robot/robot.xml")},
                                           {"robot_actuators.xml", core::readTextFile(scenes_dir + "/robot/robot_actuators.xml")},
                                           {"fixtures.xml", readDomainFile(domain, domain.fixtures)},
                                           {"scene.xml", mainFile(domain, "")}};
  const ModelPtr bare = loadModelFromFiles(files, "scene.xml", domain.dir + "/" + domain.fixtures);
  DataPtr data(mj_makeData(bare.get()));
  mj_forward(bare.get(), data.get());

  std::mt19937 rng(seed);
  const auto jitter = [&](double bound) { return bound > 0 ? std::uniform_real_distribution<double>(-bound, bound)(rng) : 0.0; };
  std::string objects, welds;
  std::map<std::string, std::array<double, 3>> top_of;  // where things stand on each table
  for (const auto& object : variant.objects) {
    const RegionSpec& region = *domain.findRegion(object.region);
    const double* site = data->site_xpos + 3 * requireId(bare.get(), mjOBJ_SITE, region.site);
    const std::array<double, 3> base = object.on.empty() ? std::array<double, 3>{site[0], site[1], site[2]} : top_of.at(object.on);
    const double x = std::clamp(object.x + jitter(variant.jitter_position), -region.area[0], region.area[0]);
    const double y = std::clamp(object.y + jitter(variant.jitter_position), -region.area[1], region.area[1]);
    const double yaw = object.yaw + jitter(variant.jitter_yaw);
    const std::array<double, 3> at{base[0] + x, base[1] + y, base[2] + 0.002};
    if (object.shape == "table") top_of[object.id] = {at[0], at[1], at[2] + object.size.at("height")};
    objects += "    <body name=\"" + object.id + "\" pos=\"" + vec({at[0], at[1], at[2]}) + "\" euler=\"0 0 " + fmt(yaw) + "\">";
    if (movable(object)) {
      objects += "<freejoint name=\"" + object.id + "/free\"/>";
      // A grasp attaches the object to the hand by this weld, off until the
      // fingers close on it. Stiffer than MuJoCo's default time constant of
      // 0.02 s, under which a pot held by its rim rattled out of its pose in the hand.
      welds += "    <weld name=\"" + graspWeldName(object.id) + "\" body1=\"" + std::string(kHandBody) + "\" body2=\"" + object.id +
               "\" active=\"false\" solref=\"0.005 1\"/>\n";
    }
    objects += ShapeWriter(object).geoms() + "</body>\n";
  }
  ComposedScene scene;
  scene.mjcf = mainFile(domain, objects, welds);
  files["scene.xml"] = scene.mjcf;
  scene.model = loadModelFromFiles(files, "scene.xml", variant.source);
  return scene;
}

double nominalSize(const ObjectSpec& object) {
  if (object.shape == "screw") return 2 * object.size.at("shank_radius");
  if (object.shape == "workpiece") return object.size.at("hole");
  return 0.0;
}

std::string graspWeldName(const std::string& object) { return "grasp/" + object; }

std::string objectOfGeom(const mjModel* model, int geom) {
  const char* name = mj_id2name(model, mjOBJ_GEOM, geom);
  if (!name) return "";
  const std::string text = name;
  const size_t slash = text.find('/');
  return slash == std::string::npos ? "" : text.substr(0, slash);
}

}  // namespace grab_tamp::sim
