// ELF32 loader with validation of every offset and size before use (no LLVM
// needed: the format is small and the checks are what matter).
#include "trax/sim/Program.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

namespace trax::sim {
namespace {

constexpr uint32_t PT_LOAD = 1;
constexpr uint32_t PF_X = 1;
constexpr uint32_t SHT_NOBITS = 8;

struct Reader {
  std::span<const uint8_t> bytes;
  const std::string &name;

  [[noreturn]] void fail(const std::string &what) const {
    throw LoadError(name + ": " + what);
  }
  void need(uint64_t offset, uint64_t size, const std::string &what) const {
    if (offset > bytes.size() || size > bytes.size() - offset)
      fail(what + " (bytes " + std::to_string(offset) + ".." +
           std::to_string(offset + size) + ") lies outside the file (" +
           std::to_string(bytes.size()) + " bytes)");
  }
  uint32_t u8(uint64_t o) const { return bytes[o]; }
  uint32_t u16(uint64_t o) const { return bytes[o] | bytes[o + 1] << 8; }
  uint32_t u32(uint64_t o) const { return u16(o) | u16(o + 2) << 16; }
};

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%x", v);
  return buf;
}

} // namespace

Program loadProgram(std::span<const uint8_t> image, const std::string &name) {
  Reader r{image, name};
  if (image.size() < 4 || std::memcmp(image.data(),
                                      "\x7f"
                                      "ELF",
                                      4) != 0)
    r.fail("not an ELF file (bad magic)");
  if (image.size() < 52)
    r.fail("truncated ELF header (" + std::to_string(image.size()) +
           " bytes, need 52)");
  if (r.u8(4) != 1)
    r.fail("wrong ELF class " + std::to_string(r.u8(4)) +
           " (TRaX executables are ELF32)");
  if (r.u8(5) != 1)
    r.fail("wrong data encoding " + std::to_string(r.u8(5)) +
           " (TRaX executables are little-endian)");
  if (r.u8(6) != 1)
    r.fail("unsupported ELF version " + std::to_string(r.u8(6)));
  uint32_t type = r.u16(16), machine = r.u16(18);
  if (machine != EM_TRAX)
    r.fail("wrong e_machine " + hex(machine) +
           " (not a TRaX executable; expected 0x5452)");
  if (type != 2)
    r.fail("e_type " + std::to_string(type) +
           " is not ET_EXEC (link the object first)");
  if (r.u32(20) != 1)
    r.fail("unsupported e_version " + std::to_string(r.u32(20)));
  Program p;
  p.name = name;
  p.entry = r.u32(24);
  uint32_t phoff = r.u32(28), shoff = r.u32(32);
  p.flags = r.u32(36);
  uint32_t ehsize = r.u16(40), phentsize = r.u16(42), phnum = r.u16(44);
  uint32_t shentsize = r.u16(46), shnum = r.u16(48), shstrndx = r.u16(50);
  if (p.flags & ~(EF_TRAX_FMA | EF_TRAX_APPROX))
    r.fail("unknown e_flags bits " +
           hex(p.flags & ~(EF_TRAX_FMA | EF_TRAX_APPROX)));
  if (ehsize != 52)
    r.fail("bad e_ehsize " + std::to_string(ehsize));
  if (phnum == 0)
    r.fail("no program headers");
  if (phentsize != 32)
    r.fail("bad e_phentsize " + std::to_string(phentsize));
  r.need(phoff, uint64_t(phnum) * 32, "the program header table");

  bool haveText = false;
  for (uint32_t k = 0; k < phnum; ++k) {
    uint64_t h = phoff + uint64_t(k) * 32;
    uint32_t ptype = r.u32(h), offset = r.u32(h + 4), vaddr = r.u32(h + 8);
    uint32_t filesz = r.u32(h + 16), memsz = r.u32(h + 20),
             pflags = r.u32(h + 24);
    if (ptype != PT_LOAD)
      continue;
    std::string what = "segment " + std::to_string(k);
    r.need(offset, filesz, what);
    if (filesz > memsz)
      r.fail(what + ": p_filesz " + std::to_string(filesz) +
             " exceeds p_memsz " + std::to_string(memsz));
    if (pflags & PF_X) {
      if (haveText)
        r.fail(what + ": more than one executable segment");
      haveText = true;
      if (vaddr % 4 || filesz % 4)
        r.fail(what +
               ": executable segment address or size is not a multiple of 4");
      if (filesz == 0)
        r.fail(what + ": empty executable segment");
      if (uint64_t(vaddr) + memsz > 0xffffffffull)
        r.fail(what + ": executable segment wraps around the address space");
      p.textBase = vaddr;
      p.text.resize(filesz / 4);
      for (uint32_t w = 0; w < filesz / 4; ++w)
        p.text[w] = r.u32(offset + uint64_t(w) * 4);
    } else {
      if (memsz == 0)
        continue;
      if (vaddr < LocalStoreBase)
        r.fail(what + ": data segment at local address " + hex(vaddr) +
               " is below the first mapped address 0x100");
      if (uint64_t(vaddr) + memsz > 0x80000000ull)
        r.fail(what + ": data segment ends beyond 2 GiB");
      DataSegment d;
      d.vaddr = vaddr;
      d.memSize = memsz;
      d.bytes.assign(image.begin() + offset, image.begin() + offset + filesz);
      p.dataEnd = std::max(p.dataEnd, vaddr + memsz);
      p.data.push_back(std::move(d));
    }
  }
  if (!haveText)
    r.fail("no executable (PF_X) PT_LOAD segment");
  for (size_t a = 0; a < p.data.size(); ++a)
    for (size_t b = a + 1; b < p.data.size(); ++b)
      if (p.data[a].vaddr < p.data[b].vaddr + p.data[b].memSize &&
          p.data[b].vaddr < p.data[a].vaddr + p.data[a].memSize)
        r.fail("data segments overlap at local address " +
               hex(std::max(p.data[a].vaddr, p.data[b].vaddr)));
  uint64_t textEnd = uint64_t(p.textBase) + 4 * p.text.size();
  if (p.entry % 4 || p.entry < p.textBase || p.entry >= textEnd)
    r.fail("entry point " + hex(p.entry) + " is not an instruction in .text [" +
           hex(p.textBase) + ", " + hex(static_cast<uint32_t>(textEnd)) + ")");

  // Section headers are optional for running, but when present they must be
  // sane.
  if (shnum > 0) {
    if (shentsize != 40)
      r.fail("bad e_shentsize " + std::to_string(shentsize));
    r.need(shoff, uint64_t(shnum) * 40, "the section header table");
    if (shstrndx >= shnum)
      r.fail("e_shstrndx " + std::to_string(shstrndx) + " is not a section");
    uint64_t strh = shoff + uint64_t(shstrndx) * 40;
    uint32_t stroff = r.u32(strh + 16), strsize = r.u32(strh + 20);
    r.need(stroff, strsize, "the section name table");
    for (uint32_t k = 0; k < shnum; ++k) {
      uint64_t h = shoff + uint64_t(k) * 40;
      uint32_t nameoff = r.u32(h), stype = r.u32(h + 4), offset = r.u32(h + 16),
               size = r.u32(h + 20);
      std::string what = "section " + std::to_string(k);
      if (stype != SHT_NOBITS && stype != 0)
        r.need(offset, size, what);
      std::string sname;
      if (nameoff < strsize) {
        const char *s =
            reinterpret_cast<const char *>(image.data()) + stroff + nameoff;
        sname.assign(s, strnlen(s, strsize - nameoff));
      }
      if (sname == ".trax.slots") {
        if (size != 8)
          r.fail(".trax.slots has " + std::to_string(size) +
                 " bytes, expected 8");
        p.slotMask = uint64_t(r.u32(offset)) | uint64_t(r.u32(offset + 4))
                                                   << 32;
      }
    }
  }
  p.dataEnd = (p.dataEnd + 15) & ~15u;
  return p;
}

Program loadProgramFile(const std::string &path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw LoadError(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  if (in.bad())
    throw LoadError(path + ": read error");
  return loadProgram(bytes, path);
}

} // namespace trax::sim
