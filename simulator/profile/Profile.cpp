// Profile::build: resolves every (context, pc) sample into frames and adds it
// up per function, line and pc, and into folded stacks.
#include "trax/profile/Profile.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

namespace trax::profile {

namespace {

std::string hexAddress(uint32_t a) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", a);
  return buf;
}

// Frames of each pc, outermost first, computed once.
class FrameCache {
public:
  FrameCache(const ProfileInput &in) : in_(in), cache_(in.textWords + 8) {}

  const std::vector<Frame> &at(uint32_t pc) {
    if (pc >= cache_.size())
      cache_.resize(pc + 1);
    auto &slot = cache_[pc];
    if (slot)
      return *slot;
    const uint32_t address = in_.textBase + 4 * pc;
    std::vector<Frame> frames;
    if (in_.map)
      for (const debuginfo::SourceFrame &f : in_.map->frames(address))
        frames.push_back({f.function, f.file, f.path, f.line});
    std::reverse(frames.begin(), frames.end());
    const debuginfo::FunctionSymbol *symbol =
        in_.map ? in_.map->symbolAt(address) : nullptr;
    if (frames.empty())
      frames.push_back(
          {symbol ? symbol->name : hexAddress(address), "", "", 0});
    for (Frame &f : frames)
      if (f.function.empty())
        f.function = symbol ? symbol->name : "??";
    slot = std::move(frames);
    return *slot;
  }

private:
  const ProfileInput &in_;
  std::vector<std::optional<std::vector<Frame>>> cache_;
};

void add(Counts &into, const Counts &c) {
  into.instructions += c.instructions;
  into.cycles += c.cycles;
  if (into.stalls.size() < c.stalls.size())
    into.stalls.resize(c.stalls.size(), 0);
  for (size_t k = 0; k < c.stalls.size(); ++k)
    into.stalls[k] += c.stalls[k];
}

std::string frameName(const std::string &function) {
  std::string s = function;
  std::replace(s.begin(), s.end(), ';', ':'); // ';' separates frames
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

} // namespace

Profile Profile::build(const ProfileInput &in) {
  Profile p;
  p.program = in.program;
  p.timed = in.collector->timed();
  p.chipCycles = in.chipCycles;
  p.stallCauses = in.stalls.causes;
  p.debugInfo = in.map && in.map->hasDebugInfo();
  if (!p.debugInfo) {
    p.note = in.map && !in.map->problem().empty()
                 ? in.map->problem()
                 : in.program + ": no debug information";
    p.note += "; functions come from the ELF symbols (or are pc addresses) and "
              "there is no "
              "line data";
    if (p.note.find("trax-cc -g") == std::string::npos)
      p.note += " (compile with trax-cc -g)";
  }
  FrameCache frames(in);
  const std::vector<Sample> samples = in.collector->samples();

  // Per pc: its own counts, the stalls added once per pc (they are not split by
  // context).
  std::map<uint32_t, Counts> byPc;
  for (const Sample &s : samples) {
    Counts &c = byPc[s.pc];
    c.instructions += s.instructions;
    c.cycles += s.cycles;
  }
  for (auto &[pc, c] : byPc)
    if (pc < in.stalls.byPc.size())
      c.stalls = in.stalls.byPc[pc];
  std::map<std::string, FunctionRow> functions;
  std::map<std::pair<std::string, uint32_t>, LineRow> lines;
  for (const auto &[pc, c] : byPc) {
    const Frame &leaf = frames.at(pc).back();
    add(p.totals, c);
    p.pcs.push_back({in.textBase + 4 * pc, c, leaf});
    FunctionRow &f = functions[leaf.function];
    f.name = leaf.function;
    add(f.self, c);
    if (leaf.line || !leaf.file.empty()) {
      LineRow &l =
          lines[{leaf.path.empty() ? leaf.file : leaf.path, leaf.line}];
      l.file = leaf.file, l.path = leaf.path, l.line = leaf.line,
      l.function = leaf.function;
      add(l.self, c);
    }
  }

  // Inclusive counts and folded stacks need the dynamic context of every
  // sample.
  std::map<std::string, uint64_t> folded;
  for (const Sample &s : samples) {
    std::vector<const Frame *> stack;
    for (uint32_t site : in.collector->callChain(s.context))
      for (const Frame &f : frames.at(site))
        stack.push_back(&f);
    for (const Frame &f : frames.at(s.pc))
      stack.push_back(&f);
    const Counts c{s.instructions, s.cycles, {}};
    std::set<std::string> seenFunctions;
    std::set<std::pair<std::string, uint32_t>> seenLines;
    std::string key;
    for (const Frame *f : stack) {
      if (seenFunctions.insert(f->function).second) {
        FunctionRow &row = functions[f->function];
        row.name = f->function;
        add(row.total, c);
      }
      if (f->line || !f->file.empty()) {
        std::pair<std::string, uint32_t> lineKey{
            f->path.empty() ? f->file : f->path, f->line};
        if (seenLines.insert(lineKey).second) {
          LineRow &row = lines[lineKey];
          if (row.file.empty() && row.path.empty())
            row.file = f->file, row.path = f->path, row.line = f->line,
            row.function = f->function;
          add(row.total, c);
        }
      }
      key += (key.empty() ? "" : ";") + frameName(f->function);
    }
    const uint64_t w = p.timed ? s.cycles : s.instructions;
    if (w)
      folded[key] += w;
  }
  p.folded.assign(folded.begin(), folded.end());
  for (auto &[name, row] : functions)
    p.functions.push_back(std::move(row));
  for (auto &[key, row] : lines)
    p.lines.push_back(std::move(row));
  auto heavier = [&](const auto &a, const auto &b) {
    const uint64_t wa = p.weight(a.self), wb = p.weight(b.self);
    if (wa != wb)
      return wa > wb;
    return p.weight(a.total) > p.weight(b.total);
  };
  std::stable_sort(p.functions.begin(), p.functions.end(), heavier);
  std::stable_sort(p.lines.begin(), p.lines.end(), heavier);
  return p;
}

} // namespace trax::profile
