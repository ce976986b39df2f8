// trax-objdump: shows TRaX objects and executables: -d disassembly (with
// symbols, and with relocations under -r), -h sections, -r relocations, -t
// symbols, -p ELF and program headers. Malformed files get an error naming the
// file and what is wrong.
#include <CLI/CLI.hpp>

#include "llvm/ADT/StringExtras.h"
#include "llvm/BinaryFormat/ELF.h"
#include "llvm/MC/MCAsmInfo.h"
#include "llvm/MC/MCContext.h"
#include "llvm/MC/MCDisassembler/MCDisassembler.h"
#include "llvm/MC/MCInst.h"
#include "llvm/MC/MCInstPrinter.h"
#include "llvm/MC/MCInstrInfo.h"
#include "llvm/MC/MCRegisterInfo.h"
#include "llvm/MC/MCSubtargetInfo.h"
#include "llvm/MC/MCTargetOptions.h"
#include "llvm/MC/TargetRegistry.h"
#include "llvm/Object/ELFObjectFile.h"
#include "llvm/Support/Format.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/raw_ostream.h"
#include "llvm/TargetParser/Triple.h"

#include <map>

using namespace llvm;
using namespace llvm::object;

extern "C" void LLVMInitializeTRaXTargetInfo();
extern "C" void LLVMInitializeTRaXTargetMC();
extern "C" void LLVMInitializeTRaXDisassembler();

namespace {

constexpr uint16_t EM_TRAX = 0x5452;

const char *relocationName(uint32_t Type) {
  static const char *Names[] = {"R_TRAX_NONE", "R_TRAX_32",     "R_TRAX_HI20",
                                "R_TRAX_LO12", "R_TRAX_BRANCH", "R_TRAX_JUMP"};
  return Type < std::size(Names) ? Names[Type] : "R_TRAX_<unknown>";
}

// Raw bitcode or the bitcode wrapper (llvm/Bitcode/BitcodeReader.h's two
// magics), read from the first bytes only.
bool isLLVMBitcode(const std::string &Path) {
  ErrorOr<std::unique_ptr<MemoryBuffer>> Head =
      MemoryBuffer::getFileSlice(Path, 4, 0);
  if (!Head || (*Head)->getBufferSize() < 4)
    return false;
  StringRef Magic = (*Head)->getBuffer();
  return Magic == StringRef("BC\xC0\xDE", 4) ||
         Magic == StringRef("\xDE\xC0\x17\x0B", 4);
}

struct Options {
  bool Disassemble = false, Sections = false, Relocations = false,
       Symbols = false, Headers = false, NoRawWords = false;
};

// Disassembles with the backend's MC layer (TableGen decoder and instruction
// printer).
class Disassembler {
public:
  bool init(std::string &Error) {
    const std::string TripleName = "trax-unknown-elf";
    const Target *T = TargetRegistry::lookupTarget(TripleName, Error);
    if (!T)
      return false;
    MRI.reset(T->createMCRegInfo(TripleName));
    MAI.reset(T->createMCAsmInfo(*MRI, TripleName, TargetOptions));
    MII.reset(T->createMCInstrInfo());
    STI.reset(T->createMCSubtargetInfo(TripleName, "generic", "+fma"));
    if (!MRI || !MAI || !MII || !STI) {
      Error = "the TRaX target description is incomplete";
      return false;
    }
    Ctx = std::make_unique<MCContext>(Triple(TripleName), MAI.get(), MRI.get(),
                                      STI.get());
    DisAsm.reset(T->createMCDisassembler(*STI, *Ctx));
    Printer.reset(
        T->createMCInstPrinter(Triple(TripleName), 0, *MAI, *MII, *MRI));
    if (!DisAsm || !Printer) {
      Error = "the TRaX target has no disassembler or instruction printer";
      return false;
    }
    Printer->setPrintBranchImmAsAddress(true);
    return true;
  }

