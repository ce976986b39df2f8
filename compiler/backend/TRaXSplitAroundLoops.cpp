//===-- TRaXSplitAroundLoops.cpp - Spill outer values around hot loops ----===//
//
// With a whole ray tracer inlined into trax_main, the BVH traversal sits inside
// the pixel loop, and the pixel loop's values (camera, image, pixel, shading
// constants and results) are live through the traversal without being used in
// it. When those and the traversal's own values exceed the register file,
// LLVM's greedy allocator keeps some outer values in registers across the
// traversal and spills traversal values instead, or splits a live range inside
// it, so spill code lands in the innermost loops (docs/performance.md).
//
// This pass runs on SSA machine code just before register allocation and makes
// the split the allocator misses. Pressure is the most virtual registers live
// at one point. While a loop needs more registers than are allocatable (less
// a margin), outermost such loop first, it takes that many of the values live
// through the loop and unused in it, cheapest first, and moves each out: a
// store to a spill slot right after its definition and a reload where it is
// needed again, or for a one-instruction constant a copy of that instruction.
// A reload goes to the preheader of the outermost loop around the use in which
// every loop uses the value, else right before the use; either way the value
// is never live through a loop that does not use it. Cost is the block
// frequency of the store and the reloads. Values defined inside another loop
// are left to the allocator (their store would run in that loop).
//
//===----------------------------------------------------------------------===//

#include "MCTargetDesc/TRaXMCTargetDesc.h"
#include "TRaX.h"
#include "TRaXRegisterInfo.h"
#include "llvm/ADT/BitVector.h"
#include "llvm/ADT/DenseMap.h"
#include "llvm/ADT/DenseSet.h"
#include "llvm/ADT/DepthFirstIterator.h"
#include "llvm/ADT/PostOrderIterator.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/CodeGen/MachineBlockFrequencyInfo.h"
#include "llvm/CodeGen/MachineFrameInfo.h"
#include "llvm/CodeGen/MachineFunctionPass.h"
#include "llvm/CodeGen/MachineInstrBuilder.h"
#include "llvm/CodeGen/MachineLoopInfo.h"
#include "llvm/CodeGen/MachineRegisterInfo.h"
#include "llvm/CodeGen/RegisterClassInfo.h"
#include "llvm/CodeGen/TargetInstrInfo.h"
#include "llvm/CodeGen/TargetRegisterInfo.h"
#include "llvm/CodeGen/TargetSubtargetInfo.h"
#include "llvm/Support/CommandLine.h"
#include <algorithm>

using namespace llvm;

#define DEBUG_TYPE "trax-split-around-loops"

static cl::opt<bool> EnableSplit(
    "trax-split-around-loops", cl::init(true), cl::Hidden,
    cl::desc("Spill values live through register-starved loops around them"));
static cl::opt<unsigned>
    SplitMargin("trax-split-around-loops-margin", cl::init(0), cl::Hidden,
                cl::desc("Registers a loop keeps free for the allocator"));
static cl::opt<bool> TraceSplit(
    "trax-split-around-loops-trace", cl::init(false), cl::Hidden,
    cl::desc("Print each starved loop and the values moved out of it"));

// Liveness takes a bit per virtual register and block: beyond this the
// function is left to the allocator alone.
static constexpr uint64_t MaxLivenessBits = uint64_t(1) << 26;

namespace {

class TRaXSplitAroundLoops : public MachineFunctionPass {
public:
  static char ID;
  TRaXSplitAroundLoops() : MachineFunctionPass(ID) {}

  StringRef getPassName() const override {
    return "TRaX split around register-starved loops";
  }

  void getAnalysisUsage(AnalysisUsage &AU) const override {
    AU.setPreservesCFG();
    AU.addRequired<MachineLoopInfoWrapperPass>();
    AU.addPreserved<MachineLoopInfoWrapperPass>();
    AU.addRequired<MachineBlockFrequencyInfoWrapperPass>();
    AU.addPreserved<MachineBlockFrequencyInfoWrapperPass>();
    MachineFunctionPass::getAnalysisUsage(AU);
  }

