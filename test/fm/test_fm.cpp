// The FM-spec client against a local HTTP server that replays scripted
// chat-completion replies, the offline backend, and predicate normalization.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/test_support.h"
#include "fm/local_http_server.h"
#include "grab_tamp/fm/fm_backend.h"
#include "grab_tamp/fm/http_client.h"

namespace grab_tamp::test {
namespace {

using namespace grab_tamp::fm;

const std::string kConfig = GRAB_TAMP_CONFIG_DIR;

FmSettings configuredSettings() { return FmSettings::load(kConfig + "/fm.yaml", kConfig); }

Json kitchenSpec() { return taskSpecToJson(loadTaskSpec(kConfig + "/specs/kitchen.yaml", configuredPredicates())); }

std::string completion(const std::string& content, unsigned completion_tokens = 900) {
  const Json reply{{"id", "chatcmpl-test"},
                   {"object", "chat.completion"},
                   {"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", content}}}, {"finish_reason", "stop"}}}},
                   {"usage", {{"prompt_tokens", 1200}, {"completion_tokens", completion_tokens}}}};
  return reply.dump();
}

class OpenAiBackendTest : public ::testing::Test {
 protected:
  OpenAiBackendTest() {
    settings.backend = "openai";
    settings.endpoint = server.url();
    settings.api_key_env = "GRAB_TAMP_TEST_FM_KEY";
    settings.timeout = 5.0;
    settings.backoff_initial = 0.01;
    setenv("GRAB_TAMP_TEST_FM_KEY", kSecret, 1);
  }

  SpecProposal propose() {
    SpecRequest request;
    request.domain = "kitchen";
    request.goal_text = "Serve coffee and soup for two people.";
    request.views = {{"front", std::string("\x89PNG\r\n\x1a\nfront-view", 18)}, {"left", "left-view-png"}};
    request.regions = {{"D1", "drawer"}, {"C1", "cabinet"}};
    request.goal_predicates = {"(contains ?d - dish ?x - substance)", "(stirred ?d - dish)"};
    return makeBackend(settings, configuredPredicates())->propose(request);
  }

  Json requestBody(size_t index) const { return Json::parse(server.requests().at(index).body); }

  static constexpr const char* kSecret = "sk-test-secret-4711";
  LocalHttpServer server;
  FmSettings settings = configuredSettings();
};

TEST_F(OpenAiBackendTest, AValidReplyBecomesTheSpecAndTheRequestCarriesSchemaImagesAndSampling) {
  server.enqueue({200, completion(kitchenSpec().dump())});
  const SpecProposal proposal = propose();
  ASSERT_TRUE(proposal.ok()) << proposal.message;
  EXPECT_EQ(proposal.spec.roles.size(), 7U);
  EXPECT_EQ(proposal.usage.calls, 1U);
  EXPECT_EQ(proposal.usage.generated_tokens, 900U);
  EXPECT_EQ(proposal.usage.prompt_tokens, 1200U);

  const auto request = server.requests().at(0);
  EXPECT_EQ(request.head.substr(0, 30), "POST /v1/chat/completions HTTP");
  EXPECT_NE(request.head.find(std::string("Authorization: Bearer ") + kSecret), std::string::npos);
  const Json body = requestBody(0);
  const Json schema = loadDocument(kConfig + "/task_spec.schema.json");
  EXPECT_EQ(body.at("model"), "Qwen/Qwen3.5-9B");
  EXPECT_EQ(body.at("response_format").at("type"), "json_schema");
  EXPECT_EQ(body.at("response_format").at("json_schema").at("schema"), schema);
  EXPECT_EQ(body.at("guided_json"), schema);
  EXPECT_DOUBLE_EQ(body.at("temperature").get<double>(), 0.7);
  EXPECT_EQ(body.at("top_k"), 20);
  const Json& user = body.at("messages").at(1).at("content");
  ASSERT_EQ(user.size(), 3U);  // the prompt, then one image per view
  EXPECT_NE(user[0].at("text").get<std::string>().find("Serve coffee and soup for two people."), std::string::npos);
  EXPECT_NE(user[0].at("text").get<std::string>().find("D1 (drawer), C1 (cabinet)"), std::string::npos);
  EXPECT_NE(user[0].at("text").get<std::string>().find("- REACHES_BOTTOM (binary): "), std::string::npos);
  EXPECT_EQ(user[1].at("image_url").at("url"),
            "data:image/png;base64," + base64(std::string("\x89PNG\r\n\x1a\nfront-view", 18)));
  // The key travels only in the header: not in bodies, replies or messages kept for the audit.
  for (const auto& exchange : proposal.exchanges) {
    EXPECT_EQ(exchange.request_body.find(kSecret), std::string::npos);
    EXPECT_EQ(exchange.reply_body.find(kSecret), std::string::npos);
  }
}

