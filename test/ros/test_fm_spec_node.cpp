// rostest: the real fm_spec node (offline backend) behind a real master.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <grab_tamp/ProposeSpec.h>

#include <fstream>

#include "conversions.h"
#include "fm/local_http_server.h"
#include "service_call.h"

namespace {

using namespace grab_tamp;

ProposeSpec::Response call(ProposeSpec::Request request) {
  return test::callService<ProposeSpec>("/fm_spec/propose_spec", std::move(request));
}

grab_tamp::Region region(const std::string& id, const std::string& kind) {
  grab_tamp::Region msg;
  msg.id = id;
  msg.kind = kind;
  return msg;
}

sensor_msgs::Image image(const std::string& encoding, uint32_t width, uint32_t height, size_t channels) {
  sensor_msgs::Image msg;
  msg.header.frame_id = "front";
  msg.encoding = encoding;
  msg.width = width;
  msg.height = height;
  msg.step = static_cast<uint32_t>(width * channels);
  msg.data.assign(msg.step * height, 128);
  return msg;
}

TEST(FmSpecNode, OfflineBackendReturnsTheAuthoredSpecWithARankingAndWritesIt) {
  ProposeSpec::Request request;
  request.domain = "kitchen";
  request.goal_text = "Serve coffee and soup for two people.";
  request.images = {image("rgb8", 64, 48, 3)};
  request.regions = {region("countertop", "surface"), region("D1", "drawer"), region("C1", "cabinet")};
  request.output_dir = ::testing::TempDir() + "fm_trial";
  const ProposeSpec::Response response = call(request);
  ASSERT_TRUE(response.success) << response.message;
  EXPECT_EQ(response.backend, "offline");
  EXPECT_EQ(response.spec.roles.size(), 7U);
  EXPECT_EQ(response.spec.region_order, (std::vector<std::string>{"C1", "D1"}));
  EXPECT_EQ(response.calls, 0U);
  const core::Json written = core::loadDocument(request.output_dir + "/fm/spec.json");
  EXPECT_EQ(written, core::Json::parse(response.raw_json));
}

TEST(FmSpecNode, BadRequestsGetAClearMessageAndTheNodeKeepsServing) {
  ProposeSpec::Request request;
  request.domain = "garden";
  ProposeSpec::Response response = call(request);
  EXPECT_FALSE(response.success);
  EXPECT_EQ(response.failure_kind, "bad_request");
  EXPECT_NE(response.message.find("no authored spec for domain 'garden'"), std::string::npos) << response.message;

  request.domain = "workshop";
  request.images = {image("32FC1", 4, 4, 4)};
  response = call(request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("images[0].encoding: '32FC1' is not supported"), std::string::npos) << response.message;
  request.images = {image("rgb8", 8, 8, 3)};
  request.images[0].data.resize(10);
  response = call(request);
  EXPECT_FALSE(response.success);
  EXPECT_NE(response.message.find("images[0]: data does not hold 8 rows of 24 bytes"), std::string::npos) << response.message;

  request.images.clear();
  response = call(request);
  EXPECT_TRUE(response.success) << response.message;
  EXPECT_EQ(response.spec.roles.size(), 4U);
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(FmSpecNode, OpenAiBackendRecordsEveryExchangeWithoutTheKey) {
  test::LocalHttpServer server(18765);  // the port fm_spec_node.test gives the openai client
  const core::Json spec = core::loadDocument(std::string(GRAB_TAMP_CONFIG_DIR) + "/specs/workshop.yaml");
  const core::Json reply{{"choices", {{{"message", {{"role", "assistant"}, {"content", spec.dump()}}}}}},
                         {"usage", {{"prompt_tokens", 800}, {"completion_tokens", 300}}}};
  server.enqueue({503, R"({"error": "warming up"})"});
  server.enqueue({200, reply.dump()});
  ProposeSpec::Request request;
  request.domain = "workshop";
  request.goal_text = "Fasten the screw at the marked hole.";
  request.images = {image("bgr8", 32, 24, 3)};
  request.output_dir = ::testing::TempDir() + "fm_openai_trial";
  const ProposeSpec::Response response =
      test::callService<ProposeSpec>("/fm_spec_openai/propose_spec", std::move(request));
  ASSERT_TRUE(response.success) << response.message;
  EXPECT_EQ(response.backend, "openai");
  EXPECT_EQ(response.calls, 2U);
  EXPECT_EQ(response.tokens, 300U);
  EXPECT_EQ(response.spec.roles.size(), 4U);
  const std::string folder = ::testing::TempDir() + "fm_openai_trial/fm/";
  const core::Json first_reply = core::Json::parse(readText(folder + "call_1_reply.json"));
  EXPECT_EQ(first_reply.at("status"), 503);
  const core::Json second_request = core::Json::parse(readText(folder + "call_2_request.json"));
  EXPECT_EQ(second_request.at("messages")[1].at("content")[1].at("image_url").at("url").get<std::string>().substr(0, 22),
            "data:image/png;base64,");
  const std::string goal_text = second_request.at("messages")[1].at("content")[0].at("text");
  EXPECT_NE(goal_text.find("(fastened ?s - screw ?w - workpiece)"), std::string::npos) << goal_text;
  for (const char* file : {"call_1_request.json", "call_1_reply.json", "call_2_request.json", "call_2_reply.json", "spec.json"})
    EXPECT_EQ(readText(folder + file).find("sk-test-secret-4711"), std::string::npos) << file;
  EXPECT_NE(server.requests().at(0).head.find("Authorization: Bearer sk-test-secret-4711"), std::string::npos);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fm_spec_node");
  return RUN_ALL_TESTS();
}
