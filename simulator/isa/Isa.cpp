#include "trax/isa/Isa.h"

#include <array>
#include <stdexcept>

namespace trax::isa {
namespace {

constexpr bool mentions(std::string_view operands, std::string_view token) {
  // Tokens are separated by ", " "(" ")"; "rs1" must not match inside "rs12"
  // (no such token).
  for (size_t pos = operands.find(token); pos != std::string_view::npos;
       pos = operands.find(token, pos + 1)) {
    size_t end = pos + token.size();
    bool leftOk = pos == 0 || operands[pos - 1] == ' ' ||
                  operands[pos - 1] == '(' || operands[pos - 1] == ',';
    bool rightOk = end == operands.size() || operands[end] == ',' ||
                   operands[end] == '(' || operands[end] == ')';
    if (leftOk && rightOk)
      return true;
  }
  return false;
}

constexpr uint8_t fieldsOf(std::string_view operands) {
  uint8_t f = 0;
  if (mentions(operands, "rd"))
    f |= FieldRd;
  if (mentions(operands, "rs1"))
    f |= FieldRs1;
  if (mentions(operands, "rs2"))
    f |= FieldRs2;
  if (mentions(operands, "rs3"))
    f |= FieldRs3;
  if (mentions(operands, "imm") || mentions(operands, "target"))
    f |= FieldImm;
  return f;
}

constexpr std::array<InsnInfo, NumOps> Table = {{
#define TRAX_INSN(ENUM, MNEMONIC, FORMAT, OPCODE, FUNCT, UNIT, LATENCY,        \
                  FEATURE, FLAGS, OPERANDS)                                    \
  {Op::ENUM, MNEMONIC,   Format::FORMAT,    OPCODE,                            \
   FUNCT,    Unit::UNIT, LATENCY,           Feature::FEATURE,                  \
   (FLAGS),  OPERANDS,   fieldsOf(OPERANDS)},
#include "trax/Instructions.inc"
#undef TRAX_INSN
}};

// Lookup tables: R-family instructions by funct, the others by opcode.
struct DecodeTables {
  std::array<int16_t, 256> byFunct;
  std::array<int16_t, 64> byOpcode;
  DecodeTables() {
    byFunct.fill(-1);
    byOpcode.fill(-1);
    for (const InsnInfo &i : Table) {
      if (i.format == Format::R4 || i.opcode != 1)
        byOpcode[i.opcode] = static_cast<int16_t>(i.op);
      else
        byFunct[i.funct] = static_cast<int16_t>(i.op);
    }
  }
};
const DecodeTables &tables() {
  static const DecodeTables t;
  return t;
}

} // namespace

const InsnInfo &info(Op op) { return Table[static_cast<unsigned>(op)]; }

const char *unitName(Unit unit) {
  static const char *const names[] = {
      "INTADD", "INTMUL", "BITWISE", "FPADD", "FPMUL", "FPMIN",  "FPCMP",
      "FPINV",  "CONV",   "BLT",     "DEBUG", "LOCAL", "GLOBAL", "ATOMIC"};
  return names[static_cast<unsigned>(unit)];
}

std::optional<Op> opByMnemonic(std::string_view mnemonic) {
  for (const InsnInfo &i : Table)
    if (mnemonic == i.mnemonic)
      return i.op;
  return std::nullopt;
}

int32_t minImm(Format format) {
  switch (format) {
  case Format::I:
  case Format::IL:
  case Format::S:
  case Format::B:
    return -(1 << 13);
  case Format::J:
    return -(1 << 19);
  default:
    return 0;
  }
}

int32_t maxImm(Format format) {
  switch (format) {
  case Format::I:
  case Format::IL:
  case Format::S:
  case Format::B:
    return (1 << 13) - 1;
  case Format::ISH:
    return 31;
  case Format::U:
    return (1 << 20) - 1;
  case Format::J:
    return (1 << 19) - 1;
  default:
    return 0;
  }
}

