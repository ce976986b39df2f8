//===-- TRaXCallingConv.td - TRaX calling convention -------*- tablegen -*-===//
//
// docs/isa.md "Software names (calling convention)": i32 and pointer arguments in
// a0..a7, f32 arguments in their own eight registers t0..t7 (r12..r19), each class
// counting its own registers as in RISC-V's ilp32f; then 4-byte stack slots. Results:
// i32 in a0/a1, f32 in t0/t1. One register file holds both, but separate argument
// registers let an int result and a float argument (or the reverse) each stay where
// they arrive instead of being copied out of each other's way.
//
//===----------------------------------------------------------------------===//

// A 64-bit value arrives as two i32 halves, the first flagged "split". It takes two
// consecutive registers or two stack slots, never a7 and a slot (CC_TRaX_Split64, in
// TRaXISelLowering.cpp); on the stack its first half is 8-aligned.
def CC_TRaX : CallingConv<[
  CCIfType<[i1, i8, i16], CCPromoteToType<i32>>,
  CCIfType<[i32], CCIfSplit<CCCustom<"CC_TRaX_Split64">>>,
  CCIfType<[i32], CCAssignToReg<[R4, R5, R6, R7, R8, R9, R10, R11]>>,
  CCIfType<[f32], CCAssignToReg<[R12, R13, R14, R15, R16, R17, R18, R19]>>,
  CCIfType<[i32], CCIfSplit<CCAssignToStack<4, 8>>>,
  CCIfType<[i32, f32], CCAssignToStack<4, 4>>
]>;

// Variadic arguments always go on the stack, so va_arg is a pointer walk (64-bit ones
// 8-aligned, as clang's riscv32 va_arg expects).
def CC_TRaX_VarArg : CallingConv<[
  CCIfType<[i1, i8, i16], CCPromoteToType<i32>>,
  CCIfType<[i32], CCIfSplit<CCAssignToStack<4, 8>>>,
  CCIfType<[i32, f32], CCAssignToStack<4, 4>>
]>;

def RetCC_TRaX : CallingConv<[
  CCIfType<[i1, i8, i16], CCPromoteToType<i32>>,
  CCIfType<[i32], CCAssignToReg<[R4, R5]>>,
  CCIfType<[f32], CCAssignToReg<[R12, R13]>>
]>;

// ra is saved like a callee-saved register: the prologue spills it only when the
// function makes calls.
def CSR_TRaX : CalleeSavedRegs<(add R1, R3, (sequence "R%u", 36, 63))>;
