#include "trax/debugger/Run.h"

#include "trax/debugger/ProgramInfo.h"
#include "trax/debugger/Session.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace trax::debugger {

int runDebugSession(sim::Machine &machine, const sim::Program &program,
                    const std::string &programPath, const std::string &scriptPath,
                    uint32_t thread) {
  if (thread >= machine.numThreads())
    throw std::runtime_error("--debug-thread " + std::to_string(thread) +
                             ": the chip has threads 0-" +
                             std::to_string(machine.numThreads() - 1));
  std::ifstream script;
  if (!scriptPath.empty()) {
    script.open(scriptPath);
    if (!script)
      throw std::runtime_error(scriptPath + ": cannot read the debugger script");
  }
  std::unique_ptr<ProgramInfo> info = ProgramInfo::load(programPath);
  SessionOptions options;
  options.in = scriptPath.empty() ? &std::cin : &script;
  options.out = &std::cout;
  // A transcript of a script or a pipe shows each command after its prompt.
  options.echo = !scriptPath.empty() || !::isatty(STDIN_FILENO);
  options.thread = thread;
  Session session(machine, program, *info, options);
  int status = session.run([](std::string_view bytes) {
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
  std::cout.flush();
  return status;
}

} // namespace trax::debugger
