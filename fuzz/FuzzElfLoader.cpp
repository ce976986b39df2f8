// The ELF loader (trax_sim's loadProgram) and what trax-sim does next with a program it
// accepted: decode, disassemble, and a short run on a one-thread chip. Any input must end in
// a LoadError, a ConfigError or a (possibly faulting) run, never a crash or a hang.
#include "trax/isa/Disassembler.h"
#include "trax/sim/Machine.h"

#include <cstddef>
#include <cstdint>
#include <span>

using namespace trax;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  sim::Program program;
  try {
    program = sim::loadProgram(std::span<const uint8_t>(data, size), "fuzz.elf");
  } catch (const sim::LoadError &) {
    return 0;
  }
  for (size_t k = 0; k < program.text.size() && k < 4096; ++k)
    (void)isa::disassemble(program.text[k]);
  sim::ChipConfig chip;
  chip.tms = chip.tps = 1;
  chip.hostThreads = 1;
  chip.localStoreSize = 16 * 1024;
  chip.globalWords = 1u << 16;
  chip.maxInstructions = 20000; // bounded: loops end in an InstructionLimit fault
  chip.fma = program.flags & sim::EF_TRAX_FMA;
  try {
    MemoryImage image;
    sim::addFrameBuffer(image, 8, 8, chip.tms);
    sim::finishImage(image, chip.globalWords);
    sim::Machine machine(program, chip, image);
    (void)machine.run([](std::string_view) {});
  } catch (const sim::ConfigError &) {
  }
  return 0;
}
