// The files of trax-sim --profile (docs/profiler.md): JSON, folded stacks,
// annotated source, and the stderr summary.
#include "trax/profile/Profile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace trax::profile {

namespace {

nlohmann::json countsJson(const Profile &p, const Counts &c) {
  nlohmann::json j{{"instructions", c.instructions}};
  if (p.timed) {
    j["cycles"] = c.cycles;
    nlohmann::json stalls = nlohmann::json::object();
    for (size_t k = 0; k < p.stallCauses.size(); ++k)
      stalls[p.stallCauses[k]] = k < c.stalls.size() ? c.stalls[k] : 0;
    j["stall_cycles"] = stalls;
  }
  return j;
}

std::string percent(uint64_t part, uint64_t whole) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%5.1f%%",
                whole ? 100.0 * double(part) / double(whole) : 0.0);
  return buf;
}

// Line 0 is DWARF's "no source line" (code the compiler merged or hoisted).
std::string location(const std::string &file, uint32_t line) {
  if (file.empty())
    return std::string();
  return file + ":" + std::to_string(line) +
         (line ? "" : " (no line: compiler-generated)");
}

uint64_t stallSum(const Counts &c) {
  uint64_t s = 0;
  for (uint64_t v : c.stalls)
    s += v;
  return s;
}

} // namespace

std::string profileJson(const Profile &p) {
  nlohmann::json j;
  j["program"] = p.program;
  j["mode"] = p.timed ? "timing" : "functional";
  j["weight"] = p.weightName();
  j["debug_info"] = p.debugInfo;
  if (!p.note.empty())
    j["note"] = p.note;
  j["totals"] = countsJson(p, p.totals);
  if (p.timed) {
    j["chip_cycles"] = p.chipCycles;
    j["stall_causes"] = p.stallCauses;
  }
  j["definitions"] = {
      {"self", "counted at the instruction's innermost source frame (inlined "
               "functions are "
               "functions)"},
      {"total", "counted once wherever the function or line is on the stack: "
                "inlining sites "
                "and the dynamic call stack"},
      {"cycles",
       "thread-cycles: for each issue, the cycles since the thread's previous "
       "issue (the stall before it plus its issue cycle)"},
      {"stall_cycles",
       "the cycle-level model's stall cycles charged to the instruction "
       "issued after the stall, by cause (self only)"}};
  nlohmann::json functions = nlohmann::json::array();
  for (const FunctionRow &f : p.functions)
    functions.push_back({{"name", f.name},
                         {"self", countsJson(p, f.self)},
                         {"total", countsJson(p, f.total)}});
  j["functions"] = functions;
  nlohmann::json lines = nlohmann::json::array();
  for (const LineRow &l : p.lines)
    lines.push_back({{"file", l.file},
                     {"path", l.path},
                     {"line", l.line},
                     {"function", l.function},
                     {"self", countsJson(p, l.self)},
                     {"total", countsJson(p, l.total)}});
  j["lines"] = lines;
  nlohmann::json pcs = nlohmann::json::array();
  for (const PcRow &r : p.pcs) {
    char address[16];
    std::snprintf(address, sizeof address, "0x%08x", r.address);
    nlohmann::json row = countsJson(p, r.self);
    row["pc"] = address;
    row["function"] = r.where.function;
    if (!r.where.file.empty()) {
      row["file"] = r.where.file;
      row["line"] = r.where.line;
    }
    pcs.push_back(row);
  }
  j["pcs"] = pcs;
  return j.dump(1) + "\n";
}

std::string foldedText(const Profile &p) {
  std::string out;
  for (const auto &[stack, weight] : p.folded)
    out += stack + " " + std::to_string(weight) + "\n";
  return out;
}

