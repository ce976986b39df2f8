// The ELF loader's validation: every malformed input is a LoadError naming the
// problem.
#include "trax/sim/ProgramBuilder.h"

#include <cstring>
#include <gtest/gtest.h>

namespace trax::sim {
namespace {

using isa::Op;

std::vector<uint8_t> goodElf() {
  ProgramBuilder b;
  b.string("data");
  b.bss(64);
  b.setSlotMask(0x86);
  b.li(reg::a0, 1);
  b.halt();
  return b.elf();
}

void put16(std::vector<uint8_t> &e, size_t at, uint32_t v) {
  e[at] = uint8_t(v), e[at + 1] = uint8_t(v >> 8);
}
void put32(std::vector<uint8_t> &e, size_t at, uint32_t v) {
  put16(e, at, v), put16(e, at + 2, v >> 16);
}
uint32_t get32(const std::vector<uint8_t> &e, size_t at) {
  uint32_t v;
  std::memcpy(&v, &e[at], 4);
  return v;
}

std::string loadError(const std::vector<uint8_t> &e) {
  try {
    loadProgram(e, "bad.elf");
  } catch (const LoadError &err) {
    std::string m = err.what();
    EXPECT_EQ(m.rfind("bad.elf: ", 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
    return m;
  }
  ADD_FAILURE() << "no LoadError";
  return "";
}

TEST(Loader, GoodProgram) {
  Program p = loadProgram(goodElf(), "good.elf");
  EXPECT_EQ(p.textBase, ProgramBuilder::TextBase);
  EXPECT_EQ(p.entry, ProgramBuilder::TextBase);
  EXPECT_EQ(p.text.size(), 2u);
  ASSERT_EQ(p.data.size(), 1u);
  EXPECT_EQ(p.data[0].vaddr, 256u);
  EXPECT_EQ(p.data[0].bytes.size(), 5u);
  EXPECT_EQ(p.data[0].memSize, 5u + 3 + 64);
  EXPECT_EQ(p.dataEnd, 256u + 80);
  ASSERT_TRUE(p.slotMask);
  EXPECT_EQ(*p.slotMask, 0x86u);
}

TEST(Loader, TruncatedFiles) {
  auto e = goodElf();
  for (size_t n : {size_t(0), size_t(3), size_t(20), size_t(51)})
    EXPECT_NE(loadError(std::vector<uint8_t>(e.begin(), e.begin() + n)), "");
  EXPECT_NE(loadError(std::vector<uint8_t>(e.begin(), e.begin() + 60))
                .find("program header"),
            std::string::npos);
  // Cut inside .text: the segment lies outside the file.
  uint32_t textOff = get32(e, 52 + 4);
  EXPECT_NE(loadError(std::vector<uint8_t>(e.begin(), e.begin() + textOff + 2))
                .find("outside the file"),
            std::string::npos);
}

TEST(Loader, WrongIdentity) {
  auto e = goodElf();
  e[1] = 'X';
  EXPECT_NE(loadError(e).find("magic"), std::string::npos);
  e = goodElf();
  e[4] = 2;
  EXPECT_NE(loadError(e).find("class"), std::string::npos);
  e = goodElf();
  e[5] = 2;
  EXPECT_NE(loadError(e).find("little-endian"), std::string::npos);
  e = goodElf();
  put16(e, 18, 0xf3); // RISC-V
  EXPECT_NE(loadError(e).find("e_machine 0xf3"), std::string::npos);
  e = goodElf();
  put16(e, 16, 1); // ET_REL
  EXPECT_NE(loadError(e).find("ET_EXEC"), std::string::npos);
  e = goodElf();
  put32(e, 36, 1u << 5);
  EXPECT_NE(loadError(e).find("e_flags"), std::string::npos);
}

TEST(Loader, BadHeadersAndSegments) {
  auto e = goodElf();
  put32(e, 28, 0xfffffff0u); // e_phoff
  EXPECT_NE(loadError(e).find("program header table"), std::string::npos);
  e = goodElf();
  put32(e, 32, static_cast<uint32_t>(e.size()) - 8); // e_shoff near the end
  EXPECT_NE(loadError(e).find("section header table"), std::string::npos);
  e = goodElf();
  put32(e, 24, ProgramBuilder::TextBase + 64); // entry outside .text
  EXPECT_NE(loadError(e).find("entry point"), std::string::npos);
  e = goodElf();
  put32(e, 24, ProgramBuilder::TextBase + 2);
  EXPECT_NE(loadError(e).find("entry point"), std::string::npos);
  e = goodElf();
  put32(e, 84 + 8, 0x10); // data below local address 256
  EXPECT_NE(loadError(e).find("below"), std::string::npos);
  e = goodElf();
  put32(e, 84 + 16, 0x1000); // filesz beyond the file / memsz
  EXPECT_NE(loadError(e), "");
  e = goodElf();
  put32(e, 52 + 24, 6); // text segment loses PF_X
  EXPECT_NE(loadError(e).find("executable"), std::string::npos);
  e = goodElf();
  put16(e, 50, 99); // e_shstrndx
  EXPECT_NE(loadError(e).find("e_shstrndx"), std::string::npos);
  e = goodElf();
  uint32_t shoff = get32(e, 32);
  put32(e, shoff + 40 * 1 + 16, 0x7fffffff); // .text section offset
  EXPECT_NE(loadError(e).find("section 1"), std::string::npos);
}

TEST(Loader, MissingFile) {
  try {
    loadProgramFile("/nonexistent/prog.elf");
    FAIL();
  } catch (const LoadError &e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/prog.elf: cannot open"),
              std::string::npos);
  }
}

TEST(Loader, FuzzedHeadersNeverCrash) {
  auto good = goodElf();
  uint32_t state = 7;
  for (int k = 0; k < 20000; ++k) {
    auto e = good;
    for (int j = 0; j < 4; ++j) {
      state = state * 1103515245u + 12345u;
      size_t at = (state >> 8) % std::min<size_t>(e.size(), 200);
      e[at] = static_cast<uint8_t>(state >> 24);
    }
    try {
      loadProgram(e, "fuzz.elf");
    } catch (const LoadError &) {
    }
  }
}

} // namespace
} // namespace trax::sim
