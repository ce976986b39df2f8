# Constructor tables: trax-ld puts every .init_array (and .preinit_array) at the end of
# .rodata in call order (.preinit_array, .init_array.<priority> from low to high, plain
# .init_array last), between __init_array_start and __init_array_end, and keeps them under
# --gc-sections; without any, the two symbols are equal. .ctors (LLVM's default, run
# backwards by crt code TRaX does not have) is an error rather than silently never run.
# REQUIRES: trax-as, trax-ld
# RUN: split-file %s %t
# RUN: trax-as %t/start.s -o %t/start.o
# RUN: trax-as %t/tables.s -o %t/tables.o
# RUN: trax-ld %t/start.o %t/tables.o -o %t/exe
# RUN: llvm-objdump -s -j .rodata %t/exe | FileCheck %s --check-prefix=TABLE
# .rodata holds one word of its own (0x2a), then the table: pre, 101, 200, default.
# TABLE: 0100 2a000000 {{[0-9a-f]+}} {{[0-9a-f]+}} {{[0-9a-f]+}}
# RUN: llvm-nm %t/exe | FileCheck %s --check-prefix=BOUNDS
# BOUNDS: 00000114 {{.*}} __init_array_end
# BOUNDS: 00000104 {{.*}} __init_array_start

# The order inside the table, as addresses: pre < 101 < 200 < default.
# RUN: llvm-objdump -s -j .rodata %t/exe | %python %t/order.py %t/exe

# Kept by --gc-sections, though nothing refers to the constructors.
# RUN: trax-ld --gc-sections %t/start.o %t/tables.o -o %t/gc
# RUN: llvm-objdump -s -j .rodata %t/gc | %python %t/order.py %t/gc

# No constructors: an empty table.
# RUN: trax-ld %t/start.o -o %t/none
# RUN: llvm-nm %t/none | FileCheck %s --check-prefix=EMPTY
# EMPTY: [[#%x,END:]] {{.*}} __init_array_end
# EMPTY: [[#END]] {{.*}} __init_array_start

# RUN: trax-as %t/ctors.s -o %t/ctors.o
# RUN: not trax-ld %t/start.o %t/ctors.o -o %t/bad 2>&1 | FileCheck %s --check-prefix=CTORS -DFILE=%t/ctors.o
# CTORS: trax-ld: error: [[FILE]]: constructors in .ctors are never run on TRaX: put them in .init_array (as trax-cc and trax-llc do)

#--- start.s
  .text
  .globl _start
_start:
  lui a0, %hi(__init_array_start)
  addi a0, a0, %lo(__init_array_start)
  lui a1, %hi(__init_array_end)
  addi a1, a1, %lo(__init_array_end)
  halt
  .section .rodata
  .word 42
#--- tables.s
  .text
  .globl ctor_default, ctor_101, ctor_200, ctor_pre
ctor_default:
  jalr zero, ra, 0
ctor_200:
  jalr zero, ra, 0
ctor_101:
  jalr zero, ra, 0
ctor_pre:
  jalr zero, ra, 0
  .section .init_array,"aw",@init_array
  .word ctor_default
  .section .init_array.200,"aw",@init_array
  .word ctor_200
  .section .init_array.101,"aw",@init_array
  .word ctor_101
  .section .preinit_array,"aw",@preinit_array
  .word ctor_pre
#--- ctors.s
  .text
f:
  jalr zero, ra, 0
  .section .ctors,"aw",@progbits
  .word f
#--- order.py
# Reads llvm-objdump -s of .rodata on stdin and the symbol table of argv[1] (llvm-nm): the
# four table words must be the constructors' addresses in call order.
import subprocess, sys
words = []
for line in sys.stdin:
    parts = line.split()
    if parts and all(c in "0123456789abcdef" for c in parts[0]) and len(parts[0]) == 4:
        for w in parts[1:5]:
            if len(w) == 8:
                words.append(int.from_bytes(bytes.fromhex(w), "little"))
symbols = {}
for line in subprocess.run(["llvm-nm", sys.argv[1]], capture_output=True, text=True).stdout.splitlines():
    value, _, name = line.split()
    symbols[name] = int(value, 16)
want = [symbols[n] for n in ("ctor_pre", "ctor_101", "ctor_200", "ctor_default")]
start = (symbols["__init_array_start"] - 0x100) // 4
got = words[start:start + 4]
if got != want:
    sys.exit("table %s, expected %s" % ([hex(w) for w in got], [hex(w) for w in want]))
