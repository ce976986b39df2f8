// simtrax's legacy names that the rest of trax.hpp does not cover: FLOAT_MAX,
// profile(), and the simtrax operations TRaX cannot perform (loadl1, the noise
// unit, trax_printformat, the stream_* ray-stream extension), each refused at
// the line that uses it with the reason (docs/runtime.md "simtrax names").
// The header-slot macros (TRAX_START_COSTS ...) are in trax/slots.h.
#pragma once

#ifndef TRAX_ALWAYS_INLINE
#define TRAX_ALWAYS_INLINE inline __attribute__((always_inline))
#endif

// simtrax's "no hit yet" distance. simtrax wrote the double literal 1e36; TRaX
// has no double, so it is the float nearest to it. (A program that defines its
// own FLOAT_MAX first keeps its own.)
#ifndef FLOAT_MAX
#define FLOAT_MAX 1e36f
#endif

// simtrax's kernel-profiling marker. simtrax's compiler had no intrinsic for it
// and its host build made it a no-op; here too. trax-sim --profile gives the
// per-function and per-line counts instead (docs/profiler.md).
TRAX_ALWAYS_INLINE void profile(int) {}

// A use of any of these is a compile-time error at the user's line
// (`unavailable`: clang, GCC 12; an older host compiler errors on the call).
#if __has_attribute(unavailable)
#define TRAX_SIMTRAX_UNSUPPORTED(why)                                          \
  __attribute__((unavailable("unsupported: " why)))
#else
#define TRAX_SIMTRAX_UNSUPPORTED(why)                                          \
  __attribute__((error("unsupported: " why)))
#endif

#define TRAX_SIMTRAX_WHY_LOADL1                                                \
  "simtrax's loadl1 asked whether a word is in the L1 cache (1 or 0) without " \
  "loading it; TRaX has no cache-probe instruction. To read the word, use loadi"
int loadl1(int base, int offset = 0)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_LOADL1);

#define TRAX_SIMTRAX_WHY_NOISE                                                 \
  "simtrax has no noise unit (its simulator has no noise instruction and its " \
  "host build's trax_noise returned 1.0f); write the noise function in code "  \
  "(Perlin's permutation table is at loadi(0, TRAX_START_PERMUTE))"
float trax_noise(float x, float y, float z)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_NOISE);
void trax_write_srf(float x, float y, float z)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_NOISE);
void trax_write_sri(int x, int y, int z)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_NOISE);
float trax_callnoise() TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_NOISE);

#define TRAX_SIMTRAX_WHY_PRINTFORMAT                                           \
  "trax_printformat read printf's arguments from simtrax's MIPS varargs "      \
  "stack; call printf, which takes the same format and arguments"
void trax_printformat(const char **format)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_PRINTFORMAT);

#define TRAX_SIMTRAX_WHY_STREAM                                                \
  "simtrax's ray-stream instructions were a research extension that neither "  \
  "simtrax's compiler nor its simulator could run, and TRaX has no such "      \
  "instructions; keep work queues in global memory (atomicinc, loadi/storei)"
void start_stream_write(int stream_id)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
void stream_writei(int value) TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
void stream_writef(float value)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
void end_stream_write() TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
int start_stream_read() TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
int stream_readi() TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
float stream_readf() TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
void end_stream_read() TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
int stream_size(int stream_id)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
int stream_schedule(int schedule_id)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);
void set_stream_read_id(int stream_id)
    TRAX_SIMTRAX_UNSUPPORTED(TRAX_SIMTRAX_WHY_STREAM);

#undef TRAX_SIMTRAX_WHY_LOADL1
#undef TRAX_SIMTRAX_WHY_NOISE
#undef TRAX_SIMTRAX_WHY_PRINTFORMAT
#undef TRAX_SIMTRAX_WHY_STREAM
#undef TRAX_SIMTRAX_UNSUPPORTED
