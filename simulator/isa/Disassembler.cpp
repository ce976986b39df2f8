#include "trax/isa/Disassembler.h"

#include <cstdio>

namespace trax::isa {

std::string disassemble(const Fields &f) {
  const InsnInfo &i = info(f.op);
  std::string out = i.mnemonic;
  std::string_view ops = i.operands;
  if (!ops.empty())
    out += ' ';
  // Substitutes each operand token of the table's operands column.
  for (size_t k = 0; k < ops.size();) {
    auto starts = [&](std::string_view tok) {
      return ops.substr(k, tok.size()) == tok;
    };
    if (starts("rd")) {
      out += registerName(f.rd);
      k += 2;
    } else if (starts("rs1") || starts("rs2") || starts("rs3")) {
      uint8_t r = ops[k + 2] == '1' ? f.rs1 : ops[k + 2] == '2' ? f.rs2 : f.rs3;
      out += registerName(r);
      k += 3;
    } else if (starts("imm")) {
      out += std::to_string(f.imm);
      k += 3;
    } else if (starts("target")) {
      out += std::to_string(f.imm);
      k += 6;
    } else {
      out += ops[k++];
    }
  }
  return out;
}

std::string disassemble(uint32_t word) {
  if (auto f = decode(word))
    return disassemble(*f);
  char buf[32];
  std::snprintf(buf, sizeof buf, ".word 0x%08x", word);
  return buf;
}

} // namespace trax::isa
