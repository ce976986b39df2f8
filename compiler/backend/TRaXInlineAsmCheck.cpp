//===-- TRaXInlineAsmCheck.cpp - Refuse what TRaX inline asm cannot do -----===//
//
// Before instruction selection, every inline-asm call is checked against what
// the TRaX constraints mean (TRaXInlineAsmConstraints.cpp): an unsupported
// constraint letter, an unknown register name (also in the clobbers, which
// selection would otherwise ignore silently), a value wider than a register,
// an immediate out of its field's range, a memory operand outside the local
// store. Each is an error on the call, which the front end locates at the
// user's source line (its !srcloc), and the call is removed so that selection
// does not report it a second time in its own words, or stop at LLVM's fatal
// "incompatible type" check for tied operands.
//
//===----------------------------------------------------------------------===//

#include "TRaX.h"
#include "TRaXISelLowering.h"
#include "TRaXSubtarget.h"
#include "TRaXTargetMachine.h"
#include "llvm/ADT/STLExtras.h"
#include "llvm/ADT/StringExtras.h"
#include "llvm/IR/Constants.h"
#include "llvm/IR/DiagnosticInfo.h"
#include "llvm/IR/InlineAsm.h"
#include "llvm/IR/InstIterator.h"
#include "llvm/IR/Instructions.h"
#include "llvm/Pass.h"

using namespace llvm;

#define DEBUG_TYPE "trax-inline-asm-check"

namespace {

const char *const SupportedConstraints =
    "TRaX supports r and f (one register file), i, n, s, S, X, I (14-bit "
    "signed), J (zero), K (0..31), m, o, A (local-store memory) and {register}";

class TRaXInlineAsmCheck : public FunctionPass {
  const TRaXTargetMachine &TM;

public:
  static char ID;
  explicit TRaXInlineAsmCheck(const TRaXTargetMachine &TM)
      : FunctionPass(ID), TM(TM) {}
  StringRef getPassName() const override { return "TRaX inline asm check"; }
  bool runOnFunction(Function &F) override;

private:
  std::string problemWith(const CallBase &Call) const;
  std::string problemWithCode(const TargetLowering::AsmOperandInfo &Op,
                              StringRef Code) const;
  const TargetLowering *TLI = nullptr;
  const TargetRegisterInfo *TRI = nullptr;
};

bool fitsOneRegister(const Type *Ty) {
  if (Ty->isPointerTy())
    return true;
  return (Ty->isIntegerTy() || Ty->isFloatingPointTy()) &&
         Ty->getPrimitiveSizeInBits() <= 32;
}

std::string describe(const Type *Ty) {
  std::string S;
  raw_string_ostream OS(S);
  Ty->print(OS);
  return S;
}

// The IR type of each constraint's operand (null for clobbers and labels):
// direct outputs are the call's results in order; indirect outputs and inputs
// take the arguments in order.
SmallVector<Type *, 8>
operandTypes(const CallBase &Call,
             const InlineAsm::ConstraintInfoVector &Constraints) {
  SmallVector<Type *, 8> Types;
  unsigned Result = 0, Arg = 0;
  for (const InlineAsm::ConstraintInfo &C : Constraints) {
    Type *Ty = nullptr;
    if (C.Type == InlineAsm::isOutput && !C.isIndirect) {
      Type *Ret = Call.getType();
      auto *ST = dyn_cast<StructType>(Ret);
      Ty = ST ? ST->getElementType(Result) : Ret;
      ++Result;
    } else if (C.Type == InlineAsm::isOutput || C.Type == InlineAsm::isInput) {
      if (Arg < Call.arg_size())
        Ty = C.isIndirect ? Call.getParamElementType(Arg)
                          : Call.getArgOperand(Arg)->getType();
      ++Arg;
    }
    Types.push_back(Ty);
  }
  return Types;
}

} // namespace

char TRaXInlineAsmCheck::ID = 0;

std::string
TRaXInlineAsmCheck::problemWithCode(const TargetLowering::AsmOperandInfo &Op,
                                    StringRef Code) const {
  if (!Code.empty() && isDigit(Code[0]))
    return ""; // tied to an output: checked with the output
  TargetLowering::ConstraintType Kind = TLI->getConstraintType(Code);
  std::string Quoted = "'" + Code.str() + "'";
  switch (Kind) {
  case TargetLowering::C_Register:
  case TargetLowering::C_RegisterClass: {
    if (Code.size() < 3 || Code.front() != '{')
      return ""; // "r", "f": any 32-bit value (wider ones are refused above)
    if (Code == "{memory}" || Code == "{cc}")
      return ""; // TRaX has no condition codes: nothing to clobber
    std::string Why;
    if (!TRaXTargetLowering::namedRegister(TRI, Code.slice(1, Code.size() - 1),
                                           &Why))
      return (Op.Type == InlineAsm::isClobber ? "clobber list: " : "") + Why;
    return "";
  }
  case TargetLowering::C_Immediate: {
    auto *C = dyn_cast_or_null<ConstantInt>(Op.CallOperandVal);
    if (Op.Type != InlineAsm::isInput || !C)
      return "constraint " + Quoted + " needs an integer constant";
    if (auto Range = TRaXTargetLowering::immediateConstraintRange(Code)) {
      int64_t V = C->getSExtValue();
      if (V < Range->first || V > Range->second)
        return "value " + std::to_string(V) + " is out of range for constraint " +
               Quoted + " (" + std::to_string(Range->first) + ".." +
               std::to_string(Range->second) + ")";
    }
    return "";
  }
  case TargetLowering::C_Memory: {
    if (!Op.isIndirect || !Op.CallOperandVal)
      return "";
    unsigned AS = Op.CallOperandVal->getType()->getPointerAddressSpace();
    if (AS != TRaXAS::Local)
      return "memory constraint " + Quoted + " takes a local-store operand; "
             "address space " + std::to_string(AS) +
             " is reached with a register operand (\"r\") holding its word "
             "address, as ldg/stg/g* take it";
    return "";
  }
  case TargetLowering::C_Other:
  case TargetLowering::C_Address:
    return "";
  case TargetLowering::C_Unknown:
    break;
  }
  return "unsupported inline asm constraint " + Quoted + "; " +
         SupportedConstraints;
}

