#include "trax/profile/Session.h"

#include "trax/sim/Machine.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace trax::profile {

namespace {

// Before a possibly long simulation: every output file can be created.
void checkWritable(const std::string &path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw ProfileError(path + ": cannot write the profile (" +
                       std::strerror(errno) + ")");
}

} // namespace

Session::Session(std::string file, std::string programPath,
                 const sim::Program &program, bool fma, bool timed)
    : file_(std::move(file)), programPath_(std::move(programPath)),
      textBase_(program.textBase),
      textWords_(static_cast<uint32_t>(program.text.size())),
      collector_(sim::decodeProgram(program, fma), textWords_, timed) {
  if (file_.empty())
    throw ProfileError("--profile needs a file name");
  checkWritable(file_);
  checkWritable(file_ + ".folded");
  checkWritable(file_ + ".annotated.txt");
}

Profile Session::finish(const StallTable &stalls, uint64_t chipCycles,
                        bool quiet) {
  debuginfo::SourceMap map = debuginfo::SourceMap::fromFile(programPath_);
  ProfileInput in;
  in.program = programPath_;
  in.textBase = textBase_;
  in.textWords = textWords_;
  in.collector = &collector_;
  in.map = &map;
  in.stalls = stalls;
  in.chipCycles = chipCycles;
  Profile p = Profile::build(in);
  writeProfileFiles(p, file_);
  if (!quiet)
    std::fputs(summaryText(p, file_).c_str(), stderr);
  return p;
}

} // namespace trax::profile
