#include "trax/profile/Collector.h"

#include <algorithm>
#include <map>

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
  if (context >= l.rows.size())
    l.rows.resize(context + 1);
  Cell &cell = cellOf(l.rows[context], pc);
  ++cell.instructions;
  if (timed_) {
    cell.cycles +=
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

Collector::Cell &Collector::cellOf(Row &row, uint32_t pc) {
  if (row.cells.empty()) {
    row.base = pc;
    row.cells.resize(1);
  } else if (pc < row.base) {
    row.cells.insert(row.cells.begin(), row.base - pc, Cell{});
    row.base = pc;
  } else if (pc - row.base >= row.cells.size()) {
    row.cells.resize(pc - row.base + 1);
  }
  return row.cells[pc - row.base];
}

std::vector<Sample> Collector::samples() const {
  std::vector<Sample> out;
  for (uint32_t c = 0; c < contexts_.size(); ++c) {
    std::map<uint32_t, Cell> merged;
    for (const Lane &l : lanes_)
      if (c < l.rows.size())
        for (size_t k = 0; k < l.rows[c].cells.size(); ++k) {
          const Cell &cell = l.rows[c].cells[k];
          if (cell.instructions || cell.cycles) {
            Cell &m = merged[l.rows[c].base + static_cast<uint32_t>(k)];
            m.instructions += cell.instructions;
            m.cycles += cell.cycles;
          }
        }
    for (const auto &[pc, cell] : merged)
      out.push_back({c, pc, cell.instructions, cell.cycles});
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
