// What the C++ that course code writes needs from a C++ runtime, for TRaX
// builds (--host builds get the host's): the handlers behind pure virtual
// calls, the operator delete of virtual destructors (never reached: `delete`
// is a TRaX-rule error, and TRaX has no heap), atexit for static objects'
// destructors (run when the thread's trax_main returns or it calls exit),
// assert's and libc++'s failure reports, and the std::sort instantiations
// libc++'s headers declare extern. Each failure prints what went wrong and
// stops the thread with a fault that trax-sim locates (pc, function, line).
#include "trax/intrinsics.hpp"

#include <algorithm>
#include <new>

using size_t = __SIZE_TYPE__;

namespace {

[[noreturn]] void fail(const char *format, const char *detail) {
  unsigned words[1] = {static_cast<unsigned>(
      reinterpret_cast<__UINTPTR_TYPE__>(static_cast<const void *>(detail)))};
  __trax_print(format, words);
  __builtin_trap();
}

// Up to 32 functions per thread, as C requires at least.
constexpr int atexitLimit = 32;
void (*atexitFunctions[atexitLimit])(void *);
void *atexitArguments[atexitLimit];
int atexitCount = 0;

void callPlain(void *function) {
  reinterpret_cast<void (*)()>(function)();
}

int registerAtExit(void (*function)(void *), void *argument) {
  if (atexitCount == atexitLimit)
    fail("%s", "atexit: more than 32 functions registered by one thread (C's "
               "limit; each static object with a destructor takes one)\n");
  atexitFunctions[atexitCount] = function;
  atexitArguments[atexitCount] = argument;
  ++atexitCount;
  return 0;
}

} // namespace

extern "C" {

[[noreturn]] void __cxa_pure_virtual() {
  fail("%s", "pure virtual function called (from a constructor or destructor "
             "of an abstract class?)\n");
}
[[noreturn]] void __cxa_deleted_virtual() {
  fail("%s", "deleted virtual function called\n");
}

int atexit(void (*function)()) {
  return registerAtExit(
      reinterpret_cast<void (*)(void *)>(reinterpret_cast<void *>(callPlain)),
      reinterpret_cast<void *>(function));
}
int __cxa_atexit(void (*function)(void *), void *argument, void *) {
  return registerAtExit(function, argument);
}

// Called by _start (trax-cc adds the call when the program registers any) and
// exit(): last registered, first run.
void __traxrt_run_atexit() {
  while (atexitCount > 0) {
    --atexitCount;
    atexitFunctions[atexitCount](atexitArguments[atexitCount]);
  }
}

// assert()'s report (runtime/std/include/assert.h traps after it, in the
// user's code): file:line: function: Assertion `expr' failed.
void __traxrt_assert_report(const char *file, int line, const char *function,
                            const char *expression) {
  unsigned words[4] = {
      static_cast<unsigned>(reinterpret_cast<__UINTPTR_TYPE__>(file)),
      static_cast<unsigned>(line),
      static_cast<unsigned>(reinterpret_cast<__UINTPTR_TYPE__>(
          function ? function : "?")),
      static_cast<unsigned>(reinterpret_cast<__UINTPTR_TYPE__>(expression))};
  __trax_print("%s:%d: %s: Assertion `%s' failed.\n", words);
}

// picolibc's own assert() path (a program that calls __assert_func itself).
[[noreturn]] void __assert_func(const char *file, int line,
                                const char *function, const char *expression) {
  __traxrt_assert_report(file, line, function, expression);
  __builtin_trap();
}

} // extern "C"

// Reached only through a virtual destructor's deleting variant or library code.
void operator delete(void *) noexcept {
  fail("%s", "operator delete called: TRaX has no heap\n");
}
void operator delete(void *, size_t) noexcept {
  fail("%s", "operator delete called: TRaX has no heap\n");
}
void operator delete[](void *) noexcept {
  fail("%s", "operator delete[] called: TRaX has no heap\n");
}
void operator delete[](void *, size_t) noexcept {
  fail("%s", "operator delete[] called: TRaX has no heap\n");
}
// Library code that allocates (a std::function holding a large callable, say)
// compiles, and stops here if it runs.
void *operator new(size_t) {
  fail("%s", "operator new called by library code: TRaX has no heap (a "
             "std::function holding a callable larger than its buffer?)\n");
}
void *operator new(size_t, std::align_val_t) {
  fail("%s", "operator new called by library code: TRaX has no heap\n");
}
void operator delete(void *, std::align_val_t) noexcept {
  fail("%s", "operator delete called: TRaX has no heap\n");
}
void operator delete(void *, size_t, std::align_val_t) noexcept {
  fail("%s", "operator delete called: TRaX has no heap\n");
}
void *operator new[](size_t) {
  fail("%s", "operator new[] called by library code: TRaX has no heap\n");
}

namespace std {
inline namespace __1 {
// libc++'s assertion and abort report (hardening checks, std::optional's
// value() on an empty optional, ...).
[[noreturn]] void __libcpp_verbose_abort(const char *format, ...) {
  fail("libc++: %s\n", format);
}
} // namespace __1
} // namespace std

#include "SortInstances.inc"
