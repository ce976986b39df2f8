// The end-of-run summary (stderr) and the same figures as JSON (--stats).
#pragma once

#include "trax/sim/Machine.h"

#include <nlohmann/json.hpp>
#include <string>

namespace trax::simtool {

nlohmann::json statsJson(const sim::RunResult &result,
                         const sim::ChipConfig &chip,
                         const std::string &program);
std::string summaryText(const sim::RunResult &result,
                        const sim::ChipConfig &chip);

} // namespace trax::simtool
