// The C library's output functions for TRaX code compiled as C (printf,
// fprintf, snprintf, sprintf, puts, putchar, fputs, fputc, putc, and the
// stdin/stdout/stderr objects they name); C++ code
// gets inline versions from <stdio.h> (runtime/std/include/stdio.h) that go
// through trax.hpp's printf. Everything goes to trax-sim's output; a TRaX
// thread has no streams of its own.
#include "trax/format_words.hpp"
#include "trax/intrinsics.hpp"

#include "CFunction.h"

namespace {
int printString(const char *format, const char *s) {
  unsigned words[1] = {static_cast<unsigned>(
      reinterpret_cast<__UINTPTR_TYPE__>(static_cast<const void *>(s)))};
  __trax_print(format, words);
  return 0;
}
int printChar(int c) {
  unsigned words[1] = {static_cast<unsigned>(c & 255)};
  __trax_print("%c", words);
  return c & 255;
}
} // namespace

// Distinct non-null values, never dereferenced.
extern "C" void *const trax_c_stdin __asm__("stdin");
extern "C" void *const trax_c_stdout __asm__("stdout");
extern "C" void *const trax_c_stderr __asm__("stderr");
void *const trax_c_stdin = reinterpret_cast<void *>(4);
void *const trax_c_stdout = reinterpret_cast<void *>(8);
void *const trax_c_stderr = reinterpret_cast<void *>(12);

TRAX_C_FUNCTION(int, puts, (const char *s)) { return printString("%s\n", s); }
TRAX_C_FUNCTION(int, fputs, (const char *s, void *)) {
  return printString("%s", s);
}
TRAX_C_FUNCTION(int, putchar, (int c)) { return printChar(c); }
TRAX_C_FUNCTION(int, fputc, (int c, void *)) { return printChar(c); }
TRAX_C_FUNCTION(int, putc, (int c, void *)) { return printChar(c); }

// C's printf family: the varargs are read as the format says and packed into
// print words as trax.hpp's printf packs them (int, unsigned, char and
// pointers: one word each). C promotes float arguments to double, which TRaX
// does not have: passing one is a TRaX-rule error in the caller, so a
// floating-point conversion can only meet an argument that does not exist,
// and the formatter stops the program there. The same holds for 64-bit
// integers (%lld), which a print word does not hold.
namespace {

constexpr int maxWords = 32;

struct Words {
  unsigned word[maxWords];
  int count = 0;
  bool overflow = false;
  void push(unsigned w) {
    if (count == maxWords)
      overflow = true;
    else
      word[count++] = w;
  }
};

void collect(const char *format, __builtin_va_list args, Words &out) {
  for (const char *p = format; *p; ++p) {
    if (*p != '%')
      continue;
    ++p;
    if (*p == '%')
      continue;
    while (*p == '-' || *p == '+' || *p == ' ' || *p == '#' || *p == '0')
      ++p;
    if (*p == '*') {
      out.push(static_cast<unsigned>(__builtin_va_arg(args, int)));
      ++p;
    }
    while (*p >= '0' && *p <= '9')
      ++p;
    if (*p == '.') {
      ++p;
      if (*p == '*') {
        out.push(static_cast<unsigned>(__builtin_va_arg(args, int)));
        ++p;
      }
      while (*p >= '0' && *p <= '9')
        ++p;
    }
    while (*p == 'h' || *p == 'l' || *p == 'z' || *p == 't' || *p == 'j' ||
           *p == 'L')
      ++p;
    switch (*p) {
    case 'd': case 'i': case 'u': case 'x': case 'X': case 'o': case 'c':
      out.push(static_cast<unsigned>(__builtin_va_arg(args, int)));
      break;
    case 's': case 'p':
      out.push(static_cast<unsigned>(reinterpret_cast<__UINTPTR_TYPE__>(
          __builtin_va_arg(args, const void *))));
      break;
    case '\0':
      return;
    default: // a floating-point or unknown conversion: no word (see above)
      break;
    }
  }
}

// The words of the arguments after `format` (va_list copied in by value).
Words wordsOf(const char *format, __builtin_va_list args) {
  Words w;
  collect(format, args, w);
  if (w.overflow) {
    unsigned none[1] = {0};
    __trax_print("printf: more than 32 arguments\n", none);
    __builtin_trap();
  }
  return w;
}

// Prints and returns the length of the text, as C's printf (formatted once
// more for the length: the print instruction reports nothing).
int printWords(const char *format, const Words &w) {
  int length = trax::detail::formatWords(nullptr, 0, format, w.word, nullptr,
                                         w.count);
  __trax_print(format, w.word);
  return length;
}

} // namespace

#define TRAX_WORDS_AFTER(format)                                               \
  __builtin_va_list args;                                                      \
  __builtin_va_start(args, format);                                            \
  Words w = wordsOf(format, args);                                             \
  __builtin_va_end(args)

TRAX_C_FUNCTION(int, printf, (const char *format, ...)) {
  TRAX_WORDS_AFTER(format);
  return printWords(format, w);
}
TRAX_C_FUNCTION(int, fprintf, (void *, const char *format, ...)) {
  TRAX_WORDS_AFTER(format);
  return printWords(format, w);
}
TRAX_C_FUNCTION(int, snprintf,
                (char *buffer, __SIZE_TYPE__ size, const char *format, ...)) {
  TRAX_WORDS_AFTER(format);
  return trax::detail::formatWords(buffer, static_cast<unsigned>(size), format,
                                   w.word, nullptr, w.count);
}
TRAX_C_FUNCTION(int, sprintf, (char *buffer, const char *format, ...)) {
  TRAX_WORDS_AFTER(format);
  return trax::detail::formatWords(buffer, 0x7fffffffu, format, w.word,
                                   nullptr, w.count);
}
