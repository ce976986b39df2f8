//===-- TRaXCallingConv.td - TRaX calling convention -------*- tablegen -*-===//
//
// docs/isa.md "Software names (calling convention)": eight argument registers a0..a7
// for any mix of i32/f32/pointers, then 4-byte stack slots; a0/a1 return values.
//
//===----------------------------------------------------------------------===//

// A 64-bit value arrives as two i32 halves, the first flagged "split". It takes two
// consecutive registers or two stack slots, never a7 and a slot (CC_TRaX_Split64, in
// TRaXISelLowering.cpp); on the stack its first half is 8-aligned.
def CC_TRaX : CallingConv<[
  CCIfType<[i1, i8, i16], CCPromoteToType<i32>>,
  CCIfType<[i32], CCIfSplit<CCCustom<"CC_TRaX_Split64">>>,
  CCIfType<[i32, f32], CCAssignToReg<[R4, R5, R6, R7, R8, R9, R10, R11]>>,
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
  CCIfType<[i32, f32], CCAssignToReg<[R4, R5]>>
]>;

// ra is saved like a callee-saved register: the prologue spills it only when the
// function makes calls.
def CSR_TRaX : CalleeSavedRegs<(add R1, R3, (sequence "R%u", 36, 63))>;