  bool runOnMachineFunction(MachineFunction &MF) override;

private:
  // Where a value moved out of a loop is made available again.
  struct Home {
    MachineBasicBlock *MBB;
    bool AtUse; // before the block's first use, else before its terminators
    bool operator==(const Home &O) const {
      return MBB == O.MBB && AtUse == O.AtUse;
    }
  };

  MachineFunction *MF = nullptr;
  MachineRegisterInfo *MRI = nullptr;
  MachineLoopInfo *MLI = nullptr;
  MachineBlockFrequencyInfo *MBFI = nullptr;
  const TargetInstrInfo *TII = nullptr;
  const TargetRegisterInfo *TRI = nullptr;

  // Virtual registers live into each block (SSA liveness; a PHI's operand is
  // live out of its incoming block only).
  DenseMap<const MachineBasicBlock *, BitVector> LiveIn, LiveOut;

  void computeLiveness();
  unsigned maxPressure(const MachineBasicBlock &MBB) const;
  using HomeMap = DenseMap<MachineBasicBlock *, Home>; // by use block
  HomeMap homesOf(Register Reg) const;
  double cost(Register Reg, const HomeMap &Homes) const;
  void split(Register Reg, const HomeMap &Homes);
};

} // namespace

char TRaXSplitAroundLoops::ID = 0;

// An instruction whose only input is an immediate: a copy of it anywhere gives
// the same value in one instruction, as cheap as a reload and without a store.
static bool isCopyableConstant(const MachineInstr &MI) {
  switch (MI.getOpcode()) {
  case TRaX::LUI:
    return MI.getOperand(1).isImm();
  case TRaX::ADDI:
    return MI.getOperand(1).isReg() && MI.getOperand(1).getReg() == TRaX::R0 &&
           MI.getOperand(2).isImm();
  default:
    return false;
  }
}

// The block where a use reads the value: a PHI reads it at the end of the
// incoming block.
static MachineBasicBlock *useBlock(MachineOperand &MO) {
  MachineInstr &MI = *MO.getParent();
  if (MI.isPHI())
    return MI.getOperand(MO.getOperandNo() + 1).getMBB();
  return MI.getParent();
}

void TRaXSplitAroundLoops::computeLiveness() {
  unsigned N = MRI->getNumVirtRegs();
  DenseMap<const MachineBasicBlock *, BitVector> Gen, Kill, PhiUses;
  for (MachineBasicBlock &MBB : *MF) {
    BitVector &G = Gen[&MBB], &K = Kill[&MBB];
    G.resize(N);
    K.resize(N);
    PhiUses[&MBB].resize(N);
    LiveIn[&MBB] = BitVector(N);
    LiveOut[&MBB] = BitVector(N);
  }
  for (MachineBasicBlock &MBB : *MF) {
    BitVector &G = Gen[&MBB], &K = Kill[&MBB];
    for (MachineInstr &MI : MBB) {
      if (MI.isDebugInstr())
        continue;
      for (MachineOperand &MO : MI.operands()) {
        if (!MO.isReg() || !MO.getReg().isVirtual())
          continue;
        unsigned Idx = MO.getReg().virtRegIndex();
        if (MO.isDef()) {
          K.set(Idx);
        } else if (MI.isPHI()) {
          PhiUses[useBlock(MO)].set(Idx);
        } else if (!K.test(Idx)) {
          G.set(Idx);
        }
      }
    }
  }
  bool Changed = true;
  // Backward problem: visit blocks in post order.
  SmallVector<MachineBasicBlock *, 64> PostOrder(post_order(MF));
  while (Changed) {
    Changed = false;
    for (MachineBasicBlock *MBB : PostOrder) {
      BitVector Out = PhiUses[MBB];
      for (MachineBasicBlock *Succ : MBB->successors())
        Out |= LiveIn[Succ];
      BitVector In = Out;
      In.reset(Kill[MBB]);
      In |= Gen[MBB];
      if (In != LiveIn[MBB] || Out != LiveOut[MBB]) {
        LiveIn[MBB] = std::move(In);
        LiveOut[MBB] = std::move(Out);
        Changed = true;
      }
    }
  }
}

