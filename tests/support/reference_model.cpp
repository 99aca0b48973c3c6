#include "support/reference_model.hpp"

#include "src/model/parser.hpp"
#include "support/test_util.hpp"

namespace boresight::testing {

const ReferenceModel& referenceModel() {
    static const ReferenceModel r{model::loadModelSpec(sourcePath("models/atlast50-lumped/atlast50-lumped.urdf")),
                                  control::loadControlConfig(sourcePath("models/atlast50-lumped/control.yaml"))};
    return r;
}

const char* const kSmallDaisyScan = R"(scan:
  pattern: lissajous_daisy
  amplitude_xel_deg: 0.5
  amplitude_el_deg: 1.0
  frequency_xel: 2
  frequency_el: 1
  precession_deg: 15
  repetitions: 2
  ramp_s: auto
  limits: {speed_deg_s: 0.5, acceleration_deg_s2: 0.3}
)";

}  // namespace boresight::testing
