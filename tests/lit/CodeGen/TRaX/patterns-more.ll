; Selection patterns no other CodeGen test reached (found by listing the patterns in
; TRaXGenDAGISel.inc and grepping the tests): blockaddress (%hi/%lo of a block) with
; indirectbr (jalr zero), llvm.trap and llvm.debugtrap (the all-zero word), plain
; (non-atomic) loads and stores of a global register (gread/gset), branches on x > -1 and
; x < 1 against the zero register, a branch on a negated floating-point compare, the
; return address, and the two compares that need two instructions (ueq, one).
; Floats come through memory, so the checks do not depend on float argument registers.
; REQUIRES: trax-backend, trax-objdump
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s
; RUN: %llc -verify-machineinstrs -filetype=obj < %s -o %t.o
; RUN: trax-objdump -d %t.o | FileCheck %s --check-prefix=WORD

declare void @f()
declare void @llvm.trap()
declare void @llvm.debugtrap()
declare ptr @llvm.returnaddress(i32)

define i32 @indirect_goto(i32 %i) {
; CHECK-LABEL: indirect_goto:
; CHECK-NEXT: # %bb.0: # %entry
; CHECK-NEXT: beq a0, zero, .LBB0_3
; CHECK-NEXT: # %bb.1: # %entry
; CHECK-NEXT: lui t0, %hi(.Ltmp0)
; CHECK-NEXT: addi t0, t0, %lo(.Ltmp0)
; CHECK-NEXT: jalr zero, t0, 0
; CHECK-NEXT: .Ltmp1: # Block address taken
; CHECK-NEXT: .LBB0_2: # %two
; CHECK-NEXT: addi a0, zero, 2
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB0_3:
; CHECK-NEXT: lui t0, %hi(.Ltmp1)
; CHECK-NEXT: addi t0, t0, %lo(.Ltmp1)
; CHECK-NEXT: jalr zero, t0, 0
; CHECK-NEXT: .Ltmp0: # Block address taken
; CHECK-NEXT: .LBB0_4: # %one
; CHECK-NEXT: addi a0, zero, 1
; CHECK-NEXT: jalr zero, ra, 0
entry:
  %t = select i1 true, ptr blockaddress(@indirect_goto, %one), ptr blockaddress(@indirect_goto, %two)
  %c = icmp eq i32 %i, 0
  %dest = select i1 %c, ptr blockaddress(@indirect_goto, %two), ptr %t
  indirectbr ptr %dest, [label %one, label %two]
one:
  ret i32 1
two:
  ret i32 2
}
define void @trap() {
; CHECK-LABEL: trap:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: .long 0 # trap: the all-zero word is an illegal instruction
; CHECK-NEXT: .Lfunc_end
; WORD-LABEL: <trap>:
; WORD-NEXT: 00000000 <illegal instruction>
  call void @llvm.trap()
  unreachable
}
define void @debugtrap() {
; CHECK-LABEL: debugtrap:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: .long 0 # trap: the all-zero word is an illegal instruction
; CHECK-NEXT: jalr zero, ra, 0
; WORD-LABEL: <debugtrap>:
; WORD-NEXT: 00000000 <illegal instruction>
  call void @llvm.debugtrap()
  ret void
}
define i32 @global_register_plain(ptr addrspace(2) %r) {
; CHECK-LABEL: global_register_plain:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: srli t0, a0, 2
; CHECK-NEXT: gread a0, (t0)
; CHECK-NEXT: addi t1, a0, 5
; CHECK-NEXT: gset t1, (t0)
; CHECK-NEXT: jalr zero, ra, 0
  %v = load i32, ptr addrspace(2) %r
  %w = add i32 %v, 5
  store i32 %w, ptr addrspace(2) %r
  ret i32 %v
}
define void @branch_not_negative(i32 %x) {
; CHECK-LABEL: branch_not_negative:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: blt a0, zero, .LBB4_2
; CHECK-NEXT: # %bb.1: # %t
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: .LBB4_2: # %e
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp sgt i32 %x, -1
  br i1 %c, label %t, label %e
t:
  call void @f()
  br label %e
e:
  ret void
}
define void @branch_not_positive(i32 %x) {
; CHECK-LABEL: branch_not_positive:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: bge zero, a0, .LBB5_2
; CHECK-NEXT: # %bb.1: # %e
; CHECK-NEXT: jalr zero, ra, 0
; CHECK-NEXT: .LBB5_2: # %t
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %c = icmp slt i32 %x, 1
  br i1 %c, label %t, label %e
t:
  call void @f()
  br label %e
e:
  ret void
}
define void @branch_unordered_ge(ptr %p) {
; CHECK-LABEL: branch_unordered_ge:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 0(a0)
; CHECK-NEXT: lw t1, 4(a0)
; CHECK-NEXT: flt t0, t0, t1
; CHECK-NEXT: bne t0, zero, .LBB6_2
; CHECK-NEXT: # %bb.1: # %t
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, f
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: .LBB6_2: # %e
; CHECK-NEXT: jalr zero, ra, 0
  %a = load float, ptr %p
  %q = getelementptr float, ptr %p, i32 1
  %b = load float, ptr %q
  %c = fcmp uge float %a, %b
  br i1 %c, label %t, label %e
t:
  call void @f()
  br label %e
e:
  ret void
}
define ptr @return_address() {
; CHECK-LABEL: return_address:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, ra, 0
; CHECK-NEXT: jalr zero, ra, 0
  %r = call ptr @llvm.returnaddress(i32 0)
  ret ptr %r
}
define i32 @fcmp_ueq(ptr %p) {
; CHECK-LABEL: fcmp_ueq:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 0(a0)
; CHECK-NEXT: lw t1, 4(a0)
; CHECK-NEXT: flt t2, t0, t1
; CHECK-NEXT: flt t0, t1, t0
; CHECK-NEXT: or t0, t0, t2
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %a = load float, ptr %p
  %q = getelementptr float, ptr %p, i32 1
  %b = load float, ptr %q
  %c = fcmp ueq float %a, %b
  %r = zext i1 %c to i32
  ret i32 %r
}
define i32 @fcmp_one(ptr %p) {
; CHECK-LABEL: fcmp_one:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lw t0, 0(a0)
; CHECK-NEXT: lw t1, 4(a0)
; CHECK-NEXT: flt t2, t0, t1
; CHECK-NEXT: flt t0, t1, t0
; CHECK-NEXT: or a0, t0, t2
; CHECK-NEXT: jalr zero, ra, 0
  %a = load float, ptr %p
  %q = getelementptr float, ptr %p, i32 1
  %b = load float, ptr %q
  %c = fcmp one float %a, %b
  %r = zext i1 %c to i32
  ret i32 %r
}
