// The C library's string functions (<string.h>, <cstring>) for TRaX code:
// byte loops over the thread's local store (memcpy, memset and memmove are in
// memory.cpp, where the backend finds them). --host builds use the host C
// library's, which compute the same results. Exported under the C names by asm
// labels, so no C header's declarations are needed here.
#include "CFunction.h"

using size_t = __SIZE_TYPE__;

TRAX_C_FUNCTION(size_t, strlen, (const char *s)) {
  size_t n = 0;
  while (s[n])
    ++n;
  return n;
}
TRAX_C_FUNCTION(size_t, strnlen, (const char *s, size_t limit)) {
  size_t n = 0;
  while (n < limit && s[n])
    ++n;
  return n;
}
TRAX_C_FUNCTION(int, strcmp, (const char *a, const char *b)) {
  while (*a && *a == *b)
    ++a, ++b;
  return static_cast<unsigned char>(*a) - static_cast<unsigned char>(*b);
}
TRAX_C_FUNCTION(int, strncmp, (const char *a, const char *b, size_t n)) {
  for (; n; --n, ++a, ++b)
    if (*a != *b || !*a)
      return static_cast<unsigned char>(*a) - static_cast<unsigned char>(*b);
  return 0;
}
TRAX_C_FUNCTION(char *, strcpy, (char *to, const char *from)) {
  char *d = to;
  while ((*d++ = *from++))
    ;
  return to;
}
TRAX_C_FUNCTION(char *, strncpy, (char *to, const char *from, size_t n)) {
  size_t i = 0;
  for (; i < n && from[i]; ++i)
    to[i] = from[i];
  for (; i < n; ++i)
    to[i] = 0;
  return to;
}
TRAX_C_FUNCTION(char *, strcat, (char *to, const char *from)) {
  trax_c_strcpy(to + trax_c_strlen(to), from);
  return to;
}
TRAX_C_FUNCTION(char *, strncat, (char *to, const char *from, size_t n)) {
  char *d = to + trax_c_strlen(to);
  size_t i = 0;
  for (; i < n && from[i]; ++i)
    d[i] = from[i];
  d[i] = 0;
  return to;
}
TRAX_C_FUNCTION(char *, strchr, (const char *s, int c)) {
  for (;; ++s) {
    if (*s == static_cast<char>(c))
      return const_cast<char *>(s);
    if (!*s)
      return nullptr;
  }
}
TRAX_C_FUNCTION(char *, strrchr, (const char *s, int c)) {
  const char *found = nullptr;
  for (;; ++s) {
    if (*s == static_cast<char>(c))
      found = s;
    if (!*s)
      return const_cast<char *>(found);
  }
}
TRAX_C_FUNCTION(size_t, strspn, (const char *s, const char *accept)) {
  size_t n = 0;
  while (s[n] && trax_c_strchr(accept, s[n]))
    ++n;
  return n;
}
TRAX_C_FUNCTION(size_t, strcspn, (const char *s, const char *reject)) {
  size_t n = 0;
  while (s[n] && !trax_c_strchr(reject, s[n]))
    ++n;
  return n;
}
TRAX_C_FUNCTION(char *, strpbrk, (const char *s, const char *accept)) {
  s += trax_c_strcspn(s, accept);
  return *s ? const_cast<char *>(s) : nullptr;
}
TRAX_C_FUNCTION(char *, strstr, (const char *haystack, const char *needle)) {
  size_t n = trax_c_strlen(needle);
  for (; *haystack; ++haystack)
    if (trax_c_strncmp(haystack, needle, n) == 0)
      return const_cast<char *>(haystack);
  return n == 0 ? const_cast<char *>(haystack) : nullptr;
}
TRAX_C_FUNCTION(int, memcmp, (const void *a, const void *b, size_t n)) {
  const auto *x = static_cast<const unsigned char *>(a);
  const auto *y = static_cast<const unsigned char *>(b);
  for (size_t i = 0; i < n; ++i)
    if (x[i] != y[i])
      return x[i] - y[i];
  return 0;
}
TRAX_C_FUNCTION(void *, memchr, (const void *s, int c, size_t n)) {
  const auto *p = static_cast<const unsigned char *>(s);
  for (size_t i = 0; i < n; ++i)
    if (p[i] == static_cast<unsigned char>(c))
      return const_cast<unsigned char *>(p + i);
  return nullptr;
}
