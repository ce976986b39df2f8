// The runtime function behind trax/format.hpp's snprintf and sprintf
// (runtime/lib/format.cpp). Declared apart from the templates because
// format.cpp is also compiled by the host's compiler (into libtrax_host and the
// runtime tests), which trax/print.hpp's clang builtins do not build with.
#pragma once

namespace trax::detail {

// Formats `format` over `count` argument words (packed as trax/print.hpp packs
// printf's) into `buffer`: at most size - 1 characters and a NUL when size > 0.
// Returns the length of the full text, as C's snprintf. `strings` (--host only;
// null on TRaX) holds the %s arguments, indexed by their words. A format that
// printf would refuse stops the program as printf would; one with more
// conversions than words does too.
int formatWords(char *buffer, unsigned size, const char *format,
                const unsigned *words, const char *const *strings, int count);

} // namespace trax::detail
