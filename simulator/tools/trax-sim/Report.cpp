#include "Report.h"

#include <cstdio>
#include <map>

namespace trax::simtool {

namespace {
std::map<std::string, uint64_t> byClass(const sim::RunStats &s) {
  std::map<std::string, uint64_t> m;
  for (unsigned k = 0; k < isa::NumOps; ++k)
    if (s.byOp[k])
      m[isa::unitName(isa::info(static_cast<isa::Op>(k)).unit)] += s.byOp[k];
  return m;
}
} // namespace

nlohmann::json statsJson(const sim::RunResult &r, const sim::ChipConfig &chip,
                         const std::string &program) {
  const sim::RunStats &s = r.stats;
  nlohmann::json j;
  j["program"] = program;
  j["tms"] = chip.tms;
  j["tps"] = chip.tps;
  j["threads"] = s.threads;
  j["halted_threads"] = s.halted;
  j["rounds"] = s.rounds;
  j["host_threads"] = s.hostThreads;
  j["instructions"] = s.instructions;
  j["by_class"] = byClass(s);
  nlohmann::json ops = nlohmann::json::object();
  for (unsigned k = 0; k < isa::NumOps; ++k)
    if (s.byOp[k])
      ops[isa::info(static_cast<isa::Op>(k)).mnemonic] = s.byOp[k];
  j["by_opcode"] = ops;
  j["host_seconds"] = s.hostSeconds;
  j["instructions_per_second"] =
      s.hostSeconds > 0 ? s.instructions / s.hostSeconds : 0.0;
  if (r.fault) {
    j["fault"] = {{"kind", sim::faultKindName(r.fault->kind)},
                  {"thread", r.fault->thread},
                  {"pc", r.fault->pc},
                  {"instruction", r.fault->instruction},
                  {"address", r.fault->address},
                  {"message", r.fault->message}};
  } else {
    j["fault"] = nullptr;
  }
  return j;
}

std::string summaryText(const sim::RunResult &r, const sim::ChipConfig &chip) {
  const sim::RunStats &s = r.stats;
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line,
                "trax-sim: %u threads (%u TMs x %u TPs), %u halted, %llu "
                "rounds, %u host threads\n",
                s.threads, chip.tms, chip.tps, s.halted,
                static_cast<unsigned long long>(s.rounds), s.hostThreads);
  out += line;
  std::snprintf(line, sizeof line, "instructions: %llu\n",
                static_cast<unsigned long long>(s.instructions));
  out += line;
  out += "instruction mix by class:";
  for (const auto &[name, count] : byClass(s)) {
    std::snprintf(line, sizeof line, " %s %llu (%.1f%%)", name.c_str(),
                  static_cast<unsigned long long>(count),
                  100.0 * static_cast<double>(count) /
                      static_cast<double>(s.instructions));
    out += line;
  }
  out += "\n";
  double rate = s.hostSeconds > 0 ? s.instructions / s.hostSeconds : 0;
  std::snprintf(line, sizeof line,
                "host time: %.3f s, %.1f M simulated instructions per second\n",
                s.hostSeconds, rate / 1e6);
  out += line;
  return out;
}

} // namespace trax::simtool
