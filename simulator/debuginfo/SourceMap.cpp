#include "trax/debuginfo/SourceMap.h"
#include "SourceMapImpl.h"

#include "llvm/DebugInfo/DIContext.h"
#include "llvm/Support/Error.h"
#include "llvm/Support/MemoryBuffer.h"

#include <cerrno>
#include <cstring>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace trax::debuginfo {

SourceMap::SourceMap(SourceMap &&) noexcept = default;
SourceMap &SourceMap::operator=(SourceMap &&) noexcept = default;
SourceMap::~SourceMap() = default;

SourceMap SourceMap::fromImage(std::span<const uint8_t> elf, const std::string &name) {
  SourceMap map;
  map.bytes_.assign(elf.begin(), elf.end());
  map.name_ = name;
  return map;
}

SourceMap SourceMap::fromFile(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    SourceMap map;
    map.name_ = path;
    map.parsed_ = true;
    map.problem_ = path + ": cannot open file";
    return map;
  }
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return fromImage(bytes, path);
}

void SourceMap::parse() const {
  if (parsed_)
    return;
  parsed_ = true;
  llvm::MemoryBufferRef buffer(
      llvm::StringRef(reinterpret_cast<const char *>(bytes_.data()), bytes_.size()), name_);
  auto object = llvm::object::ObjectFile::createObjectFile(buffer);
  if (!object) {
    problem_ = name_ + ": " + llvm::toString(object.takeError());
    return;
  }
  bool hasLines = false;
  for (const llvm::object::SectionRef &s : (*object)->sections()) {
    auto sectionName = s.getName();
    if (!sectionName)
      llvm::consumeError(sectionName.takeError());
    else if (*sectionName == ".debug_line")
      hasLines = true;
  }
  if (!hasLines) {
    problem_ = name_ + ": no debug information (compile with trax-cc -g)";
    return;
  }
  auto impl = std::make_unique<Impl>();
  impl->object = std::move(*object);
  // Recoverable DWARF errors (a truncated table, a bad form) leave the rest readable.
  auto ignore = [](llvm::Error e) { llvm::consumeError(std::move(e)); };
  impl->dwarf = llvm::DWARFContext::create(*impl->object,
                                           llvm::DWARFContext::ProcessDebugRelocations::Ignore,
                                           nullptr, "", ignore, ignore);
  impl_ = std::move(impl);
}

std::vector<SourceFrame> SourceMap::frames(uint32_t pc) const {
  parse();
  std::vector<SourceFrame> out;
  if (!impl_)
    return out;
  llvm::DILineInfoSpecifier spec(llvm::DILineInfoSpecifier::FileLineInfoKind::RelativeFilePath,
                                 llvm::DILineInfoSpecifier::FunctionNameKind::ShortName);
  llvm::DIInliningInfo inlining = impl_->dwarf->getInliningInfoForAddress(
      {pc, llvm::object::SectionedAddress::UndefSection}, spec);
  for (uint32_t k = 0; k < inlining.getNumberOfFrames(); ++k) {
    const llvm::DILineInfo &f = inlining.getFrame(k);
    if (f.Line == 0 && f.FileName == llvm::DILineInfo::BadString)
      continue;
    SourceFrame frame;
    if (f.FunctionName != llvm::DILineInfo::BadString)
      frame.function = f.FunctionName;
    if (f.FileName != llvm::DILineInfo::BadString)
      frame.file = f.FileName;
    frame.line = f.Line;
    frame.column = f.Column;
    out.push_back(std::move(frame));
  }
  // The same chain with absolute paths, for readers of the source (the profiler's listing).
  spec.FLIKind = llvm::DILineInfoSpecifier::FileLineInfoKind::AbsoluteFilePath;
  llvm::DIInliningInfo absolute = impl_->dwarf->getInliningInfoForAddress(
      {pc, llvm::object::SectionedAddress::UndefSection}, spec);
  for (uint32_t k = 0, o = 0; k < absolute.getNumberOfFrames() && o < out.size(); ++k) {
    const llvm::DILineInfo &f = absolute.getFrame(k);
    if (f.Line == 0 && f.FileName == llvm::DILineInfo::BadString)
      continue;
    if (f.FileName != llvm::DILineInfo::BadString)
      out[o].path = f.FileName;
    ++o;
  }
  return out;
}

std::string SourceMap::describe(uint32_t pc) const {
  std::string text;
  for (const SourceFrame &f : frames(pc)) {
    text += text.empty() ? "" : ", inlined into ";
    text += f.function.empty() ? std::string("??") : f.function;
    text += " at " + (f.file.empty() ? std::string("??") : f.file);
    if (f.line) {
      text += ":" + std::to_string(f.line);
      if (f.column)
        text += ":" + std::to_string(f.column);
    }
  }
  return text;
}

namespace {

// The child's answer: the problem text, then one text per pc, each as a 32-bit length and
// its bytes.
void put(std::string &out, const std::string &s) {
  uint32_t n = static_cast<uint32_t>(s.size());
  out.append(reinterpret_cast<const char *>(&n), 4);
  out += s;
}

bool take(const std::string &in, size_t &at, std::string &s) {
  uint32_t n;
  if (in.size() - at < 4)
    return false;
  std::memcpy(&n, in.data() + at, 4);
  at += 4;
  if (in.size() - at < n)
    return false;
  s.assign(in, at, n);
  at += n;
  return true;
}

bool writeAll(int fd, const std::string &s) {
  for (size_t done = 0; done < s.size();) {
    ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

} // namespace

std::vector<std::string> SourceMap::describeIsolated(const std::vector<uint32_t> &pcs) const {
  std::vector<std::string> out(pcs.size());
  if (parsed_ && !impl_)
    return out; // already known to have no usable debug information
  int fds[2];
  if (::pipe(fds) != 0) {
    problem_ = name_ + ": cannot start the debug-information reader (pipe)";
    return out;
  }
  pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    problem_ = name_ + ": cannot start the debug-information reader (fork)";
    return out;
  }
  if (child == 0) {
    ::close(fds[0]);
    int devNull = ::open("/dev/null", O_WRONLY);
    if (devNull >= 0)
      ::dup2(devNull, STDERR_FILENO); // a crash report from the reader is not ours to print
    std::string answer;
    std::vector<std::string> texts;
    for (uint32_t pc : pcs)
      texts.push_back(describe(pc));
    put(answer, problem_);
    for (const std::string &t : texts)
      put(answer, t);
    _exit(writeAll(fds[1], answer) ? 0 : 3);
  }
  ::close(fds[1]);
  std::string answer;
  char buf[4096];
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  bool timedOut = false;
  for (;;) {
    int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                    deadline - std::chrono::steady_clock::now())
                                    .count());
    pollfd p{fds[0], POLLIN, 0};
    int ready = left > 0 ? ::poll(&p, 1, left) : 0;
    if (ready < 0 && errno == EINTR)
      continue;
    if (ready <= 0) {
      timedOut = true;
      ::kill(child, SIGKILL);
      break;
    }
    ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break;
    answer.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  size_t at = 0;
  std::string problem;
  bool complete = !timedOut && WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                  take(answer, at, problem);
  std::vector<std::string> texts(pcs.size());
  for (size_t k = 0; complete && k < pcs.size(); ++k)
    complete = take(answer, at, texts[k]);
  if (!complete) {
    problem_ = name_ + (timedOut ? ": reading the debug information took too long"
                                 : ": the debug information is damaged (LLVM's DWARF reader "
                                   "failed on it)");
    return out;
  }
  problem_ = problem;
  return texts;
}

} // namespace trax::debuginfo
