; trax-llc -filetype=obj writes the instruction words of docs/isa.md (little-endian),
; resolves branches within the function, leaves relocations (R_TRAX_HI20/LO12/JUMP)
; for symbols, and sets e_flags bit 0 when fused multiply-add is used.
; REQUIRES: trax-backend, trax-llc
; RUN: trax-llc -filetype=obj %s -o %t.o
; RUN: llvm-objdump -s -j .text %t.o | FileCheck %s --check-prefix=BYTES
; RUN: llvm-readelf -h -r %t.o | FileCheck %s --check-prefix=ELF
; RUN: trax-llc -filetype=obj -mattr=+fma %s -o %t.fma.o
; RUN: llvm-readelf -h %t.fma.o | FileCheck %s --check-prefix=FMA

@g = global i32 0
declare void @ext()

; add a0, a0, a1      = funct 0x00 | rs2 5 | rs1 4 | rd 4 | 0x01 = 0x00144101
; jalr zero, ra, 0    = imm 0 | rs1 1 | rd 0 | 0x18           = 0x00001018
define i32 @add(i32 %a, i32 %b) {
  %r = add i32 %a, %b
  ret i32 %r
}

; blt a1, a0, +2      = imm 2 | rs2 4 | rs1 5 | 0x22            = 0x00084162
; addi a0, a1, 0      = imm 0 | rs1 5 | rd 4 | 0x02             = 0x00005102
; BYTES: 0000 01411400 18100000 62410800 02510000
define i32 @max(i32 %a, i32 %b) {
  %c = icmp sgt i32 %a, %b
  %r = select i1 %c, i32 %a, i32 %b
  ret i32 %r
}

; lui t0, %hi(g)      = 0x28 | rd 12 -> 0x00000328 (+ R_TRAX_HI20)
; lw a0, %lo(g)(t0)   = 0x14 | rd 4 | rs1 12 -> 0x0000c114 (+ R_TRAX_LO12)
; BYTES-NEXT: 0010 18100000 28030000 14c10000 18100000
define i32 @load_g() {
  %v = load i32, ptr @g
  ret i32 %v
}

; fmadd a0, a0, a1, a2 (only with +fma)
define float @fused(float %a, float %b, float %c) {
  %r = call float @llvm.fmuladd.f32(float %a, float %b, float %c)
  ret float %r
}

define void @tail() {
  call void @ext()
  ret void
}
declare float @llvm.fmuladd.f32(float, float, float)

; ELF: Machine: 5452
; ELF: Flags: 0x0
; ELF: Relocation section '.rela.text'
; ELF: 00000014 {{[0-9a-f]+}}02 {{.*}} g + 0
; ELF: 00000018 {{[0-9a-f]+}}03 {{.*}} g + 0
; ELF: {{[0-9a-f]+}}05 {{.*}} ext + 0
; FMA: Flags: 0x1
