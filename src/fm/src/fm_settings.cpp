#include "grab_tamp/fm/fm_settings.h"

#include <sstream>

namespace grab_tamp::fm {
namespace {

using core::Diagnostics;
using core::FieldReader;
using core::Json;

// Reads a required section; `read` sees an empty object when it is missing.
template <typename Read>
void section(const FieldReader& root, const std::string& key, const std::vector<std::string>& known, Read read) {
  static const Json empty = Json::object();
  const std::string path = core::childPath(root.path(), key);
  if (!root.has(key)) root.diagnostics().add(path, "required section is missing");
  const Json& node = root.has(key) ? root.node().at(key) : empty;
  FieldReader reader(node, path, root.diagnostics());
  if (!reader.isObject()) {
    root.diagnostics().add(path, "must be a map");
    return;
  }
  reader.rejectUnknownKeys(known);
  read(reader);
}

double number(const FieldReader& reader, const std::string& key, double low, double high) {
  const auto value = reader.optionalNumber(key);
  if (!value) {
    if (!reader.has(key)) reader.diagnostics().add(core::childPath(reader.path(), key), "required field is missing");
    return low;
  }
  if (*value < low || *value > high) {
    std::ostringstream range;
    range << "must be in [" << low << ", " << high << "] (got " << *value << ")";
    reader.diagnostics().add(core::childPath(reader.path(), key), range.str());
  }
  return *value;
}

StructuredOutput structuredOutput(const FieldReader& reader) {
  const std::string mode = reader.requiredString("structured_output");
  if (mode == "response_format") return StructuredOutput::ResponseFormat;
  if (mode == "guided_json") return StructuredOutput::GuidedJson;
  if (mode != "both" && !mode.empty())
    reader.diagnostics().add(core::childPath(reader.path(), "structured_output"),
                             "unknown mode '" + mode + "' (expected response_format, guided_json or both)");
  return StructuredOutput::Both;
}

}  // namespace

FmSettings FmSettings::fromDocument(const Json& document, const std::string& source, const std::string& config_dir) {
  Diagnostics diagnostics(source);
  FieldReader root(document, "", diagnostics);
  diagnostics.throwIfAny();
  root.rejectUnknownKeys({"backend", "offline", "openai", "budget", "normalization"});
  FmSettings s;
  s.config_dir = config_dir;
  s.backend = root.requiredString("backend");
  if (s.backend != "offline" && s.backend != "openai" && !s.backend.empty())
    diagnostics.add("backend", "unknown backend '" + s.backend + "' (expected offline or openai)");
  section(root, "offline", {"specs_dir", "region_priors"}, [&](const FieldReader& r) {
    s.specs_dir = r.requiredString("specs_dir");
    s.region_priors = r.requiredString("region_priors");
  });
  section(root, "openai",
          {"endpoint", "model", "api_key_env", "prompts_dir", "structured_output", "sampling", "max_tokens_per_call",
           "timeout", "max_retries", "backoff_initial", "backoff_max"},
          [&](const FieldReader& r) {
            s.endpoint = r.requiredString("endpoint");
            s.model = r.requiredString("model");
            s.api_key_env = r.requiredString("api_key_env");
            s.prompts_dir = r.requiredString("prompts_dir");
            s.structured_output = structuredOutput(r);
            s.max_tokens_per_call = static_cast<unsigned>(number(r, "max_tokens_per_call", 1, 1e6));
            s.timeout = number(r, "timeout", 0.001, 3600);
            s.max_retries = static_cast<unsigned>(number(r, "max_retries", 0, 100));
            s.backoff_initial = number(r, "backoff_initial", 0, 600);
            s.backoff_max = number(r, "backoff_max", 0, 3600);
            section(r, "sampling", {"temperature", "top_p", "top_k", "min_p", "presence_penalty"}, [&](const FieldReader& p) {
              s.sampling.temperature = number(p, "temperature", 0, 2);
              s.sampling.top_p = number(p, "top_p", 0, 1);
              s.sampling.top_k = static_cast<int>(number(p, "top_k", -1, 1e6));
              s.sampling.min_p = number(p, "min_p", 0, 1);
              s.sampling.presence_penalty = number(p, "presence_penalty", -2, 2);
            });
          });
  section(root, "budget", {"max_calls", "max_generated_tokens"}, [&](const FieldReader& r) {
    s.max_calls = static_cast<unsigned>(number(r, "max_calls", 1, 1e6));
    s.max_generated_tokens = static_cast<unsigned>(number(r, "max_generated_tokens", 1, 1e9));
  });
  section(root, "normalization", {"synonyms", "min_similarity"}, [&](const FieldReader& r) {
    s.synonyms = r.requiredString("synonyms");
    s.min_similarity = number(r, "min_similarity", 0, 1);
  });
  diagnostics.throwIfAny();
  return s;
}

FmSettings FmSettings::load(const std::string& path, const std::string& config_dir) {
  return fromDocument(core::loadDocument(path), path, config_dir);
}

std::string FmSettings::resolve(const std::string& relative) const {
  if (relative.empty() || relative[0] == '/' || config_dir.empty()) return relative;
  return config_dir + "/" + relative;
}

}  // namespace grab_tamp::fm
