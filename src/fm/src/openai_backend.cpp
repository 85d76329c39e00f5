// The openai backend: chat completions from any OpenAI-compatible server,
// constrained to the TaskSpec JSON Schema, validated by the core, with one
// repair prompt for an invalid reply, all within the per-trial budget.
#include <chrono>
#include <cstdlib>
#include <map>
#include <optional>
#include <thread>

#include "backends.h"
#include "grab_tamp/core/text.h"
#include "grab_tamp/fm/http_client.h"

namespace grab_tamp::fm {
namespace {

using core::Json;
using core::joined;

std::string render(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) text = core::replaceAll(text, "{{" + key + "}}", value);
  return text;
}

std::string excerpt(const std::string& text) { return text.size() <= 300 ? text : text.substr(0, 300) + "..."; }

class OpenAiBackend : public FmBackend {
 public:
  OpenAiBackend(const FmSettings& settings, const core::PredicateRegistry& predicates)
      : settings_(settings),
        predicates_(predicates),
        normalizer_(predicates, core::loadDocument(settings.resolve(settings.synonyms)), settings.resolve(settings.synonyms),
                    settings.min_similarity),
        schema_(core::loadDocument(settings.resolve("task_spec.schema.json"))),
        system_prompt_(core::readTextFile(settings.resolve(settings.prompts_dir) + "/system.txt")),
        user_prompt_(core::readTextFile(settings.resolve(settings.prompts_dir) + "/user.txt")),
        repair_prompt_(core::readTextFile(settings.resolve(settings.prompts_dir) + "/repair.txt")) {}

  SpecProposal propose(const SpecRequest& request) override {
    SpecProposal proposal;
    Json messages = Json::array({{{"role", "system"}, {"content", system_prompt_}}, userMessage(request)});
    for (int attempt = 0; attempt < 2; ++attempt) {
      const std::optional<std::string> content = complete(messages, proposal);
      if (!content) return proposal;
      const std::vector<std::string> errors = interpret(*content, proposal);
      if (errors.empty()) return proposal;
      if (attempt == 1) {
        proposal.failure = FailureKind::InvalidReply;
        proposal.message = "the FM's reply was still invalid after one repair prompt:\n" + joined(errors, "\n");
        return proposal;
      }
      messages.push_back({{"role", "assistant"}, {"content", *content}});
      messages.push_back({{"role", "user"}, {"content", render(repair_prompt_, {{"errors", joined(errors, "\n")}})}});
    }
    return proposal;
  }

 private:
  Json userMessage(const SpecRequest& request) const {
    std::vector<std::string> regions, predicates;
    for (const auto& region : request.regions) regions.push_back(region.id + " (" + region.kind + ")");
    for (const auto& definition : core::builtinPredicates()) {
      const char* arity = definition.arity == core::PredicateArity::Unary    ? "unary"
                          : definition.arity == core::PredicateArity::Binary ? "binary"
                                                                            : "set";
      predicates.push_back("- " + definition.name + " (" + arity + "): " + definition.meaning);
    }
    const std::string text = render(user_prompt_, {{"goal", request.goal_text},
                                                   {"regions", regions.empty() ? "none" : joined(regions, ", ")},
                                                   {"goal_predicates", joined(request.goal_predicates, ", ")},
                                                   {"predicates", joined(predicates, "\n")}});
    Json content = Json::array({{{"type", "text"}, {"text", text}}});
    for (const auto& view : request.views)
      content.push_back({{"type", "image_url"}, {"image_url", {{"url", "data:image/png;base64," + base64(view.png)}}}});
    return {{"role", "user"}, {"content", content}};
  }

  Json requestBody(const Json& messages, unsigned max_tokens) const {
    const Sampling& s = settings_.sampling;
    Json body{{"model", settings_.model},
              {"messages", messages},
              {"max_tokens", max_tokens},
              {"temperature", s.temperature},
              {"top_p", s.top_p},
              {"top_k", s.top_k},
              {"min_p", s.min_p},
              {"presence_penalty", s.presence_penalty}};
    if (settings_.structured_output != StructuredOutput::GuidedJson)
      body["response_format"] = {{"type", "json_schema"},
                                 {"json_schema", {{"name", "task_spec"}, {"schema", schema_}, {"strict", true}}}};
    if (settings_.structured_output != StructuredOutput::ResponseFormat) body["guided_json"] = schema_;
    return body;
  }

  std::vector<std::string> headers() const {
    std::vector<std::string> list{"Content-Type: application/json"};
    const char* key = settings_.api_key_env.empty() ? nullptr : std::getenv(settings_.api_key_env.c_str());
    if (key && *key) list.push_back(std::string("Authorization: Bearer ") + key);
    return list;
  }

