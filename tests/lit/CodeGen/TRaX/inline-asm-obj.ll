; Inline asm text is parsed by the TRaX assembler when the object is written: its
; instructions (pseudo-instructions and directives too) are encoded like trax-as's,
; and %hi/%lo of a symbol operand leave R_TRAX_HI20/LO12 relocations.
; REQUIRES: trax-backend, trax-llc, trax-objdump
; RUN: trax-llc -filetype=obj %s -o %t.o
; RUN: trax-objdump -d -r %t.o | FileCheck %s

@g = global i32 5

; addi a0, a0, 1 = imm 1 | rs1 4 | rd 4 | 0x02 = 0x00044102
; CHECK-LABEL: <f>:
; CHECK-NEXT: 00044102 addi a0, a0, 1
; CHECK-NEXT: slli a0, a0, 3
; li beyond 14 bits is lui + addi (100000 = 24 << 12 | 1696).
; CHECK-NEXT: lui [[T:[a-z0-9]+]], 24
; CHECK-NEXT: addi [[T]], [[T]], 1696
; CHECK-NEXT: 12345678 <illegal instruction>
; CHECK-NEXT: lui [[P:[a-z0-9]+]], 0
; CHECK-NEXT: R_TRAX_HI20 g
; CHECK-NEXT: lw [[P]], 0([[P]])
; CHECK-NEXT: R_TRAX_LO12 g
define i32 @f(i32 %x) {
  %a = call i32 asm sideeffect "addi $0, $0, 1\0Aslli $0, $0, 3", "=r,0"(i32 %x)
  %b = call i32 asm sideeffect "li $0, 100000", "=r"()
  %c = add i32 %a, %b
  call void asm sideeffect ".word 0x12345678", ""()
  %d = call i32 asm sideeffect "lui $0, %hi($1)\0Alw $0, %lo($1)($0)", "=r,S"(ptr @g)
  %e = add i32 %c, %d
  ret i32 %e
}
