#include "InvocationCapture.h"

#include <clang/AST/ASTConsumer.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/FrontendPluginRegistry.h>

namespace trax::driver {

namespace {

constexpr const char *pluginName = "trax-capture-invocation";

// One front end runs at a time in trax-cc.
std::unique_ptr<CapturedInvocation> captured;
bool silence = false;

class CaptureAction : public clang::PluginASTAction {
protected:
  std::unique_ptr<clang::ASTConsumer>
  CreateASTConsumer(clang::CompilerInstance &ci, llvm::StringRef) override {
    auto result = std::make_unique<CapturedInvocation>();
    result->invocation =
        std::make_shared<clang::CompilerInvocation>(ci.getInvocation());
    clang::SourceManager &sources = ci.getSourceManager();
    if (sources.getMainFileID().isValid())
      result->mainFile = llvm::MemoryBuffer::getMemBufferCopy(
          sources.getBufferData(sources.getMainFileID()),
          sources.getBufferOrFake(sources.getMainFileID())
              .getBufferIdentifier());
    // The plugin's own arguments are not the preprocessor's business.
    result->invocation->getFrontendOpts().AddPluginActions.clear();
    captured = std::move(result);
    if (silence)
      ci.getDiagnostics().setSuppressAllDiagnostics(true);
    return std::make_unique<clang::ASTConsumer>(); // observes nothing
  }
  bool ParseArgs(const clang::CompilerInstance &,
                 const std::vector<std::string> &) override {
    return true;
  }
  ActionType getActionType() override { return CmdlineBeforeMainAction; }
};

clang::FrontendPluginRegistry::Add<CaptureAction>
    registration(pluginName, "records the front end's CompilerInvocation");

} // namespace

std::vector<std::string> invocationCaptureArgs(bool silenceFrontEnd) {
  captured.reset();
  silence = silenceFrontEnd;
  return {"-Xclang", "-add-plugin", "-Xclang", pluginName};
}

std::unique_ptr<CapturedInvocation> takeCapturedInvocation() {
  silence = false;
  return std::move(captured);
}

} // namespace trax::driver
