; Inline-asm constraints and operand printing (docs/backend.md "Inline assembly"):
; r and f are the one register file, I/J/K/n/i immediates, m/o/A the imm(reg) of the
; local-store loads and stores, {name} a TRaX register or the RISC-V x-name the riscv32
; front end writes, clobbers saved around the asm; modifiers z, i, a, c, n.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s
; RUN: %llc -verify-machineinstrs -O0 < %s | FileCheck %s --check-prefix=O0

@g = global [4 x i32] zeroinitializer

; CHECK-LABEL: regs:
; CHECK: #APP
; CHECK-NEXT: addi a0, a0, 1
; CHECK: #APP
; CHECK-NEXT: add a0, a0, a1
define i32 @regs(i32 %x, i32 %y) {
  %a = call i32 asm "addi $0, $0, 1", "=r,0"(i32 %x)
  %b = call i32 asm "add $0, $1, $2", "=r,r,r"(i32 %a, i32 %y)
  ret i32 %b
}

; Floats are in the general registers: "f" takes t0 (the first float argument).
; CHECK-LABEL: floats:
; CHECK: #APP
; CHECK-NEXT: fmul t0, t0, t0
define float @floats(float %x) {
  %r = call float asm "fmul $0, $1, $1", "=f,f"(float %x)
  ret float %r
}

; CHECK-LABEL: immediates:
; CHECK-DAG: addi [[A:[a-z0-9]+]], a0, -8192
; CHECK-DAG: addi [[B:[a-z0-9]+]], [[A]], 8191
; CHECK-DAG: slli [[C:[a-z0-9]+]], [[B]], 31
; CHECK-DAG: add [[D:[a-z0-9]+]], [[C]], zero
; CHECK-DAG: addi [[E:[a-z0-9]+]], [[D]], 100
; CHECK-DAG: add {{[a-z0-9]+}}, [[E]], a1
; CHECK-DAG: lui [[H:[a-z0-9]+]], 524287
; CHECK-DAG: addi {{[a-z0-9]+}}, [[H]], -5
define i32 @immediates(i32 %x, i32 %y) {
  %a = call i32 asm "addi $0, $1, $2", "=r,r,I"(i32 %x, i32 -8192)
  %b = call i32 asm "addi $0, $1, $2", "=r,r,I"(i32 %a, i32 8191)
  %c = call i32 asm "slli $0, $1, $2", "=r,r,K"(i32 %b, i32 31)
  %d = call i32 asm "add $0, $1, ${2:z}", "=r,r,J"(i32 %c, i32 0)
  ; %i: "i" for an immediate operand, nothing for a register.
  %e = call i32 asm "add${2:i} $0, $1, $2", "=r,r,n"(i32 %d, i32 100)
  %f = call i32 asm "add${2:i} $0, $1, $2", "=r,r,r"(i32 %e, i32 %y)
  ; n takes any 32-bit constant; c prints it bare, n negated.
  %h = call i32 asm "lui $0, ${1:c}", "=r,n"(i32 524287)
  %i = call i32 asm "addi $0, $1, ${2:n}", "=r,r,n"(i32 %h, i32 5)
  %s = add i32 %f, %i
  ret i32 %s
}