  // Returns false for a word that is not an instruction.
  bool print(uint32_t Word, uint64_t Address, std::string &Text, MCInst &Inst) {
    uint8_t Bytes[4] = {uint8_t(Word), uint8_t(Word >> 8), uint8_t(Word >> 16),
                        uint8_t(Word >> 24)};
    uint64_t Size;
    if (DisAsm->getInstruction(Inst, Size, Bytes, Address, nulls()) !=
        MCDisassembler::Success)
      return false;
    Text.clear();
    raw_string_ostream OS(Text);
    Printer->printInst(&Inst, Address, "", *STI, OS);
    OS.flush();
    StringRef Trimmed = StringRef(Text).ltrim();
    Text = Trimmed.str();
    return true;
  }
  const MCInstrInfo &instrInfo() const { return *MII; }

private:
  MCTargetOptions TargetOptions;
  std::unique_ptr<MCRegisterInfo> MRI;
  std::unique_ptr<MCAsmInfo> MAI;
  std::unique_ptr<MCInstrInfo> MII;
  std::unique_ptr<MCSubtargetInfo> STI;
  std::unique_ptr<MCContext> Ctx;
  std::unique_ptr<MCDisassembler> DisAsm;
  std::unique_ptr<MCInstPrinter> Printer;
};

class Dumper {
public:
  Dumper(const std::string &Path, const ELF32LEObjectFile &Obj,
         const Options &Opts, Disassembler *DisAsm)
      : Path(Path), Obj(Obj), Opts(Opts), DisAsm(DisAsm) {}

  bool run() {
    if (!validate())
      return false;
    outs() << Path << ":\tfile format elf32-trax\n";
    if (Opts.Headers && !headers())
      return false;
    if (Opts.Sections && !sections())
      return false;
    if (Opts.Symbols && !symbols())
      return false;
    if (Opts.Relocations && !Opts.Disassemble && !relocations())
      return false;
    if (Opts.Disassemble && !disassemble())
      return false;
    return true;
  }

private:
  bool error(const Twine &Message) {
    errs() << "trax-objdump: error: " << Path << ": " << Message << "\n";
    return false;
  }
  bool error(Error E) { return error(toString(std::move(E))); }

  // LLVM's ELFObjectFile reports some malformed tables with report_fatal_error
  // (an abort) when iterated; check them with the error-returning ELFFile
  // interface first.
  bool validate() {
    const auto &File = Obj.getELFFile();
    auto SectionsOrErr = File.sections();
    if (!SectionsOrErr)
      return error(SectionsOrErr.takeError());
    auto Sections = *SectionsOrErr;
    for (unsigned I = 0; I < Sections.size(); ++I) {
      const auto &Shdr = Sections[I];
      std::string Where = "section " + std::to_string(I);
      if (auto Name = File.getSectionName(Shdr); !Name)
        return error(Where + ": " + toString(Name.takeError()));
      if (Shdr.sh_type == ELF::SHT_SYMTAB) {
        auto Symbols = File.symbols(&Shdr);
        if (!Symbols)
          return error(Where + ": " + toString(Symbols.takeError()));
        auto Strtab = File.getStringTableForSymtab(Shdr, Sections);
        if (!Strtab)
          return error(Where + ": " + toString(Strtab.takeError()));
        for (const auto &Sym : *Symbols) {
          if (auto Name = Sym.getName(*Strtab); !Name)
            return error(Where + ": " + toString(Name.takeError()));
          if (Sym.st_shndx >= Sections.size() &&
              Sym.st_shndx < ELF::SHN_LORESERVE)
            return error(Where + ": a symbol has section index " +
                         Twine(Sym.st_shndx) + " past the " +
                         Twine(Sections.size()) + " sections");
          if (Sym.st_shndx == ELF::SHN_XINDEX)
            return error(Where + ": SHN_XINDEX symbols are not supported");
        }
      }
      if (Shdr.sh_type == ELF::SHT_REL)
        return error(
            Where +
            ": SHT_REL relocations are not used by TRaX (expected SHT_RELA)");
      if (Shdr.sh_type == ELF::SHT_RELA) {
        if (Shdr.sh_info >= Sections.size() ||
            Shdr.sh_link >= Sections.size() ||
            Sections[Shdr.sh_link].sh_type != ELF::SHT_SYMTAB)
          return error(Where + ": relocation section with bad sh_info " +
                       Twine(Shdr.sh_info) + " or sh_link " +
                       Twine(Shdr.sh_link));
        auto Relas = File.relas(Shdr);
        if (!Relas)
          return error(Where + ": " + toString(Relas.takeError()));
        auto Symbols = File.symbols(&Sections[Shdr.sh_link]);
        if (!Symbols)
          return error(Where + ": " + toString(Symbols.takeError()));
        for (const auto &R : *Relas)
          if (R.getSymbol(false) >= Symbols->size())
            return error(Where + ": a relocation refers to symbol " +
                         Twine(R.getSymbol(false)) + " past the " +
                         Twine(Symbols->size()) + " symbols");
      }
      if (Shdr.sh_type != ELF::SHT_NOBITS && Shdr.sh_type != ELF::SHT_NULL)
        if (auto Contents = File.getSectionContents(Shdr); !Contents)
          return error(Where + ": " + toString(Contents.takeError()));
    }
    return true;
  }

