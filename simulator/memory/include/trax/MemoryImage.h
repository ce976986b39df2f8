// The initial contents of TRaX global memory, built part by part before a run.
// Used by trax-sim and by --host programs (so both see the same layout word for word).
#pragma once

#include "trax/slots.h"

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace trax {

// One named region of global memory, for --explain-layout and the docs.
struct MemoryPart {
  std::string name;
  uint32_t start = 0; // word address
  uint32_t words = 0;
  bool built = true;  // false: skipped because the program does not read it
};

class MemoryImage {
public:
  MemoryImage() : words_(TRAX_HEADER_WORDS, 0) {}

  // Reserves `count` zeroed words aligned to `align` words; returns the start address.
  uint32_t allocate(const std::string &name, uint32_t count, uint32_t align = 1) {
    uint64_t start = (words_.size() + align - 1) / align * align;
    words_.resize(start + count, 0);
    parts_.push_back({name, static_cast<uint32_t>(start), count, true});
    return static_cast<uint32_t>(start);
  }
  // Records a part that was not built (address 0), so the layout report can show it.
  void skip(const std::string &name) { parts_.push_back({name, 0, 0, false}); }

  void setSlot(int slot, uint32_t value) { words_.at(slot) = value; }
  void setSlotFloat(int slot, float value) { setFloat(slot, value); }
  uint32_t slot(int slot) const { return words_.at(slot); }

  void set(uint32_t address, uint32_t value) { words_.at(address) = value; }
  void setFloat(uint32_t address, float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, 4);
    words_.at(address) = bits;
  }
  uint32_t get(uint32_t address) const { return words_.at(address); }
  float getFloat(uint32_t address) const {
    float f;
    uint32_t bits = words_.at(address);
    std::memcpy(&f, &bits, 4);
    return f;
  }

  uint32_t size() const { return static_cast<uint32_t>(words_.size()); }
  const std::vector<uint32_t> &words() const { return words_; }
  std::vector<uint32_t> &words() { return words_; }
  const std::vector<MemoryPart> &parts() const { return parts_; }

private:
  std::vector<uint32_t> words_;
  std::vector<MemoryPart> parts_;
};

} // namespace trax
