// trax_timing's configuration reader (simtrax's --config-file format plus TRaX's keywords),
// then the validation that decides whether the values describe a chip.
#include "trax/timing/TimingConfig.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  trax::timing::TimingConfig config;
  try {
    trax::timing::parseTimingConfig(
        std::string_view(reinterpret_cast<const char *>(data), size), "fuzz.config", config);
    config.validate();
    (void)config.minimumSharedLatency();
  } catch (const trax::timing::TimingConfigError &) {
  }
  return 0;
}