  bool headers() {
    const auto &H = Obj.getELFFile().getHeader();
    outs() << "\nELF header:\n  type "
           << (H.e_type == ELF::ET_EXEC  ? "EXEC"
               : H.e_type == ELF::ET_REL ? "REL"
                                         : "other")
           << ", entry " << format_hex(H.e_entry, 10) << ", flags "
           << format_hex(H.e_flags, 6);
    if (H.e_flags & 1)
      outs() << " fma";
    if (H.e_flags & 2)
      outs() << " approx";
    outs() << "\n\nProgram headers:\n";
    auto PhdrsOrErr = Obj.getELFFile().program_headers();
    if (!PhdrsOrErr)
      return error(PhdrsOrErr.takeError());
    for (const auto &P : *PhdrsOrErr) {
      outs() << "  " << (P.p_type == ELF::PT_LOAD ? "LOAD" : "OTHER") << " off "
             << format_hex(P.p_offset, 10) << " vaddr "
             << format_hex(P.p_vaddr, 10) << " filesz "
             << format_hex(P.p_filesz, 10) << " memsz "
             << format_hex(P.p_memsz, 10) << " flags "
             << ((P.p_flags & ELF::PF_R) ? "r" : "-")
             << ((P.p_flags & ELF::PF_W) ? "w" : "-")
             << ((P.p_flags & ELF::PF_X) ? "x" : "-")
             << ((P.p_flags & ELF::PF_X) ? "  (instruction memory)"
                                         : "  (local store image)")
             << "\n";
    }
    return true;
  }

  bool sections() {
    outs() << "\nSections:\nIdx Name                 Size     Address  Type\n";
    unsigned Index = 0;
    for (const SectionRef &S : Obj.sections()) {
      Expected<StringRef> Name = S.getName();
      if (!Name)
        return error(Name.takeError());
      std::string Type = S.isText()   ? "TEXT"
                         : S.isBSS()  ? "BSS"
                         : S.isData() ? "DATA"
                                      : "";
      outs() << format("%3u %-20s %08" PRIx64 " %08" PRIx64 " %s\n", Index++,
                       Name->str().c_str(), S.getSize(), S.getAddress(),
                       Type.c_str());
    }
    return true;
  }

  bool symbolName(const SymbolRef &Sym, std::string &Name) {
    Expected<StringRef> NameOrErr = Sym.getName();
    if (!NameOrErr)
      return error(NameOrErr.takeError());
    Name = NameOrErr->str();
    Expected<SymbolRef::Type> Type = Sym.getType();
    if (Type && *Type == SymbolRef::ST_Debug && Name.empty()) {
      Expected<section_iterator> Sec = Sym.getSection();
      if (Sec && *Sec != Obj.section_end())
        if (Expected<StringRef> SecName = (*Sec)->getName())
          Name = SecName->str();
    }
    return true;
  }

  bool symbols() {
    outs() << "\nSYMBOL TABLE:\n";
    for (const ELFSymbolRef Sym : Obj.symbols()) {
      std::string Name;
      if (!symbolName(Sym, Name))
        return false;
      Expected<uint64_t> Value = Sym.getValue();
      Expected<section_iterator> Sec = Sym.getSection();
      if (!Value)
        return error(Value.takeError());
      if (!Sec)
        return error(Sec.takeError());
      std::string SecName = "*UND*";
      auto Flags = Sym.getFlags();
      if (!Flags)
        return error(Flags.takeError());
      if (*Flags & SymbolRef::SF_Absolute)
        SecName = "*ABS*";
      else if (*Flags & SymbolRef::SF_Common)
        SecName = "*COM*";
      else if (*Sec != Obj.section_end())
        if (Expected<StringRef> N = (*Sec)->getName())
          SecName = N->str();
      char Binding = Sym.getBinding() == ELF::STB_LOCAL  ? 'l'
                     : Sym.getBinding() == ELF::STB_WEAK ? 'w'
                                                         : 'g';
      char Type = Sym.getELFType() == ELF::STT_FUNC      ? 'F'
                  : Sym.getELFType() == ELF::STT_OBJECT  ? 'O'
                  : Sym.getELFType() == ELF::STT_SECTION ? 'S'
                  : Sym.getELFType() == ELF::STT_FILE    ? 'f'
                                                         : ' ';
      outs() << format("%08" PRIx64 " %c %c %-12s %08" PRIx64 " %s\n", *Value,
                       Binding, Type, SecName.c_str(), Sym.getSize(),
                       Name.c_str());
    }
    return true;
  }

