; Set-condition on integers (slt/sltu and friends) and floats (feq/flt/fle, NaN-aware).
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

define i32 @eq(i32 %a, i32 %b) { %c = icmp eq i32 %a, %b
; CHECK-LABEL: eq:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: xor t0, a0, a1
; CHECK-NEXT: sltiu a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @eq0(i32 %a) { %c = icmp eq i32 %a, 0
; CHECK-LABEL: eq0:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sltiu a0, a0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @ne(i32 %a, i32 %b) { %c = icmp ne i32 %a, %b
; CHECK-LABEL: ne:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: xor t0, a0, a1
; CHECK-NEXT: sltu a0, zero, t0
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @slt(i32 %a, i32 %b) { %c = icmp slt i32 %a, %b
; CHECK-LABEL: slt:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slt a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @slti(i32 %a) { %c = icmp slt i32 %a, 100
; CHECK-LABEL: slti:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slti a0, a0, 100
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @sgt(i32 %a, i32 %b) { %c = icmp sgt i32 %a, %b
; CHECK-LABEL: sgt:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slt a0, a1, a0
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @sle(i32 %a, i32 %b) { %c = icmp sle i32 %a, %b
; CHECK-LABEL: sle:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slt t0, a1, a0
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @sge(i32 %a, i32 %b) { %c = icmp sge i32 %a, %b
; CHECK-LABEL: sge:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: slt t0, a0, a1
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @ult(i32 %a, i32 %b) { %c = icmp ult i32 %a, %b
; CHECK-LABEL: ult:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sltu a0, a0, a1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @ugt(i32 %a, i32 %b) { %c = icmp ugt i32 %a, %b
; CHECK-LABEL: ugt:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sltu a0, a1, a0
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @ule(i32 %a, i32 %b) { %c = icmp ule i32 %a, %b
; CHECK-LABEL: ule:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sltu t0, a1, a0
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @uge(i32 %a, i32 %b) { %c = icmp uge i32 %a, %b
; CHECK-LABEL: uge:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: sltu t0, a0, a1
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @foeq(float %a, float %b) { %c = fcmp oeq float %a, %b
; CHECK-LABEL: foeq:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: feq a0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @folt(float %a, float %b) { %c = fcmp olt float %a, %b
; CHECK-LABEL: folt:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt a0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @fole(float %a, float %b) { %c = fcmp ole float %a, %b
; CHECK-LABEL: fole:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fle a0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @fogt(float %a, float %b) { %c = fcmp ogt float %a, %b
; CHECK-LABEL: fogt:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: flt a0, t1, t0
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @foge(float %a, float %b) { %c = fcmp oge float %a, %b
; CHECK-LABEL: foge:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fle a0, t1, t0
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @fune(float %a, float %b) { %c = fcmp une float %a, %b
; CHECK-LABEL: fune:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: feq t0, t0, t1
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @funo(float %a, float %b) { %c = fcmp uno float %a, %b
; CHECK-LABEL: funo:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: feq t1, t1, t1
; CHECK-NEXT: feq t0, t0, t0
; CHECK-NEXT: and t0, t0, t1
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @ford(float %a, float %b) { %c = fcmp ord float %a, %b
; CHECK-LABEL: ford:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: feq t1, t1, t1
; CHECK-NEXT: feq t0, t0, t0
; CHECK-NEXT: and a0, t0, t1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
define i32 @fult(float %a, float %b) { %c = fcmp ult float %a, %b
; CHECK-LABEL: fult:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: fle t0, t1, t0
; CHECK-NEXT: xori a0, t0, 1
; CHECK-NEXT: jalr zero, ra, 0
  %r = zext i1 %c to i32
  ret i32 %r }
