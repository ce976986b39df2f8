// Refuses, at the user's #include line, the standard headers that need what
// TRaX lacks. Headers included by the library itself are not checked (libc++
// includes some of these internally for parts TRaX code can use).
#include "RefusedHeaders.h"

#include <clang/Basic/SourceManager.h>
#include <clang/Lex/PPCallbacks.h>
#include <clang/Lex/Preprocessor.h>
#include <llvm/ADT/StringSwitch.h>

namespace trax::driver {

namespace {

constexpr std::string_view noHeap =
    "it allocates from a heap, which TRaX does not have; use std::array, a "
    "fixed-size array or std::span over one, or keep large data in global "
    "memory (trax::global<T>, loadi/storei)";
constexpr std::string_view noStrings =
    "std::string allocates from a heap, which TRaX does not have; use "
    "const char * or std::string_view, and snprintf into a char array";
constexpr std::string_view noStreams =
    "C++ streams need a heap, locales and files, which TRaX does not have; "
    "use printf (<cstdio> or trax.hpp)";
constexpr std::string_view noThreads =
    "TRaX threads are the hardware's own (every thread runs trax_main); use "
    "atomicinc, barrier and the semaphores of trax.hpp";
constexpr std::string_view noExceptions =
    "TRaX has no exceptions; return an error value or std::optional";
constexpr std::string_view noRtti =
    "TRaX has no run-time type information; use virtual functions or a "
    "type tag";
constexpr std::string_view noFiles =
    "TRaX programs have no file system; the scene comes in global memory "
    "(trax-sim --model) and output goes through printf and the frame buffer";
constexpr std::string_view noClock =
    "TRaX has no wall clock; trax_clock() counts the thread's cycles";
constexpr std::string_view noLocale =
    "TRaX has no locales or wide characters; use char and the C locale's "
    "functions of <cctype>";
constexpr std::string_view noSignals =
    "TRaX has no signals or non-local jumps";
constexpr std::string_view glmStrings =
    "glm::to_string builds a std::string, which needs a heap TRaX does not "
    "have; print the components with printf (\"%f %f %f\", v.x, v.y, v.z)";
constexpr std::string_view notStandard =
    "<bits/stdc++.h> is GCC's internal header, not standard C++; include the "
    "headers you use (<algorithm>, <cmath>, <array>, ...)";

} // namespace

std::optional<std::string_view> refusedHeaderReason(std::string_view name) {
  using Reason = std::optional<std::string_view>;
  return llvm::StringSwitch<Reason>(llvm::StringRef(name.data(), name.size()))
      .Cases("vector", "deque", "list", "forward_list", "map", "set", noHeap)
      .Cases("unordered_map", "unordered_set", "queue", "stack", "valarray",
             noHeap)
      .Cases("memory", "memory_resource", "scoped_allocator", "any", noHeap)
      .Cases("flat_map", "flat_set", "inplace_vector", "generator", noHeap)
      .Cases("string", "sstream", "spanstream", "syncstream", "regex",
             noStrings)
      .Cases("format", "print", "charconv", noStrings)
      .Cases("iostream", "istream", "ostream", "fstream", "iomanip", noStreams)
      .Cases("ios", "iosfwd", "streambuf", "strstream", noStreams)
      .Cases("thread", "mutex", "shared_mutex", "condition_variable", "future",
             noThreads)
      .Cases("semaphore", "latch", "barrier", "stop_token", "atomic",
             noThreads)
      .Cases("threads.h", "pthread.h", "stdatomic.h", noThreads)
      .Cases("exception", "stdexcept", "system_error", "expected", noExceptions)
      .Cases("typeinfo", "typeindex", noRtti)
      .Cases("filesystem", "fcntl.h", "unistd.h", "dirent.h", "sys/stat.h",
             noFiles)
      .Cases("chrono", "ctime", "time.h", "sys/time.h", noClock)
      .Cases("locale", "clocale", "locale.h", "codecvt", noLocale)
      .Cases("cwchar", "cwctype", "wchar.h", "wctype.h", "cuchar", noLocale)
      .Case("uchar.h", noLocale)
      .Cases("csignal", "signal.h", "csetjmp", "setjmp.h", noSignals)
      .Cases("malloc.h", "alloca.h", noHeap)
      .Case("bits/stdc++.h", notStandard)
      .Case("glm/gtx/string_cast.hpp", glmStrings)
      .Default(std::nullopt);
}

namespace {

class RefusedHeaderCheck : public clang::PPCallbacks {
public:
  RefusedHeaderCheck(clang::DiagnosticsEngine &diagnostics,
                     clang::SourceManager &sources)
      : diagnostics_(diagnostics), sources_(sources),
        id_(diagnostics.getCustomDiagID(
            clang::DiagnosticsEngine::Fatal,
            "<%0> cannot be used in TRaX code: %1")) {}

  void InclusionDirective(clang::SourceLocation hash, const clang::Token &,
                          llvm::StringRef fileName, bool,
                          clang::CharSourceRange range,
                          clang::OptionalFileEntryRef, llvm::StringRef,
                          llvm::StringRef, const clang::Module *, bool,
                          clang::SrcMgr::CharacteristicKind) override {
    if (sources_.isInSystemHeader(sources_.getExpansionLoc(hash)))
      return;
    if (auto reason = refusedHeaderReason(
            std::string_view(fileName.data(), fileName.size())))
      diagnostics_.Report(range.getBegin(), id_)
          << fileName << llvm::StringRef(reason->data(), reason->size())
          << range;
  }

  // Some refused headers exist in neither libc++ 19 nor the C library
  // (<flat_map>, <pthread.h>, ...): no "file not found" for them, the
  // InclusionDirective that follows reports why.
  bool FileNotFound(llvm::StringRef fileName) override {
    return refusedHeaderReason(
               std::string_view(fileName.data(), fileName.size()))
        .has_value();
  }

private:
  clang::DiagnosticsEngine &diagnostics_;
  clang::SourceManager &sources_;
  unsigned id_;
};

} // namespace

void checkRefusedHeaders(clang::CompilerInstance &compiler) {
  compiler.getPreprocessor().addPPCallbacks(
      std::make_unique<RefusedHeaderCheck>(compiler.getDiagnostics(),
                                           compiler.getSourceManager()));
}

} // namespace trax::driver
