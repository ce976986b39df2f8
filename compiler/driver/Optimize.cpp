#include "Optimize.h"

#include <llvm/Analysis/CGSCCPassManager.h>
#include <llvm/Analysis/LoopAnalysisManager.h>
#include <llvm/IR/PassManager.h>
#include <llvm/Passes/PassBuilder.h>

namespace trax::driver {

void optimizeModule(llvm::Module &module, llvm::TargetMachine *machine,
                    int optLevel, Pipeline pipeline) {
  llvm::LoopAnalysisManager loops;
  llvm::FunctionAnalysisManager functions;
  llvm::CGSCCAnalysisManager sccs;
  llvm::ModuleAnalysisManager modules;
  llvm::PipelineTuningOptions tuning;
  tuning.LoopVectorization = false; // TRaX has no vector registers
  tuning.SLPVectorization = false;
  llvm::PassBuilder builder(machine, tuning);
  builder.registerModuleAnalyses(modules);
  builder.registerCGSCCAnalyses(sccs);
  builder.registerFunctionAnalyses(functions);
  builder.registerLoopAnalyses(loops);
  builder.crossRegisterProxies(loops, functions, sccs, modules);

  llvm::OptimizationLevel level = optLevel == 0   ? llvm::OptimizationLevel::O0
                                  : optLevel == 1 ? llvm::OptimizationLevel::O1
                                  : optLevel == 2 ? llvm::OptimizationLevel::O2
                                                  : llvm::OptimizationLevel::O3;
  llvm::ModulePassManager passes;
  if (level == llvm::OptimizationLevel::O0)
    passes =
        builder.buildO0DefaultPipeline(level, pipeline == Pipeline::PreLink);
  else if (pipeline == Pipeline::PreLink)
    passes = builder.buildLTOPreLinkDefaultPipeline(level);
  else
    passes = builder.buildPerModuleDefaultPipeline(level);
  passes.run(module, modules);
}

} // namespace trax::driver
