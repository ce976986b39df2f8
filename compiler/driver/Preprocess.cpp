#include "Preprocess.h"

#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/FrontendActions.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <clang/Frontend/Utils.h>
#include <llvm/Support/raw_ostream.h>

namespace trax::driver {

bool preprocess(const CapturedInvocation &captured, const Options &options,
                const std::string &output, bool writeDependencies) {
  auto invocation =
      std::make_shared<clang::CompilerInvocation>(*captured.invocation);
  clang::FrontendOptions &frontEnd = invocation->getFrontendOpts();
  frontEnd.ProgramAction = clang::frontend::PrintPreprocessedInput;
  frontEnd.OutputFile = output;
  // A file is read again by name, so that "..." includes are found beside
  // it; standard input only exists as the buffer the front end read.
  if (!frontEnd.Inputs.empty() && frontEnd.Inputs[0].getFile() == "-" &&
      captured.mainFile)
    frontEnd.Inputs[0] = clang::FrontendInputFile(
        captured.mainFile->getMemBufferRef(), frontEnd.Inputs[0].getKind());
  if (!writeDependencies)
    invocation->getDependencyOutputOpts().OutputFile.clear();
  // clang's -E output options (clang/lib/Frontend/CompilerInvocation.cpp).
  clang::PreprocessorOutputOptions &text =
      invocation->getPreprocessorOutputOpts();
  text.ShowCPP = !options.macrosOnly;
  text.ShowMacros = options.macrosOnly || options.macrosAndText;
  text.ShowLineMarkers = !options.noLineMarkers;
  text.ShowComments = options.keepComments;

  clang::CompilerInstance compiler;
  compiler.setInvocation(invocation);
  compiler.getDiagnosticOpts().ShowColors = llvm::errs().has_colors();
  compiler.createDiagnostics(new clang::TextDiagnosticPrinter(
                                 llvm::errs(), &compiler.getDiagnosticOpts()),
                             true);
  clang::PrintPreprocessedAction action;
  return compiler.ExecuteAction(action) &&
         !compiler.getDiagnostics().hasErrorOccurred();
}

} // namespace trax::driver