  struct Reloc {
    uint64_t Offset;
    uint32_t Type;
    std::string Target;
  };

  // Relocations per relocated section index.
  bool collectRelocations(std::map<uint64_t, std::vector<Reloc>> &Out) {
    for (const SectionRef &S : Obj.sections()) {
      Expected<section_iterator> Target = S.getRelocatedSection();
      if (!Target)
        return error(Target.takeError());
      if (*Target == Obj.section_end())
        continue;
      for (const RelocationRef &R : S.relocations()) {
        ELFRelocationRef ER(R);
        Reloc Rel{R.getOffset(), uint32_t(R.getType()), ""};
        symbol_iterator Sym = R.getSymbol();
        if (Sym != Obj.symbol_end() && !symbolName(*Sym, Rel.Target))
          return false;
        int64_t Addend = 0;
        if (Expected<int64_t> A = ER.getAddend())
          Addend = *A;
        else
          consumeError(A.takeError());
        if (Addend)
          Rel.Target +=
              (Addend < 0 ? "-0x" : "+0x") +
              utohexstr(Addend < 0 ? -uint64_t(Addend) : uint64_t(Addend));
        Out[(*Target)->getIndex()].push_back(Rel);
      }
    }
    return true;
  }

  bool relocations() {
    std::map<uint64_t, std::vector<Reloc>> Relocs;
    if (!collectRelocations(Relocs))
      return false;
    for (const SectionRef &S : Obj.sections()) {
      auto It = Relocs.find(S.getIndex());
      if (It == Relocs.end())
        continue;
      Expected<StringRef> Name = S.getName();
      if (!Name)
        return error(Name.takeError());
      outs() << "\nRELOCATION RECORDS FOR [" << *Name
             << "]:\nOFFSET   TYPE           VALUE\n";
      for (const Reloc &R : It->second)
        outs() << format("%08" PRIx64 " %-14s %s\n", R.Offset,
                         relocationName(R.Type), R.Target.c_str());
    }
    return true;
  }

  bool disassemble() {
    std::map<uint64_t, std::vector<Reloc>> Relocs;
    if (Opts.Relocations && !collectRelocations(Relocs))
      return false;
    bool Executable = Obj.getELFFile().getHeader().e_type == ELF::ET_EXEC;
    for (const SectionRef &S : Obj.sections()) {
      if (!S.isText())
        continue;
      Expected<StringRef> Name = S.getName();
      if (!Name)
        return error(Name.takeError());
      Expected<StringRef> Contents = S.getContents();
      if (!Contents)
        return error(Contents.takeError());
      // Symbols of this section by address (functions first when names share
      // one).
      std::multimap<uint64_t, std::string> Labels;
      std::map<uint64_t, std::string> Targets;
      for (const ELFSymbolRef Sym : Obj.symbols()) {
        Expected<section_iterator> Sec = Sym.getSection();
        if (!Sec)
          return error(Sec.takeError());
        if (*Sec == Obj.section_end() || **Sec != S ||
            Sym.getELFType() == ELF::STT_SECTION)
          continue;
        std::string SymName;
        Expected<uint64_t> Address = Sym.getAddress();
        if (!Address)
          return error(Address.takeError());
        if (!symbolName(Sym, SymName))
          return false;
        Labels.emplace(*Address, SymName);
        Targets.emplace(*Address, SymName);
      }
      outs() << "\nDisassembly of section " << *Name << ":\n";
      std::vector<Reloc> *SectionRelocs = nullptr;
      if (auto It = Relocs.find(S.getIndex()); It != Relocs.end())
        SectionRelocs = &It->second;
      uint64_t Base = S.getAddress();
      StringRef Bytes = *Contents;
      for (uint64_t Offset = 0; Offset < Bytes.size(); Offset += 4) {
        uint64_t Address = Base + Offset;
        auto [First, Last] = Labels.equal_range(Address);
        for (auto L = First; L != Last; ++L)
          outs() << "\n"
                 << format("%08" PRIx64, Address) << " <" << L->second
                 << ">:\n";
        if (Offset + 4 > Bytes.size()) {
          outs() << format("%8" PRIx64 ":  ", Address)
                 << "<truncated: " << Bytes.size() - Offset
                 << " trailing bytes>\n";
          break;
        }
        uint32_t Word = support::endian::read32le(Bytes.data() + Offset);
        outs() << format("%8" PRIx64 ":  ", Address);
        if (!Opts.NoRawWords)
          outs() << format("%08x  ", Word);
        std::string Text;
        MCInst Inst;
        if (!DisAsm->print(Word, Address, Text, Inst)) {
          outs() << "<illegal instruction>\n";
        } else {
          outs() << Text;
          const MCInstrDesc &Desc = DisAsm->instrInfo().get(Inst.getOpcode());
          for (unsigned I = 0; I < Inst.getNumOperands(); ++I) {
            if (I < Desc.getNumOperands() &&
                Desc.operands()[I].OperandType == MCOI::OPERAND_PCREL &&
                Inst.getOperand(I).isImm()) {
              auto T = Targets.find(Address + 4 * Inst.getOperand(I).getImm());
              if (T != Targets.end())
                outs() << " <" << T->second << ">";
            }
          }
          outs() << "\n";
        }
        if (SectionRelocs)
          for (const Reloc &R : *SectionRelocs)
            if (R.Offset == Offset || (Executable && R.Offset == Address))
              outs() << format("\t\t%08" PRIx64 ":  ", R.Offset)
                     << relocationName(R.Type) << "\t" << R.Target << "\n";
      }
    }
    return true;
  }

