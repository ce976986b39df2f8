; Constant materialisation: zero register, addi (14-bit), lui, lui + addi with a
; never-negative low part; f32 constants from their bit patterns.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

define i32 @zero() { ret i32 0 }
; CHECK-LABEL: zero:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, zero, 0
; CHECK-NEXT: jalr zero, ra, 0
define i32 @small() { ret i32 8191 }
; CHECK-LABEL: small:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, zero, 8191
; CHECK-NEXT: jalr zero, ra, 0
define i32 @small_neg() { ret i32 -8192 }
; CHECK-LABEL: small_neg:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, zero, -8192
; CHECK-NEXT: jalr zero, ra, 0
define i32 @lui_only() { ret i32 4096 }
; CHECK-LABEL: lui_only:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi a0, zero, 4096
; CHECK-NEXT: jalr zero, ra, 0
define i32 @lui_addi() { ret i32 305419896 }
; CHECK-LABEL: lui_addi:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 74565
; CHECK-NEXT: addi a0, t0, 1656
; CHECK-NEXT: jalr zero, ra, 0
define i32 @negative() { ret i32 -123456 }
; CHECK-LABEL: negative:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 1048545
; CHECK-NEXT: addi a0, t0, 3520
; CHECK-NEXT: jalr zero, ra, 0
define i32 @int_min() { ret i32 -2147483648 }
; CHECK-LABEL: int_min:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui a0, 524288
; CHECK-NEXT: jalr zero, ra, 0
define float @fzero() { ret float 0.0 }
; CHECK-LABEL: fzero:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi t0, zero, 0
; CHECK-NEXT: jalr zero, ra, 0
define float @fone() { ret float 1.0 }
; CHECK-LABEL: fone:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 260096
; CHECK-NEXT: jalr zero, ra, 0
define float @fodd() { ret float 0x3FB99999A0000000 }
; CHECK-LABEL: fodd:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 253132
; CHECK-NEXT: addi t0, t0, 3277
; CHECK-NEXT: jalr zero, ra, 0
define float @fnegzero() { ret float -0.0 }
; CHECK-LABEL: fnegzero:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 524288
; CHECK-NEXT: jalr zero, ra, 0
