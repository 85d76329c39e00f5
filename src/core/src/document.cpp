#include "grab_tamp/core/document.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace grab_tamp::core {
namespace {

const Json& emptyArray() {
  static const Json kEmpty = Json::array();
  return kEmpty;
}

Json scalarToJson(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  // A quoted scalar ("1", 'yes') stays a string; only plain scalars are typed.
  if (node.Tag() == "!") return text;
  if (text == "null" || text == "~" || text.empty()) return nullptr;
  if (text == "true" || text == "True") return true;
  if (text == "false" || text == "False") return false;
  try {
    size_t used = 0;
    long long integer = std::stoll(text, &used);
    if (used == text.size()) return integer;
  } catch (const std::exception&) {
  }
  try {
    size_t used = 0;
    double number = std::stod(text, &used);
    if (used == text.size()) return number;
  } catch (const std::exception&) {
  }
  return text;
}

Json yamlToJson(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return scalarToJson(node);
    case YAML::NodeType::Sequence: {
      Json array = Json::array();
      for (const auto& item : node) array.push_back(yamlToJson(item));
      return array;
    }
    case YAML::NodeType::Map: {
      Json object = Json::object();
      for (const auto& entry : node) object[entry.first.as<std::string>()] = yamlToJson(entry.second);
      return object;
    }
    default:
      return nullptr;
  }
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream stream(path);
  if (!stream) throw InputError({path + ": cannot open file"});
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

Json parseYamlText(const std::string& text, const std::string& source) {
  try {
    return yamlToJson(YAML::Load(text));
  } catch (const YAML::Exception& error) {
    throw InputError({source + ":" + std::to_string(error.mark.line + 1) + ":" +
                      std::to_string(error.mark.column + 1) + ": invalid YAML: " + error.msg});
  }
}

Json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& error) {
    throw InputError({source + ": invalid JSON at byte " + std::to_string(error.byte) + ": " + error.what()});
  }
}

Json loadDocument(const std::string& path) {
  const std::string text = readTextFile(path);
  return endsWith(path, ".json") ? parseJsonText(text, path) : parseYamlText(text, path);
}

std::string childPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string indexPath(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string typeName(const Json& value) {
  if (value.is_number_integer()) return "integer";
  if (value.is_number()) return "number";
  return value.type_name();
}

FieldReader::FieldReader(const Json& node, std::string path, Diagnostics& diagnostics)
    : node_(node), path_(std::move(path)), diagnostics_(diagnostics) {
  if (!node_.is_object()) diagnostics_.add(path_, "expected an object, got " + typeName(node_));
}

bool FieldReader::has(const std::string& key) const {
  return node_.is_object() && node_.contains(key) && !node_.at(key).is_null();
}

const Json* FieldReader::member(const std::string& key, bool required) const {
  if (has(key)) return &node_.at(key);
  if (required && node_.is_object()) diagnostics_.add(childPath(path_, key), "required field is missing");
  return nullptr;
}

std::string FieldReader::requiredString(const std::string& key) const {
  const Json* value = member(key, true);
  if (!value) return {};
  if (!value->is_string() || value->get<std::string>().empty()) {
    diagnostics_.add(childPath(path_, key), "expected a non-empty string, got " + typeName(*value));
    return {};
  }
  return value->get<std::string>();
}

std::string FieldReader::optionalString(const std::string& key, const std::string& fallback) const {
  const Json* value = member(key, false);
  if (!value) return fallback;
  if (!value->is_string()) {
    diagnostics_.add(childPath(path_, key), "expected a string, got " + typeName(*value));
    return fallback;
  }
  return value->get<std::string>();
}

std::optional<double> FieldReader::optionalNumber(const std::string& key) const {
  const Json* value = member(key, false);
  if (!value) return std::nullopt;
  if (!value->is_number()) {
    diagnostics_.add(childPath(path_, key), "expected a number, got " + typeName(*value));
    return std::nullopt;
  }
  return value->get<double>();
}

double FieldReader::optionalNumber(const std::string& key, double fallback) const {
  return optionalNumber(key).value_or(fallback);
}

std::optional<long long> FieldReader::optionalInteger(const std::string& key) const {
  const Json* value = member(key, false);
  if (!value) return std::nullopt;
  if (!value->is_number_integer()) {
    diagnostics_.add(childPath(path_, key), "expected an integer, got " + typeName(*value));
    return std::nullopt;
  }
  return value->get<long long>();
}

bool FieldReader::optionalBool(const std::string& key, bool fallback) const {
  const Json* value = member(key, false);
  if (!value) return fallback;
  if (!value->is_boolean()) {
    diagnostics_.add(childPath(path_, key), "expected true or false, got " + typeName(*value));
    return fallback;
  }
  return value->get<bool>();
}

const Json& FieldReader::array(const std::string& key, bool required) const {
  const Json* value = member(key, required);
  if (!value) return emptyArray();
  if (!value->is_array()) {
    diagnostics_.add(childPath(path_, key), "expected a list, got " + typeName(*value));
    return emptyArray();
  }
  return *value;
}

std::vector<std::string> FieldReader::stringList(const std::string& key, bool required) const {
  std::vector<std::string> items;
  const Json& values = array(key, required);
  for (size_t i = 0; i < values.size(); ++i) {
    if (values[i].is_string()) {
      items.push_back(values[i].get<std::string>());
    } else {
      diagnostics_.add(indexPath(childPath(path_, key), i), "expected a string, got " + typeName(values[i]));
    }
  }
  return items;
}

void FieldReader::rejectUnknownKeys(const std::vector<std::string>& known) const {
  if (!node_.is_object()) return;
  for (const auto& entry : node_.items()) {
    bool is_known = false;
    for (const auto& name : known) is_known = is_known || name == entry.key();
    if (!is_known) {
      std::string list;
      for (const auto& name : known) list += (list.empty() ? "" : ", ") + name;
      diagnostics_.add(childPath(path_, entry.key()), "unknown field (known fields: " + list + ")");
    }
  }
}

void readSection(const FieldReader& parent, const std::string& key, const std::vector<std::string>& known,
                 const std::function<void(const FieldReader&)>& read) {
  static const Json kEmpty = Json::object();
  const std::string path = childPath(parent.path(), key);
  if (!parent.has(key)) parent.diagnostics().add(path, "required section is missing");
  FieldReader section(parent.has(key) ? parent.node().at(key) : kEmpty, path, parent.diagnostics());
  if (!section.isObject()) {
    parent.diagnostics().add(path, "must be a map");
    return;
  }
  section.rejectUnknownKeys(known);
  read(section);
}

double numberInRange(const FieldReader& reader, const std::string& key, double low, double high) {
  const auto value = reader.optionalNumber(key);
  if (!value) {
    if (!reader.has(key)) reader.diagnostics().add(childPath(reader.path(), key), "required field is missing");
    return low;
  }
  if (*value < low || *value > high) {
    std::ostringstream range;
    range << "must be in [" << low << ", " << high << "] (got " << *value << ")";
    reader.diagnostics().add(childPath(reader.path(), key), range.str());
  }
  return *value;
}

}  // namespace grab_tamp::core
