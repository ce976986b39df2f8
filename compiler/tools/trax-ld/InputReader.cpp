#include "InputReader.h"

#include "llvm/BinaryFormat/ELF.h"
#include "llvm/Object/Archive.h"
#include "llvm/Object/ELF.h"
#include "llvm/Support/Format.h"

using namespace llvm;
using namespace llvm::object;

namespace traxld {

namespace {

using ELFT = ELF32LE;
using Elf = ELFFile<ELFT>;

OutputKind classifySection(StringRef Name, uint32_t Type, uint64_t Flags) {
  if (Name == ".trax.slots")
    return OutputKind::Slots;
  if (Name.starts_with(".debug_"))
    return OutputKind::Debug;
  if (!(Flags & ELF::SHF_ALLOC))
    return OutputKind::None;
  if (Type != ELF::SHT_PROGBITS && Type != ELF::SHT_NOBITS &&
      Type != ELF::SHT_INIT_ARRAY && Type != ELF::SHT_FINI_ARRAY &&
      Type != ELF::SHT_PREINIT_ARRAY)
    return OutputKind::None;
  if (Flags & ELF::SHF_EXECINSTR)
    return OutputKind::Text;
  if (Type == ELF::SHT_NOBITS)
    return OutputKind::Bss;
  if (Flags & ELF::SHF_WRITE)
    return OutputKind::Data;
  return OutputKind::Rodata;
}

class ObjectReader {
public:
  ObjectReader(ObjectFile &Obj, Diagnostics &Diag) : Obj(Obj), Diag(Diag) {}

  bool read() {
    if (!checkIdentification())
      return false;
    Expected<Elf> ElfOrErr = Elf::create(Obj.Bytes);
    if (!ElfOrErr)
      return !Diag.check(ElfOrErr.takeError(), Obj.Name);
    const Elf &File = *ElfOrErr;
    const auto &Header = File.getHeader();
    if (Header.e_machine != EM_TRAX) {
      Diag.error(Obj.Name + ": not a TRaX object (e_machine " +
                 Twine::utohexstr(Header.e_machine) + ", expected 0x5452)");
      return false;
    }
    if (Header.e_type != ELF::ET_REL) {
      Diag.error(Obj.Name + ": not a relocatable object (e_type " +
                 Twine(Header.e_type) + ")");
      return false;
    }
    if (Header.e_flags & ~(EF_TRAX_FMA | EF_TRAX_APPROX)) {
      Diag.error(
          Obj.Name + ": unknown e_flags bits 0x" +
          Twine::utohexstr(Header.e_flags & ~(EF_TRAX_FMA | EF_TRAX_APPROX)));
      return false;
    }
    Obj.ElfFlags = Header.e_flags;
    auto SectionsOrErr = File.sections();
    if (!SectionsOrErr)
      return !Diag.check(SectionsOrErr.takeError(), Obj.Name);
    Sections = *SectionsOrErr;
    return readSections(File) && readSymbols(File) && readRelocations(File) &&
           readGroups(File);
  }

private:
  bool checkIdentification() {
    StringRef B = Obj.Bytes;
    if (B.size() < ELF::EI_NIDENT || !B.starts_with("\x7f"
                                                    "ELF")) {
      Diag.error(Obj.Name + ": not an ELF file");
      return false;
    }
    if (B[ELF::EI_CLASS] != ELF::ELFCLASS32 ||
        B[ELF::EI_DATA] != ELF::ELFDATA2LSB) {
      Diag.error(Obj.Name + ": not a 32-bit little-endian ELF file");
      return false;
    }
    return true;
  }

  std::string where(unsigned Index) const {
    return Obj.Name + ": section " + std::to_string(Index);
  }

