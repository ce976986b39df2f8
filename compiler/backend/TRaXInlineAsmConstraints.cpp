//===-- TRaXInlineAsmConstraints.cpp - What inline-asm constraints mean ---===//
//
// The TRaX meaning of GCC inline-asm constraints (docs/backend.md "Inline
// assembly"): `r` and `f` are the one register file (floats live in the general
// registers), `I`/`J`/`K` the immediate fields of the ISA, `S` a symbol,
// `m`/`o`/`A` a local-store address `imm(reg)`, `{name}` one register.
// TRaXInlineAsmCheck.cpp turns what is refused here into located errors before
// selection.
//
//===----------------------------------------------------------------------===//

#include "MCTargetDesc/TRaXBaseInfo.h"
#include "TRaXISelLowering.h"
#include "TRaXRegisterInfo.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/CodeGen/SelectionDAG.h"

using namespace llvm;

TargetLowering::ConstraintType
TRaXTargetLowering::getConstraintType(StringRef Constraint) const {
  if (Constraint.size() == 1) {
    switch (Constraint[0]) {
    case 'r':
    case 'f': // no separate float registers: the same class
      return C_RegisterClass;
    case 'I':
    case 'J':
    case 'K':
      return C_Immediate;
    case 'm':
    case 'o':
    case 'A':
      return C_Memory;
    case 'i':
    case 'n':
    case 's':
    case 'X':
      return TargetLowering::getConstraintType(Constraint);
    case 'S': // RISC-V's symbolic address: GCC's s
      return C_Other;
    default:
      // 'V', '<', '>' (no auto-increment addressing), 'E'/'F' (float
      // immediates: TRaX has none), other targets' letters.
      return C_Unknown;
    }
  }
  // `{reg}`, `{memory}`; anything else (RISC-V's "vr", "cr", ...) is unknown.
  if (Constraint.size() > 2 && Constraint.front() == '{' &&
      Constraint.back() == '}')
    return TargetLowering::getConstraintType(Constraint);
  return C_Unknown;
}

// Every operand of a TRaX instruction is one 32-bit register: a wider value
// would be split over registers the asm text cannot name.
static bool fitsOneRegister(MVT VT) {
  if (VT == MVT::Other || VT == MVT::Untyped)
    return true; // not known here (a clobber)
  return !VT.isVector() && VT.getSizeInBits() <= 32;
}

// RISC-V's x-numbers, which the riscv32 front end writes for every register
// name (it turns `a0` into `x10`), to the TRaX register of the same role: -1
// for gp and tp, which TRaX has not.
static int traxEncodingOfRISCV(unsigned X) {
  static const int Map[32] = {
      0,  1,  2,  -1, -1, 12, 13, 14, // zero ra sp gp tp t0-t2
      36, 37,                         // s0 s1
      4,  5,  6,  7,  8,  9,  10, 11, // a0-a7
      38, 39, 40, 41, 42, 43, 44, 45, 46, 47, // s2-s11
      15, 16, 17, 18};                        // t3-t6
  return X < 32 ? Map[X] : -1;
}

unsigned TRaXTargetLowering::namedRegister(const TargetRegisterInfo *TRI,
                                           StringRef Name, std::string *Why) {
  std::string Lower = Name.lower();
  StringRef N = Lower;
  int Encoding = TRaXII::registerEncoding(N);
  unsigned Number;
  if (Encoding < 0 && N.size() >= 2 && N[0] == 'x' &&
      !N.drop_front().getAsInteger(10, Number) && Number < 32) {
    Encoding = traxEncodingOfRISCV(Number);
    if (Encoding < 0 && Why)
      *Why = "RISC-V's " + std::string(Number == 3 ? "gp" : "tp") + " (" +
             Lower + ") has no TRaX counterpart";
  } else if (Encoding < 0 && Why) {
    if (N.size() >= 2 && N[0] == 'f' && isDigit(N[1]))
      *Why = "TRaX has no floating-point registers ('" + Lower +
             "'): floats live in the general registers; use \"r\" or \"f\"";
    else
      *Why = "unknown TRaX register '" + Lower +
             "' (r0..r63, zero, ra, sp, fp, a0-a7, t0-t23, s0-s27)";
  }
  if (Encoding < 0)
    return 0;
  for (MCPhysReg Reg : TRaX::GPRRegClass)
    if (TRI->getEncodingValue(Reg) == unsigned(Encoding))
      return Reg;
  return 0;
}

std::pair<unsigned, const TargetRegisterClass *>
TRaXTargetLowering::getRegForInlineAsmConstraint(const TargetRegisterInfo *TRI,
                                                 StringRef Constraint,
                                                 MVT VT) const {
  if (!fitsOneRegister(VT))
    return {0, nullptr};
  if (Constraint == "r" || Constraint == "f")
    return {0, &TRaX::GPRRegClass};
  if (Constraint.size() > 2 && Constraint.front() == '{' &&
      Constraint.back() == '}') {
    StringRef Name = Constraint.slice(1, Constraint.size() - 1);
    if (unsigned Reg = namedRegister(TRI, Name))
      return {Reg, &TRaX::GPRRegClass};
    if (Constraint == "{memory}")
      return TargetLowering::getRegForInlineAsmConstraint(TRI, Constraint, VT);
    return {0, nullptr};
  }
  return TargetLowering::getRegForInlineAsmConstraint(TRI, Constraint, VT);
}

InlineAsm::ConstraintCode
TRaXTargetLowering::getInlineAsmMemConstraint(StringRef ConstraintCode) const {
  // `A` (RISC-V: an address in a register) is an ordinary `imm(reg)` operand on
  // TRaX, whose loads and stores all take an offset.
  if (ConstraintCode == "A")
    return InlineAsm::ConstraintCode::A;
  return TargetLowering::getInlineAsmMemConstraint(ConstraintCode);
}

std::optional<std::pair<int64_t, int64_t>>
TRaXTargetLowering::immediateConstraintRange(StringRef Constraint) {
  if (Constraint == "I") // the I/S/B formats' 14-bit signed immediate
    return std::pair<int64_t, int64_t>(-8192, 8191);
  if (Constraint == "J") // zero
    return std::pair<int64_t, int64_t>(0, 0);
  if (Constraint == "K") // a shift amount (ISH format), 5 bits unsigned
    return std::pair<int64_t, int64_t>(0, 31);
  return std::nullopt;
}

void TRaXTargetLowering::LowerAsmOperandForConstraint(
    SDValue Op, StringRef Constraint, std::vector<SDValue> &Ops,
    SelectionDAG &DAG) const {
  if (auto Range = immediateConstraintRange(Constraint)) {
    // Out of range or not a constant: nothing, and the caller reports it.
    if (auto *C = dyn_cast<ConstantSDNode>(Op)) {
      int64_t Value = C->getSExtValue();
      if (Value >= Range->first && Value <= Range->second)
        Ops.push_back(
            DAG.getTargetConstant(Value, SDLoc(Op), Op.getValueType()));
    }
    return;
  }
  if (Constraint == "S")
    return TargetLowering::LowerAsmOperandForConstraint(Op, "s", Ops, DAG);
  TargetLowering::LowerAsmOperandForConstraint(Op, Constraint, Ops, DAG);
}
