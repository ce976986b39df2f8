// For --host programs: the parts of libc++'s compiled library that its headers
// expect (std::sort's extern instantiations, the abort handler), compiled with
// the TRaX configuration of libc++ (runtime/std/include/__config_site), so
// that a --host program needs neither libc++.so nor its ABI library beside the
// host runtime. TRaX builds get the same from cxxabi.cpp.
#include <algorithm>

extern "C" long write(int, const void *, unsigned long);
#include <stdlib.h>

namespace std {
inline namespace __1 {
[[noreturn]] void __libcpp_verbose_abort(const char *format, ...) {
  const char prefix[] = "libc++: ";
  write(2, prefix, sizeof prefix - 1);
  unsigned long n = 0;
  while (format[n])
    ++n;
  write(2, format, n);
  write(2, "\n", 1);
  abort();
}
} // namespace __1
} // namespace std

#include "SortInstances.inc"