; A symbol: i and s (and RISC-V's S) print it for la and %hi/%lo.
; CHECK-LABEL: symbols:
; CHECK: lui a0, %hi(g+8)
; CHECK-NEXT: addi a0, a0, %lo(g+8)
; CHECK: lui {{[a-z0-9]+}}, %hi(g)
define ptr @symbols() {
  %p = call ptr asm "la $0, $1", "=r,i"(ptr getelementptr (i32, ptr @g, i32 2))
  %q = call ptr asm "lui $0, %hi($1)", "=r,S"(ptr @g)
  %r = getelementptr i8, ptr %p, i32 0
  %s = icmp eq ptr %q, %r
  %t = select i1 %s, ptr %p, ptr %q
  ret ptr %t
}

; Memory operands are imm(reg): a global through %lo, a stack slot, a pointer
; plus offset, an absolute address below 8 KiB (zero base); o and A alike.
; CHECK-LABEL: memory:
; CHECK: lui [[HI:[a-z0-9]+]], %hi(g+4)
; CHECK: lw {{[a-z0-9]+}}, %lo(g+4)([[HI]])
; CHECK: sw {{[a-z0-9]+}}, 12(a0)
; CHECK: lw {{[a-z0-9]+}}, 4000(zero)
; CHECK: sw {{[a-z0-9]+}}, {{[0-9]+}}(sp)
; CHECK: lw {{[a-z0-9]+}}, {{[0-9]+}}(sp)
; CHECK: lw {{[a-z0-9]+}}, 8(a0)
; O0-LABEL: memory:
; O0: lw {{[a-z0-9]+}}, %lo(g+4)({{[a-z0-9]+}})
define i32 @memory(ptr %p) {
  %slot = alloca i32
  %a = call i32 asm sideeffect "lw $0, $1", "=r,*m"(ptr elementtype(i32) getelementptr (i32, ptr @g, i32 1))
  %q = getelementptr i32, ptr %p, i32 3
  call void asm sideeffect "sw $0, $1", "r,*m"(i32 %a, ptr elementtype(i32) %q)
  %b = call i32 asm sideeffect "lw $0, $1", "=r,*m"(ptr elementtype(i32) inttoptr (i32 4000 to ptr))
  call void asm sideeffect "sw $0, $1", "r,*o"(i32 %b, ptr elementtype(i32) %slot)
  %c = call i32 asm sideeffect "lw $0, $1", "=r,*A"(ptr elementtype(i32) %slot)
  %r = getelementptr i32, ptr %p, i32 2
  %d = call i32 asm sideeffect "lw $0, $1", "=r,*m"(ptr elementtype(i32) %r)
  %s = add i32 %c, %d
  ret i32 %s
}

; %a prints a register as an address.
; CHECK-LABEL: address_modifier:
; CHECK: lw a0, 0(a0)
define i32 @address_modifier(ptr %p) {
  %r = call i32 asm sideeffect "lw $0, ${1:a}", "=r,r"(ptr %p)
  ret i32 %r
}

; Named registers, by TRaX name and by the RISC-V x-names of the front end
; (x10 is a0 = r4, x5 is t0 = r12, x9 is s1 = r37, x28 is t3 = r15).
; CHECK-LABEL: named:
; CHECK: addi t8, a0, 0
; CHECK: #APP
; CHECK-NEXT: addi s27, t8, 1
; CHECK: #APP
; CHECK-NEXT: addi t0, a1, 2
; CHECK: #APP
; CHECK-NEXT: addi s1, t3, 0
; CHECK: addi a0, s1, 0
define i32 @named(i32 %x, i32 %y) {
  %a = call i32 asm "addi $0, $1, 1", "={s27},{t8}"(i32 %x)
  %b = call i32 asm "addi $0, ${1}, 2", "={x5},{r5}"(i32 %y)
  %c = add i32 %a, %b
  %d = call i32 asm "addi $0, $1, 0", "={x9},{x28}"(i32 %c)
  ret i32 %d
}

; Clobbers: a callee-saved register (s27, x9 = s1) is saved and restored; a
; value live across the asm avoids the clobbered temporaries (all of t0..t23).
; CHECK-LABEL: clobbers:
; CHECK-DAG: sw s1, {{[0-9]+}}(sp)
; CHECK-DAG: sw s27, {{[0-9]+}}(sp)
; CHECK-DAG: mul [[LIVE:a[0-7]|s[0-9]+]], a0, a1
; CHECK: #APP
; CHECK-NEXT: addi [[OUT:[a-z0-9]+]], zero, 7
; CHECK-NEXT: #NO_APP
; CHECK: add a0, [[LIVE]], [[OUT]]
define i32 @clobbers(i32 %x, i32 %y) {
  %live = mul i32 %x, %y
  %v = call i32 asm sideeffect "addi $0, zero, 7", "=r,~{s27},~{x9},~{memory},~{t0},~{t1},~{t2},~{t3},~{t4},~{t5},~{t6},~{t7},~{t8},~{t9},~{t10},~{t11},~{t12},~{t13},~{t14},~{t15},~{t16},~{t17},~{t18},~{t19},~{t20},~{t21},~{t22},~{t23}"()
  %r = add i32 %live, %v
  ret i32 %r
}
