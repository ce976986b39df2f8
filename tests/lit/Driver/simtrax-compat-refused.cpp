// simtrax names TRaX cannot honour are compile-time errors at the line that uses them,
// naming the function as unsupported and saying why, in TRaX and --host builds alike.
// RUN: not trax-cc -fsyntax-only %s 2>&1 | FileCheck %s
// RUN: not trax-cc --host -fsyntax-only %s 2>&1 | FileCheck %s
// REQUIRES: trax-cc
#include "trax.hpp"

void trax_main() {
  int cached = loadl1(GetBVH(), 4);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:16: error: 'loadl1' is unavailable: unsupported: simtrax's loadl1 asked whether a word is in the L1 cache (1 or 0) without loading it; TRaX has no cache-probe instruction. To read the word, use loadi
  (void)cached;

  float n = trax_noise(0.5f, 1.0f, 2.0f);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:13: error: 'trax_noise' is unavailable: unsupported: simtrax has no noise unit (its simulator has no noise instruction and its host build's trax_noise returned 1.0f); write the noise function in code (Perlin's permutation table is at loadi(0, TRAX_START_PERMUTE))
  trax_write_srf(n, n, n);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'trax_write_srf' is unavailable: unsupported: simtrax has no noise unit
  trax_write_sri(1, 2, 3);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'trax_write_sri' is unavailable: unsupported: simtrax has no noise unit
  n = trax_callnoise();
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:7: error: 'trax_callnoise' is unavailable: unsupported: simtrax has no noise unit

  const char *format = "%d\n";
  trax_printformat(&format);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'trax_printformat' is unavailable: unsupported: trax_printformat read printf's arguments from simtrax's MIPS varargs stack; call printf, which takes the same format and arguments

  start_stream_write(1);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'start_stream_write' is unavailable: unsupported: simtrax's ray-stream instructions were a research extension that neither simtrax's compiler nor its simulator could run, and TRaX has no such instructions; keep work queues in global memory (atomicinc, loadi/storei)
  stream_writei(7);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'stream_writei' is unavailable: unsupported: simtrax's ray-stream instructions
  stream_writef(n);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'stream_writef' is unavailable: unsupported: simtrax's ray-stream instructions
  end_stream_write();
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'end_stream_write' is unavailable: unsupported: simtrax's ray-stream instructions
  int id = start_stream_read();
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:12: error: 'start_stream_read' is unavailable: unsupported: simtrax's ray-stream instructions
  id += stream_readi();
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:9: error: 'stream_readi' is unavailable: unsupported: simtrax's ray-stream instructions
  n += stream_readf();
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:8: error: 'stream_readf' is unavailable: unsupported: simtrax's ray-stream instructions
  end_stream_read();
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'end_stream_read' is unavailable: unsupported: simtrax's ray-stream instructions
  id += stream_size(id);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:9: error: 'stream_size' is unavailable: unsupported: simtrax's ray-stream instructions
  id += stream_schedule(0);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:9: error: 'stream_schedule' is unavailable: unsupported: simtrax's ray-stream instructions
  set_stream_read_id(id);
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:3: error: 'set_stream_read_id' is unavailable: unsupported: simtrax's ray-stream instructions

  // Taking the address is refused too, so nothing reaches the linker.
  int (*probe)(int, int) = &loadl1;
  // CHECK: simtrax-compat-refused.cpp:[[@LINE-1]]:29: error: 'loadl1' is unavailable
  (void)probe;
}
// CHECK-NOT: error:
// CHECK: 18 errors generated.
