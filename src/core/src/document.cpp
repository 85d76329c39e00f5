#include "grab_tamp/core/document.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "grab_tamp/core/text.h"

namespace grab_tamp::core {
namespace {

const Json& emptyArray() {
  static const Json kEmpty = Json::array();
  return kEmpty;
}

// Limits that bound what a small file can make the reader build: YAML's
// aliases repeat a node wherever they are named, so a few hundred bytes can
// stand for billions of nodes.
constexpr int kMaxNesting = 64;
constexpr size_t kMaxNodes = 100000;
// Specs, graphs, variants and PDDL are kilobytes: a file past this is not one.
constexpr std::streamoff kMaxFileBytes = 16 << 20;

std::string location(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// YAML nodes as JSON, every scalar typed as YAML 1.2's core schema would.
class YamlToJson {
 public:
  explicit YamlToJson(const std::string& source) : source_(source) {}

  Json operator()(const YAML::Node& node, int depth = 0) {
    if (depth > kMaxNesting) fail(node, "nested more than " + std::to_string(kMaxNesting) + " levels deep");
    if (++nodes_ > kMaxNodes) fail(node, "expands to more than " + std::to_string(kMaxNodes) + " nodes (aliases repeated?)");
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        return scalar(node);
      case YAML::NodeType::Sequence: {
        Json array = Json::array();
        for (const auto& item : node) array.push_back((*this)(item, depth + 1));
        return array;
      }
      case YAML::NodeType::Map: {
        Json object = Json::object();
        for (const auto& entry : node) object[entry.first.as<std::string>()] = (*this)(entry.second, depth + 1);
        return object;
      }
      default:
        return nullptr;
    }
  }

 private:
  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const {
    throw InputError({location(source_, node.Mark()) + ": " + problem});
  }

  Json scalar(const YAML::Node& node) const {
    const std::string& text = node.Scalar();
    // A quoted scalar ("1", 'yes') stays a string; only plain scalars are typed.
    if (node.Tag() == "!") return text;
    if (text == "null" || text == "~" || text.empty()) return nullptr;
    if (text == "true" || text == "True") return true;
    if (text == "false" || text == "False") return false;
    if (const auto integer = parsed<long long>(node, [](const std::string& t, size_t* used) { return std::stoll(t, used); }))
      return *integer;
    if (const auto number = parsed<double>(node, [](const std::string& t, size_t* used) { return std::stod(t, used); })) {
      if (!std::isfinite(*number)) fail(node, "'" + text + "' is not a finite number");
      return *number;
    }
    return text;
  }

  // The scalar as a number when all of it is one; a number too large for its
  // type is an error rather than a string.
  template <typename Number, typename Parse>
  std::optional<Number> parsed(const YAML::Node& node, Parse parse) const {
    const std::string& text = node.Scalar();
    try {
      size_t used = 0;
      const Number number = parse(text, &used);
      if (used == text.size()) return number;
    } catch (const std::out_of_range&) {
      if constexpr (std::is_floating_point_v<Number>) fail(node, "the number " + text + " is out of range of a double");
    } catch (const std::invalid_argument&) {
    }
    return std::nullopt;
  }

  const std::string& source_;
  size_t nodes_ = 0;
};

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream stream(path, std::ios::binary | std::ios::ate);
  if (!stream) throw InputError({path + ": cannot open file"});
  if (const std::streamoff bytes = stream.tellg(); bytes > kMaxFileBytes)
    throw InputError({path + ": " + std::to_string(bytes) + " bytes, more than the " + std::to_string(kMaxFileBytes) +
                      " an input file may hold"});
  stream.seekg(0);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

Json parseYamlText(const std::string& text, const std::string& source) {
  if (const auto at = malformedUtf8At(text)) {
    const auto line_start = text.rfind('\n', *at);
    const size_t line = static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(*at), '\n')) + 1;
    const size_t column = *at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[*at]));
    throw InputError({source + ":" + std::to_string(line) + ":" + std::to_string(column) + ": not UTF-8 text (byte " + byte + ")"});
  }
  try {
    return YamlToJson(source)(YAML::Load(text));
  } catch (const YAML::DeepRecursion& error) {
    throw InputError({location(source, error.mark) + ": invalid YAML: nested too deep (" + std::to_string(error.depth()) + " levels)"});
  } catch (const YAML::Exception& error) {
    throw InputError({location(source, error.mark) + ": invalid YAML: " + error.msg});
  }
}

Json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& error) {
    throw InputError({source + ": invalid JSON at byte " + std::to_string(error.byte) + ": " + error.what()});
  } catch (const Json::exception& error) {  // out_of_range 406: a number that overflows a double
    throw InputError({source + ": invalid JSON: " + error.what()});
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
  if (!std::isfinite(value->get<double>())) {
    diagnostics_.add(childPath(path_, key), "expected a finite number");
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
