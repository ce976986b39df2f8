// <assert.h> for TRaX code: a failed assert prints file:line, the function and
// the expression, then traps in the user's own code, so that trax-sim locates
// the fault at the assert's line at every -O level (the C library's
// __assert_func would trap inside the runtime, which has no line table). Like
// every assert.h, it has no include guard: NDEBUG may change between includes.
// --host builds keep the host C library's assert.
#include_next <assert.h>

#if defined(__riscv) && !defined(NDEBUG)
#ifdef __cplusplus
extern "C"
#endif
    void
    __traxrt_assert_report(const char *file, int line, const char *function,
                           const char *expression);
// The function as glibc's assert names it (the --host message), C++'s with
// its signature.
#ifdef __cplusplus
#define __TRAX_ASSERT_FUNCTION __PRETTY_FUNCTION__
#else
#define __TRAX_ASSERT_FUNCTION __func__
#endif
#undef assert
#define assert(expression)                                                     \
  ((expression) ? (void)0                                                      \
                : (__traxrt_assert_report(__FILE__, __LINE__,                  \
                                          __TRAX_ASSERT_FUNCTION, #expression), \
                   __builtin_trap()))
#endif
