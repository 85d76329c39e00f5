// fm_spec: the FM-spec client as a service (~propose_spec). The backend and
// its budget are ROS parameters (~fm_config from config/fm.yaml); relative
// paths in it resolve against ~config_dir. Every exchange with the FM is
// written to the request's output folder for audit and replay.
#include <ros/ros.h>

#include <grab_tamp/ProposeSpec.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "conversions.h"
#include "grab_tamp/fm/fm_backend.h"
#include "grab_tamp/planning/pddl.h"

namespace {

using namespace grab_tamp;

// PNG bytes of an image message; throws core::InputError for an unsupported encoding.
std::string encodePng(const sensor_msgs::Image& image, size_t index) {
  const std::string field = "ProposeSpec request: images[" + std::to_string(index) + "]";
  int type = 0;
  if (image.encoding == "rgb8" || image.encoding == "bgr8") type = CV_8UC3;
  else if (image.encoding == "mono8") type = CV_8UC1;
  else throw core::InputError({field + ".encoding: '" + image.encoding + "' is not supported (rgb8, bgr8 or mono8)"});
  const size_t channels = type == CV_8UC3 ? 3 : 1;
  if (image.step < image.width * channels || image.data.size() < static_cast<size_t>(image.step) * image.height)
    throw core::InputError({field + ": data does not hold " + std::to_string(image.height) + " rows of " +
                            std::to_string(image.step) + " bytes"});
  cv::Mat view(image.height, image.width, type, const_cast<uint8_t*>(image.data.data()), image.step);
  cv::Mat bgr;
  if (image.encoding == "rgb8") cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  else bgr = view;
  std::vector<uint8_t> png;
  cv::imencode(".png", bgr, png);
  return std::string(png.begin(), png.end());
}

class FmSpecNode {
 public:
  FmSpecNode(core::PredicateRegistry predicates, fm::FmSettings settings, std::string domains_dir)
      : predicates_(std::move(predicates)),
        settings_(std::move(settings)),
        backend_(fm::makeBackend(settings_, predicates_)),
        domains_dir_(std::move(domains_dir)) {}

  bool propose(ProposeSpec::Request& request, ProposeSpec::Response& response) {
    response.backend = settings_.backend;
    try {
      const fm::SpecProposal proposal = backend_->propose(specRequest(request));
      if (!request.output_dir.empty()) record(request.output_dir, proposal);
      fill(proposal, response);
    } catch (const core::InputError& error) {
      response.success = false;
      response.message = error.what();
    }
    if (response.success) {
      ROS_INFO("fm_spec: %s spec for '%s': %zu roles, %u calls, %u tokens", settings_.backend.c_str(),
               request.domain.c_str(), response.spec.roles.size(), response.calls, response.tokens);
    } else {
      ROS_WARN("fm_spec: no spec for '%s': %s", request.domain.c_str(), response.message.c_str());
    }
    return true;
  }

 private:
  fm::SpecRequest specRequest(const ProposeSpec::Request& request) const {
    fm::SpecRequest spec_request;
    spec_request.domain = request.domain;
    spec_request.goal_text = request.goal_text;
    for (size_t i = 0; i < request.images.size(); ++i) {
      const std::string name = request.images[i].header.frame_id.empty() ? "view_" + std::to_string(i) : request.images[i].header.frame_id;
      spec_request.views.push_back({name, encodePng(request.images[i], i)});
    }
    for (const auto& region : request.regions) spec_request.regions.push_back({region.id, region.kind});
    const std::string domain_file = domains_dir_ + "/" + request.domain + ".pddl";
    if (!request.domain.empty() && std::ifstream(domain_file)) {
      for (const auto& predicate : planning::loadDomain(domain_file).predicates) {
        std::string signature = "(" + predicate.name;
        for (const auto& parameter : predicate.parameters) signature += " " + parameter.name + " - " + parameter.type;
        spec_request.goal_predicates.push_back(signature + ")");
      }
    }
    return spec_request;
  }

  static void record(const std::string& output_dir, const fm::SpecProposal& proposal) {
    const std::string folder = output_dir + "/fm";
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) throw core::InputError({"ProposeSpec request: output_dir: cannot create " + folder + ": " + error.message()});
    for (size_t i = 0; i < proposal.exchanges.size(); ++i) {
      const fm::Exchange& exchange = proposal.exchanges[i];
      const std::string stem = folder + "/call_" + std::to_string(i + 1);
      std::ofstream(stem + "_request.json") << exchange.request_body;
      std::ofstream(stem + "_reply.json") << core::Json{{"url", exchange.url},   {"status", exchange.status},
                                                        {"error", exchange.error}, {"seconds", exchange.seconds},
                                                        {"body", exchange.reply_body}}.dump(2);
    }
    if (proposal.ok()) std::ofstream(folder + "/spec.json") << proposal.raw.dump(2);
  }

  static void fill(const fm::SpecProposal& proposal, ProposeSpec::Response& response) {
    response.success = proposal.ok();
    response.message = proposal.message;
    if (!proposal.ok()) response.failure_kind = fm::toString(proposal.failure);
    else response.spec = nodes::toMsg(proposal.spec);
    response.raw_json = proposal.raw.is_null() ? "" : proposal.raw.dump();
    for (const auto& normalization : proposal.normalizations) response.normalizations.push_back(fm::toString(normalization));
    response.calls = proposal.usage.calls;
    response.prompt_tokens = proposal.usage.prompt_tokens;
    response.tokens = proposal.usage.generated_tokens;
  }

  core::PredicateRegistry predicates_;
  fm::FmSettings settings_;
  std::unique_ptr<fm::FmBackend> backend_;
  std::string domains_dir_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fm_spec");
  ros::NodeHandle private_nh("~");
  std::string config_dir;
  if (!private_nh.getParam("config_dir", config_dir))
    ROS_FATAL("fm_spec: parameter %s is not set (the config folder)", private_nh.resolveName("config_dir").c_str());
  const std::string domains_dir = private_nh.param<std::string>("domains_dir", config_dir + "/domains");
  auto predicates = nodes::loadConfigParam<core::PredicateRegistry>(
      private_nh, "predicate_config", "config/predicates.yaml", &core::PredicateRegistry::fromDocument);
  const auto parse = [&](const core::Json& document, const std::string& source) {
    return fm::FmSettings::fromDocument(document, source, config_dir);
  };
  std::optional<fm::FmSettings> settings;
  if (!config_dir.empty()) settings = nodes::loadConfigParam<fm::FmSettings>(private_nh, "fm_config", "config/fm.yaml", parse);
  if (!predicates || !settings) return 1;
  try {
    FmSpecNode node(std::move(*predicates), *settings, domains_dir);
    ros::ServiceServer service = private_nh.advertiseService("propose_spec", &FmSpecNode::propose, &node);
    ROS_INFO("fm_spec: ready on %s (%s backend)", service.getService().c_str(), settings->backend.c_str());
    ros::spin();
  } catch (const core::InputError& error) {
    ROS_FATAL("fm_spec: cannot start the %s backend:\n%s", settings->backend.c_str(), error.what());
    return 1;
  }
  return 0;
}
