#pragma once
// The FM stage of Algorithm 1 (line 1): goal text and initial views in, task
// specification Psi out. Backends sit behind one interface, chosen by name:
// "offline" (authored specs, deterministic) or "openai" (any
// OpenAI-compatible chat-completions server: vLLM, llama.cpp, Ollama).
#include <memory>
#include <string>
#include <vector>

#include "grab_tamp/core/task_spec.h"
#include "grab_tamp/fm/fm_settings.h"
#include "grab_tamp/fm/predicate_normalizer.h"

namespace grab_tamp::fm {

struct View {
  std::string name;
  std::string png;  // encoded image bytes
};

struct RegionInfo {
  std::string id;
  std::string kind;  // drawer, cabinet, bin, surface
};

struct SpecRequest {
  std::string domain;  // the offline spec to use
  std::string goal_text;
  std::vector<View> views;
  std::vector<RegionInfo> regions;
  std::vector<std::string> goal_predicates;  // the task domain's, e.g. "(contains ?d - dish ?x - substance)"
};

// One HTTP exchange, kept for audit and replay (no credentials in it).
struct Exchange {
  std::string url;
  std::string request_body;
  long status = 0;  // 0: no HTTP answer (transport error)
  std::string reply_body;
  std::string error;
  double seconds = 0.0;
};

struct Usage {
  unsigned calls = 0;
  unsigned prompt_tokens = 0;
  unsigned generated_tokens = 0;
};

enum class FailureKind { None, BadRequest, InvalidReply, BudgetExhausted, Transport };
const char* toString(FailureKind kind);

struct SpecProposal {
  FailureKind failure = FailureKind::None;
  std::string message;  // why it failed, for a person
  core::TaskSpec spec;
  core::Json raw;       // the spec document as the backend produced it (after normalization)
  Usage usage;
  std::vector<Normalization> normalizations;
  std::vector<Exchange> exchanges;

  bool ok() const { return failure == FailureKind::None; }
};

class FmBackend {
 public:
  virtual ~FmBackend() = default;
  virtual SpecProposal propose(const SpecRequest& request) = 0;
};

// Throws core::InputError when the backend's files (specs, priors, prompts) are unusable.
std::unique_ptr<FmBackend> makeBackend(const FmSettings& settings, const core::PredicateRegistry& predicates);

}  // namespace grab_tamp::fm
