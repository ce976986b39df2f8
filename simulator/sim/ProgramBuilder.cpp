#include "trax/sim/ProgramBuilder.h"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace trax::sim {

ProgramBuilder::Label ProgramBuilder::newLabel() {
  labels_.push_back(-1);
  return {static_cast<uint32_t>(labels_.size() - 1)};
}

void ProgramBuilder::bind(Label label) {
  labels_.at(label.id) = static_cast<int64_t>(words_.size());
}

void ProgramBuilder::emit(isa::Op op, unsigned rd, unsigned rs1, unsigned rs2,
                          int32_t imm, unsigned rs3) {
  isa::Fields f;
  f.op = op;
  f.rd = static_cast<uint8_t>(rd);
  f.rs1 = static_cast<uint8_t>(rs1);
  f.rs2 = static_cast<uint8_t>(rs2);
  f.rs3 = static_cast<uint8_t>(rs3);
  f.imm = imm;
  if (rd > 63 || rs1 > 63 || rs2 > 63 || rs3 > 63)
    throw std::invalid_argument("register above 63");
  words_.push_back(isa::encode(f));
}

void ProgramBuilder::branch(isa::Op op, unsigned rs1, unsigned rs2,
                            Label target) {
  fixups_.push_back({static_cast<uint32_t>(words_.size()), target.id});
  emit(op, 0, rs1, rs2, 0);
}

void ProgramBuilder::jal(unsigned rd, Label target) {
  fixups_.push_back({static_cast<uint32_t>(words_.size()), target.id});
  emit(isa::Op::JAL, rd, 0, 0, 0);
}

void ProgramBuilder::li(unsigned rd, uint32_t value) {
  int32_t v = static_cast<int32_t>(value);
  if (v >= isa::minImm(isa::Format::I) && v <= isa::maxImm(isa::Format::I)) {
    i(isa::Op::ADDI, rd, reg::zero, v);
    return;
  }
  emit(isa::Op::LUI, rd, 0, 0, static_cast<int32_t>(value >> 12));
  if (value & 0xfff)
    i(isa::Op::ADDI, rd, rd, static_cast<int32_t>(value & 0xfff));
}

unsigned ProgramBuilder::liLength(uint32_t value) {
  int32_t v = static_cast<int32_t>(value);
  if (v >= isa::minImm(isa::Format::I) && v <= isa::maxImm(isa::Format::I))
    return 1;
  return (value & 0xfff) ? 2 : 1;
}

void ProgramBuilder::lf(unsigned rd, float value) {
  li(rd, std::bit_cast<uint32_t>(value));
}

uint32_t ProgramBuilder::data(std::span<const uint8_t> bytes, uint32_t align) {
  if (bssBytes_)
    throw std::logic_error("data after bss");
  while (data_.size() % align)
    data_.push_back(0);
  uint32_t address = DataBase + static_cast<uint32_t>(data_.size());
  data_.insert(data_.end(), bytes.begin(), bytes.end());
  return address;
}

uint32_t ProgramBuilder::dataWords(std::span<const uint32_t> words) {
  std::vector<uint8_t> bytes(words.size() * 4);
  std::memcpy(bytes.data(), words.data(), bytes.size());
  return data(bytes, 4);
}

uint32_t ProgramBuilder::string(std::string_view text) {
  std::vector<uint8_t> bytes(text.begin(), text.end());
  bytes.push_back(0);
  return data(bytes, 1);
}

uint32_t ProgramBuilder::bss(uint32_t bytes, uint32_t align) {
  uint32_t end = static_cast<uint32_t>(data_.size()) + bssBytes_;
  uint32_t pad = (align - end % align) % align;
  bssBytes_ += pad + bytes;
  return DataBase + end + pad;
}

namespace {

struct Writer {
  std::vector<uint8_t> out;
  void u8(uint32_t v) { out.push_back(static_cast<uint8_t>(v)); }
  void u16(uint32_t v) { u8(v), u8(v >> 8); }
  void u32(uint32_t v) { u16(v), u16(v >> 16); }
  void align(size_t a) {
    while (out.size() % a)
      out.push_back(0);
  }
  void put32(size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k)
      out[at + k] = static_cast<uint8_t>(v >> (8 * k));
  }
};

} // namespace