  bool readSections(const Elf &File) {
    Obj.Sections.resize(Sections.size());
    for (unsigned I = 1; I < Sections.size(); ++I) {
      const auto &Shdr = Sections[I];
      Expected<StringRef> NameOrErr = File.getSectionName(Shdr);
      if (!NameOrErr)
        return !Diag.check(NameOrErr.takeError(), where(I));
      if (Shdr.sh_type == ELF::SHT_REL) {
        Diag.error(
            where(I) + " (" + *NameOrErr +
            "): SHT_REL relocations are not used by TRaX (expected SHT_RELA)");
        return false;
      }
      if (Shdr.sh_type == ELF::SHT_SYMTAB) {
        if (SymtabIndex) {
          Diag.error(Obj.Name + ": more than one symbol table");
          return false;
        }
        SymtabIndex = I;
      }
      OutputKind Kind =
          classifySection(*NameOrErr, Shdr.sh_type, Shdr.sh_flags);
      if (Kind == OutputKind::None)
        continue;
      auto Section = std::make_unique<InputSection>();
      Section->File = &Obj;
      Section->Index = I;
      Section->Name = NameOrErr->str();
      Section->Type = Shdr.sh_type;
      Section->Flags = Shdr.sh_flags;
      Section->Alignment = Shdr.sh_addralign ? Shdr.sh_addralign : 1;
      if (!isPowerOf2_32(Section->Alignment)) {
        Diag.error(where(I) + " (" + Section->Name + "): alignment " +
                   Twine(Section->Alignment) + " is not a power of two");
        return false;
      }
      if (Section->Alignment > MaxAlignment) {
        Diag.error(where(I) + " (" + Section->Name + "): alignment " +
                   Twine(Section->Alignment) + " is larger than " +
                   Twine(MaxAlignment));
        return false;
      }
      Section->Size = Shdr.sh_size;
      Section->Kind = Kind;
      if (Shdr.sh_type != ELF::SHT_NOBITS) {
        auto ContentsOrErr = File.getSectionContents(Shdr);
        if (!ContentsOrErr)
          return !Diag.check(ContentsOrErr.takeError(),
                             where(I) + " (" + Section->Name + ")");
        Section->Contents = *ContentsOrErr;
      }
      if (Kind == OutputKind::Slots && Section->Size != 8) {
        Diag.error(where(I) + " (.trax.slots): size " + Twine(Section->Size) +
                   ", expected 8 (a 64-bit mask)");
        return false;
      }
      Obj.Sections[I] = std::move(Section);
    }
    return true;
  }

  bool readSymbols(const Elf &File) {
    if (!SymtabIndex)
      return true; // an object without symbols (rare but valid)
    const auto &Symtab = Sections[SymtabIndex];
    auto SymbolsOrErr = File.symbols(&Symtab);
    if (!SymbolsOrErr)
      return !Diag.check(SymbolsOrErr.takeError(), Obj.Name + ": symbol table");
    auto StrtabOrErr = File.getStringTableForSymtab(Symtab, Sections);
    if (!StrtabOrErr)
      return !Diag.check(StrtabOrErr.takeError(), Obj.Name + ": symbol table");
    unsigned Index = 0;
    for (const auto &Sym : *SymbolsOrErr) {
      InputSymbol In;
      auto NameOrErr = Sym.getName(*StrtabOrErr);
      if (!NameOrErr)
        return !Diag.check(NameOrErr.takeError(),
                           Obj.Name + ": symbol " + Twine(Index));
      In.Name = NameOrErr->str();
      In.Binding = Sym.getBinding();
      In.Type = Sym.getType();
      In.SectionIndex = Sym.st_shndx;
      In.Value = Sym.st_value;
      In.Size = Sym.st_size;
      if (Sym.st_shndx == ELF::SHN_XINDEX) {
        Diag.error(Obj.Name + ": symbol '" + In.Name +
                   "' uses SHN_XINDEX (unsupported)");
        return false;
      }
      bool Special = Sym.st_shndx == ELF::SHN_UNDEF ||
                     Sym.st_shndx == ELF::SHN_ABS ||
                     Sym.st_shndx == ELF::SHN_COMMON;
      if (!Special) {
        if (Sym.st_shndx >= Sections.size()) {
          Diag.error(Obj.Name + ": symbol '" + In.Name +
                     "' has section index " + Twine(Sym.st_shndx) +
                     " past the " + Twine(Sections.size()) + " sections");
          return false;
        }
        In.Section = Obj.Sections[Sym.st_shndx].get();
      }
      if (In.Type == ELF::STT_SECTION && In.Section)
        In.Name = In.Section->Name;
      if (In.Section && In.Value > In.Section->Size) {
        Diag.error(Obj.Name + ": symbol '" + In.Name + "' value 0x" +
                   Twine::utohexstr(In.Value) +
                   " lies past the end of section " + In.Section->Name);
        return false;
      }
      if (Index != 0 && In.Binding != ELF::STB_LOCAL &&
          In.Binding != ELF::STB_GLOBAL && In.Binding != ELF::STB_WEAK) {
        Diag.error(Obj.Name + ": symbol '" + In.Name +
                   "' has unknown binding " + Twine(unsigned(In.Binding)));
        return false;
      }
      Obj.Symbols.push_back(std::move(In));
      ++Index;
    }
    return true;
  }

