#pragma once
// Reading structured input. YAML and JSON files are both turned into one JSON
// document so that a single reader validates either format. Field readers
// record problems in Diagnostics with the JSON path of the field.
#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "grab_tamp/core/input_error.h"

namespace grab_tamp::core {

using Json = nlohmann::json;

// Parses a .json file as JSON, anything else as YAML. Throws InputError
// naming the file (and line for syntax errors).
Json loadDocument(const std::string& path);
Json parseYamlText(const std::string& text, const std::string& source);
// The whole file; throws InputError ("path: cannot open file").
std::string readTextFile(const std::string& path);
Json parseJsonText(const std::string& text, const std::string& source);

std::string childPath(const std::string& parent, const std::string& key);
std::string indexPath(const std::string& parent, size_t index);

// Field access on a JSON object that records type and presence errors.
class FieldReader {
 public:
  FieldReader(const Json& node, std::string path, Diagnostics& diagnostics);

  bool isObject() const { return node_.is_object(); }
  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  const Json& node() const { return node_; }
  Diagnostics& diagnostics() const { return diagnostics_; }

  std::string requiredString(const std::string& key) const;
  std::string optionalString(const std::string& key, const std::string& fallback) const;
  std::optional<double> optionalNumber(const std::string& key) const;
  double optionalNumber(const std::string& key, double fallback) const;
  std::optional<long long> optionalInteger(const std::string& key) const;
  bool optionalBool(const std::string& key, bool fallback) const;
  std::vector<std::string> stringList(const std::string& key, bool required) const;
  // Returns the array under key (empty when absent and not required).
  const Json& array(const std::string& key, bool required) const;
  // Reports every key not in `known`, which catches misspelled fields.
  void rejectUnknownKeys(const std::vector<std::string>& known) const;

 private:
  const Json* member(const std::string& key, bool required) const;

  const Json& node_;
  std::string path_;
  Diagnostics& diagnostics_;
};

std::string typeName(const Json& value);

// Reads the required map under `key` of `parent` with `read`. A missing
// section, one that is not a map, and unknown keys are recorded; `read` is
// called on the section (an empty map when it is missing) in every case
// but the last, so its own missing fields are reported too.
void readSection(const FieldReader& parent, const std::string& key, const std::vector<std::string>& known,
                 const std::function<void(const FieldReader&)>& read);
// A required number within [low, high]; missing and out-of-range values are recorded.
double numberInRange(const FieldReader& reader, const std::string& key, double low, double high);

}  // namespace grab_tamp::core
