#pragma once
// pi_R from commonsense: regions ranked by how likely they hold objects of
// the task's role categories (config/fm/region_priors.yaml).
#include <map>
#include <string>
#include <vector>

#include "grab_tamp/core/task_spec.h"
#include "grab_tamp/fm/fm_backend.h"

namespace grab_tamp::fm {

class RegionPriors {
 public:
  static RegionPriors fromDocument(const core::Json& document, const std::string& source);
  static RegionPriors load(const std::string& path);

  double likelihood(const std::string& category, const std::string& region_kind) const;
  // Inspectable regions (surfaces are observed from the start), most likely first; ties keep the given order.
  std::vector<std::string> rank(const core::TaskSpec& spec, const std::vector<RegionInfo>& regions) const;

 private:
  double default_ = 0.0;
  std::map<std::string, std::map<std::string, double>> table_;
};

}  // namespace grab_tamp::fm
