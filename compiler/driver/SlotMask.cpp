#include "SlotMask.h"

#include "trax/slots.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/GlobalVariable.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Operator.h>
#include <llvm/Transforms/Utils/ModuleUtils.h>

#include <unordered_set>

namespace trax::driver {

namespace {

constexpr unsigned globalMemorySpace = 1;

enum class AddressKind { Constant, FromMemory, Unknown };

struct AddressAnalysis {
  std::unordered_set<const llvm::Value *> visiting;

  // Classifies an integer or pointer value by where it comes from.
  AddressKind classify(const llvm::Value *v, int64_t &constant) {
    if (auto *c = llvm::dyn_cast<llvm::ConstantInt>(v)) {
      constant = c->getSExtValue();
      return AddressKind::Constant;
    }
    if (llvm::isa<llvm::ConstantPointerNull>(v)) {
      constant = 0;
      return AddressKind::Constant;
    }
    if (auto *load = llvm::dyn_cast<llvm::LoadInst>(v))
      return load->getPointerAddressSpace() == globalMemorySpace
                 ? AddressKind::FromMemory
                 : AddressKind::Unknown;
    if (!visiting.insert(v).second)
      return AddressKind::Unknown; // a cycle without a memory read on the way
    AddressKind result = classifyOperands(v, constant);
    visiting.erase(v);
    return result;
  }

  AddressKind classifyOperands(const llvm::Value *v, int64_t &constant) {
    const auto *op = llvm::dyn_cast<llvm::Operator>(v);
    if (!op)
      return AddressKind::Unknown; // arguments, calls (thread ids)
    unsigned opcode = op->getOpcode();
    bool arithmetic =
        opcode == llvm::Instruction::Add || opcode == llvm::Instruction::Sub ||
        opcode == llvm::Instruction::Mul || opcode == llvm::Instruction::Shl ||
        opcode == llvm::Instruction::Or ||
        opcode == llvm::Instruction::IntToPtr ||
        opcode == llvm::Instruction::PtrToInt ||
        opcode == llvm::Instruction::ZExt ||
        opcode == llvm::Instruction::SExt ||
        opcode == llvm::Instruction::Trunc ||
        opcode == llvm::Instruction::BitCast ||
        opcode == llvm::Instruction::AddrSpaceCast ||
        opcode == llvm::Instruction::GetElementPtr ||
        opcode == llvm::Instruction::PHI || opcode == llvm::Instruction::Select;
    if (!arithmetic)
      return AddressKind::Unknown;
    // Any operand read from memory makes the whole address a part address.
    bool allConstant = true;
    for (unsigned i = 0; i < op->getNumOperands(); ++i) {
      const llvm::Value *operand = op->getOperand(i);
      if (opcode == llvm::Instruction::Select && i == 0)
        continue; // the condition is not part of the address
      int64_t c = 0;
      AddressKind kind = classify(operand, c);
      if (kind == AddressKind::FromMemory)
        return AddressKind::FromMemory;
      if (kind == AddressKind::Unknown)
        allConstant = false;
    }
    if (!allConstant)
      return AddressKind::Unknown;
    // All constant but not folded (rare after optimisation): be conservative.
    return AddressKind::Unknown;
  }
};

// The byte address of a constant global-memory pointer (4 x the word address),
// if it is one.
std::optional<int64_t> constantByteAddress(const llvm::Value *pointer,
                                           const llvm::DataLayout &dl) {
  llvm::APInt offset(64, 0);
  const llvm::Value *base =
      pointer->stripAndAccumulateConstantOffsets(dl, offset, true);
  if (llvm::isa<llvm::ConstantPointerNull>(base))
    return offset.getSExtValue();
  if (auto *expr = llvm::dyn_cast<llvm::ConstantExpr>(base))
    if (expr->getOpcode() == llvm::Instruction::IntToPtr)
      if (auto *c = llvm::dyn_cast<llvm::ConstantInt>(expr->getOperand(0)))
        return c->getSExtValue() + offset.getSExtValue();
  return std::nullopt;
}

} // namespace

uint64_t computeSlotMask(const llvm::Module &module) {
  const llvm::DataLayout &dl = module.getDataLayout();
  uint64_t mask = 0;
  for (const llvm::Function &f : module) {
    for (const llvm::BasicBlock &block : f) {
      for (const llvm::Instruction &inst : block) {
        const auto *load = llvm::dyn_cast<llvm::LoadInst>(&inst);
        if (!load || load->getPointerAddressSpace() != globalMemorySpace)
          continue;
        const llvm::Value *pointer = load->getPointerOperand();
        if (auto byteAddress = constantByteAddress(pointer, dl)) {
          int64_t word = *byteAddress / 4;
          if (word >= 0 && word < 64)
            mask |= uint64_t(1) << word;
          continue;
        }
        AddressAnalysis analysis;
        int64_t ignored = 0;
        if (analysis.classify(pointer, ignored) != AddressKind::FromMemory)
          return ~uint64_t(0);
      }
    }
  }
  return mask;
}

void recordSlotMask(llvm::Module &module, uint64_t mask) {
  llvm::LLVMContext &context = module.getContext();
  auto *type = llvm::Type::getInt64Ty(context);
  auto *variable = new llvm::GlobalVariable(
      module, type, /*isConstant=*/true, llvm::GlobalValue::InternalLinkage,
      llvm::ConstantInt::get(type, mask), "__trax_slots");
  variable->setSection(".trax.slots");
  variable->setAlignment(llvm::Align(8));
  // Nothing refers to it: keep it through code generation.
  llvm::appendToUsed(module, {variable});
}

} // namespace trax::driver