TEST_F(OpenAiBackendTest, MalformedJsonGetsOneRepairPrompt) {
  server.enqueue({200, completion("Sure! Here is the spec: {roles: [")});
  server.enqueue({200, completion(kitchenSpec().dump())});
  const SpecProposal proposal = propose();
  ASSERT_TRUE(proposal.ok()) << proposal.message;
  EXPECT_EQ(proposal.usage.calls, 2U);
  const Json messages = requestBody(1).at("messages");
  ASSERT_EQ(messages.size(), 4U);
  EXPECT_EQ(messages[2].at("role"), "assistant");
  EXPECT_NE(messages[3].at("content").get<std::string>().find("the reply is not JSON"), std::string::npos);
}

TEST_F(OpenAiBackendTest, ASchemaInvalidSpecIsRepairedWithTheValidationErrorsQuoted) {
  Json broken = kitchenSpec();
  broken["roles"][0]["cardinality"] = 0;
  server.enqueue({200, completion(broken.dump())});
  server.enqueue({200, completion(kitchenSpec().dump())});
  const SpecProposal proposal = propose();
  ASSERT_TRUE(proposal.ok()) << proposal.message;
  const std::string repair = requestBody(1).at("messages")[3].at("content");
  EXPECT_NE(repair.find("FM reply: roles[0].cardinality: must be in [1, 32] (got 0)"), std::string::npos) << repair;
}

TEST_F(OpenAiBackendTest, StillInvalidAfterTheRepairIsAnInvalidReply) {
  server.enqueue({200, completion("[]")});
  server.enqueue({200, completion("{}")});
  const SpecProposal proposal = propose();
  EXPECT_EQ(proposal.failure, FailureKind::InvalidReply);
  EXPECT_EQ(proposal.usage.calls, 2U);
  EXPECT_NE(proposal.message.find("still invalid after one repair prompt"), std::string::npos) << proposal.message;
  EXPECT_NE(proposal.message.find("roles"), std::string::npos) << proposal.message;
}

TEST_F(OpenAiBackendTest, FreeFormPredicateNamesAreMappedAndRecorded) {
  Json spec = kitchenSpec();
  spec["relations"][0]["predicate"] = "fits inside";
  spec["relations"][1]["predicate"] = "long enough to reach the bottom";
  spec["roles"][0]["unary"][0] = "open_cavity";
  server.enqueue({200, completion(spec.dump())});
  const SpecProposal proposal = propose();
  ASSERT_TRUE(proposal.ok()) << proposal.message;
  EXPECT_EQ(proposal.spec.relations[0].predicate, "INSERTABLE_IN");
  EXPECT_EQ(proposal.spec.relations[1].predicate, "REACHES_BOTTOM");
  ASSERT_EQ(proposal.normalizations.size(), 3U);
  EXPECT_EQ(toString(proposal.normalizations[1]), "relations[0].predicate: 'fits inside' -> INSERTABLE_IN (synonym, 1.00)");
}

TEST_F(OpenAiBackendTest, AnUnmappablePredicateIsRejectedWithTheVocabulary) {
  Json spec = kitchenSpec();
  spec["relations"][0]["predicate"] = "is glued to";
  server.enqueue({200, completion(spec.dump())});
  server.enqueue({200, completion(spec.dump())});
  const SpecProposal proposal = propose();
  EXPECT_EQ(proposal.failure, FailureKind::InvalidReply);
  EXPECT_NE(proposal.message.find("relations[0].predicate: unknown predicate 'is glued to'"), std::string::npos)
      << proposal.message;
  EXPECT_NE(proposal.message.find("INSERTABLE_IN"), std::string::npos) << proposal.message;
}

TEST_F(OpenAiBackendTest, ServerErrorsAndRateLimitsAreRetriedWithBackoff) {
  server.enqueue({500, R"({"error": "overloaded"})"});
  server.enqueue({429, R"({"error": "slow down"})", 0.0, "Retry-After: 0\r\n"});
  server.enqueue({200, completion(kitchenSpec().dump())});
  const SpecProposal proposal = propose();
  ASSERT_TRUE(proposal.ok()) << proposal.message;
  EXPECT_EQ(proposal.usage.calls, 3U);
  EXPECT_EQ(proposal.exchanges[0].status, 500);
  EXPECT_EQ(proposal.exchanges[1].status, 429);
}

TEST_F(OpenAiBackendTest, ATimeoutIsATransportFailureAfterTheRetries) {
  settings.timeout = 0.2;
  settings.max_retries = 1;
  server.enqueue({200, completion(kitchenSpec().dump()), 1.0});
  server.enqueue({200, completion(kitchenSpec().dump()), 1.0});
  const SpecProposal proposal = propose();
  EXPECT_EQ(proposal.failure, FailureKind::Transport);
  EXPECT_EQ(proposal.usage.calls, 2U);
  EXPECT_NE(proposal.message.find("failed after 2 attempts: Timeout was reached"), std::string::npos) << proposal.message;
}