unsigned TRaXSplitAroundLoops::maxPressure(const MachineBasicBlock &MBB) const {
  BitVector Live = LiveOut.lookup(&MBB);
  unsigned Max = Live.count();
  for (const MachineInstr &MI : llvm::reverse(MBB)) {
    if (MI.isDebugInstr())
      continue;
    // Its results are live together with what lives past it, then die above it.
    SmallVector<unsigned, 2> Defs;
    for (const MachineOperand &MO : MI.operands())
      if (MO.isReg() && MO.isDef() && MO.getReg().isVirtual())
        Defs.push_back(MO.getReg().virtRegIndex());
    for (unsigned D : Defs)
      Live.set(D);
    Max = std::max(Max, unsigned(Live.count()));
    for (unsigned D : Defs)
      Live.reset(D);
    if (MI.isPHI())
      continue;
    for (const MachineOperand &MO : MI.operands())
      if (MO.isReg() && MO.readsReg() && MO.getReg().isVirtual())
        Live.set(MO.getReg().virtRegIndex());
    Max = std::max(Max, unsigned(Live.count()));
  }
  return Max;
}

TRaXSplitAroundLoops::HomeMap
TRaXSplitAroundLoops::homesOf(Register Reg) const {
  MachineBasicBlock *DefBB = MRI->getVRegDef(Reg)->getParent();
  DenseSet<MachineBasicBlock *> UseBlocks;
  for (MachineOperand &MO : MRI->use_nodbg_operands(Reg))
    UseBlocks.insert(useBlock(MO));
  auto UsedIn = [&](const MachineLoop *L) {
    return llvm::any_of(UseBlocks,
                        [&](MachineBasicBlock *UB) { return L->contains(UB); });
  };
  // Whether a value made available at L's preheader would be live through a
  // loop inside L that does not use it.
  auto HoldsUnusedLoop = [&](const MachineLoop *L) {
    SmallVector<const MachineLoop *, 8> Work(L->begin(), L->end());
    while (!Work.empty()) {
      const MachineLoop *S = Work.pop_back_val();
      if (!UsedIn(S))
        return true;
      Work.append(S->begin(), S->end());
    }
    return false;
  };
  HomeMap Homes;
  for (MachineBasicBlock *UB : UseBlocks) {
    if (UB == DefBB)
      continue; // those uses keep the original value, live only locally
    Home H{UB, true};
    MachineLoop *L = MLI->getLoopFor(UB);
    if (L && !L->contains(DefBB) && L->getLoopPreheader() &&
        !HoldsUnusedLoop(L)) {
      while (MachineLoop *P = L->getParentLoop()) {
        if (P->contains(DefBB) || !P->getLoopPreheader() || HoldsUnusedLoop(P))
          break;
        L = P;
      }
      H = {L->getLoopPreheader(), false};
    }
    if (H.MBB != DefBB) // else the original value reaches the use
      Homes[UB] = H;
  }
  return Homes;
}

double TRaXSplitAroundLoops::cost(Register Reg, const HomeMap &Homes) const {
  const MachineInstr &Def = *MRI->getVRegDef(Reg);
  double Cost = isCopyableConstant(Def)
                    ? 0
                    : MBFI->getBlockFreqRelativeToEntryBlock(Def.getParent());
  SmallVector<Home, 8> Seen;
  for (auto &[UB, H] : Homes)
    if (!llvm::is_contained(Seen, H)) {
      Seen.push_back(H);
      Cost += MBFI->getBlockFreqRelativeToEntryBlock(H.MBB);
    }
  return Cost;
}