  bool readRelocations(const Elf &File) {
    for (unsigned I = 1; I < Sections.size(); ++I) {
      const auto &Shdr = Sections[I];
      if (Shdr.sh_type != ELF::SHT_RELA)
        continue;
      if (Shdr.sh_info >= Sections.size() || Shdr.sh_link != SymtabIndex) {
        Diag.error(where(I) + ": relocation section with bad sh_info " +
                   Twine(Shdr.sh_info) + " or sh_link " + Twine(Shdr.sh_link));
        return false;
      }
      InputSection *Target = Obj.Sections[Shdr.sh_info].get();
      if (!Target)
        continue; // relocations for a section we drop (.eh_frame, .llvm_addrsig
                  // ...)
      auto RelasOrErr = File.relas(Shdr);
      if (!RelasOrErr)
        return !Diag.check(RelasOrErr.takeError(), where(I));
      for (const auto &R : *RelasOrErr) {
        Relocation Rel{static_cast<uint32_t>(R.r_offset), R.getType(false),
                       R.getSymbol(false), R.r_addend};
        std::string Location = Obj.Name + ":(" + Target->Name + "+0x" +
                               Twine::utohexstr(Rel.Offset).str() + ")";
        if (Rel.Type > R_TRAX_JUMP) {
          Diag.error(Location + ": unknown relocation type " + Twine(Rel.Type));
          return false;
        }
        if (Rel.SymbolIndex >= Obj.Symbols.size()) {
          Diag.error(Location + ": relocation refers to symbol " +
                     Twine(Rel.SymbolIndex) + " past the " +
                     Twine(Obj.Symbols.size()) + " symbols");
          return false;
        }
        uint64_t Width = Rel.Type == R_TRAX_NONE ? 0 : 4;
        if (uint64_t(Rel.Offset) + Width > Target->Size ||
            Target->Type == ELF::SHT_NOBITS) {
          Diag.error(Location + ": relocation lies outside section " +
                     Target->Name + " (size 0x" +
                     Twine::utohexstr(Target->Size) + ")");
          return false;
        }
        Target->Relocations.push_back(Rel);
      }
    }
    return true;
  }

