#pragma once
// The observed graph G_O^k: every object seen so far with its evidence, the
// inspectable regions and whether they were inspected, and observed relations
// such as (in cup_1 D1). It only grows: objects once seen are kept.
#include <map>
#include <string>
#include <vector>

#include "grab_tamp/core/document.h"
#include "grab_tamp/core/evidence.h"

namespace grab_tamp::core {

struct Region {
  std::string id;
  std::string kind;        // drawer, cabinet, bin, surface, ...
  bool inspected = false;  // opened and observed (always true for open surfaces)
  std::vector<std::string> contains;
  bool open = false;       // its door or drawer stands open (an open surface always is)
};

// (on item support): the item, in no region, stands on another object's measured top.
inline constexpr const char* kStandsOnRelation = "on";

struct ObservedRelation {
  std::string predicate;
  std::string subject;
  std::string object;
};

class ObservedGraph {
 public:
  const std::vector<ObjectEvidence>& objects() const { return objects_; }
  const std::vector<Region>& regions() const { return regions_; }
  const std::vector<ObservedRelation>& relations() const { return relations_; }
  int step() const { return step_; }

  const ObjectEvidence* findObject(const std::string& id) const;
  const Region* findRegion(const std::string& id) const;
  std::vector<std::string> uninspectedRegions() const;
  // In a region of the map, the fixture a region is named after (the
  // workbench), or standing on another object: somewhere a plan can reach it.
  bool isPlaced(const ObjectEvidence& object) const;

  // Adds new objects and refines known ones (matched by id); records each
  // object in its region. Increments the step counter.
  void update(const std::vector<ObjectEvidence>& observations);
  void addRegion(Region region);
  void markInspected(const std::string& region_id);  // and open: inspecting opens it
  void markClosed(const std::string& region_id);
  void addRelation(ObservedRelation relation);  // a relation already there is kept once
  // Drops an object, its place in its region and its relations (a false
  // detection a closer look found nothing at). False when there is none.
  bool removeObject(const std::string& id);
  void clear();
  void setStep(int step) { step_ = step; }

 private:
  Region& regionFor(const std::string& id);

  std::vector<ObjectEvidence> objects_;
  std::map<std::string, size_t> object_index_;
  std::vector<Region> regions_;
  std::vector<ObservedRelation> relations_;
  int step_ = 0;
};

// JSON I/O. Reading validates and throws InputError naming the field.
Json graphToJson(const ObservedGraph& graph);
ObservedGraph graphFromJson(const Json& document, const std::string& source);
ObservedGraph loadObservedGraph(const std::string& path);
Json evidenceToJson(const ObjectEvidence& evidence);

}  // namespace grab_tamp::core
