// Prints instructions in the canonical assembly syntax of docs/isa.md: the
// mnemonic, a space, then the table's operands with registers by software name,
// immediates in decimal and branch/jal targets as the signed word offset the
// encoding holds.
#pragma once

#include "trax/isa/Isa.h"

#include <cstdint>
#include <string>

namespace trax::isa {

std::string disassemble(const Fields &fields);
// An illegal word prints as ".word 0x...".
std::string disassemble(uint32_t word);

} // namespace trax::isa
