// TRAX_C_FUNCTION(result, name, (parameters)) defines a C library function of
// the runtime under its C name through an asm label, so that its source needs
// no C header's declaration of it (whose exception specifications differ
// between C libraries). The C++ name is trax_c_<name>, which other runtime code
// may call. tests/runtime builds with TRAX_RUNTIME_TEST_NAMES, which drops the
// label so the functions sit beside the host's own.
#pragma once

#ifdef TRAX_RUNTIME_TEST_NAMES
#define TRAX_C_FUNCTION(result, cname, parameters)                             \
  extern "C" result trax_c_##cname parameters
#else
#define TRAX_C_FUNCTION(result, cname, parameters)                             \
  extern "C" result trax_c_##cname parameters __asm__(#cname);                 \
  extern "C" result trax_c_##cname parameters
#endif
