// The TRaX ISA as data, generated from docs/isa.csv (trax/Instructions.inc):
// opcode enum, per-instruction properties, decoding and encoding of instruction
// words.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace trax::isa {

enum class Op : uint16_t {
#define TRAX_INSN(ENUM, ...) ENUM,
#include "trax/Instructions.inc"
#undef TRAX_INSN
};
#define TRAX_INSN(ENUM, ...) +1
inline constexpr unsigned NumOps = 0
#include "trax/Instructions.inc"
    ;
#undef TRAX_INSN

enum class Format : uint8_t {
  R,
  R1,
  RA,
  R0,
  RD,
  RS,
  RP,
  R4,
  I,
  ISH,
  IL,
  S,
  B,
  U,
  J
};
enum class Unit : uint8_t {
  INTADD,
  INTMUL,
  BITWISE,
  FPADD,
  FPMUL,
  FPMIN,
  FPCMP,
  FPINV,
  CONV,
  BLT,
  DEBUG,
  LOCAL,
  GLOBAL,
  ATOMIC
};
enum class Feature : uint8_t { BASE, FMA };

enum Flag : uint32_t {
  F_LOAD = 1u << 0,
  F_STORE = 1u << 1,
  F_LOCAL = 1u << 2,
  F_GLOBAL = 1u << 3,
  F_ATOMIC = 1u << 4,
  F_SYNC = 1u << 5,
  F_BRANCH = 1u << 6,
  F_JUMP = 1u << 7,
  F_INDIRECT = 1u << 8,
  F_TERMINATOR = 1u << 9,
  F_SIDE_EFFECT = 1u << 10,
  F_NO_RD = 1u << 11,
  F_MAY_FAULT = 1u << 12,
};

// The fields an instruction's assembly operands mention (from the table's
// operands column); every other field of the word must be zero.
enum Field : uint8_t {
  FieldRd = 1,
  FieldRs1 = 2,
  FieldRs2 = 4,
  FieldRs3 = 8,
  FieldImm = 16,
};

struct InsnInfo {
  Op op;
  const char *mnemonic;
  Format format;
  uint8_t opcode;
  uint8_t funct;
  Unit unit;
  uint8_t latency;
  Feature feature;
  uint32_t flags;
  const char *operands;
  uint8_t fields; // Field bits
};

const InsnInfo &info(Op op);
const char *unitName(Unit unit);
// Looks an instruction up by mnemonic ("fcvt.s.w"); nullopt if there is none.
std::optional<Op> opByMnemonic(std::string_view mnemonic);

// An instruction word split into fields; `imm` is sign-extended (zero-extended
// for lui).
struct Fields {
  Op op{};
  uint8_t rd = 0, rs1 = 0, rs2 = 0, rs3 = 0;
  int32_t imm = 0;
};

// Decodes a word; nullopt if it is no instruction (unknown opcode/funct, a
// non-zero unused field, a shift amount outside 0..31). Feature-gated
// instructions decode regardless of whether the chip has the feature; the
// caller checks info(op).feature.
std::optional<Fields> decode(uint32_t word);

// Encodes fields into a word; throws std::invalid_argument if a register is
// above 63 or the immediate does not fit the format.
uint32_t encode(const Fields &fields);

// Immediate range of a format: [minImm, maxImm].
int32_t minImm(Format format);
int32_t maxImm(Format format);

// Software name of register r (isa.md "Software names"): zero ra sp fp a0..a7
// t0..t23 s0..s27.
const char *registerName(unsigned r);

} // namespace trax::isa