std::vector<uint8_t> ProgramBuilder::elf() const {
  std::vector<uint32_t> text = words_;
  for (const Fixup &f : fixups_) {
    int64_t target = labels_.at(f.label);
    if (target < 0)
      throw std::logic_error("label " + std::to_string(f.label) +
                             " is never bound");
    isa::Fields fields = *isa::decode(text[f.index]);
    fields.imm = static_cast<int32_t>(target - f.index);
    text[f.index] = isa::encode(fields);
  }
  uint32_t entry = TextBase;
  if (hasEntry_) {
    if (labels_.at(entry_) < 0)
      throw std::logic_error("entry label is never bound");
    entry = TextBase + 4 * static_cast<uint32_t>(labels_[entry_]);
  }
  const bool hasData = !data_.empty() || bssBytes_;
  const uint32_t phnum = hasData ? 2 : 1;
  Writer w;
  w.out.resize(52 + 32 * phnum, 0);
  w.align(16);
  const uint32_t textOff = static_cast<uint32_t>(w.out.size());
  for (uint32_t word : text)
    w.u32(word);
  w.align(4);
  const uint32_t dataOff = static_cast<uint32_t>(w.out.size());
  w.out.insert(w.out.end(), data_.begin(), data_.end());
  w.align(4);
  const uint32_t slotsOff = static_cast<uint32_t>(w.out.size());
  if (hasSlotMask_) {
    w.u32(static_cast<uint32_t>(slotMask_));
    w.u32(static_cast<uint32_t>(slotMask_ >> 32));
  }
  const std::string names =
      std::string("\0.text\0.data\0.bss\0.trax.slots\0.shstrtab\0", 41);
  const uint32_t strOff = static_cast<uint32_t>(w.out.size());
  w.out.insert(w.out.end(), names.begin(), names.end());
  w.align(4);
  const uint32_t shOff = static_cast<uint32_t>(w.out.size());
  struct Section {
    uint32_t name, type, flags, addr, offset, size;
  };
  std::vector<Section> sections = {
      {0, 0, 0, 0, 0, 0},
      {1, 1, 6, TextBase, textOff, 4 * uint32_t(text.size())}};
  if (!data_.empty())
    sections.push_back({7, 1, 3, DataBase, dataOff, uint32_t(data_.size())});
  if (bssBytes_)
    sections.push_back({13, 8, 3, DataBase + uint32_t(data_.size()),
                        dataOff + uint32_t(data_.size()), bssBytes_});
  if (hasSlotMask_)
    sections.push_back({18, 1, 0, 0, slotsOff, 8});
  sections.push_back({30, 3, 0, 0, strOff, uint32_t(names.size())});
  for (const Section &s : sections) {
    w.u32(s.name), w.u32(s.type), w.u32(s.flags), w.u32(s.addr),
        w.u32(s.offset), w.u32(s.size);
    w.u32(0), w.u32(0), w.u32(4), w.u32(0);
  }
  // ELF header.
  std::memcpy(w.out.data(),
              "\x7f"
              "ELF\x01\x01\x01",
              7);
  auto h16 = [&](size_t at, uint32_t v) {
    w.out[at] = static_cast<uint8_t>(v),
    w.out[at + 1] = static_cast<uint8_t>(v >> 8);
  };
  h16(16, 2);       // ET_EXEC
  h16(18, EM_TRAX); // e_machine
  w.put32(20, 1);
  w.put32(24, entry);
  w.put32(28, 52);
  w.put32(32, shOff);
  w.put32(36, flags_);
  h16(40, 52);
  h16(42, 32);
  h16(44, phnum);
  h16(46, 40);
  h16(48, static_cast<uint32_t>(sections.size()));
  h16(50, static_cast<uint32_t>(sections.size() - 1));
  auto phdr = [&](size_t at, uint32_t offset, uint32_t vaddr, uint32_t filesz,
                  uint32_t memsz, uint32_t flags) {
    w.put32(at, 1);
    w.put32(at + 4, offset);
    w.put32(at + 8, vaddr);
    w.put32(at + 12, vaddr);
    w.put32(at + 16, filesz);
    w.put32(at + 20, memsz);
    w.put32(at + 24, flags);
    w.put32(at + 28, 4);
  };
  phdr(52, textOff, TextBase, 4 * uint32_t(text.size()),
       4 * uint32_t(text.size()), 5);
  if (hasData)
    phdr(84, dataOff, DataBase, uint32_t(data_.size()),
         uint32_t(data_.size()) + bssBytes_, 6);
  return w.out;
}

Program ProgramBuilder::program(const std::string &name) const {
  return loadProgram(elf(), name);
}

} // namespace trax::sim
