; Frames: callee-saved spills, a value live across a call in a saved register, frames
; larger than the 14-bit offset (the address is formed in a scavenged register), and
; a frame pointer for variable-sized objects.
; REQUIRES: trax-backend
; RUN: %llc -verify-machineinstrs < %s | FileCheck %s

declare void @use(ptr)
declare i32 @get()

define i32 @live_across_call(i32 %a) {
; CHECK-LABEL: live_across_call:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: sw s0, 8(sp) # 4-byte Folded Spill
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: addi s0, a0, 0
; CHECK-NEXT: jal ra, get
; CHECK-NEXT: add a0, a0, s0
; CHECK-NEXT: lw s0, 8(sp) # 4-byte Folded Reload
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %r = call i32 @get()
  %s = add i32 %r, %a
  ret i32 %s
}
define void @small_frame() {
; CHECK-LABEL: small_frame:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -32
; CHECK-NEXT: addi a0, sp, 12
; CHECK-NEXT: sw ra, 28(sp) # 4-byte Folded Spill
; CHECK-NEXT: jal ra, use
; CHECK-NEXT: lw ra, 28(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 32
; CHECK-NEXT: jalr zero, ra, 0
  %a = alloca [4 x i32]
  call void @use(ptr %a)
  ret void
}
define void @huge_frame() {
; CHECK-LABEL: huge_frame:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: lui t0, 1048570
; CHECK-NEXT: addi t0, t0, 560
; CHECK-NEXT: add sp, sp, t0
; CHECK-NEXT: lui t0, 5
; CHECK-NEXT: addi a0, sp, 8
; CHECK-NEXT: addi t0, t0, 3532
; CHECK-NEXT: add t0, t0, sp
; CHECK-NEXT: sw ra, 0(t0) # 4-byte Folded Spill
; CHECK-NEXT: lui t0, 5
; CHECK-NEXT: addi t0, t0, 3528
; CHECK-NEXT: add t0, t0, sp
; CHECK-NEXT: sw s0, 0(t0) # 4-byte Folded Spill
; CHECK-NEXT: addi s0, sp, 8
; CHECK-NEXT: jal ra, use
; CHECK-NEXT: lui t0, 4
; CHECK-NEXT: addi t1, zero, 7
; CHECK-NEXT: addi t0, t0, 3616
; CHECK-NEXT: add t0, s0, t0
; CHECK-NEXT: sw t1, 0(t0)
; CHECK-NEXT: lui t0, 5
; CHECK-NEXT: addi t0, t0, 3528
; CHECK-NEXT: add t0, t0, sp
; CHECK-NEXT: lw s0, 0(t0) # 4-byte Folded Reload
; CHECK-NEXT: lui t0, 5
; CHECK-NEXT: addi t0, t0, 3532
; CHECK-NEXT: add t0, t0, sp
; CHECK-NEXT: lw ra, 0(t0) # 4-byte Folded Reload
; CHECK-NEXT: lui t0, 5
; CHECK-NEXT: addi t0, t0, 3536
; CHECK-NEXT: add sp, sp, t0
; CHECK-NEXT: jalr zero, ra, 0
  %a = alloca [6000 x i32]
  call void @use(ptr %a)
  %p = getelementptr [6000 x i32], ptr %a, i32 0, i32 5000
  store i32 7, ptr %p
  ret void
}
define void @dynamic_alloca(i32 %n) {
; CHECK-LABEL: dynamic_alloca:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: slli t0, a0, 2
; CHECK-NEXT: sw fp, 8(sp) # 4-byte Folded Spill
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: addi fp, sp, 16
; CHECK-NEXT: addi t0, t0, 15
; CHECK-NEXT: andi t0, t0, -16
; CHECK-NEXT: sub a0, sp, t0
; CHECK-NEXT: addi sp, a0, 0
; CHECK-NEXT: jal ra, use
; CHECK-NEXT: addi sp, fp, -16
; CHECK-NEXT: lw fp, 8(sp) # 4-byte Folded Reload
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %a = alloca i32, i32 %n
  call void @use(ptr %a)
  ret void
}
define void @frame_pointer() "frame-pointer"="all" {
; CHECK-LABEL: frame_pointer:
; CHECK-NEXT: # %bb.0:
; CHECK-NEXT: addi sp, sp, -16
; CHECK-NEXT: addi a0, sp, 4
; CHECK-NEXT: sw fp, 8(sp) # 4-byte Folded Spill
; CHECK-NEXT: sw ra, 12(sp) # 4-byte Folded Spill
; CHECK-NEXT: addi fp, sp, 16
; CHECK-NEXT: jal ra, use
; CHECK-NEXT: lw fp, 8(sp) # 4-byte Folded Reload
; CHECK-NEXT: lw ra, 12(sp) # 4-byte Folded Reload
; CHECK-NEXT: addi sp, sp, 16
; CHECK-NEXT: jalr zero, ra, 0
  %a = alloca i32
  call void @use(ptr %a)
  ret void
}
