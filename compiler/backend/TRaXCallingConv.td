//===-- TRaXCallingConv.td - TRaX calling convention -------*- tablegen -*-===//
//
// docs/isa.md "Software names (calling convention)": eight argument registers a0..a7
// for any mix of i32/f32/pointers, then 4-byte stack slots; a0/a1 return values.
//
//===----------------------------------------------------------------------===//

def CC_TRaX : CallingConv<[
  CCIfType<[i1, i8, i16], CCPromoteToType<i32>>,
  CCIfType<[i32, f32], CCAssignToReg<[R4, R5, R6, R7, R8, R9, R10, R11]>>,
  CCIfType<[i32, f32], CCAssignToStack<4, 4>>
]>;

// Variadic arguments always go on the stack, so va_arg is a pointer walk.
def CC_TRaX_VarArg : CallingConv<[
  CCIfType<[i1, i8, i16], CCPromoteToType<i32>>,
  CCIfType<[i32, f32], CCAssignToStack<4, 4>>
]>;

def RetCC_TRaX : CallingConv<[
  CCIfType<[i1, i8, i16], CCPromoteToType<i32>>,
  CCIfType<[i32, f32], CCAssignToReg<[R4, R5]>>
]>;

// ra is saved like a callee-saved register: the prologue spills it only when the
// function makes calls.
def CSR_TRaX : CalleeSavedRegs<(add R1, R3, (sequence "R%u", 36, 63))>;