std::optional<Fields> decode(uint32_t word) {
  const DecodeTables &t = tables();
  unsigned opcode = word & 63;
  int index = opcode == 1 ? t.byFunct[word >> 24] : t.byOpcode[opcode];
  if (index < 0)
    return std::nullopt;
  const InsnInfo &i = Table[static_cast<unsigned>(index)];
  Fields f;
  f.op = i.op;
  uint32_t a = (word >> 6) & 63, b = (word >> 12) & 63, c = (word >> 18) & 63;
  uint32_t used = 0; // bits of the word that the format gives meaning to
  switch (i.format) {
  case Format::R4:
    f.rd = static_cast<uint8_t>(a);
    f.rs1 = static_cast<uint8_t>(b);
    f.rs2 = static_cast<uint8_t>(c);
    f.rs3 = static_cast<uint8_t>((word >> 24) & 63);
    used = 0x3fffffffu;
    break;
  case Format::I:
  case Format::IL:
  case Format::ISH:
    f.rd = static_cast<uint8_t>(a);
    f.rs1 = static_cast<uint8_t>(b);
    f.imm = static_cast<int32_t>(word) >> 18;
    used = 0xffffffffu;
    if (i.format == Format::ISH && (f.imm < 0 || f.imm > 31))
      return std::nullopt;
    break;
  case Format::S:
    f.rs2 = static_cast<uint8_t>(a);
    f.rs1 = static_cast<uint8_t>(b);
    f.imm = static_cast<int32_t>(word) >> 18;
    used = 0xffffffffu;
    break;
  case Format::B:
    f.rs1 = static_cast<uint8_t>(a);
    f.rs2 = static_cast<uint8_t>(b);
    f.imm = static_cast<int32_t>(word) >> 18;
    used = 0xffffffffu;
    break;
  case Format::U:
    f.rd = static_cast<uint8_t>(a);
    f.imm = static_cast<int32_t>(word >> 12);
    used = 0xffffffffu;
    break;
  case Format::J:
    f.rd = static_cast<uint8_t>(a);
    f.imm = static_cast<int32_t>(word) >> 12;
    used = 0xffffffffu;
    break;
  default: // R family: only the fields the operands mention may be non-zero
    used = 0xff00003fu;
    if (i.fields & FieldRd) {
      f.rd = static_cast<uint8_t>(a);
      used |= 63u << 6;
    }
    if (i.fields & FieldRs1) {
      f.rs1 = static_cast<uint8_t>(b);
      used |= 63u << 12;
    }
    if (i.fields & FieldRs2) {
      f.rs2 = static_cast<uint8_t>(c);
      used |= 63u << 18;
    }
    break;
  }
  if (word & ~used)
    return std::nullopt;
  return f;
}

uint32_t encode(const Fields &f) {
  const InsnInfo &i = info(f.op);
  if (f.rd > 63 || f.rs1 > 63 || f.rs2 > 63 || f.rs3 > 63)
    throw std::invalid_argument(std::string(i.mnemonic) +
                                ": register number above 63");
  bool hasImm = i.fields & FieldImm;
  if (hasImm && (f.imm < minImm(i.format) || f.imm > maxImm(i.format)))
    throw std::invalid_argument(std::string(i.mnemonic) + ": immediate " +
                                std::to_string(f.imm) + " out of range");
  auto imm14 = [&] { return (static_cast<uint32_t>(f.imm) & 0x3fffu) << 18; };
  uint32_t w = i.opcode;
  switch (i.format) {
  case Format::R4:
    return w | f.rd << 6 | f.rs1 << 12 | f.rs2 << 18 |
           static_cast<uint32_t>(f.rs3) << 24;
  case Format::I:
  case Format::IL:
  case Format::ISH:
    return w | f.rd << 6 | f.rs1 << 12 | imm14();
  case Format::S:
    return w | f.rs2 << 6 | f.rs1 << 12 | imm14();
  case Format::B:
    return w | f.rs1 << 6 | f.rs2 << 12 | imm14();
  case Format::U:
  case Format::J:
    return w | f.rd << 6 | (static_cast<uint32_t>(f.imm) & 0xfffffu) << 12;
  default:
    w |= static_cast<uint32_t>(i.funct) << 24;
    if (i.fields & FieldRd)
      w |= f.rd << 6;
    if (i.fields & FieldRs1)
      w |= f.rs1 << 12;
    if (i.fields & FieldRs2)
      w |= f.rs2 << 18;
    return w;
  }
}

const char *registerName(unsigned r) {
  static const std::array<std::string, 64> names = [] {
    std::array<std::string, 64> n;
    n[0] = "zero";
    n[1] = "ra";
    n[2] = "sp";
    n[3] = "fp";
    for (unsigned k = 0; k < 8; ++k)
      n[4 + k] = "a" + std::to_string(k);
    for (unsigned k = 0; k < 24; ++k)
      n[12 + k] = "t" + std::to_string(k);
    for (unsigned k = 0; k < 28; ++k)
      n[36 + k] = "s" + std::to_string(k);
    return n;
  }();
  return r < 64 ? names[r].c_str() : "?";
}

static_assert(NumOps < 256,
              "decoded instructions keep the op in a byte-sized table index");

} // namespace trax::isa
