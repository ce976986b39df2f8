// trax-mkdemo: writes a small TRaX executable built with the program builder,
// so that the simulator can be demonstrated before trax-cc exists.
#include "trax/sim/DemoPrograms.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>

int main(int argc, char **argv) {
  CLI::App app{"trax-mkdemo: writes a demo TRaX executable (mandelbrot)"};
  std::string output;
  uint32_t maxIterations = 256;
  app.add_option("-o,--output", output, "executable to write")->required();
  app.add_option("--max-iterations", maxIterations,
                 "mandelbrot iteration limit")
      ->check(CLI::Range(1u, 1u << 20));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::vector<uint8_t> elf = trax::sim::mandelbrotProgram(maxIterations).elf();
  std::ofstream out(output, std::ios::binary);
  out.write(reinterpret_cast<const char *>(elf.data()),
            static_cast<std::streamsize>(elf.size()));
  if (!out) {
    std::fprintf(stderr, "trax-mkdemo: error: %s: cannot write\n",
                 output.c_str());
    return 2;
  }
  return 0;
}
