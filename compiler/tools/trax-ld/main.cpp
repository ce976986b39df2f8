// trax-ld: links TRaX ELF32 relocatable objects and static archives into an
// executable for trax-sim. See docs/tools.md.
#include "Linker.h"

#include <CLI/CLI.hpp>

#include "llvm/Support/FileSystem.h"

#include <map>
#include <tuple>

using namespace traxld;

int main(int argc, char **argv) {
  CLI::App App{
      "trax-ld: links TRaX objects (.o) and archives (.a) into an executable"};
  LinkOptions Options;
  std::vector<std::string> Inputs;
  std::vector<std::string> LibraryPaths, Libraries;
  // Checked after parsing: an unknown option is reported first.
  App.add_option("inputs", Inputs, "object files and archives");
  App.add_option("-o,--output", Options.OutputPath, "output executable")
      ->capture_default_str();
  App.add_option("-e,--entry", Options.Entry, "entry symbol")
      ->capture_default_str();
  // One value per -L/-l: a vector option would otherwise swallow the object
  // files after it.
  App.add_option("-L,--library-path", LibraryPaths,
                 "directory searched for -l libraries")
      ->allow_extra_args(false);
  App.add_option("-l,--library", Libraries,
                 "links lib<name>.a from a -L directory")
      ->allow_extra_args(false);
  std::vector<std::string> Origins, Labels;
  App.add_option("--reference-origin", Origins,
                 "<symbol>=<text>: names <text> as where an undefined <symbol> "
                 "is referenced from (trax-cc names the sources of its "
                 "temporary object)")
      ->allow_extra_args(false);
  App.add_option("--input-label", Labels,
                 "<file>=<text>: calls the input <file> <text> in messages")
      ->allow_extra_args(false);
  App.add_flag("--gc-sections", Options.GcSections,
               "removes sections not reachable from the entry point");
  App.add_option("--text-base", Options.TextBase,
                 "instruction-memory address of .text")
      ->capture_default_str();
  App.add_option("--local-store-size", Options.LocalStoreSize,
                 "local store size the .rodata/.data/.bss image must fit in")
      ->capture_default_str();
  try {
    App.parse(argc, argv);
  } catch (const CLI::ParseError &E) {
    if (E.get_exit_code() == 0) // --help
      return App.exit(E);
    llvm::errs() << "trax-ld: error: " << E.what() << " (see trax-ld --help)\n";
    return 1;
  }
  if (Inputs.empty() && Libraries.empty()) {
    llvm::errs() << "trax-ld: error: no input files (see trax-ld --help)\n";
    return 1;
  }
  if (Options.TextBase % 4) {
    llvm::errs() << "trax-ld: error: --text-base 0x"
                 << llvm::Twine::utohexstr(Options.TextBase)
                 << " is not a multiple of 4\n";
    return 1;
  }

  for (const std::string &Name : Libraries) {
    std::string Found;
    for (const std::string &Dir : LibraryPaths) {
      std::string Candidate = Dir + "/lib" + Name + ".a";
      if (llvm::sys::fs::exists(Candidate)) {
        Found = Candidate;
        break;
      }
    }
    if (Found.empty()) {
      llvm::errs() << "trax-ld: error: cannot find library -l" << Name
                   << " (lib" << Name << ".a in the -L directories)\n";
      return 1;
    }
    Inputs.push_back(Found);
  }

  // Both take <key>=<text>; the key is the part before the first '=' (symbol
  // names and trax-cc's temporary paths contain none).
  std::map<std::string, std::string> InputLabels;
  for (auto [Values, Map, Flag] :
       {std::tuple(&Origins, &Options.ReferenceOrigins, "--reference-origin"),
        std::tuple(&Labels, &InputLabels, "--input-label")}) {
    for (const std::string &Value : *Values) {
      size_t Equals = Value.find('=');
      if (Equals == std::string::npos || Equals == 0) {
        llvm::errs() << "trax-ld: error: " << Flag << " '" << Value
                     << "' is not <name>=<text>\n";
        return 1;
      }
      (*Map)[Value.substr(0, Equals)] = Value.substr(Equals + 1);
    }
  }

  Diagnostics Diag;
  Linker Link(Options, Diag);
  for (const std::string &Path : Inputs) {
    InputGroup Group;
    if (!readInputFile(Path, Group, Diag))
      continue;
    if (auto Label = InputLabels.find(Path);
        Label != InputLabels.end() && !Group.IsArchive)
      for (auto &Obj : Group.Objects)
        Obj->Name = Label->second;
    Link.addInput(std::move(Group));
  }
  if (Diag.errorCount())
    return 1;
  if (!Link.link()) {
    llvm::sys::fs::remove(Options.OutputPath);
    return 1;
  }
  return 0;
}
