#pragma once
// config/fm.yaml: the backend, its endpoint and sampling, the per-trial
// budget and the normalization of free-form predicate names.
#include <string>

#include "grab_tamp/core/document.h"

namespace grab_tamp::fm {

enum class StructuredOutput { ResponseFormat, GuidedJson, Both };

struct Sampling {
  double temperature = 0.7;
  double top_p = 0.8;
  int top_k = 20;
  double min_p = 0.0;
  double presence_penalty = 0.0;
};

struct FmSettings {
  std::string backend = "offline";
  std::string config_dir;  // relative paths below are resolved against it
  // offline
  std::string specs_dir, region_priors;
  // openai
  std::string endpoint, model, api_key_env, prompts_dir;
  StructuredOutput structured_output = StructuredOutput::Both;
  Sampling sampling;
  unsigned max_tokens_per_call = 8192;
  double timeout = 120.0;
  unsigned max_retries = 3;
  double backoff_initial = 1.0, backoff_max = 30.0;
  // budget
  unsigned max_calls = 15;
  unsigned max_generated_tokens = 24576;
  // normalization
  std::string synonyms;
  double min_similarity = 0.5;

  // Every field is required; throws core::InputError naming the field.
  static FmSettings fromDocument(const core::Json& document, const std::string& source, const std::string& config_dir);
  static FmSettings load(const std::string& path, const std::string& config_dir);
  std::string resolve(const std::string& relative) const;
};

}  // namespace grab_tamp::fm
