// printf for TRaX without doubles.
//
// C varargs promote float to double, which TRaX does not have. This printf is a
// variadic template instead: each argument becomes one 32-bit word (floats as
// binary32, strings as their address), and one `print` instruction formats them
// (docs/isa.md "Printing").
// --host formats the same words with the simulator's formatter, so the bytes
// are identical.
#pragma once

#include "trax/intrinsics.hpp"

namespace trax::detail {

template <class T> inline constexpr bool alwaysFalse = false;

struct PrintWords {
  unsigned *words;
  const char **strings; // --host: the %s arguments, indexed by their words
  int count = 0;
};

template <class T>
TRAX_ALWAYS_INLINE void putWord(PrintWords &out, const T &value) {
  using U = __remove_cvref(T);
  if constexpr (__is_same(U, float)) {
    out.words[out.count] = __builtin_bit_cast(unsigned, value);
  } else if constexpr (__is_same(U, double) || __is_same(U, long double)) {
    static_assert(
        alwaysFalse<T>,
        "printf: TRaX has no double; pass a float (add the 'f' suffix "
        "to literals)");
  } else if constexpr (__is_integral(U) || __is_enum(U)) {
#ifndef TRAX_HOST // (host size_t and long are 64-bit; TRaX's are 32-bit)
    static_assert(sizeof(U) <= 4, "printf: a 64-bit integer does not fit a print word; cast it "
                                  "to int or unsigned");
#endif
    out.words[out.count] = static_cast<unsigned>(value);
  } else if constexpr (__is_pointer(__decay(U)) || __is_array(U)) {
#ifdef TRAX_HOST
    // A host pointer does not fit a word: pass its index; the formatter looks
    // it up.
    out.strings[out.count] =
        static_cast<const char *>(static_cast<const void *>(value));
    out.words[out.count] = static_cast<unsigned>(out.count);
#else
    out.words[out.count] = static_cast<unsigned>(
        reinterpret_cast<__UINTPTR_TYPE__>(static_cast<const void *>(value)));
#endif
  } else {
    static_assert(alwaysFalse<T>,
                  "printf: arguments must be integers, floats, characters, "
                  "strings or pointers");
  }
  ++out.count;
}

} // namespace trax::detail

// Formatted output: %d %i %u %x %X %o %c %s %f %e %g %p %% with flags, width,
// precision. Returns 0 (the output is produced by the simulator, which does not
// report its length).
template <class... Args>
TRAX_ALWAYS_INLINE int printf(const char *format, const Args &...args) {
  unsigned words[sizeof...(Args) + 1] = {};
  const char *strings[sizeof...(Args) + 1] = {};
  trax::detail::PrintWords out{words, strings};
  (trax::detail::putWord(out, args), ...);
#ifdef TRAX_HOST
  trax::host::print(format, words, out.count, strings);
#else
  trax::detail::printWords(format, words, out.count);
#endif
  return 0;
}