void TRaXSplitAroundLoops::split(Register Reg, const HomeMap &Homes) {
  MachineInstr &Def = *MRI->getVRegDef(Reg);
  MachineBasicBlock *DefBB = Def.getParent();
  const TargetRegisterClass *RC = MRI->getRegClass(Reg);
  bool Copy = isCopyableConstant(Def);
  int Slot = -1;
  if (!Copy) {
    Slot = MF->getFrameInfo().CreateSpillStackObject(TRI->getSpillSize(*RC),
                                                     TRI->getSpillAlign(*RC));
    MachineBasicBlock::iterator After =
        Def.isPHI() ? DefBB->getFirstNonPHI() : std::next(Def.getIterator());
    TII->storeRegToStackSlot(*DefBB, After, Reg, /*isKill=*/false, Slot, RC,
                             TRI, Register());
  }
  // One reload (or copy) per home, made before the uses are renamed.
  SmallVector<std::pair<Home, Register>, 8> Made;
  auto Make = [&](const Home &H) {
    for (auto &[Done, New] : Made)
      if (Done == H)
        return New;
    MachineBasicBlock &MBB = *H.MBB;
    MachineBasicBlock::iterator At = MBB.getFirstTerminator();
    if (H.AtUse) {
      for (MachineInstr &MI : MBB) {
        if (MI.isTerminator())
          break;
        if (!MI.isPHI() && !MI.isDebugInstr() &&
            MI.readsRegister(Reg, /*TRI=*/nullptr)) {
          At = MI.getIterator();
          break;
        }
      }
    }
    Register New = MRI->createVirtualRegister(RC);
    if (Copy) {
      MachineInstr &C = TII->duplicate(MBB, At, Def);
      C.getOperand(0).setReg(New);
      C.setDebugLoc(H.AtUse && At != MBB.end() ? At->getDebugLoc()
                                               : DebugLoc());
    } else {
      TII->loadRegFromStackSlot(MBB, At, New, Slot, RC, TRI, Register());
    }
    Made.push_back({H, New});
    return New;
  };
  SmallVector<std::pair<MachineOperand *, Home>, 16> Renames;
  for (MachineOperand &MO : MRI->use_nodbg_operands(Reg))
    if (auto It = Homes.find(useBlock(MO)); It != Homes.end())
      Renames.push_back({&MO, It->second});
  for (auto &[MO, H] : Renames)
    MO->setReg(Make(H));
  MRI->clearKillFlags(Reg);
  for (auto &[H, New] : Made)
    MRI->clearKillFlags(New);
  if (Copy && MRI->use_nodbg_empty(Reg)) {
    // Every use has its own copy now; debug uses of the dead original say
    // the value is gone rather than name a register nothing defines.
    for (MachineOperand &MO :
         llvm::make_early_inc_range(MRI->use_operands(Reg)))
      MO.setReg(Register());
    Def.eraseFromParent();
  }
}