std::string TRaXInlineAsmCheck::problemWith(const CallBase &Call) const {
  const auto *IA = cast<InlineAsm>(Call.getCalledOperand());
  InlineAsm::ConstraintInfoVector Constraints = IA->ParseConstraints();
  SmallVector<Type *, 8> Types = operandTypes(Call, Constraints);
  // Tied operands first: LLVM's constraint parsing stops the compiler on ties
  // between types of different kinds.
  for (unsigned I = 0; I < Constraints.size(); ++I) {
    const InlineAsm::ConstraintInfo &C = Constraints[I];
    if (C.Type != InlineAsm::isInput || C.Codes.empty() ||
        !isDigit(C.Codes[0][0]))
      continue;
    unsigned Output;
    if (StringRef(C.Codes[0]).getAsInteger(10, Output) ||
        Output >= Constraints.size() || !Types[Output] || !Types[I])
      return "input %" + std::to_string(I) + " is tied to no output operand";
    Type *Out = Types[Output], *In = Types[I];
    if (Out != In &&
        (Out->isIntOrPtrTy() != In->isIntOrPtrTy() || !fitsOneRegister(Out) ||
         !fitsOneRegister(In)))
      return "tied operands have different types (" + describe(Out) + " and " +
             describe(In) + "); give the input the output's type";
  }
  // A value in registers only ("r", "{a0}") must fit one.
  auto InRegistersOnly = [&](const InlineAsm::ConstraintInfo &C) {
    return llvm::all_of(C.Codes, [&](const std::string &Code) {
      auto Kind = TLI->getConstraintType(Code);
      return isDigit(Code[0]) || Kind == TargetLowering::C_Register ||
             Kind == TargetLowering::C_RegisterClass;
    });
  };
  for (unsigned I = 0; I < Constraints.size(); ++I)
    if (Types[I] && !Constraints[I].isIndirect && !fitsOneRegister(Types[I]) &&
        InRegistersOnly(Constraints[I]))
      return "operand %" + std::to_string(I) + " (" + describe(Types[I]) +
             ") does not fit a TRaX register, which holds 32 bits (pass a "
             "wider value as two 32-bit operands)";

  const DataLayout &DL = Call.getDataLayout();
  TargetLowering::AsmOperandInfoVector Ops =
      TLI->ParseConstraints(DL, TRI, Call);
  for (const TargetLowering::AsmOperandInfo &Op : Ops) {
    if (Op.Type == InlineAsm::isLabel)
      continue;
    // Usable if one of its alternatives ("rm", "imr") is.
    std::string First;
    bool Usable = false;
    for (const std::string &Code : Op.Codes) {
      std::string Why = problemWithCode(Op, Code);
      if (Why.empty()) {
        Usable = true;
        break;
      }
      if (First.empty())
        First = Why;
    }
    if (!Usable && !First.empty())
      return First;
  }
  return "";
}

bool TRaXInlineAsmCheck::runOnFunction(Function &F) {
  const TRaXSubtarget *STI = TM.getSubtargetImpl(F);
  TLI = STI->getTargetLowering();
  TRI = STI->getRegisterInfo();
  SmallVector<CallBase *, 4> Refused;
  for (Instruction &I : instructions(F)) {
    auto *Call = dyn_cast<CallBase>(&I);
    if (!Call || !Call->isInlineAsm())
      continue;
    std::string Why = problemWith(*Call);
    if (Why.empty())
      continue;
    F.getContext().diagnose(DiagnosticInfoInlineAsm(*Call, Why));
    Refused.push_back(Call);
  }
  for (CallBase *Call : Refused) {
    if (isa<CallBrInst>(Call))
      continue; // asm goto: its edges stay; selection may report it again
    if (!Call->getType()->isVoidTy())
      Call->replaceAllUsesWith(PoisonValue::get(Call->getType()));
    Call->eraseFromParent();
  }
  return !Refused.empty();
}

FunctionPass *llvm::createTRaXInlineAsmCheckPass(const TRaXTargetMachine &TM) {
  return new TRaXInlineAsmCheck(TM);
}
