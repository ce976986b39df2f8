// snprintf and sprintf for TRaX code: C's formatting into a caller's buffer,
// without doubles.
//
// The arguments are packed into 32-bit words exactly as trax/print.hpp's printf
// packs them (floats as binary32, strings as their address, on --host as an
// index into a strings array); trax::detail::formatWords (runtime/lib/format.cpp)
// then formats them in TRaX code, giving the same bytes as the simulator's
// printf formatter for the same format and words (docs/runtime.md "snprintf").
#pragma once

#include "trax/format_words.hpp"
#include "trax/print.hpp"

namespace trax::detail {

template <class... Args>
TRAX_ALWAYS_INLINE int formatInto(char *buffer, unsigned size,
                                  const char *format, const Args &...args) {
  unsigned words[sizeof...(Args) + 1];
#ifdef TRAX_HOST
  const char *strings[sizeof...(Args) + 1] = {};
#else
  const char **strings = nullptr; // TRaX: a string's word is its address
#endif
  PrintWords out{words, strings};
  (putWord(out, args), ...);
  return formatWords(buffer, size, format, words, strings, out.count);
}

} // namespace trax::detail

// C's snprintf: the length the full text has; at most size - 1 characters and a
// NUL are written (nothing when size is 0).
template <class... Args>
TRAX_ALWAYS_INLINE int snprintf(char *buffer, __SIZE_TYPE__ size,
                                const char *format, const Args &...args) {
  unsigned limit;
  if constexpr (sizeof(size) > sizeof(unsigned)) // --host: size_t is 64-bit
    limit = size > 0xffffffffu ? 0xffffffffu : static_cast<unsigned>(size);
  else
    limit = static_cast<unsigned>(size);
  return trax::detail::formatInto(buffer, limit, format, args...);
}

// C's sprintf: snprintf with no limit.
template <class... Args>
TRAX_ALWAYS_INLINE int sprintf(char *buffer, const char *format,
                               const Args &...args) {
  return trax::detail::formatInto(buffer, 0xffffffffu, format, args...);
}