bool TRaXSplitAroundLoops::runOnMachineFunction(MachineFunction &Fn) {
  if (!EnableSplit || skipFunction(Fn.getFunction()))
    return false;
  MF = &Fn;
  MRI = &Fn.getRegInfo();
  MLI = &getAnalysis<MachineLoopInfoWrapperPass>().getLI();
  if (MLI->empty())
    return false;
  if (uint64_t(MRI->getNumVirtRegs()) * Fn.getNumBlockIDs() > MaxLivenessBits)
    return false;
  MBFI = &getAnalysis<MachineBlockFrequencyInfoWrapperPass>().getMBFI();
  TII = Fn.getSubtarget().getInstrInfo();
  TRI = Fn.getSubtarget().getRegisterInfo();
  RegisterClassInfo RCI;
  RCI.runOnMachineFunction(Fn);
  unsigned Registers = RCI.getNumAllocatableRegs(&TRaX::GPRRegClass);
  unsigned Budget = Registers > SplitMargin ? Registers - SplitMargin : 0;

  SmallVector<MachineLoop *, 16> Loops;
  for (MachineLoop *Top : *MLI)
    for (MachineLoop *L : depth_first(Top))
      Loops.push_back(L);
  DenseSet<MachineLoop *> Done;
  bool Changed = false;
  // Each round moves values out of one starved loop, then measures again; a
  // loop is visited once.
  for (unsigned Round = 0; Round <= Loops.size(); ++Round) {
    computeLiveness();
    DenseMap<const MachineBasicBlock *, unsigned> BlockMax;
    for (MachineBasicBlock &MBB : Fn)
      BlockMax[&MBB] = maxPressure(MBB);
    MachineLoop *Worst = nullptr;
    unsigned WorstExcess = 0;
    for (MachineLoop *L : Loops) {
      if (Done.contains(L))
        continue;
      unsigned Max = 0;
      for (MachineBasicBlock *MBB : L->blocks())
        Max = std::max(Max, BlockMax[MBB]);
      unsigned Excess = Max > Budget ? Max - Budget : 0;
      // The outermost starved loop first: what it moves out (values of the
      // loops around it) relieves every loop inside it too.
      if (Excess && (!Worst || L->getLoopDepth() < Worst->getLoopDepth() ||
                     (L->getLoopDepth() == Worst->getLoopDepth() &&
                      Excess > WorstExcess))) {
        Worst = L;
        WorstExcess = Excess;
      }
    }
    if (!Worst)
      break;
    // Values live into the loop that no instruction in it reads or writes.
    BitVector Through = LiveIn[Worst->getHeader()];
    for (MachineBasicBlock *MBB : Worst->blocks())
      for (MachineInstr &MI : *MBB)
        for (MachineOperand &MO : MI.operands())
          if (MO.isReg() && MO.getReg().isVirtual())
            Through.reset(MO.getReg().virtRegIndex());
    // As many as the loop lacks, cheapest first.
    SmallVector<std::pair<double, Register>, 16> Candidates;
    for (unsigned Idx : Through.set_bits()) {
      Register Reg = Register::index2VirtReg(Idx);
      MachineInstr *Def = MRI->getVRegDef(Reg);
      if (!Def || Def->isImplicitDef() || Def->isTerminator())
        continue;
      // The store goes right after the definition: not inside another loop
      // (a traversal's result live through the next traversal would be stored
      // on every iteration of the first).
      const MachineLoop *DefLoop = MLI->getLoopFor(Def->getParent());
      if (DefLoop && !DefLoop->contains(Worst) && !isCopyableConstant(*Def))
        continue;
      Candidates.push_back({cost(Reg, homesOf(Reg)), Reg});
    }
    llvm::stable_sort(Candidates, llvm::less_first());
    SmallVector<Register, 16> Take;
    for (unsigned I = 0; I < Candidates.size() && I < WorstExcess; ++I)
      Take.push_back(Candidates[I].second);
    if (TraceSplit)
      errs() << "split: loop " << printMBBReference(*Worst->getHeader())
             << " depth " << Worst->getLoopDepth() << " excess " << WorstExcess
             << ": " << Take.size() << " of " << Candidates.size() << "\n";
    for (Register Reg : Take) {
      HomeMap Homes = homesOf(Reg);
      if (TraceSplit) {
        errs() << "  " << printReg(Reg) << " reloaded in";
        for (auto &[UB, H] : Homes)
          errs() << " " << printMBBReference(*H.MBB)
                 << (H.AtUse ? "" : " (preheader)");
        errs() << "\n";
      }
      split(Reg, Homes);
    }
    Changed |= !Take.empty();
    Done.insert(Worst);
  }
  return Changed;
}

FunctionPass *llvm::createTRaXSplitAroundLoopsPass() {
  return new TRaXSplitAroundLoops();
}