std::string annotatedText(const Profile &p) {
  const uint64_t total = p.weight(p.totals);
  // Hot: among the 10 heaviest lines by self weight, those with at least 1% of
  // the total.
  std::set<std::pair<std::string, uint32_t>> hot;
  for (size_t k = 0; k < p.lines.size() && k < 10; ++k) {
    const LineRow &l = p.lines[k];
    if (p.weight(l.self) * 100 >= total && p.weight(l.self) > 0)
      hot.insert({l.path.empty() ? l.file : l.path, l.line});
  }
  std::map<std::string, std::map<uint32_t, const LineRow *>> byFile;
  std::map<std::string, uint64_t> fileWeight;
  for (const LineRow &l : p.lines) {
    const std::string key = l.path.empty() ? l.file : l.path;
    byFile[key][l.line] = &l;
    fileWeight[key] += p.weight(l.self);
  }
  std::vector<std::string> files;
  for (const auto &[f, w] : fileWeight)
    files.push_back(f);
  std::stable_sort(files.begin(), files.end(),
                   [&](const std::string &a, const std::string &b) {
                     return fileWeight[a] > fileWeight[b];
                   });

  std::ostringstream out;
  out << "# trax-sim --profile: " << p.program << " ("
      << (p.timed ? "timing" : "functional")
      << " mode)\n# self: the line's own " << p.weightName()
      << " (code inlined from elsewhere counts at its own line); total: with "
         "everything "
         "it calls or has inlined into it; '>>' marks the hottest lines (the "
         "top 10 by "
         "self with at least 1%).\n";
  if (p.timed)
    out << "# columns: self cycles, % of all " << total
        << " thread-cycles, total cycles, self instructions, self stall "
           "cycles\n";
  else
    out << "# columns: self instructions, % of all " << total
        << ", total instructions\n";
  if (!p.debugInfo) {
    out << "# " << p.note << "\n";
    return out.str();
  }
  for (const std::string &file : files) {
    const auto &rows = byFile[file];
    const LineRow &any = *rows.begin()->second;
    out << "\n== " << (any.file.empty() ? file : any.file) << "  (self "
        << fileWeight[file] << " " << p.weightName() << ", "
        << percent(fileWeight[file], total) << ")\n";
    std::vector<std::string> source;
    {
      std::ifstream in(file);
      for (std::string line; std::getline(in, line);)
        source.push_back(line);
    }
    if (source.empty())
      out << "   (source not readable at " << file << ": counted lines only)\n";
    // Lines with counts, with 2 lines of context around them.
    std::set<uint32_t> shown;
    for (const auto &[line, row] : rows)
      for (int64_t k = int64_t(line) - 2; k <= int64_t(line) + 2; ++k)
        if (k >= 1 &&
            (source.empty() ? k == line : k <= int64_t(source.size())))
          shown.insert(static_cast<uint32_t>(k));
    if (rows.count(0))
      shown.insert(0);
    uint32_t previous = 0;
    bool first = true;
    for (uint32_t line : shown) {
      if (!first && line > previous + 1)
        out << "   ...\n";
      first = false;
      previous = line;
      auto it = rows.find(line);
      char counts[128] = "";
      if (it != rows.end()) {
        const LineRow &r = *it->second;
        if (p.timed)
          std::snprintf(counts, sizeof counts, "%12llu %s %12llu %12llu %12llu",
                        (unsigned long long)r.self.cycles,
                        percent(r.self.cycles, total).c_str(),
                        (unsigned long long)r.total.cycles,
                        (unsigned long long)r.self.instructions,
                        (unsigned long long)stallSum(r.self));
        else
          std::snprintf(counts, sizeof counts, "%12llu %s %12llu",
                        (unsigned long long)r.self.instructions,
                        percent(r.self.instructions, total).c_str(),
                        (unsigned long long)r.total.instructions);
      }
      const int width = p.timed ? 12 + 7 + 13 * 3 : 12 + 7 + 13;
      char head[200];
      std::snprintf(head, sizeof head, "%s %-*s %5u | ",
                    hot.count({file, line}) ? ">>" : "  ", width, counts, line);
      out << head
          << (line == 0 ? std::string("(no line: compiler-generated code)")
              : line <= source.size() ? source[line - 1]
                                      : std::string())
          << "\n";
    }
  }
  return out.str();
}

void writeProfileFiles(const Profile &p, const std::string &file) {
  auto write = [](const std::string &path, const std::string &text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out)
      throw ProfileError(path + ": cannot write the profile (" +
                         std::strerror(errno) + ")");
    out << text;
    out.flush();
    if (!out)
      throw ProfileError(path + ": cannot write the profile (" +
                         std::strerror(errno) + ")");
  };
  write(file, profileJson(p));
  write(file + ".folded", foldedText(p));
  write(file + ".annotated.txt", annotatedText(p));
}

std::string summaryText(const Profile &p, const std::string &file, size_t top) {
  const uint64_t total = p.weight(p.totals);
  std::ostringstream out;
  out << "profile: " << total << " "
      << (p.timed ? "thread-cycles" : "instructions")
      << (p.timed
              ? " (" + std::to_string(p.totals.instructions) + " instructions)"
              : "")
      << " -> " << file << ", " << file << ".folded, " << file
      << ".annotated.txt\n";
  if (!p.note.empty())
    out << "  note: " << p.note << "\n";
  if (p.timed && total) {
    out << "  thread-cycles: " << percent(p.totals.instructions, total)
        << " issue";
    for (size_t k = 0; k < p.stallCauses.size() && k < p.totals.stalls.size();
         ++k)
      out << ", " << percent(p.totals.stalls[k], total) << " "
          << p.stallCauses[k];
    out << "\n";
  }
  out << "  top functions (self " << p.weightName() << ", total):\n";
  for (size_t k = 0; k < p.functions.size() && k < top; ++k) {
    const FunctionRow &f = p.functions[k];
    out << "    " << percent(p.weight(f.self), total) << " "
        << percent(p.weight(f.total), total) << "  " << f.name << "\n";
  }
  if (p.debugInfo) {
    out << "  top lines (self " << p.weightName() << "):\n";
    for (size_t k = 0; k < p.lines.size() && k < top; ++k) {
      const LineRow &l = p.lines[k];
      out << "    " << percent(p.weight(l.self), total) << "  "
          << location(l.file, l.line) << "  " << l.function << "\n";
    }
  }
  return out.str();
}

} // namespace trax::profile
