// The offline backend: the authored spec of the request's domain, with the
// region order ranked from the commonsense priors over the scene's regions.
#include "backends.h"

#include <fstream>

#include "grab_tamp/fm/region_ranking.h"

namespace grab_tamp::fm {
namespace {

class OfflineBackend : public FmBackend {
 public:
  OfflineBackend(const FmSettings& settings, const core::PredicateRegistry& predicates)
      : settings_(settings), predicates_(predicates), priors_(RegionPriors::load(settings.resolve(settings.region_priors))) {}

  SpecProposal propose(const SpecRequest& request) override {
    SpecProposal proposal;
    const std::string path = settings_.resolve(settings_.specs_dir) + "/" + request.domain + ".yaml";
    if (request.domain.empty() || !std::ifstream(path)) {
      proposal.failure = FailureKind::BadRequest;
      proposal.message = "offline backend: no authored spec for domain '" + request.domain + "' (" + path + ")";
      return proposal;
    }
    proposal.spec = core::loadTaskSpec(path, predicates_);
    if (!request.regions.empty()) proposal.spec.region_order = priors_.rank(proposal.spec, request.regions);
    proposal.raw = core::taskSpecToJson(proposal.spec);
    return proposal;
  }

 private:
  FmSettings settings_;
  const core::PredicateRegistry& predicates_;
  RegionPriors priors_;
};

}  // namespace

std::unique_ptr<FmBackend> makeOfflineBackend(const FmSettings& settings, const core::PredicateRegistry& predicates) {
  return std::make_unique<OfflineBackend>(settings, predicates);
}

}  // namespace grab_tamp::fm