  // COMDAT groups: remember signatures; the linker keeps the first group of
  // each name.
  bool readGroups(const Elf &File) {
    for (unsigned I = 1; I < Sections.size(); ++I) {
      const auto &Shdr = Sections[I];
      if (Shdr.sh_type != ELF::SHT_GROUP)
        continue;
      auto WordsOrErr =
          File.template getSectionContentsAsArray<ELFT::Word>(Shdr);
      if (!WordsOrErr)
        return !Diag.check(WordsOrErr.takeError(), where(I) + " (group)");
      if (WordsOrErr->empty() || Shdr.sh_info >= Obj.Symbols.size()) {
        Diag.error(where(I) + ": malformed section group");
        return false;
      }
      if (!((*WordsOrErr)[0] & ELF::GRP_COMDAT))
        continue;
      const std::string &Signature = Obj.Symbols[Shdr.sh_info].Name;
      for (ELFT::Word Member : WordsOrErr->drop_front()) {
        if (Member >= Sections.size()) {
          Diag.error(where(I) + ": section group member " + Twine(Member) +
                     " out of range");
          return false;
        }
        Groups[Signature].push_back(Member);
      }
    }
    return true;
  }

public:
  std::map<std::string, std::vector<unsigned>> Groups;

private:
  ObjectFile &Obj;
  Diagnostics &Diag;
  ArrayRef<ELFT::Shdr> Sections;
  unsigned SymtabIndex = 0;
};

} // namespace

bool readObject(ObjectFile &Obj, Diagnostics &Diag,
                std::map<std::string, std::vector<unsigned>> &Groups) {
  ObjectReader Reader(Obj, Diag);
  if (!Reader.read())
    return false;
  Groups = std::move(Reader.Groups);
  return true;
}

bool readInputFile(const std::string &Path, InputGroup &Group,
                   Diagnostics &Diag) {
  auto BufferOrErr = MemoryBuffer::getFile(Path, /*IsText=*/false,
                                           /*RequiresNullTerminator=*/false);
  if (!BufferOrErr) {
    Diag.error(Path + ": " + BufferOrErr.getError().message());
    return false;
  }
  Group.Buffer = std::move(*BufferOrErr);
  StringRef Bytes = Group.Buffer->getBuffer();
  if (!Bytes.starts_with(ArchiveMagic)) {
    auto Obj = std::make_unique<ObjectFile>();
    Obj->Name = Path;
    Obj->Bytes = Bytes;
    if (!readObject(*Obj, Diag, Obj->Groups))
      return false;
    Group.Objects.push_back(std::move(Obj));
    return true;
  }
  Group.IsArchive = true;
  Expected<std::unique_ptr<Archive>> ArchiveOrErr =
      Archive::create(Group.Buffer->getMemBufferRef());
  if (!ArchiveOrErr)
    return !Diag.check(ArchiveOrErr.takeError(), Path);
  Error Err = Error::success();
  bool Ok = true;
  for (const Archive::Child &Child : (*ArchiveOrErr)->children(Err)) {
    Expected<StringRef> NameOrErr = Child.getName();
    if (!NameOrErr) {
      Ok = !Diag.check(NameOrErr.takeError(), Path) && Ok;
      continue;
    }
    if (NameOrErr->empty() || *NameOrErr == "/" || *NameOrErr == "//")
      continue;
    Expected<StringRef> DataOrErr = Child.getBuffer();
    if (!DataOrErr) {
      Ok = !Diag.check(DataOrErr.takeError(), Path + "(" + *NameOrErr + ")") &&
           Ok;
      continue;
    }
    // LLVM's reader takes the member's size from its header: a member cut off
    // by the end of the file would be read past the buffer.
    if (DataOrErr->end() > Bytes.end()) {
      Diag.error(Path + "(" + *NameOrErr + "): member of " +
                 Twine(DataOrErr->size()) + " bytes goes past the end of the " +
                 "archive (truncated)");
      Ok = false;
      continue;
    }
    auto Obj = std::make_unique<ObjectFile>();
    Obj->Name = (Path + "(" + *NameOrErr + ")").str();
    Obj->Bytes = *DataOrErr;
    Obj->Included = false;
    if (!readObject(*Obj, Diag, Obj->Groups)) {
      Ok = false;
      continue;
    }
    Group.Objects.push_back(std::move(Obj));
  }
  if (Err)
    Ok = !Diag.check(std::move(Err), Path) && Ok;
  return Ok;
}

} // namespace traxld
