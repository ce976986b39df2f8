// The clang front end runs in process (libclang-cpp) rather than as a clang-19
// subprocess: the TRaX rules need the AST with exact source locations and
// fix-its (an AST consumer next to code generation), the IR is handed over in
// memory, and one process start saves ~20 ms per file. The clang driver library
// still builds the cc1 command line, so the target flags are exactly those of
// `clang-19 --target=riscv32-unknown-elf -march=rv32imaf -mabi=ilp32f`.
#include "FrontEnd.h"

#include "AsmLocations.h"
#include "RefusedHeaders.h"
#include "Toolchain.h"
#include "TraxRules.h"

#include <clang/CodeGen/CodeGenAction.h>
#include <clang/Driver/Compilation.h>
#include <clang/Driver/Driver.h>
#include <clang/Driver/Job.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/CompilerInvocation.h>
#include <clang/Frontend/FrontendActions.h>
#include <clang/Frontend/MultiplexConsumer.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <llvm/Support/raw_ostream.h>

namespace trax::driver {

namespace {

// Code generation with the TRaX rules checked first on the same AST.
class CheckedEmitAction : public clang::EmitLLVMOnlyAction {
public:
  CheckedEmitAction(llvm::LLVMContext *context, RuleOptions rules,
                    SourceFacts &facts)
      : EmitLLVMOnlyAction(context), rules_(rules), facts_(facts) {}

protected:
  std::unique_ptr<clang::ASTConsumer>
  CreateASTConsumer(clang::CompilerInstance &ci,
                    llvm::StringRef file) override {
    checkRefusedHeaders(ci);
    std::vector<std::unique_ptr<clang::ASTConsumer>> consumers;
    consumers.push_back(createTraxRulesConsumer(ci, rules_, facts_));
    consumers.push_back(EmitLLVMOnlyAction::CreateASTConsumer(ci, file));
    return std::make_unique<clang::MultiplexConsumer>(std::move(consumers));
  }

private:
  RuleOptions rules_;
  SourceFacts &facts_;
};

class CheckOnlyAction : public clang::SyntaxOnlyAction {
public:
  CheckOnlyAction(RuleOptions rules, SourceFacts &facts)
      : rules_(rules), facts_(facts) {}

protected:
  std::unique_ptr<clang::ASTConsumer>
  CreateASTConsumer(clang::CompilerInstance &ci, llvm::StringRef) override {
    checkRefusedHeaders(ci);
    return createTraxRulesConsumer(ci, rules_, facts_);
  }

private:
  RuleOptions rules_;
  SourceFacts &facts_;
};

// C sources get C17 unless a C standard was asked for (the default, C++20, is
// C++ only).
std::string languageStandard(const Options &o, const std::string &path) {
  bool isC = llvm::StringRef(path).ends_with(".c");
  bool cxxStandard = llvm::StringRef(o.standard).contains("++");
  return isC && cxxStandard ? "c17" : o.standard;
}

std::vector<std::string> clangArguments(const Options &o, const Toolchain &t,
                                        const std::string &path) {
  std::vector<std::string> args = {
      t.clangExecutable, "--target=riscv32-unknown-elf", "-march=rv32imaf",
      "-mabi=ilp32f", "-ffreestanding", "-fno-exceptions", "-fno-rtti",
      "-fno-math-errno", "-fno-threadsafe-statics", "-fno-use-cxa-atexit",
      "-msmall-data-limit=0",
      "-std=" + languageStandard(o, path),
      // Without FMA every multiply and add rounds separately, as on --host.
      o.fma ? "-ffp-contract=on" : "-ffp-contract=off",
      "-O" + std::to_string(o.optLevel), "-Xclang", "-disable-llvm-passes",
      "-c", "-emit-llvm", "-DTRAX=1", "-D__TRAX__=1"};
  // The standard library (docs/runtime.md "Standard library"): nothing of the
  // host's, then trax.hpp, our overrides, libc++, clang's own headers, the C
  // library and GLM. All are system headers, so the TRaX rules check only the
  // user's code.
  args.insert(args.end(),
              {"-nostdinc++", "-nostdlibinc", "-isystem", t.runtimeInclude,
               "-isystem", t.stdOverrideInclude, "-isystem", t.libcxxInclude,
               "-idirafter", t.cLibraryInclude, "-idirafter", t.glmInclude});
  if (o.debugInfo)
    args.push_back("-g");
  if (o.approxSpecial) {
    // arcp/afn on divides and square roots: the backend then selects
    // frcpa/frsqrta/fdiva.
    args.insert(args.end(),
                {"-freciprocal-math", "-fapprox-func", "-D__TRAX_APPROX__=1"});
  }
  if (o.fma)
    args.push_back("-D__TRAX_FMA__=1");
  for (const std::string &a : o.frontEndArgs)
    args.push_back(a);
  args.push_back(path);
  args.push_back("-o");
  args.push_back("/dev/null");
  return args;
}

} // namespace

std::unique_ptr<llvm::Module>
compileSource(const Options &options, const Toolchain &toolchain,
              const std::string &path, llvm::LLVMContext &context,
              SourceFacts &facts, bool syntaxOnly) {
  auto diagOptions = llvm::makeIntrusiveRefCnt<clang::DiagnosticOptions>();
  diagOptions->ShowColors = llvm::errs().has_colors();
  auto *printer =
      new clang::TextDiagnosticPrinter(llvm::errs(), diagOptions.get());
  auto diagnostics = llvm::makeIntrusiveRefCnt<clang::DiagnosticsEngine>(
      llvm::makeIntrusiveRefCnt<clang::DiagnosticIDs>(), diagOptions, printer);

  std::vector<std::string> args = clangArguments(options, toolchain, path);
  std::vector<const char *> argPointers;
  for (const std::string &a : args)
    argPointers.push_back(a.c_str());

  clang::driver::Driver driver(toolchain.clangExecutable, "riscv32-unknown-elf",
                               *diagnostics);
  driver.setTitle("trax-cc");
  driver.setCheckInputsExist(false);
  std::unique_ptr<clang::driver::Compilation> compilation(
      driver.BuildCompilation(argPointers));
  facts.hadErrors = true; // until the front end has run cleanly
  if (!compilation || diagnostics->hasErrorOccurred())
    return nullptr;
  const clang::driver::JobList &jobs = compilation->getJobs();
  if (jobs.size() != 1 || !llvm::isa<clang::driver::Command>(*jobs.begin())) {
    llvm::errs() << "trax-cc: error: unexpected front-end job list for '"
                 << path << "'\n";
    return nullptr;
  }
  const auto &command = llvm::cast<clang::driver::Command>(*jobs.begin());
  if (options.verbose) {
    llvm::errs() << "trax-cc: front end (in process):";
    for (const char *a : command.getArguments())
      llvm::errs() << ' ' << a;
    llvm::errs() << '\n';
  }

  clang::CompilerInstance compiler;
  if (!clang::CompilerInvocation::CreateFromArgs(
          compiler.getInvocation(), command.getArguments(), *diagnostics))
    return nullptr;
  facts.hadErrors = false;
  compiler.getDiagnosticOpts().ShowColors = diagOptions->ShowColors;
  auto *ciPrinter = new clang::TextDiagnosticPrinter(
      llvm::errs(), &compiler.getDiagnosticOpts());
  compiler.createDiagnostics(ciPrinter, true);

  RuleOptions rules;
  rules.warnMutableGlobals = options.warnMutableGlobals;
  rules.warnByValue = options.warnByValue;
  rules.expectTraxMain =
      options.stage == Stage::Link && options.inputs.size() == 1;

  if (syntaxOnly) {
    CheckOnlyAction action(rules, facts);
    facts.hadErrors = !compiler.ExecuteAction(action) ||
                      compiler.getDiagnostics().hasErrorOccurred();
    return nullptr;
  }
  CheckedEmitAction action(&context, rules, facts);
  if (!compiler.ExecuteAction(action) ||
      compiler.getDiagnostics().hasErrorOccurred()) {
    facts.hadErrors = true;
    return nullptr;
  }
  std::unique_ptr<llvm::Module> module = action.takeModule();
  // The backend runs after this SourceManager is gone: keep inline asm
  // locations in the module (AsmLocations.h).
  if (module)
    recordAsmLocations(*module, compiler.getSourceManager());
  return module;
}

} // namespace trax::driver
