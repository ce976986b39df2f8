// Builds TRaX executables in memory from C++ (until the assembler exists, and
// afterwards for simulator unit tests): instructions by table op, labels for
// branches, data, a real ELF.
#pragma once

#include "trax/isa/Isa.h"
#include "trax/sim/Program.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace trax::sim {

namespace reg {
inline constexpr unsigned zero = 0, ra = 1, sp = 2, fp = 3;
inline constexpr unsigned a0 = 4, a1 = 5, a2 = 6, a3 = 7, a4 = 8, a5 = 9,
                          a6 = 10, a7 = 11;
inline constexpr unsigned t(unsigned k) { return 12 + k; } // t0..t23
inline constexpr unsigned s(unsigned k) { return 36 + k; } // s0..s27
} // namespace reg

class ProgramBuilder {
public:
  struct Label {
    uint32_t id;
  };
  static constexpr uint32_t TextBase = 0x1000;
  static constexpr uint32_t DataBase = LocalStoreBase;

  Label newLabel();
  void bind(Label label);
  // The byte address the next instruction will have.
  uint32_t here() const {
    return TextBase + 4 * static_cast<uint32_t>(words_.size());
  }

  // Any instruction by its fields (those the format does not use must be 0).
  void emit(isa::Op op, unsigned rd = 0, unsigned rs1 = 0, unsigned rs2 = 0,
            int32_t imm = 0, unsigned rs3 = 0);
  void r(isa::Op op, unsigned rd, unsigned rs1, unsigned rs2 = 0) {
    emit(op, rd, rs1, rs2);
  }
  void i(isa::Op op, unsigned rd, unsigned rs1, int32_t imm) {
    emit(op, rd, rs1, 0, imm);
  }
  // Stores: value register rs2 to imm(rs1).
  void store(isa::Op op, unsigned value, unsigned base, int32_t imm) {
    emit(op, 0, base, value, imm);
  }
  void branch(isa::Op op, unsigned rs1, unsigned rs2, Label target);
  void jal(unsigned rd, Label target);
  void r4(isa::Op op, unsigned rd, unsigned rs1, unsigned rs2, unsigned rs3) {
    emit(op, rd, rs1, rs2, 0, rs3);
  }
  void op0(isa::Op op) { emit(op); } // halt, barrier
  // Pseudo-instructions of docs/isa.md: li (lui + addi), a float constant, mv.
  void li(unsigned rd, uint32_t value);
  void lf(unsigned rd, float value);
  // How many words li(rd, value) emits.
  static unsigned liLength(uint32_t value);
  void mv(unsigned rd, unsigned rs) { i(isa::Op::ADDI, rd, rs, 0); }
  void halt() { op0(isa::Op::HALT); }
  // A raw word in .text (for illegal-instruction tests).
  void word(uint32_t raw) { words_.push_back(raw); }

  // Local-store data: returns the local address.
  uint32_t data(std::span<const uint8_t> bytes, uint32_t align = 4);
  uint32_t dataWords(std::span<const uint32_t> words);
  uint32_t string(std::string_view text); // NUL-terminated
  uint32_t bss(uint32_t bytes, uint32_t align = 4);

  void setFlags(uint32_t flags) { flags_ = flags; }
  void setSlotMask(uint64_t mask) { slotMask_ = mask, hasSlotMask_ = true; }
  void setEntry(Label label) { entry_ = label.id, hasEntry_ = true; }

  // The ELF executable; throws std::logic_error for an unbound label or a
  // target out of range.
  std::vector<uint8_t> elf() const;
  Program program(const std::string &name = "<builder>") const;

private:
  struct Fixup {
    uint32_t index;
    uint32_t label;
  };
  std::vector<uint32_t> words_;
  std::vector<int64_t> labels_; // word index, -1 unbound
  std::vector<Fixup> fixups_;
  std::vector<uint8_t> data_;
  uint32_t bssBytes_ = 0;
  uint32_t flags_ = 0;
  uint64_t slotMask_ = 0;
  bool hasSlotMask_ = false;
  uint32_t entry_ = 0;
  bool hasEntry_ = false;
};

} // namespace trax::sim
