#include "grab_tamp/fm/fm_settings.h"


namespace grab_tamp::fm {
namespace {

using core::Diagnostics;
using core::FieldReader;
using core::Json;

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
  core::readSection(root, "offline", {"specs_dir", "region_priors"}, [&](const FieldReader& r) {
    s.specs_dir = r.requiredString("specs_dir");
    s.region_priors = r.requiredString("region_priors");
  });
  core::readSection(root, "openai",
          {"endpoint", "model", "api_key_env", "prompts_dir", "structured_output", "sampling", "max_tokens_per_call",
           "timeout", "max_retries", "backoff_initial", "backoff_max"},
          [&](const FieldReader& r) {
            s.endpoint = r.requiredString("endpoint");
            s.model = r.requiredString("model");
            s.api_key_env = r.requiredString("api_key_env");
            s.prompts_dir = r.requiredString("prompts_dir");
            s.structured_output = structuredOutput(r);
            s.max_tokens_per_call = static_cast<unsigned>(core::numberInRange(r, "max_tokens_per_call", 1, 1e6));
            s.timeout = core::numberInRange(r, "timeout", 0.001, 3600);
            s.max_retries = static_cast<unsigned>(core::numberInRange(r, "max_retries", 0, 100));
            s.backoff_initial = core::numberInRange(r, "backoff_initial", 0, 600);
            s.backoff_max = core::numberInRange(r, "backoff_max", 0, 3600);
            core::readSection(r, "sampling", {"temperature", "top_p", "top_k", "min_p", "presence_penalty"}, [&](const FieldReader& p) {
              s.sampling.temperature = core::numberInRange(p, "temperature", 0, 2);
              s.sampling.top_p = core::numberInRange(p, "top_p", 0, 1);
              s.sampling.top_k = static_cast<int>(core::numberInRange(p, "top_k", -1, 1e6));
              s.sampling.min_p = core::numberInRange(p, "min_p", 0, 1);
              s.sampling.presence_penalty = core::numberInRange(p, "presence_penalty", -2, 2);
            });
          });
  core::readSection(root, "budget", {"max_calls", "max_generated_tokens"}, [&](const FieldReader& r) {
    s.max_calls = static_cast<unsigned>(core::numberInRange(r, "max_calls", 1, 1e6));
    s.max_generated_tokens = static_cast<unsigned>(core::numberInRange(r, "max_generated_tokens", 1, 1e9));
  });
  core::readSection(root, "normalization", {"synonyms", "min_similarity"}, [&](const FieldReader& r) {
    s.synonyms = r.requiredString("synonyms");
    s.min_similarity = core::numberInRange(r, "min_similarity", 0, 1);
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
