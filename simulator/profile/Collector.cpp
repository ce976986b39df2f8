#include "trax/profile/Collector.h"

#include <algorithm>

namespace trax::profile {

namespace {
constexpr uint8_t Plain = 0, Call = 1, Return = 2;
constexpr uint8_t ReturnAddress = 1; // ra
} // namespace

Collector::Collector(const std::vector<sim::DecodedInsn> &code,
                     uint32_t textWords, bool timed)
    : kind_(code.size(), Plain), textWords_(textWords), timed_(timed) {
  for (size_t k = 0; k < code.size(); ++k) {
    const sim::DecodedInsn &d = code[k];
    if ((d.op == static_cast<uint16_t>(isa::Op::JAL) ||
         d.op == static_cast<uint16_t>(isa::Op::JALR)) &&
        d.rd == ReturnAddress)
      kind_[k] = Call;
    else if (d.op == static_cast<uint16_t>(isa::Op::JALR) &&
             d.rd == sim::SinkRegister && d.rs1 == ReturnAddress)
      kind_[k] = Return;
  }
}

void Collector::begin(unsigned lanes, uint32_t threads) {
  lanes_.resize(std::max<size_t>(lanes_.size(), lanes));
  tracks_.resize(std::max<size_t>(tracks_.size(), threads));
}

uint32_t Collector::child(unsigned lane, uint32_t parent, uint32_t callSite) {
  const uint64_t key = (uint64_t(parent) << 32) | callSite;
  auto &cache = lanes_[lane].children;
  if (auto it = cache.find(key); it != cache.end())
    return it->second;
  std::lock_guard lock(contextsMutex_);
  auto [it, added] =
      contextIndex_.try_emplace(key, static_cast<uint32_t>(contexts_.size()));
  if (added)
    contexts_.push_back({parent, callSite});
  cache.emplace(key, it->second);
  return it->second;
}

void Collector::executed(unsigned lane, const sim::ThreadState &t, uint32_t pc,
                         uint64_t cycle) {
  Track &track = tracks_[t.id];
  Lane &l = lanes_[lane];
  const uint32_t context = track.stack.back();
  if (context >= l.instructions.size()) {
    l.instructions.resize(context + 1);
    l.cycles.resize(context + 1);
  }
  std::vector<uint64_t> &counts = l.instructions[context];
  if (counts.empty())
    counts.assign(kind_.size(), 0);
  ++counts[pc];
  if (timed_) {
    std::vector<uint64_t> &cycles = l.cycles[context];
    if (cycles.empty())
      cycles.assign(kind_.size(), 0);
    cycles[pc] +=
        static_cast<uint64_t>(static_cast<int64_t>(cycle) - track.lastIssue);
    track.lastIssue = static_cast<int64_t>(cycle);
  }
  // A call or return that faulted left the pc where it was: the stack stays.
  if (t.pc == pc || pc >= textWords_)
    return;
  if (kind_[pc] == Call)
    track.stack.push_back(
        track.stack.size() < MaxDepth ? child(lane, context, pc) : context);
  else if (kind_[pc] == Return && track.stack.size() > 1)
    track.stack.pop_back();
}

std::vector<Sample> Collector::samples() const {
  std::vector<Sample> out;
  for (uint32_t c = 0; c < contexts_.size(); ++c)
    for (uint32_t pc = 0; pc < kind_.size(); ++pc) {
      Sample s{c, pc, 0, 0};
      for (const Lane &l : lanes_) {
        if (c < l.instructions.size() && !l.instructions[c].empty())
          s.instructions += l.instructions[c][pc];
        if (c < l.cycles.size() && !l.cycles[c].empty())
          s.cycles += l.cycles[c][pc];
      }
      if (s.instructions || s.cycles)
        out.push_back(s);
    }
  return out;
}

std::vector<uint32_t> Collector::callChain(uint32_t context) const {
  std::vector<uint32_t> chain;
  for (uint32_t c = context; c != 0; c = contexts_[c].parent)
    chain.push_back(contexts_[c].callSite);
  std::reverse(chain.begin(), chain.end());
  return chain;
}

} // namespace trax::profile
