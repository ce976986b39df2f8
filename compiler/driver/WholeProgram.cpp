#include "WholeProgram.h"

#include "GlobalConstructors.h"

#include <llvm/ADT/StringSwitch.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Linker/Linker.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/raw_ostream.h>
#include <llvm/Transforms/Utils/ModuleUtils.h>

#include <algorithm>

namespace trax::driver {

namespace {

// Called by the backend after optimisation (large memory operations, 64-bit
// shifts and division), so they must survive internalisation.
bool isRuntimeEntry(llvm::StringRef name) {
  return llvm::StringSwitch<bool>(name)
      .Cases("_start", "memcpy", "memset", "memmove", true)
      .Cases("__ashldi3", "__lshrdi3", "__ashrdi3", "__muldi3", true)
      .Cases("__divdi3", "__udivdi3", "__moddi3", "__umoddi3", true)
      .Cases("__fixsfdi", "__fixunssfdi", "__floatdisf", "__floatundisf", true)
      .Default(false);
}

// Every thread has its own copy of the globals, so every thread runs the
// constructors: call them at the start of _start, in priority order.
void runConstructorsFromStart(llvm::Module &module) {
  llvm::Function *start = module.getFunction("_start");
  if (!start || start->isDeclaration())
    return;
  std::vector<llvm::Function *> constructors = takeGlobalConstructors(module);
  llvm::IRBuilder<> builder(&*start->getEntryBlock().getFirstInsertionPt());
  for (llvm::Function *f : constructors)
    builder.CreateCall(f);
}

// A program that registers destructors of static objects (atexit, with
// -fno-use-cxa-atexit) runs them when trax_main returns: _start calls the
// runtime's __traxrt_run_atexit before it halts. Programs without static
// destructors do not pay for the call.
bool registersExitFunctions(const llvm::Module &module) {
  for (const char *name : {"atexit", "__cxa_atexit"})
    if (const llvm::Function *f = module.getFunction(name); f && !f->use_empty())
      return true;
  return false;
}

void runExitFunctionsBeforeHalt(llvm::Module &module) {
  llvm::Function *start = module.getFunction("_start");
  llvm::Function *run = module.getFunction("__traxrt_run_atexit");
  if (!start || start->isDeclaration() || !run)
    return;
  llvm::SmallVector<llvm::CallInst *, 2> halts;
  for (llvm::BasicBlock &block : *start)
    for (llvm::Instruction &i : block)
      if (auto *call = llvm::dyn_cast<llvm::CallInst>(&i))
        if (llvm::Function *callee = call->getCalledFunction();
            callee && callee->getName() == "__trax_halt")
          halts.push_back(call);
  for (llvm::CallInst *halt : halts)
    llvm::CallInst::Create(run->getFunctionType(), run, "", halt);
}

} // namespace

std::unique_ptr<llvm::Module>
linkProgram(std::vector<std::unique_ptr<llvm::Module>> units,
            const std::string &runtimePath,
            const std::vector<std::string> &inputNames, bool traxMainReported) {
  std::unique_ptr<llvm::Module> program = std::move(units.front());
  llvm::Linker linker(*program);
  for (size_t i = 1; i < units.size(); ++i) {
    if (linker.linkInModule(std::move(units[i]))) {
      llvm::errs() << "trax-cc: error: cannot link '" << inputNames[i]
                   << "' into the program\n";
      return nullptr;
    }
  }
  llvm::Function *main = program->getFunction("trax_main");
  if (!main || main->isDeclaration()) {
    // A definition with C++ linkage (no trax.hpp included) is accepted too.
    if (llvm::Function *mangled = program->getFunction("_Z9trax_mainv");
        mangled && !mangled->isDeclaration()) {
      if (main)
        main->replaceAllUsesWith(mangled), main->eraseFromParent();
      mangled->setName("trax_main");
    } else {
      if (!traxMainReported) {
        llvm::errs() << "trax-cc: error: no 'trax_main' function in";
        for (const std::string &n : inputNames)
          llvm::errs() << " '" << n << "'";
        llvm::errs() << ": every TRaX thread starts at 'void trax_main()'\n";
      }
      return nullptr;
    }
  }

  // _start (runtime bitcode, built without -g) calls trax_main. Inlined there, trax_main's
  // code would lose its line information (LLVM drops the locations of code inlined into a
  // function without debug information), so with -g it stays a function: trax-sim's fault
  // reports then name trax_main's file:line.
  if (llvm::Function *m = program->getFunction("trax_main"); m && m->getSubprogram())
    m->addFnAttr(llvm::Attribute::NoInline);

  llvm::SMDiagnostic diagnostic;
  std::unique_ptr<llvm::Module> runtime =
      llvm::parseIRFile(runtimePath, diagnostic, program->getContext());
  if (!runtime) {
    llvm::errs() << "trax-cc: error: cannot read the runtime '" << runtimePath
                 << "': " << diagnostic.getMessage() << "\n";
    return nullptr;
  }
  // Only what the program uses comes in, plus the entry and the backend's
  // helpers.
  auto *voidFn = llvm::FunctionType::get(
      llvm::Type::getVoidTy(program->getContext()), false);
  program->getOrInsertFunction("_start", voidFn);
  for (llvm::Function &f : *runtime)
    if (!f.isDeclaration() && isRuntimeEntry(f.getName()))
      program->getOrInsertFunction(f.getName(), f.getFunctionType());
  bool exitFunctions = registersExitFunctions(*program);
  if (exitFunctions)
    program->getOrInsertFunction("__traxrt_run_atexit", voidFn);
  if (linker.linkInModule(std::move(runtime), llvm::Linker::LinkOnlyNeeded)) {
    llvm::errs() << "trax-cc: error: cannot link the runtime '" << runtimePath
                 << "'\n";
    return nullptr;
  }
  runConstructorsFromStart(*program);
  if (exitFunctions)
    runExitFunctionsBeforeHalt(*program);
  return program;
}

void prepareForWholeProgramOptimisation(llvm::Module &module,
                                        bool inlineEverything) {
  for (llvm::GlobalValue &g : module.global_values()) {
    if (g.isDeclaration() || g.hasLocalLinkage() ||
        g.getName().starts_with("llvm."))
      continue;
    if (isRuntimeEntry(g.getName()))
      continue;
    g.setLinkage(llvm::GlobalValue::InternalLinkage);
    g.setVisibility(llvm::GlobalValue::DefaultVisibility);
    if (auto *object = llvm::dyn_cast<llvm::GlobalObject>(&g))
      object->setComdat(nullptr);
  }
  if (!inlineEverything)
    return;
  for (llvm::Function &f : module) {
    if (f.isDeclaration() || isRuntimeEntry(f.getName()) ||
        f.hasFnAttribute(llvm::Attribute::NoInline))
      continue;
    f.addFnAttr(llvm::Attribute::AlwaysInline);
  }
}

} // namespace trax::driver