  // One chat completion, with retries on 429, 5xx and transport errors;
  // nullopt (and the failure in `proposal`) when there is none.
  std::optional<std::string> complete(const Json& messages, SpecProposal& proposal) {
    Usage& usage = proposal.usage;
    for (unsigned retry = 0;; ++retry) {
      if (usage.calls >= settings_.max_calls || usage.generated_tokens >= settings_.max_generated_tokens) {
        proposal.failure = FailureKind::BudgetExhausted;
        proposal.message = "the FM budget is used up: " + std::to_string(usage.calls) + " of " + std::to_string(settings_.max_calls) +
                           " calls, " + std::to_string(usage.generated_tokens) + " of " +
                           std::to_string(settings_.max_generated_tokens) + " generated tokens";
        return std::nullopt;
      }
      const unsigned max_tokens = std::min(settings_.max_tokens_per_call, settings_.max_generated_tokens - usage.generated_tokens);
      const std::string url = settings_.endpoint + "/chat/completions";
      const std::string body = requestBody(messages, max_tokens).dump();
      ++usage.calls;
      const HttpReply reply = http_.post(url, headers(), body, settings_.timeout);
      proposal.exchanges.push_back({url, body, reply.status, reply.body, reply.error, reply.seconds});
      if (reply.status == 200) return readCompletion(reply.body, proposal);
      const bool retryable = reply.status == 0 || reply.status == 429 || reply.status >= 500;
      const std::string what = reply.status == 0 ? reply.error : "HTTP " + std::to_string(reply.status) + ": " + excerpt(reply.body);
      if (!retryable || retry >= settings_.max_retries) {
        proposal.failure = FailureKind::Transport;
        proposal.message = "the FM server at " + url + " failed" +
                           (retryable ? " after " + std::to_string(retry + 1) + " attempts" : "") + ": " + what;
        return std::nullopt;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(backoff(retry, reply.retry_after)));
    }
  }

  double backoff(unsigned retry, double retry_after) const {
    const double exponential = settings_.backoff_initial * static_cast<double>(1U << std::min(retry, 20U));
    return std::min(settings_.backoff_max, retry_after >= 0 ? retry_after : exponential);
  }

  std::optional<std::string> readCompletion(const std::string& body, SpecProposal& proposal) const {
    const Json reply = Json::parse(body, nullptr, false);
    const bool has_content = reply.is_object() && reply.contains("choices") && reply["choices"].is_array() &&
                             !reply["choices"].empty() && reply["choices"][0].contains("message") &&
                             reply["choices"][0]["message"].contains("content") &&
                             reply["choices"][0]["message"]["content"].is_string();
    if (!has_content) {
      proposal.failure = FailureKind::Transport;
      proposal.message = "the FM server's reply is not a chat completion: " + excerpt(body);
      return std::nullopt;
    }
    const std::string content = reply["choices"][0]["message"]["content"];
    const Json usage = reply.value("usage", Json::object());
    proposal.usage.prompt_tokens += usage.value("prompt_tokens", 0U);
    // Servers that do not report usage are charged about one token per four characters.
    proposal.usage.generated_tokens += usage.value("completion_tokens", static_cast<unsigned>(content.size() / 4 + 1));
    return content;
  }

  // Parses, normalizes and validates a reply; the problems, or none when it is a valid spec.
  std::vector<std::string> interpret(const std::string& content, SpecProposal& proposal) const {
    Json document = Json::parse(content, nullptr, false);
    if (document.is_discarded()) return {"the reply is not JSON (expected one object following the schema)"};
    std::vector<Normalization> normalizations = normalizer_.normalizeSpec(document);
    try {
      proposal.spec = core::taskSpecFromJson(document, "FM reply", predicates_);
    } catch (const core::InputError& error) {
      return error.messages();
    }
    proposal.raw = document;
    proposal.normalizations = std::move(normalizations);
    return {};
  }

  FmSettings settings_;
  const core::PredicateRegistry& predicates_;
  PredicateNormalizer normalizer_;
  Json schema_;
  std::string system_prompt_, user_prompt_, repair_prompt_;
  HttpClient http_;
};

}  // namespace

std::unique_ptr<FmBackend> makeOpenAiBackend(const FmSettings& settings, const core::PredicateRegistry& predicates) {
  return std::make_unique<OpenAiBackend>(settings, predicates);
}

const char* toString(FailureKind kind) {
  switch (kind) {
    case FailureKind::None: return "none";
    case FailureKind::BadRequest: return "bad_request";
    case FailureKind::InvalidReply: return "invalid_reply";
    case FailureKind::BudgetExhausted: return "budget_exhausted";
    case FailureKind::Transport: return "transport";
  }
  return "?";
}

std::unique_ptr<FmBackend> makeBackend(const FmSettings& settings, const core::PredicateRegistry& predicates) {
  if (settings.backend == "openai") return makeOpenAiBackend(settings, predicates);
  return makeOfflineBackend(settings, predicates);
}

}  // namespace grab_tamp::fm
