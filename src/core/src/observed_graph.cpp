#include "grab_tamp/core/observed_graph.h"

#include <algorithm>
#include <limits>
#include <set>

namespace grab_tamp::core {

const ObjectEvidence* ObservedGraph::findObject(const std::string& id) const {
  auto found = object_index_.find(id);
  return found == object_index_.end() ? nullptr : &objects_[found->second];
}

const Region* ObservedGraph::findRegion(const std::string& id) const {
  for (const auto& region : regions_) {
    if (region.id == id) return &region;
  }
  return nullptr;
}

std::vector<std::string> ObservedGraph::uninspectedRegions() const {
  std::vector<std::string> ids;
  for (const auto& region : regions_) {
    if (!region.inspected) ids.push_back(region.id);
  }
  return ids;
}

bool ObservedGraph::isPlaced(const ObjectEvidence& object) const {
  return !object.region.empty() || findRegion(object.id) || std::any_of(relations_.begin(), relations_.end(), [&](const ObservedRelation& r) {
           return r.predicate == kStandsOnRelation && r.subject == object.id;
         });
}

Region& ObservedGraph::regionFor(const std::string& id) {
  for (auto& region : regions_) {
    if (region.id == id) return region;
  }
  regions_.push_back(Region{id, "", false, {}});
  return regions_.back();
}

void ObservedGraph::update(const std::vector<ObjectEvidence>& observations) {
  for (const auto& observation : observations) {
    auto found = object_index_.find(observation.id);
    if (found == object_index_.end()) {
      object_index_[observation.id] = objects_.size();
      objects_.push_back(observation);
    } else {
      refineEvidence(objects_[found->second], observation);
    }
    if (observation.region.empty()) continue;
    auto& contents = regionFor(observation.region).contains;
    if (std::find(contents.begin(), contents.end(), observation.id) == contents.end()) {
      contents.push_back(observation.id);
    }
  }
  ++step_;
}

void ObservedGraph::addRegion(Region region) {
  Region& slot = regionFor(region.id);
  slot.kind = region.kind;
  slot.inspected = slot.inspected || region.inspected;
  slot.open = slot.open || region.open;
  for (auto& id : region.contains) {
    if (std::find(slot.contains.begin(), slot.contains.end(), id) == slot.contains.end()) slot.contains.push_back(id);
  }
}

void ObservedGraph::markInspected(const std::string& region_id) {
  Region& region = regionFor(region_id);
  region.inspected = region.open = true;
}

void ObservedGraph::markClosed(const std::string& region_id) { regionFor(region_id).open = false; }

void ObservedGraph::addRelation(ObservedRelation relation) {
  const auto same = [&](const ObservedRelation& r) {
    return r.predicate == relation.predicate && r.subject == relation.subject && r.object == relation.object;
  };
  if (std::none_of(relations_.begin(), relations_.end(), same)) relations_.push_back(std::move(relation));
}

bool ObservedGraph::removeObject(const std::string& id) {
  const auto found = object_index_.find(id);
  if (found == object_index_.end()) return false;
  objects_.erase(objects_.begin() + static_cast<std::ptrdiff_t>(found->second));
  object_index_.clear();
  for (size_t i = 0; i < objects_.size(); ++i) object_index_[objects_[i].id] = i;
  for (auto& region : regions_) region.contains.erase(std::remove(region.contains.begin(), region.contains.end(), id), region.contains.end());
  relations_.erase(std::remove_if(relations_.begin(), relations_.end(),
                                  [&](const ObservedRelation& r) { return r.subject == id || r.object == id; }),
                   relations_.end());
  return true;
}

void ObservedGraph::clear() { *this = ObservedGraph(); }

namespace {

// Objects one graph may hold: a room's scene holds tens, and grounding's
// candidate lists grow with them.
constexpr size_t kMaxObjects = 1000;

Json quantityToJson(const MaybeQuantity& quantity) {
  if (!quantity) return nullptr;
  return Json{{"value", quantity->value}, {"stddev", quantity->stddev}};
}

void putQuantity(Json& object, const char* key, const MaybeQuantity& quantity) {
  if (quantity) object[key] = quantityToJson(quantity);
}

MaybeQuantity readQuantity(const FieldReader& parent, const std::string& key) {
  if (!parent.has(key)) return std::nullopt;
  const Json& value = parent.node().at(key);
  const std::string path = childPath(parent.path(), key);
  if (value.is_number()) return Quantity{value.get<double>(), 0.0};
  FieldReader reader(value, path, parent.diagnostics());
  if (!reader.isObject()) return std::nullopt;
  reader.rejectUnknownKeys({"value", "stddev"});
  auto measured = reader.optionalNumber("value");
  const double stddev = reader.optionalNumber("stddev", 0.0);
  if (!measured) {
    parent.diagnostics().add(childPath(path, "value"), "required field is missing");
    return std::nullopt;
  }
  if (stddev < 0.0) parent.diagnostics().add(childPath(path, "stddev"), "must be >= 0");
  return Quantity{*measured, stddev};
}

// A length, an area or a width: a measured size is never negative.
MaybeQuantity readSize(const FieldReader& parent, const std::string& key) {
  MaybeQuantity size = readQuantity(parent, key);
  if (size && size->value < 0.0)
    parent.diagnostics().add(childPath(parent.path(), key), "a size must be >= 0 (got " + std::to_string(size->value) + ")");
  return size;
}

template <typename Read>
void readGroup(const FieldReader& parent, const std::string& key, const std::vector<std::string>& fields, Read read) {
  if (!parent.has(key)) return;
  FieldReader group(parent.node().at(key), childPath(parent.path(), key), parent.diagnostics());
  if (!group.isObject()) return;
  group.rejectUnknownKeys(fields);
  read(group);
}

// How often each tip type was read: {"phillips": 3, "flat": 1}.
std::map<std::string, int> readTypeReadings(const FieldReader& tip) {
  std::map<std::string, int> readings;
  if (!tip.has("readings")) return readings;
  FieldReader counts(tip.node().at("readings"), childPath(tip.path(), "readings"), tip.diagnostics());
  if (!counts.isObject()) {
    tip.diagnostics().add(counts.path(), "expected a map from tip type to how often it was read");
    return readings;
  }
  for (const auto& [type, count] : counts.node().items()) {
    const std::optional<long long> times = counts.optionalInteger(type);
    if (!times) continue;
    if (*times < 1 || *times > std::numeric_limits<int>::max()) {
      tip.diagnostics().add(childPath(counts.path(), type), "must be a positive count of readings");
      continue;
    }
    readings[type] = static_cast<int>(*times);
  }
  return readings;
}

// An optional [x, y, z]; `problem` is reported when it is anything else.
std::optional<std::array<double, 3>> readPoint(const FieldReader& reader, const std::string& key, const std::string& problem) {
  const Json& point = reader.array(key, false);
  if (point.empty()) return std::nullopt;
  if (point.size() != 3 || !std::all_of(point.begin(), point.end(), [](const Json& v) { return v.is_number(); })) {
    reader.diagnostics().add(childPath(reader.path(), key), problem);
    return std::nullopt;
  }
  return std::array<double, 3>{point[0].get<double>(), point[1].get<double>(), point[2].get<double>()};
}

ObjectEvidence readEvidence(const FieldReader& reader) {
  ObjectEvidence evidence;
  reader.rejectUnknownKeys({"id", "label", "score", "region", "views", "position", "yaw", "extents", "cavity",
                            "support", "tip", "grasp_width", "nominal_size", "thin_end"});
  evidence.id = reader.requiredString("id");
  evidence.label = reader.requiredString("label");
  evidence.score = reader.optionalNumber("score", 1.0);
  if (evidence.score < 0.0 || evidence.score > 1.0) {
    reader.diagnostics().add(childPath(reader.path(), "score"), "must lie in [0, 1]");
  }
  evidence.region = reader.optionalString("region", "");
  evidence.views = reader.stringList("views", false);
  if (const auto position = readPoint(reader, "position", "expected [x, y, z] in metres")) evidence.position = *position;
  evidence.yaw = reader.optionalNumber("yaw", 0.0);
  readGroup(reader, "extents", {"length", "width", "height"}, [&](const FieldReader& group) {
    evidence.extents = {readSize(group, "length"), readSize(group, "width"), readSize(group, "height")};
  });
  readGroup(reader, "cavity", {"opening", "inner_depth"}, [&](const FieldReader& group) {
    evidence.cavity = {readSize(group, "opening"), readSize(group, "inner_depth")};
  });
  readGroup(reader, "support", {"height", "length", "width", "area", "free_area"}, [&](const FieldReader& group) {
    evidence.support = {readQuantity(group, "height"), readSize(group, "length"), readSize(group, "width"),
                        readSize(group, "area"), readSize(group, "free_area")};
  });
  readGroup(reader, "tip", {"type", "size", "readings"}, [&](const FieldReader& group) {
    evidence.tip = {group.optionalString("type", ""), readSize(group, "size"), readTypeReadings(group)};
    Tip settled;
    addTipReadings(settled, evidence.tip.readings);
    if (!evidence.tip.readings.empty() && settled.type != evidence.tip.type)
      group.diagnostics().add(childPath(group.path(), "type"),
                              "'" + evidence.tip.type + "' is not the type its readings settle on ('" + settled.type + "')");
  });
  evidence.grasp_width = readSize(reader, "grasp_width");
  evidence.nominal_size = readSize(reader, "nominal_size");
  evidence.thin_end = readPoint(reader, "thin_end", "expected [x, y, z] in metres from the centre");
  return evidence;
}

}  // namespace

Json evidenceToJson(const ObjectEvidence& e) {
  Json object{{"id", e.id}, {"label", e.label}, {"score", e.score}, {"region", e.region}, {"views", e.views},
              {"position", e.position}, {"yaw", e.yaw}};
  Json extents = Json::object(), cavity = Json::object(), support = Json::object(), tip = Json::object();
  putQuantity(extents, "length", e.extents.length);
  putQuantity(extents, "width", e.extents.width);
  putQuantity(extents, "height", e.extents.height);
  putQuantity(cavity, "opening", e.cavity.opening);
  putQuantity(cavity, "inner_depth", e.cavity.inner_depth);
  putQuantity(support, "height", e.support.height);
  putQuantity(support, "length", e.support.length);
  putQuantity(support, "width", e.support.width);
  putQuantity(support, "area", e.support.area);
  putQuantity(support, "free_area", e.support.free_area);
  if (!e.tip.type.empty()) tip["type"] = e.tip.type;
  putQuantity(tip, "size", e.tip.size);
  if (!e.tip.readings.empty()) tip["readings"] = e.tip.readings;
  if (!extents.empty()) object["extents"] = extents;
  if (!cavity.empty()) object["cavity"] = cavity;
  if (!support.empty()) object["support"] = support;
  if (!tip.empty()) object["tip"] = tip;
  putQuantity(object, "grasp_width", e.grasp_width);
  putQuantity(object, "nominal_size", e.nominal_size);
  if (e.thin_end) object["thin_end"] = *e.thin_end;
  return object;
}

Json graphToJson(const ObservedGraph& graph) {
  Json objects = Json::array(), regions = Json::array(), relations = Json::array();
  for (const auto& object : graph.objects()) objects.push_back(evidenceToJson(object));
  for (const auto& region : graph.regions()) {
    regions.push_back({{"id", region.id}, {"kind", region.kind}, {"inspected", region.inspected},
                       {"contains", region.contains}, {"open", region.open}});
  }
  for (const auto& relation : graph.relations()) {
    relations.push_back({{"predicate", relation.predicate}, {"subject", relation.subject}, {"object", relation.object}});
  }
  return {{"step", graph.step()}, {"objects", objects}, {"regions", regions}, {"relations", relations}};
}

ObservedGraph graphFromJson(const Json& document, const std::string& source) {
  Diagnostics diagnostics(source);
  FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"step", "objects", "regions", "relations"});

  ObservedGraph graph;
  const Json& regions = root.array("regions", false);
  for (size_t i = 0; i < regions.size(); ++i) {
    FieldReader reader(regions[i], indexPath("regions", i), diagnostics);
    if (!reader.isObject()) continue;
    reader.rejectUnknownKeys({"id", "kind", "inspected", "contains", "open"});
    const bool inspected = reader.optionalBool("inspected", false);
    const std::string id = reader.requiredString("id");
    if (graph.findRegion(id)) diagnostics.add(childPath(reader.path(), "id"), "duplicate region id '" + id + "'");
    graph.addRegion(Region{id, reader.optionalString("kind", ""), inspected, {}, reader.optionalBool("open", inspected)});
  }

  std::vector<ObjectEvidence> objects;
  std::set<std::string> ids;
  const Json& object_list = root.array("objects", true);
  if (object_list.size() > kMaxObjects) {
    diagnostics.add("objects", std::to_string(object_list.size()) + " objects, more than the " + std::to_string(kMaxObjects) +
                                   " a graph may hold");
    diagnostics.throwIfAny();
  }
  for (size_t i = 0; i < object_list.size(); ++i) {
    FieldReader reader(object_list[i], indexPath("objects", i), diagnostics);
    if (!reader.isObject()) continue;
    ObjectEvidence evidence = readEvidence(reader);
    if (!ids.insert(evidence.id).second) diagnostics.add(childPath(reader.path(), "id"), "duplicate object id '" + evidence.id + "'");
    if (!evidence.region.empty() && !graph.findRegion(evidence.region)) {
      diagnostics.add(childPath(reader.path(), "region"), "unknown region '" + evidence.region + "' (not in regions)");
    }
    objects.push_back(std::move(evidence));
  }

  const auto requireObject = [&](const std::string& path, const std::string& id) {
    if (!ids.count(id)) diagnostics.add(path, "unknown object '" + id + "' (not in objects)");
  };
  for (size_t i = 0; i < regions.size(); ++i) {
    FieldReader reader(regions[i], indexPath("regions", i), diagnostics);
    if (!reader.isObject() || !reader.has("contains")) continue;
    const std::vector<std::string> contained = reader.stringList("contains", false);
    for (size_t k = 0; k < contained.size(); ++k) requireObject(indexPath(childPath(reader.path(), "contains"), k), contained[k]);
  }
  const Json& relations = root.array("relations", false);
  for (size_t i = 0; i < relations.size(); ++i) {
    FieldReader reader(relations[i], indexPath("relations", i), diagnostics);
    if (!reader.isObject()) continue;
    reader.rejectUnknownKeys({"predicate", "subject", "object"});
    const ObservedRelation relation{reader.requiredString("predicate"), reader.requiredString("subject"), reader.requiredString("object")};
    if (relation.predicate != kStandsOnRelation)
      diagnostics.add(childPath(reader.path(), "predicate"),
                      "unknown relation '" + relation.predicate + "' (known: " + kStandsOnRelation + ")");
    requireObject(childPath(reader.path(), "subject"), relation.subject);
    requireObject(childPath(reader.path(), "object"), relation.object);
    graph.addRelation(relation);
  }
  const auto step = root.optionalInteger("step");
  if (step && (*step < 0 || *step > std::numeric_limits<int>::max()))
    diagnostics.add("step", "must be in [0, " + std::to_string(std::numeric_limits<int>::max()) + "] (got " + std::to_string(*step) + ")");
  diagnostics.throwIfAny();
  graph.update(objects);
  graph.setStep(static_cast<int>(step.value_or(0)));
  return graph;
}

ObservedGraph loadObservedGraph(const std::string& path) { return graphFromJson(loadDocument(path), path); }

}  // namespace grab_tamp::core
