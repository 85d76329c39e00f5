#pragma once
// One observation: detect in every view, merge each object's detections
// across the views, measure each object once on its merged cloud.
#include <memory>
#include <string>
#include <vector>

#include "grab_tamp/core/evidence.h"
#include "grab_tamp/perception/detector.h"
#include "grab_tamp/perception/perception_settings.h"
#include "grab_tamp/perception/sensor_frame.h"

namespace grab_tamp::perception {

class ObservationPipeline {
 public:
  ObservationPipeline(PerceptionSettings settings, std::unique_ptr<Detector> detector);

  // Object evidence in the world frame, without ids or regions (the
  // observed graph assigns them). Throws PerceptionError on a bad frame.
  std::vector<core::ObjectEvidence> observe(const std::vector<SensorFrame>& frames,
                                            const std::vector<std::string>& vocabulary);

 private:
  PerceptionSettings settings_;
  std::unique_ptr<Detector> detector_;
};

// Whether `item`'s bottom rests on `support`'s measured top, within its extent.
bool standsOn(const core::ObjectEvidence& item, const core::ObjectEvidence& support);

// Sets each support's free area: its top's area less the footprints of the
// objects standing on it.
void computeFreeAreas(std::vector<core::ObjectEvidence>& objects);

}  // namespace grab_tamp::perception