  const std::string &Path;
  const ELF32LEObjectFile &Obj;
  const Options &Opts;
  Disassembler *DisAsm;
};

} // namespace

int main(int argc, char **argv) {
  CLI::App App{
      "trax-objdump: shows TRaX objects and executables (docs/tools.md)"};
  App.set_help_flag("--help",
                    "prints this help message and exits"); // -h is the sections
  Options Opts;
  std::vector<std::string> Inputs;
  // Checked after parsing: an unknown option is reported first.
  App.add_option("inputs", Inputs, "objects and executables");
  App.add_flag("-d,--disassemble", Opts.Disassemble,
               "disassembles executable sections");
  App.add_flag("-h,--section-headers", Opts.Sections, "lists the sections");
  App.add_flag("-r,--reloc", Opts.Relocations,
               "lists relocations (inline with -d)");
  App.add_flag("-t,--syms", Opts.Symbols, "lists the symbol table");
  App.add_flag("-p,--private-headers", Opts.Headers,
               "shows the ELF and program headers");
  App.add_flag("--no-show-raw-insn", Opts.NoRawWords,
               "leaves out the instruction words");
  try {
    App.parse(argc, argv);
  } catch (const CLI::ParseError &E) {
    if (E.get_exit_code() == 0) // --help
      return App.exit(E);
    llvm::errs() << "trax-objdump: error: " << E.what()
                 << " (see trax-objdump --help)\n";
    return 1;
  }
  if (Inputs.empty()) {
    llvm::errs()
        << "trax-objdump: error: no input files (see trax-objdump --help)\n";
    return 1;
  }
  if (!Opts.Disassemble && !Opts.Sections && !Opts.Relocations &&
      !Opts.Symbols && !Opts.Headers) {
    errs() << "trax-objdump: error: nothing to show: give at least one of -d, "
              "-h, -r, -t, -p\n";
    return 1;
  }

  Disassembler DisAsm;
  if (Opts.Disassemble) {
    LLVMInitializeTRaXTargetInfo();
    LLVMInitializeTRaXTargetMC();
    LLVMInitializeTRaXDisassembler();
    std::string Error;
    if (!DisAsm.init(Error)) {
      errs() << "trax-objdump: error: " << Error << "\n";
      return 1;
    }
  }
  bool Ok = true;
  for (const std::string &Path : Inputs) {
    // `trax-cc -c` writes LLVM bitcode (whole-program optimisation happens at
    // the link), which LLVM's object reader would call "not a valid object".
    if (isLLVMBitcode(Path)) {
      errs() << "trax-objdump: error: " << Path
             << ": LLVM bitcode object from trax-cc -c; link it with trax-cc, "
                "or use trax-cc -S for assembly\n";
      Ok = false;
      continue;
    }
    Expected<OwningBinary<ObjectFile>> BinaryOrErr =
        ObjectFile::createObjectFile(Path);
    if (!BinaryOrErr) {
      errs() << "trax-objdump: error: " << Path << ": "
             << toString(BinaryOrErr.takeError()) << "\n";
      Ok = false;
      continue;
    }
    auto *Obj = dyn_cast<ELF32LEObjectFile>(BinaryOrErr->getBinary());
    if (!Obj || Obj->getELFFile().getHeader().e_machine != EM_TRAX) {
      errs() << "trax-objdump: error: " << Path
             << ": not a TRaX file (expected ELF32 little-endian, e_machine "
                "0x5452)\n";
      Ok = false;
      continue;
    }
    Dumper D(Path, *Obj, Opts, &DisAsm);
    Ok = D.run() && Ok;
  }
  return Ok ? 0 : 1;
}
