; Inline asm TRaX cannot honour is an error on the asm call (located by its !srcloc,
; here "at line N"; trax-cc turns it into file:line:col), never a crash, a silent
; miscompile or LLVM's generic "couldn't allocate": constraints the check before
; selection refuses, and what the assembler refuses in the text.
; REQUIRES: trax-backend, trax-llc
; RUN: split-file %s %t
; RUN: not trax-llc %t/constraints.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=CONS
; RUN: not %llc %t/constraints.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=CONS
; RUN: not trax-llc -O0 %t/constraints.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=CONS
; RUN: not trax-llc %t/text.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=TEXT
; RUN: not trax-llc -filetype=obj %t/text.ll -o /dev/null 2>&1 | FileCheck %s --check-prefix=TEXT

; CONS-DAG: error: unsupported inline asm constraint 'x'; TRaX supports r and f {{.*}} at line 1
; CONS-DAG: error: unsupported inline asm constraint 'vr'; {{.*}} at line 2
; CONS-DAG: error: unsupported inline asm constraint '<'; {{.*}} at line 3
; CONS-DAG: error: unsupported inline asm constraint 'E'; {{.*}} at line 4
; CONS-DAG: error: unknown TRaX register 'q7' (r0..r63, zero, ra, sp, fp, a0-a7, t0-t23, s0-s27) at line 5
; CONS-DAG: error: clobber list: unknown TRaX register 't24' {{.*}} at line 6
; CONS-DAG: error: clobber list: RISC-V's tp (x4) has no TRaX counterpart at line 7
; CONS-DAG: error: TRaX has no floating-point registers ('f10'): floats live in the general registers; use "r" or "f" at line 8
; CONS-DAG: error: operand %0 (i64) does not fit a TRaX register, which holds 32 bits {{.*}} at line 9
; CONS-DAG: error: operand %1 (double) does not fit a TRaX register{{.*}} at line 10
; CONS-DAG: error: tied operands have different types (i32 and float); give the input the output's type at line 11
; CONS-DAG: error: value 8192 is out of range for constraint 'I' (-8192..8191) at line 12
; CONS-DAG: error: value -8193 is out of range for constraint 'I' (-8192..8191) at line 13
; CONS-DAG: error: value 32 is out of range for constraint 'K' (0..31) at line 14
; CONS-DAG: error: value 1 is out of range for constraint 'J' (0..0) at line 15
; CONS-DAG: error: constraint 'I' needs an integer constant at line 16
; CONS-DAG: error: memory constraint 'm' takes a local-store operand; address space 1 is reached with a register operand ("r") holding its word address{{.*}} at line 17
; CONS-NOT: couldn't allocate
; CONS-NOT: invalid operand for inline asm constraint

;--- constraints.ll
define void @constraints(i32 %x, i64 %w, double %d, float %f, ptr addrspace(1) %gp) {
  %1 = call i32 asm sideeffect "", "=r,x"(i32 %x), !srcloc !1
  %2 = call i32 asm sideeffect "", "=r,^vr"(i32 %x), !srcloc !2
  %3 = call i32 asm sideeffect "", "=r,*<"(ptr elementtype(i32) null), !srcloc !3
  %4 = call i32 asm sideeffect "", "=r,E"(float 1.0), !srcloc !4
  %5 = call i32 asm sideeffect "", "={q7}"(), !srcloc !5
  call void asm sideeffect "", "~{t24}"(), !srcloc !6
  call void asm sideeffect "", "~{x4}"(), !srcloc !7
  %8 = call float asm sideeffect "", "={f10},0"(float %f), !srcloc !8
  %9 = call i64 asm sideeffect "", "=r,0"(i64 %w), !srcloc !9
  %10 = call i32 asm sideeffect "", "=r,r"(double %d), !srcloc !10
  %11 = call i32 asm sideeffect "", "=r,0"(float %f), !srcloc !11
  call void asm sideeffect "", "I"(i32 8192), !srcloc !12
  call void asm sideeffect "", "I"(i32 -8193), !srcloc !13
  call void asm sideeffect "", "K"(i32 32), !srcloc !14
  call void asm sideeffect "", "J"(i32 1), !srcloc !15
  call void asm sideeffect "", "I"(i32 %x), !srcloc !16
  %17 = call i32 asm sideeffect "ldg $0, $1", "=r,*m"(ptr addrspace(1) elementtype(i32) %gp), !srcloc !17
  ret void
}
!1 = !{i64 1}
!2 = !{i64 2}
!3 = !{i64 3}
!4 = !{i64 4}
!5 = !{i64 5}
!6 = !{i64 6}
!7 = !{i64 7}
!8 = !{i64 8}
!9 = !{i64 9}
!10 = !{i64 10}
!11 = !{i64 11}
!12 = !{i64 12}
!13 = !{i64 13}
!14 = !{i64 14}
!15 = !{i64 15}
!16 = !{i64 16}
!17 = !{i64 17}

; The assembler's errors show the line of the expanded asm string; trax-cc maps each
; to the user's source line through that line's cookie (!21 has one per line;
; tests/lit/Driver/inline-asm-errors.cpp).
; TEXT-DAG: error: <inline asm>:2:2: unknown instruction 'bogus'
; TEXT-DAG: error: <inline asm>:1:15: immediate must be an integer in [-8192, 8191] or %lo(symbol)
; TEXT-DAG: error: invalid operand in inline asm: 'add $0, $0, ${0:q}' at line 23
; TEXT-DAG: error: <inline asm>:1:15: shift amount must be an integer in [0, 31]

;--- text.ll
define i32 @text(i32 %x) {
  %a = call i32 asm sideeffect "addi $0, $0, 1\0A bogus $0", "=r,0"(i32 %x), !srcloc !21
  %b = call i32 asm sideeffect "addi $0, $0, 100000", "=r,0"(i32 %a), !srcloc !22
  %c = call i32 asm sideeffect "add $0, $0, ${0:q}", "=r,0"(i32 %b), !srcloc !23
  %d = call i32 asm sideeffect "slli $0, $0, $1", "=r,n,0"(i32 40, i32 %c), !srcloc !24
  ret i32 %d
}
!21 = !{i64 20, i64 21}
!22 = !{i64 22}
!23 = !{i64 23}
!24 = !{i64 24}
