// The TRaX `print` formatter (docs/isa.md "Printing"): a printf-style format
// string whose arguments are 32-bit words, floats as binary32. Standalone (no
// simulator dependencies) so that trax-sim and `--host` programs print exactly
// the same bytes.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace trax {

// A malformed format string or an unreadable argument; the message says what
// and where.
struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Returns argument word `index` (0-based, in conversion order, `*` included);
// throws FormatError (or anything else) when the word cannot be read.
using WordReader = std::function<uint32_t(uint32_t index)>;
// Returns the NUL-terminated string at `address` (for %s); throws when it
// cannot be read.
using StringReader = std::function<std::string(uint32_t address)>;

// Formats like C printf with %d %i %u %x %X %o %c %s %f %e %g %E %G %p %%,
// flags `-+ #0`, width and precision (digits or `*`). Length modifiers h, hh,
// l, ll, z, t, j are accepted and ignored (every argument is one 32-bit word).
std::string formatPrint(std::string_view format, const WordReader &words,
                        const StringReader &strings);

// The `printi` instruction's text: the signed decimal value and a newline.
std::string formatPrintInt(int32_t value);
// The `printf` instruction's text: the shortest decimal that reads back as the
// same binary32 value (std::to_chars), "nan", "inf", "-inf", and a newline.
std::string formatPrintFloat(float value);

} // namespace trax