TEST_F(OpenAiBackendTest, AClientErrorIsNotRetried) {
  server.enqueue({400, R"({"error": "unknown model"})"});
  const SpecProposal proposal = propose();
  EXPECT_EQ(proposal.failure, FailureKind::Transport);
  EXPECT_EQ(proposal.usage.calls, 1U);
  EXPECT_NE(proposal.message.find("HTTP 400: {\"error\": \"unknown model\"}"), std::string::npos) << proposal.message;
}

TEST_F(OpenAiBackendTest, BudgetExhaustionIsReportedAsSuch) {
  settings.max_calls = 2;
  settings.max_retries = 5;
  for (int i = 0; i < 3; ++i) server.enqueue({503, "{}"});
  SpecProposal proposal = propose();
  EXPECT_EQ(proposal.failure, FailureKind::BudgetExhausted);
  EXPECT_EQ(proposal.usage.calls, 2U);
  EXPECT_NE(proposal.message.find("the FM budget is used up: 2 of 2 calls"), std::string::npos) << proposal.message;

  settings = configuredSettings();
  settings.backend = "openai";
  settings.endpoint = server.url();
  settings.max_generated_tokens = 1000;
  server.enqueue({200, completion("{}", 1000)});  // invalid, and the whole token budget
  proposal = propose();
  EXPECT_EQ(proposal.failure, FailureKind::BudgetExhausted);
  EXPECT_NE(proposal.message.find("1000 of 1000 generated tokens"), std::string::npos) << proposal.message;
  EXPECT_EQ(requestBody(3).at("max_tokens"), 1000);  // never asks for more than is left
}

TEST(OfflineBackend, TheAuthoredSpecsOfAllDomainsValidate) {
  const auto backend = makeBackend(configuredSettings(), configuredPredicates());
  for (const std::string domain : {"kitchen", "living_room", "workshop"}) {
    SpecRequest request;
    request.domain = domain;
    const SpecProposal proposal = backend->propose(request);
    ASSERT_TRUE(proposal.ok()) << domain << ": " << proposal.message;
    EXPECT_FALSE(proposal.spec.goals.empty()) << domain;
    EXPECT_EQ(proposal.usage.calls, 0U);
    EXPECT_EQ(taskSpecToJson(taskSpecFromJson(proposal.raw, domain, configuredPredicates())), proposal.raw);
  }
}

TEST(OfflineBackend, RanksRegionsByWhereTheRoleCategoriesUsuallyAre) {
  SpecRequest request;
  request.domain = "kitchen";
  request.regions = {{"countertop", "surface"}, {"D1", "drawer"}, {"B1", "bin"}, {"C1", "cabinet"}, {"D2", "drawer"}};
  const SpecProposal proposal = makeBackend(configuredSettings(), configuredPredicates())->propose(request);
  ASSERT_TRUE(proposal.ok());
  // Four dishes make the cabinet likeliest, three utensils the drawers next; the bin last; surfaces are seen already.
  EXPECT_EQ(proposal.spec.region_order, (std::vector<std::string>{"C1", "D1", "D2", "B1"}));
  request.domain = "garden";
  const SpecProposal missing = makeBackend(configuredSettings(), configuredPredicates())->propose(request);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.message.find("no authored spec for domain 'garden'"), std::string::npos);
}

TEST(PredicateNormalizer, MapsByNameSynonymOrTokenOverlapAndRefusesTheRest) {
  const FmSettings settings = configuredSettings();
  const PredicateNormalizer normalizer(configuredPredicates(), loadDocument(settings.resolve(settings.synonyms)), "synonyms",
                                       settings.min_similarity);
  EXPECT_EQ(normalizer.map("FITS_ON")->method, "exact");
  EXPECT_EQ(normalizer.map("fits-on")->method, "case");
  EXPECT_EQ(normalizer.map("Can rest on")->predicate, "FITS_ON");
  EXPECT_EQ(normalizer.map("can rest on")->method, "synonym");
  const auto similar = normalizer.map("tip matches the screw head");
  ASSERT_TRUE(similar.has_value());
  EXPECT_EQ(similar->predicate, "FITS_TOOL_HEAD");
  EXPECT_EQ(similar->method, "similarity");
  EXPECT_LT(similar->confidence, 1.0);
  EXPECT_FALSE(normalizer.map("is glued to").has_value());
}

TEST(FmSettings, ErrorsNameTheFieldAndProblem) {
  Json document = loadDocument(kConfig + "/fm.yaml");
  document["backend"] = "telepathy";
  document["openai"]["sampling"]["top_p"] = 3;
  document["budget"].erase("max_calls");
  const std::string errors = inputErrorOf([&] { FmSettings::fromDocument(document, "fm.yaml", kConfig); });
  EXPECT_NE(errors.find("fm.yaml: backend: unknown backend 'telepathy'"), std::string::npos) << errors;
  EXPECT_NE(errors.find("fm.yaml: openai.sampling.top_p: must be in [0, 1] (got 3)"), std::string::npos) << errors;
  EXPECT_NE(errors.find("fm.yaml: budget.max_calls: required field is missing"), std::string::npos) << errors;
}

TEST(Base64, EncodesWithPadding) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

}  // namespace
}  // namespace grab_tamp::test
