#include "trax/debugger/ProgramInfo.h"

#include "llvm/BinaryFormat/Dwarf.h"
#include "llvm/DebugInfo/DIContext.h"
#include "llvm/DebugInfo/DWARF/DWARFCompileUnit.h"
#include "llvm/DebugInfo/DWARF/DWARFContext.h"
#include "llvm/DebugInfo/DWARF/DWARFDebugFrame.h"
#include "llvm/DebugInfo/DWARF/DWARFExpression.h"
#include "llvm/DebugInfo/DWARF/DWARFLocationExpression.h"
#include "llvm/Object/ObjectFile.h"
#include "llvm/Support/Error.h"
#include "llvm/Support/MemoryBuffer.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace trax::debugger {

using llvm::DWARFDie;
namespace dw = llvm::dwarf;

struct ProgramInfo::Impl {
  std::unique_ptr<llvm::MemoryBuffer> buffer;
  std::unique_ptr<llvm::object::ObjectFile> object;
  std::unique_ptr<llvm::DWARFContext> dwarf;
  struct FdeRange {
    uint64_t begin, end;
    const dw::FDE *fde;
  };
  std::vector<FdeRange> fdes; // sorted by begin
  const dw::FDE *fdeFor(uint32_t pc) const {
    auto it = std::upper_bound(fdes.begin(), fdes.end(), pc,
                               [](uint64_t a, const FdeRange &r) { return a < r.begin; });
    if (it == fdes.begin())
      return nullptr;
    --it;
    return pc < it->end ? it->fde : nullptr;
  }
};

namespace {

std::string hex(uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string baseName(const std::string &path) {
  size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// `file` names `path` when it is the whole path or a tail of it starting at a '/'.
bool fileMatches(const std::string &path, const std::string &file) {
  if (file.empty() || path == file)
    return true;
  return path.size() > file.size() && path.compare(path.size() - file.size(), file.size(), file) == 0 &&
         path[path.size() - file.size() - 1] == '/';
}

} // namespace

std::unique_ptr<ProgramInfo> ProgramInfo::load(const std::string &path) {
  std::unique_ptr<ProgramInfo> info(new ProgramInfo());
  auto buffer = llvm::MemoryBuffer::getFile(path, /*IsText=*/false,
                                            /*RequiresNullTerminator=*/false);
  if (!buffer) {
    info->problem_ = path + ": cannot read file";
    return info;
  }
  auto object = llvm::object::ObjectFile::createObjectFile((*buffer)->getMemBufferRef());
  if (!object) {
    info->problem_ = path + ": " + llvm::toString(object.takeError());
    return info;
  }
  auto impl = std::make_unique<Impl>();
  impl->buffer = std::move(*buffer);
  impl->object = std::move(*object);
  auto ignore = [](llvm::Error e) { llvm::consumeError(std::move(e)); };
  impl->dwarf = llvm::DWARFContext::create(*impl->object,
                                           llvm::DWARFContext::ProcessDebugRelocations::Ignore,
                                           nullptr, "", ignore, ignore);
  llvm::DWARFContext &ctx = *impl->dwarf;

  // Line tables of every unit, one list of files.
  std::map<std::string, uint32_t> fileIds;
  for (const auto &unit : ctx.compile_units()) {
    const llvm::DWARFDebugLine::LineTable *table = ctx.getLineTableForUnit(unit.get());
    if (!table)
      continue;
    const char *compDir = unit->getCompilationDir();
    std::map<uint16_t, uint32_t> local;
    for (const auto &row : table->Rows) {
      auto [it, fresh] = local.try_emplace(row.File, 0);
      if (fresh) {
        std::string full, relative;
        table->getFileNameByIndex(row.File, compDir ? compDir : "",
                                  llvm::DILineInfoSpecifier::FileLineInfoKind::AbsoluteFilePath,
                                  full);
        table->getFileNameByIndex(row.File, compDir ? compDir : "",
                                  llvm::DILineInfoSpecifier::FileLineInfoKind::RelativeFilePath,
                                  relative);
        auto [id, added] = fileIds.try_emplace(full, static_cast<uint32_t>(info->files_.size()));
        if (added) {
          info->files_.push_back(relative.empty() ? full : relative);
          info->fullPaths_.push_back(full);
        }
        it->second = id->second;
      }
      LineRow r;
      r.address = static_cast<uint32_t>(row.Address.Address);
      r.line = row.Line;
      r.fileIndex = it->second;
      r.isStmt = row.IsStmt;
      r.endSequence = row.EndSequence;
      r.prologueEnd = row.PrologueEnd;
      info->rows_.push_back(r);
    }
  }
  std::stable_sort(info->rows_.begin(), info->rows_.end(), [](const LineRow &a, const LineRow &b) {
    return a.address < b.address || (a.address == b.address && a.endSequence && !b.endSequence);
  });
  if (info->rows_.empty())
    info->problem_ = path + ": no debug information (compile with trax-cc -g)";

  // Call-frame information.
  auto frames = ctx.getDebugFrame();
  if (!frames) {
    llvm::consumeError(frames.takeError());
  } else if (*frames) {
    for (const dw::FrameEntry &e : (*frames)->entries())
      if (const auto *fde = llvm::dyn_cast<dw::FDE>(&e))
        impl->fdes.push_back({fde->getInitialLocation(),
                              fde->getInitialLocation() + fde->getAddressRange(), fde});
    std::sort(impl->fdes.begin(), impl->fdes.end(),
              [](const Impl::FdeRange &a, const Impl::FdeRange &b) { return a.begin < b.begin; });
  }
  info->impl_ = std::move(impl);
  info->symbols_ = std::make_unique<debuginfo::SourceMap>(debuginfo::SourceMap::fromFile(path));
  return info;
}

std::string ProgramInfo::symbolAt(uint32_t pc) const {
  const debuginfo::FunctionSymbol *s = symbols_ ? symbols_->symbolAt(pc) : nullptr;
  return s ? s->name : "";
}

ProgramInfo::~ProgramInfo() = default;

bool ProgramInfo::hasLines() const { return !rows_.empty(); }

const LineRow *ProgramInfo::rowAt(uint32_t pc) const {
  auto it = std::upper_bound(rows_.begin(), rows_.end(), pc,
                             [](uint32_t a, const LineRow &r) { return a < r.address; });
  if (it == rows_.begin())
    return nullptr;
  --it;
  // Several rows may share an address; the last one describes the code that follows.
  if (it->endSequence || it->line == 0)
    return nullptr;
  return &*it;
}

std::string ProgramInfo::fullPath(uint32_t fileIndex) const {
  return fileIndex < fullPaths_.size() ? fullPaths_[fileIndex] : "";
}

std::vector<uint32_t> ProgramInfo::lineAddresses(const std::string &file, uint32_t line,
                                                 uint32_t &resolvedLine, std::string &fileName,
                                                 std::string &problem) const {
  std::vector<uint32_t> out;
  std::vector<bool> fileOk(files_.size());
  bool any = false;
  for (size_t k = 0; k < files_.size(); ++k) {
    fileOk[k] = file.empty() ? false : fileMatches(fullPaths_[k], file) || fileMatches(files_[k], file);
    any |= fileOk[k];
  }
  if (file.empty() && !rows_.empty()) {
    // The file of the entry function's unit: the one with trax_main, else the first.
    auto entry = functionAddresses("trax_main");
    const LineRow *r = entry.empty() ? &rows_.front() : rowAt(entry.front());
    if (r) {
      fileOk[r->fileIndex] = true;
      any = true;
    }
  }
  if (!any) {
    problem = "no source file matches \"" + file + "\"";
    if (!files_.empty()) {
      problem += " (files with code:";
      for (size_t k = 0; k < files_.size() && k < 8; ++k)
        problem += " " + baseName(files_[k]);
      problem += files_.size() > 8 ? " ...)" : ")";
    }
    return out;
  }
  // The smallest line >= `line` with code in a matching file.
  uint32_t best = 0;
  for (const LineRow &r : rows_)
    if (!r.endSequence && r.line >= line && fileOk[r.fileIndex] && (best == 0 || r.line < best))
      best = r.line;
  if (best == 0) {
    problem = "no code at or after line " + std::to_string(line);
    return out;
  }
  resolvedLine = best;
  // The first address of every block of rows of that line (a block ends at a row of
  // another line): each inlined copy, each piece the optimiser moved.
  bool inBlock = false;
  for (const LineRow &r : rows_) {
    bool mine = !r.endSequence && r.line == best && fileOk[r.fileIndex];
    if (mine && !inBlock && r.isStmt) {
      if (out.empty() || out.back() != r.address)
        out.push_back(r.address);
      fileName = files_[r.fileIndex];
    }
    if (r.endSequence || r.line != 0)
      inBlock = mine && (inBlock || r.isStmt);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<uint32_t> ProgramInfo::functionAddresses(const std::string &name) const {
  std::vector<uint32_t> out;
  if (!impl_)
    return out;
  for (const auto &unit : impl_->dwarf->compile_units()) {
    for (const auto &entry : unit->dies()) {
      DWARFDie die(unit.get(), &entry);
      bool concrete = die.getTag() == dw::DW_TAG_subprogram;
      bool inlined = die.getTag() == dw::DW_TAG_inlined_subroutine;
      if (!concrete && !inlined)
        continue;
      const char *n = die.getSubroutineName(llvm::DINameKind::ShortName);
      const char *linkage = die.getSubroutineName(llvm::DINameKind::LinkageName);
      if (!(n && name == n) && !(linkage && name == linkage))
        continue;
      auto ranges = die.getAddressRanges();
      if (!ranges) {
        llvm::consumeError(ranges.takeError());
        continue;
      }
      if (ranges->empty())
        continue;
      uint64_t low = ranges->front().LowPC, high = ranges->front().HighPC;
      for (const auto &r : *ranges)
        if (r.LowPC < low) {
          low = r.LowPC;
          high = r.HighPC;
        }
      uint32_t at = static_cast<uint32_t>(low);
      if (concrete) {
        // After the prologue: the first row past the entry with a line of its own.
        const LineRow *first = rowAt(at);
        for (const LineRow &r : rows_)
          if (r.address > low && r.address < high && r.line != 0 && !r.endSequence &&
              r.isStmt && (!first || r.line != first->line || r.address > low)) {
            at = r.address;
            break;
          }
        // A frame-less function's first row is already its body.
        if (first && rowAt(at) && rowAt(at)->line > first->line + 2)
          at = static_cast<uint32_t>(low);
      }
      out.push_back(at);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

// DWARF register numbers are the register numbers (docs/isa.md; TRaXRegisterInfo.td).
constexpr unsigned NumRegs = 64;

struct UnwindResult {
  bool ok = false;
  FrameRegisters caller;
};

} // namespace

std::vector<Frame> ProgramInfo::backtrace(const FrameRegisters &regs0, const LocalReader &local,
                                          unsigned maxFrames, bool atReturn) const {
  std::vector<Frame> out;
  FrameRegisters regs = regs0;
  for (unsigned physical = 0; out.size() < maxFrames; ++physical) {
    // A caller's pc is a return address: look up the call instruction.
    uint32_t lookup = physical == 0 ? regs.pc : regs.pc - 4;
    size_t before = out.size();
    if (impl_) {
      llvm::DILineInfoSpecifier spec(
          llvm::DILineInfoSpecifier::FileLineInfoKind::RelativeFilePath,
          llvm::DILineInfoSpecifier::FunctionNameKind::ShortName);
      llvm::DIInliningInfo chain = impl_->dwarf->getInliningInfoForAddress(
          {lookup, llvm::object::SectionedAddress::UndefSection}, spec);
      for (uint32_t k = 0; k < chain.getNumberOfFrames() && out.size() < maxFrames; ++k) {
        const llvm::DILineInfo &f = chain.getFrame(k);
        if (f.FunctionName == llvm::DILineInfo::BadString && f.Line == 0)
          continue;
        Frame frame;
        frame.pc = regs.pc;
        frame.inlined = k + 1 < chain.getNumberOfFrames();
        frame.inlineDepth = k;
        frame.caller = physical > 0;
        frame.function = f.FunctionName == llvm::DILineInfo::BadString ? "??" : f.FunctionName;
        frame.file = f.FileName == llvm::DILineInfo::BadString ? "" : f.FileName;
        frame.line = f.Line;
        frame.column = f.Column;
        frame.regs = regs;
        out.push_back(std::move(frame));
      }
    }
    if (out.size() == before) {
      Frame frame;
      frame.pc = regs.pc;
      frame.function = symbolAt(lookup);
      if (frame.function.empty())
        frame.function = "??";
      frame.regs = regs;
      out.push_back(std::move(frame));
      break; // no debug information: no way to know the caller
    }
    // Unwind one physical frame.
    const dw::FDE *fde = impl_ && !(atReturn && physical == 0) ? impl_->fdeFor(lookup) : nullptr;
    FrameRegisters caller = regs;
    uint32_t cfa = 0;
    bool raKnown = false;
    uint32_t ra = 0;
    bool done = false;
    if (fde) {
      auto table = dw::UnwindTable::create(fde);
      if (!table) {
        llvm::consumeError(table.takeError());
        break;
      }
      const dw::UnwindRow *row = nullptr;
      for (const dw::UnwindRow &r : *table)
        if (r.hasAddress() && r.getAddress() <= lookup)
          row = &r;
      if (!row)
        break;
      const dw::UnwindLocation &c = row->getCFAValue();
      if (c.getLocation() != dw::UnwindLocation::RegPlusOffset || c.getRegister() >= NumRegs ||
          !regs.known[c.getRegister()])
        break;
      cfa = regs.value[c.getRegister()] + static_cast<uint32_t>(c.getOffset());
      for (unsigned reg = 0; reg < NumRegs; ++reg) {
        auto loc = row->getRegisterLocations().getRegisterLocation(reg);
        if (!loc)
          continue; // unchanged by this function
        if (loc->getLocation() == dw::UnwindLocation::CFAPlusOffset) {
          uint32_t word = 0;
          caller.known[reg] = local(cfa + static_cast<uint32_t>(loc->getOffset()), word);
          caller.value[reg] = word;
        } else if (loc->getLocation() != dw::UnwindLocation::Same) {
          caller.known[reg] = false;
        }
      }
      raKnown = caller.known[1];
      ra = caller.value[1];
    } else {
      // No CFI: a leaf that keeps ra and does not move sp (all we can assume).
      cfa = regs.value[2];
      raKnown = regs.known[1];
      ra = regs.value[1];
    }
    caller.value[2] = cfa;
    caller.known[2] = true;
    caller.pc = ra;
    if (!raKnown || ra == 0 || ra < 4 || (ra == regs.pc && cfa == regs.value[2]))
      done = true;
    // The caller must be code we know (the start-up code's call to trax_main has no lines).
    if (!done && !rowAt(ra - 4))
      done = true;
    if (done)
      break;
    regs = caller;
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Variables, types and expressions.

namespace {

struct PlacePiece;

// Where a value lives.
struct Place {
  enum Kind { Register, Memory, Value, None, Pieces } kind = None;
  uint32_t where = 0; // register number, local address, or the value itself
  std::string why;    // None: "<optimized out>" or a reason
  // Pieces: the value's bytes in order, each from its own place (DW_OP_piece). A vector may
  // hold a type not yet complete; a std::pair<Place, ...> inside Place may not (clang).
  std::vector<PlacePiece> pieces;
};

struct PlacePiece {
  Place place;
  uint32_t size = 0; // bytes
};

struct TypedPlace {
  Place place;
  DWARFDie type; // invalid: a raw 32-bit integer (registers, numbers)
};

DWARFDie stripType(DWARFDie t) {
  for (int hops = 0; hops < 32 && t.isValid() && (t.getTag() == dw::DW_TAG_typedef || t.getTag() == dw::DW_TAG_const_type ||
                         t.getTag() == dw::DW_TAG_volatile_type ||
                         t.getTag() == dw::DW_TAG_restrict_type ||
                         t.getTag() == dw::DW_TAG_atomic_type);
       ++hops)
    t = t.getAttributeValueAsReferencedDie(dw::DW_AT_type);
  return t;
}

uint64_t typeSize(DWARFDie t, unsigned depth = 0) {
  t = stripType(t);
  if (depth > 16)
    return 0;
  if (!t.isValid())
    return 4;
  if (auto s = dw::toUnsigned(t.find(dw::DW_AT_byte_size)))
    return *s;
  if (t.getTag() == dw::DW_TAG_pointer_type || t.getTag() == dw::DW_TAG_reference_type ||
      t.getTag() == dw::DW_TAG_rvalue_reference_type)
    return 4;
  if (t.getTag() == dw::DW_TAG_array_type) {
    uint64_t n = 1;
    for (DWARFDie sub : t.children())
      if (sub.getTag() == dw::DW_TAG_subrange_type) {
        if (auto c = dw::toUnsigned(sub.find(dw::DW_AT_count)))
          n *= *c;
        else if (auto u = dw::toUnsigned(sub.find(dw::DW_AT_upper_bound)))
          n *= *u + 1;
      }
    return n * typeSize(t.getAttributeValueAsReferencedDie(dw::DW_AT_type), depth + 1);
  }
  return 4;
}

std::string typeName(DWARFDie t, unsigned depth = 0) {
  if (!t.isValid())
    return "int";
  if (depth > 16)
    return "...";
  switch (t.getTag()) {
  case dw::DW_TAG_pointer_type:
    return typeName(t.getAttributeValueAsReferencedDie(dw::DW_AT_type), depth + 1) + " *";
  case dw::DW_TAG_reference_type:
    return typeName(t.getAttributeValueAsReferencedDie(dw::DW_AT_type), depth + 1) + " &";
  case dw::DW_TAG_const_type:
    return "const " + typeName(t.getAttributeValueAsReferencedDie(dw::DW_AT_type), depth + 1);
  default:
    break;
  }
  const char *n = t.getShortName();
  return n ? n : "?";
}

// Reads `size` bytes of a place (registers give their 4 bytes, little-endian).
// With `valid`, a value described in pieces may be partly known: valid[k] says whether
// byte k is (the rest print as <optimized out>); without it, all bytes must be known.
bool readBytes(const Place &p, uint64_t size, const FrameRegisters &regs, const LocalReader &local,
               std::vector<uint8_t> &bytes, std::string &why,
               std::vector<uint8_t> *valid = nullptr) {
  bytes.assign(size, 0);
  if (valid)
    valid->assign(size, 1);
  if (p.kind == Place::Pieces) {
    if (size > (1u << 16)) {
      why = "<too large to print>";
      return false;
    }
    std::vector<uint8_t> known(size, 0);
    uint64_t at = 0;
    for (const auto &[piece, pieceSize] : p.pieces) {
      std::vector<uint8_t> part;
      std::string partWhy;
      // A register or a value holds at most 4 bytes of the piece.
      uint32_t take = piece.kind == Place::Memory ? pieceSize : std::min<uint32_t>(pieceSize, 4);
      bool ok = piece.kind != Place::None && readBytes(piece, take, regs, local, part, partWhy);
      for (uint32_t k = 0; k < pieceSize && at < size; ++k, ++at) {
        known[at] = ok && k < part.size();
        bytes[at] = known[at] ? part[k] : 0;
      }
    }
    bool all = std::all_of(known.begin(), known.end(), [](uint8_t b) { return b; });
    if (!all && !valid) {
      why = "<optimized out>";
      return false;
    }
    if (valid)
      *valid = known;
    return true;
  }
  if (p.kind == Place::Register || p.kind == Place::Value) {
    uint32_t v = p.where;
    if (p.kind == Place::Register) {
      if (p.where >= NumRegs || !regs.known[p.where]) {
        why = "<not available: r" + std::to_string(p.where) + " was not saved>";
        return false;
      }
      v = regs.value[p.where];
    }
    if (size > 4) {
      why = "<not available: " + std::to_string(size) + "-byte value in a register>";
      return false;
    }
    std::memcpy(bytes.data(), &v, size);
    return true;
  }
  if (p.kind == Place::Memory) {
    if (size > (1u << 16)) {
      why = "<too large to print>";
      return false;
    }
    for (uint64_t k = 0; k < size; ++k) {
      uint32_t a = p.where + static_cast<uint32_t>(k), word = 0;
      if (!local(a & ~3u, word)) {
        why = "<cannot read local address " + hex(a) + ">";
        return false;
      }
      bytes[k] = static_cast<uint8_t>(word >> (8 * (a & 3)));
    }
    return true;
  }
  why = p.why.empty() ? "<optimized out>" : p.why;
  return false;
}

std::string formatScalar(uint64_t raw, uint64_t size, unsigned encoding, char format) {
  char buf[64];
  if (format == 'x') {
    std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(raw));
    return buf;
  }
  if (format == 'f' || (format == 0 && encoding == dw::DW_ATE_float)) {
    if (size == 8)
      std::snprintf(buf, sizeof buf, "%.17g", std::bit_cast<double>(raw));
    else
      std::snprintf(buf, sizeof buf, "%.9g", std::bit_cast<float>(static_cast<uint32_t>(raw)));
    return buf;
  }
  bool isSigned = format == 'd' || (format == 0 && (encoding == dw::DW_ATE_signed ||
                                                     encoding == dw::DW_ATE_signed_char));
  if (format == 0 && encoding == dw::DW_ATE_boolean)
    return raw ? "true" : "false";
  if (isSigned) {
    int64_t v = static_cast<int64_t>(raw << (64 - 8 * size)) >> (64 - 8 * size);
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
  } else {
    std::snprintf(buf, sizeof buf, "%llu", static_cast<unsigned long long>(raw));
  }
  std::string s = buf;
  if (format == 0 && (encoding == dw::DW_ATE_signed_char || encoding == dw::DW_ATE_unsigned_char) &&
      raw < 128 && std::isprint(static_cast<int>(raw)))
    s += std::string(" '") + static_cast<char>(raw) + "'";
  return s;
}

std::string formatBytes(DWARFDie type, const uint8_t *bytes, uint64_t size, char format,
                        unsigned depth, const uint8_t *valid = nullptr) {
  DWARFDie t = stripType(type);
  if (depth > 4)
    return "{...}";
  DWARFDie bare = t;
  bool aggregate = bare.isValid() && (bare.getTag() == dw::DW_TAG_structure_type ||
                                      bare.getTag() == dw::DW_TAG_class_type ||
                                      bare.getTag() == dw::DW_TAG_union_type ||
                                      bare.getTag() == dw::DW_TAG_array_type);
  if (valid && !aggregate && !std::all_of(valid, valid + size, [](uint8_t b) { return b; }))
    return "<optimized out>";
  auto scalar = [&](unsigned encoding) {
    uint64_t raw = 0;
    std::memcpy(&raw, bytes, std::min<uint64_t>(size, 8));
    return formatScalar(raw, std::min<uint64_t>(size, 8), encoding, format);
  };
  if (!t.isValid())
    return scalar(dw::DW_ATE_signed);
  switch (t.getTag()) {
  case dw::DW_TAG_base_type:
    return scalar(static_cast<unsigned>(dw::toUnsigned(t.find(dw::DW_AT_encoding)).value_or(
        dw::DW_ATE_signed)));
  case dw::DW_TAG_pointer_type:
  case dw::DW_TAG_reference_type:
  case dw::DW_TAG_rvalue_reference_type: {
    uint32_t v = 0;
    std::memcpy(&v, bytes, std::min<uint64_t>(size, 4));
    return format && format != 'x' ? scalar(dw::DW_ATE_unsigned) : hex(v);
  }
  case dw::DW_TAG_enumeration_type: {
    uint64_t raw = 0;
    std::memcpy(&raw, bytes, std::min<uint64_t>(size, 8));
    if (!format)
      for (DWARFDie e : t.children())
        if (e.getTag() == dw::DW_TAG_enumerator)
          if (auto v = e.find(dw::DW_AT_const_value))
            if (auto u = v->getAsUnsignedConstant(); u && *u == raw)
              if (const char *n = e.getShortName())
                return n;
    return scalar(dw::DW_ATE_signed);
  }
  case dw::DW_TAG_structure_type:
  case dw::DW_TAG_class_type:
  case dw::DW_TAG_union_type: {
    std::string s = "{";
    bool first = true;
    for (DWARFDie m : t.children()) {
      if (m.getTag() != dw::DW_TAG_member || m.find(dw::DW_AT_external))
        continue; // static members live elsewhere
      uint64_t off = dw::toUnsigned(m.find(dw::DW_AT_data_member_location)).value_or(0);
      DWARFDie mt = m.getAttributeValueAsReferencedDie(dw::DW_AT_type);
      uint64_t ms = typeSize(mt);
      s += first ? "" : ", ";
      first = false;
      const char *n = m.getShortName();
      s += std::string(n ? n : "?") + " = ";
      s += off + ms <= size ? formatBytes(mt, bytes + off, ms, format, depth + 1,
                                          valid ? valid + off : nullptr)
                            : "?";
    }
    return s + "}";
  }
  case dw::DW_TAG_array_type: {
    DWARFDie et = t.getAttributeValueAsReferencedDie(dw::DW_AT_type);
    uint64_t es = typeSize(et);
    if (es == 0)
      return "{}";
    std::string s = "{";
    uint64_t n = size / es;
    for (uint64_t k = 0; k < n && k < 32; ++k)
      s += (k ? ", " : "") + formatBytes(et, bytes + k * es, es, format, depth + 1,
                                         valid ? valid + k * es : nullptr);
    return s + (n > 32 ? ", ...}" : "}");
  }
  default:
    return scalar(dw::DW_ATE_signed);
  }
}

// Evaluates a DWARF location expression for `frame`. Supports what LLVM emits for this
// target: DW_OP_reg*, DW_OP_breg*, DW_OP_fbreg, constants, arithmetic, deref, stack_value.
Place evaluateExpression(llvm::ArrayRef<uint8_t> expr, const llvm::DWARFUnit &unit,
                         const FrameRegisters &regs, const LocalReader &local,
                         const std::optional<uint32_t> &frameBase) {
  Place p;
  llvm::DataExtractor data(llvm::StringRef(reinterpret_cast<const char *>(expr.data()), expr.size()),
                           true, unit.getAddressByteSize());
  llvm::DWARFExpression e(data, unit.getAddressByteSize(), unit.getFormParams().Format);
  std::vector<uint32_t> stack;
  bool isValue = false;
  auto reg = [&](unsigned r, uint32_t &v) {
    if (r >= NumRegs || !regs.known[r])
      return false;
    v = regs.value[r];
    return true;
  };
  std::optional<uint32_t> inRegister;
  std::vector<PlacePiece> pieces;
  for (const auto &op : e) {
    if (op.isError()) {
      p.why = "<not available: malformed location>";
      return p;
    }
    uint8_t code = op.getCode();
    if (code == dw::DW_OP_piece) {
      // The bytes described so far (a register, a value, memory, or nothing: optimised out).
      Place piece;
      if (inRegister) {
        piece.kind = Place::Register;
        piece.where = *inRegister;
      } else if (!stack.empty()) {
        piece.kind = isValue ? Place::Value : Place::Memory;
        piece.where = stack.back();
      }
      pieces.push_back({piece, static_cast<uint32_t>(std::min<uint64_t>(op.getRawOperand(0), 64))});
      inRegister.reset();
      stack.clear();
      isValue = false;
      continue;
    }
    if (inRegister || isValue) {
      p.why = "<not available: unsupported location>";
      return p;
    }
    if (code >= dw::DW_OP_reg0 && code <= dw::DW_OP_reg31) {
      inRegister = code - dw::DW_OP_reg0;
      continue;
    }
    if (code == dw::DW_OP_regx) {
      inRegister = static_cast<uint32_t>(op.getRawOperand(0));
      continue;
    }
    if (code >= dw::DW_OP_breg0 && code <= dw::DW_OP_breg31) {
      uint32_t v;
      if (!reg(code - dw::DW_OP_breg0, v)) {
        p.why = "<not available: r" + std::to_string(code - dw::DW_OP_breg0) + " unknown>";
        return p;
      }
      stack.push_back(v + static_cast<uint32_t>(op.getRawOperand(0)));
      continue;
    }
    if (code >= dw::DW_OP_lit0 && code <= dw::DW_OP_lit31) {
      stack.push_back(code - dw::DW_OP_lit0);
      continue;
    }
    switch (code) {
    case dw::DW_OP_bregx: {
      uint32_t v;
      if (!reg(static_cast<unsigned>(op.getRawOperand(0)), v)) {
        p.why = "<not available: register unknown>";
        return p;
      }
      stack.push_back(v + static_cast<uint32_t>(op.getRawOperand(1)));
      break;
    }
    case dw::DW_OP_fbreg:
      if (!frameBase) {
        p.why = "<not available: no frame base>";
        return p;
      }
      stack.push_back(*frameBase + static_cast<uint32_t>(op.getRawOperand(0)));
      break;
    case dw::DW_OP_addr:
    case dw::DW_OP_const1u:
    case dw::DW_OP_const1s:
    case dw::DW_OP_const2u:
    case dw::DW_OP_const2s:
    case dw::DW_OP_const4u:
    case dw::DW_OP_const4s:
    case dw::DW_OP_const8u:
    case dw::DW_OP_const8s:
    case dw::DW_OP_constu:
    case dw::DW_OP_consts:
      stack.push_back(static_cast<uint32_t>(op.getRawOperand(0)));
      break;
    case dw::DW_OP_plus_uconst:
      if (stack.empty())
        return p;
      stack.back() += static_cast<uint32_t>(op.getRawOperand(0));
      break;
    case dw::DW_OP_plus:
    case dw::DW_OP_minus:
    case dw::DW_OP_and:
    case dw::DW_OP_or:
    case dw::DW_OP_mul: {
      if (stack.size() < 2)
        return p;
      uint32_t b = stack.back();
      stack.pop_back();
      uint32_t &a = stack.back();
      a = code == dw::DW_OP_plus    ? a + b
          : code == dw::DW_OP_minus ? a - b
          : code == dw::DW_OP_and   ? a & b
          : code == dw::DW_OP_or    ? a | b
                                    : a * b;
      break;
    }
    case dw::DW_OP_deref: {
      uint32_t w;
      if (stack.empty() || !local(stack.back(), w)) {
        p.why = "<not available: bad address>";
        return p;
      }
      stack.back() = w;
      break;
    }
    case dw::DW_OP_stack_value:
      isValue = true;
      break;
    case dw::DW_OP_entry_value:
    case dw::DW_OP_GNU_entry_value:
      p.why = "<optimized out>";
      return p;
    default:
      p.why = std::string("<not available: ") + std::string(dw::OperationEncodingString(code)) + ">";
      return p;
    }
  }
  if (!pieces.empty()) {
    p.kind = Place::Pieces;
    p.pieces = std::move(pieces);
    return p;
  }
  if (inRegister) {
    p.kind = Place::Register;
    p.where = *inRegister;
    return p;
  }
  if (stack.empty()) {
    p.why = expr.empty() ? "<optimized out>" : "<not available>";
    return p;
  }
  p.kind = isValue ? Place::Value : Place::Memory;
  p.where = stack.back();
  return p;
}

} // namespace

// The DIEs and registers of a frame, for variable lookups.
struct FrameScope {
  std::vector<DWARFDie> chain; // innermost first (inlined subroutines, then the subprogram)
  DWARFDie scope;              // chain[frame.inlineDepth]
  std::optional<uint32_t> frameBase;
  uint32_t lookupPc = 0;
};

static FrameScope scopeOf(const ProgramInfo::Impl *impl, const Frame &frame,
                          const LocalReader &local) {
  FrameScope s;
  if (!impl)
    return s;
  // Callers' pcs are return addresses: the call is the instruction before.
  s.lookupPc = frame.caller ? frame.pc - 4 : frame.pc;
  llvm::DWARFCompileUnit *unit = impl->dwarf->getCompileUnitForCodeAddress(s.lookupPc);
  if (!unit)
    return s;
  llvm::SmallVector<DWARFDie, 4> chain;
  unit->getInlinedChainForAddress(s.lookupPc, chain);
  s.chain.assign(chain.begin(), chain.end());
  if (frame.inlineDepth < s.chain.size())
    s.scope = s.chain[frame.inlineDepth];
  if (!s.chain.empty()) {
    DWARFDie sub = s.chain.back();
    if (auto fb = sub.find(dw::DW_AT_frame_base))
      if (auto block = fb->getAsBlock()) {
        Place p = evaluateExpression(*block, *unit, frame.regs, local, std::nullopt);
        if (p.kind == Place::Register && p.where < NumRegs && frame.regs.known[p.where])
          s.frameBase = frame.regs.value[p.where];
        else if (p.kind == Place::Memory)
          s.frameBase = p.where; // DW_OP_breg form: the address is the base
      }
  }
  return s;
}

// The variable DIEs visible at pc in `scope` (descending into lexical blocks that contain it,
// not into inlined calls, which are frames of their own).
static void collectVariables(DWARFDie scope, uint32_t pc, std::vector<DWARFDie> &out) {
  for (DWARFDie c : scope.children()) {
    auto tag = c.getTag();
    if (tag == dw::DW_TAG_formal_parameter || tag == dw::DW_TAG_variable)
      out.push_back(c);
    else if (tag == dw::DW_TAG_lexical_block && c.addressRangeContainsAddress(pc))
      collectVariables(c, pc, out);
  }
}

// An inlined copy lists only the variables that kept a location; the others are only in its
// abstract origin (they print as <optimized out>).
static std::vector<DWARFDie> originOnlyVariables(DWARFDie scope, const std::vector<DWARFDie> &dies) {
  std::vector<DWARFDie> missing;
  DWARFDie origin = scope.getAttributeValueAsReferencedDie(dw::DW_AT_abstract_origin);
  if (!origin.isValid())
    return missing;
  for (DWARFDie c : origin.children()) {
    if (c.getTag() != dw::DW_TAG_formal_parameter && c.getTag() != dw::DW_TAG_variable)
      continue;
    bool present = std::any_of(dies.begin(), dies.end(), [&](DWARFDie d) {
      return d.getAttributeValueAsReferencedDie(dw::DW_AT_abstract_origin) == c;
    });
    if (!present)
      missing.push_back(c);
  }
  return missing;
}

static std::string dieName(DWARFDie d) {
  if (auto n = d.findRecursively(dw::DW_AT_name))
    if (auto s = n->getAsCString())
      return *s;
  return "";
}

static DWARFDie dieType(DWARFDie d) {
  if (auto t = d.findRecursively(dw::DW_AT_type))
    return d.getAttributeValueAsReferencedDie(*t);
  return DWARFDie();
}

static Place variablePlace(DWARFDie v, const FrameScope &s, const FrameRegisters &regs,
                           const LocalReader &local) {
  Place p;
  if (auto cv = v.find(dw::DW_AT_const_value)) {
    if (auto u = cv->getAsUnsignedConstant()) {
      p.kind = Place::Value;
      p.where = static_cast<uint32_t>(*u);
    } else if (auto i = cv->getAsSignedConstant()) {
      p.kind = Place::Value;
      p.where = static_cast<uint32_t>(*i);
    }
    return p;
  }
  auto locations = v.getLocations(dw::DW_AT_location);
  if (!locations) {
    llvm::consumeError(locations.takeError());
    p.why = "<optimized out>";
    return p;
  }
  const llvm::DWARFLocationExpression *chosen = nullptr;
  for (const auto &l : *locations)
    if (!l.Range || (l.Range->LowPC <= s.lookupPc && s.lookupPc < l.Range->HighPC)) {
      if (!chosen || (l.Range && !chosen->Range))
        chosen = &l;
    }
  if (!chosen) {
    p.why = "<optimized out>";
    return p;
  }
  return evaluateExpression(chosen->Expr, *v.getDwarfUnit(), regs, local, s.frameBase);
}

bool ProgramInfo::returnsFloat(const Frame &frame,
                               const LocalReader &local) const {
  FrameScope s = scopeOf(impl_.get(), frame, local);
  if (s.chain.empty())
    return false;
  DWARFDie type = dieType(s.chain.back()); // the physical function's subprogram
  for (unsigned depth = 0; type.isValid() && depth < 16; ++depth) {
    auto tag = type.getTag();
    if (tag != dw::DW_TAG_typedef && tag != dw::DW_TAG_const_type &&
        tag != dw::DW_TAG_volatile_type)
      break;
    type = dieType(type);
  }
  if (!type.isValid() || type.getTag() != dw::DW_TAG_base_type)
    return false;
  auto encoding = type.find(dw::DW_AT_encoding);
  auto size = type.find(dw::DW_AT_byte_size);
  return encoding && size &&
         encoding->getAsUnsignedConstant() == dw::DW_ATE_float &&
         size->getAsUnsignedConstant() == 4;
}

std::vector<Variable> ProgramInfo::variables(const Frame &frame, const LocalReader &local,
                                             bool params, bool locals) const {
  std::vector<Variable> out;
  FrameScope s = scopeOf(impl_.get(), frame, local);
  if (!s.scope.isValid())
    return out;
  std::vector<DWARFDie> dies;
  collectVariables(s.scope, s.lookupPc, dies);
  std::vector<DWARFDie> missing = originOnlyVariables(s.scope, dies);
  std::stable_partition(dies.begin(), dies.end(), [](DWARFDie d) {
    return d.getTag() == dw::DW_TAG_formal_parameter;
  });
  for (DWARFDie d : dies) {
    bool isParam = d.getTag() == dw::DW_TAG_formal_parameter;
    if ((isParam && !params) || (!isParam && !locals))
      continue;
    Variable v;
    v.name = dieName(d);
    if (v.name.empty())
      continue;
    v.parameter = isParam;
    DWARFDie type = dieType(d);
    Place p = variablePlace(d, s, frame.regs, local);
    std::vector<uint8_t> bytes;
    std::string why;
    uint64_t size = typeSize(type);
    std::vector<uint8_t> valid;
    if (readBytes(p, size, frame.regs, local, bytes, why, &valid))
      v.text = formatBytes(type, bytes.data(), size, 0, 0, valid.data());
    else
      v.text = why;
    out.push_back(std::move(v));
  }
  for (DWARFDie d : missing) {
    bool isParam = d.getTag() == dw::DW_TAG_formal_parameter;
    if ((isParam && params) || (!isParam && locals))
      out.push_back({dieName(d), isParam, "<optimized out>"});
  }
  if (params)
    std::stable_partition(out.begin(), out.end(), [](const Variable &v) { return v.parameter; });
  return out;
}

// ---------------------------------------------------------------------------------------
// print expressions: NAME, $REG, NUMBER, *E, &E, E.F, E->F, E[N], (E)

namespace {

struct ExprError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int registerNumber(std::string_view name) {
  static const char *const abi[] = {"zero", "ra", "sp", "fp"};
  for (int k = 0; k < 4; ++k)
    if (name == abi[k])
      return k;
  auto numbered = [&](std::string_view prefix, int base, int count) -> int {
    if (name.substr(0, prefix.size()) != prefix || name.size() == prefix.size())
      return -1;
    int v = 0;
    for (char c : name.substr(prefix.size())) {
      if (!std::isdigit(static_cast<unsigned char>(c)))
        return -1;
      v = v * 10 + (c - '0');
      if (v > 99)
        return -1;
    }
    return v < count ? base + v : -1;
  };
  for (auto [prefix, base, count] : {std::tuple{"r", 0, 64}, {"a", 4, 8}, {"t", 12, 24},
                                     {"s", 36, 28}})
    if (int r = numbered(prefix, base, count); r >= 0)
      return r;
  return -1;
}

class ExprParser {
public:
  ExprParser(std::string_view text, const FrameScope &s, const FrameRegisters &regs,
             const LocalReader &local, const std::vector<DWARFDie> &vars)
      : text_(text), s_(s), regs_(regs), local_(local), vars_(vars) {}

  TypedPlace parse() {
    TypedPlace v = unary();
    skipSpace();
    if (at_ < text_.size())
      throw ExprError("unexpected \"" + std::string(text_.substr(at_)) + "\" in the expression");
    return v;
  }

private:
  void skipSpace() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])))
      ++at_;
  }
  bool eat(std::string_view token) {
    skipSpace();
    if (text_.substr(at_, token.size()) == token) {
      at_ += token.size();
      return true;
    }
    return false;
  }
  std::string identifier() {
    skipSpace();
    size_t start = at_;
    while (at_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_'))
      ++at_;
    if (start == at_)
      throw ExprError(at_ < text_.size()
                          ? "expected a name at \"" + std::string(text_.substr(at_)) + "\""
                          : "the expression ends too early");
    return std::string(text_.substr(start, at_ - start));
  }
  uint32_t number() {
    skipSpace();
    size_t start = at_;
    int base = 10;
    if (text_.substr(at_, 2) == "0x" || text_.substr(at_, 2) == "0X") {
      base = 16;
      at_ += 2;
      start = at_;
    }
    uint64_t v = 0;
    while (at_ < text_.size() && std::isxdigit(static_cast<unsigned char>(text_[at_]))) {
      char c = static_cast<char>(std::tolower(static_cast<unsigned char>(text_[at_])));
      unsigned d = std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : c - 'a' + 10;
      if (d >= static_cast<unsigned>(base))
        break;
      v = v * base + d;
      if (v > 0xffffffffull)
        throw ExprError("number too large");
      ++at_;
    }
    if (start == at_)
      throw ExprError("expected a number");
    return static_cast<uint32_t>(v);
  }

  TypedPlace unary() {
    if (++depth_ > 64)
      throw ExprError("the expression nests too deeply");
    struct Leave {
      unsigned &d;
      ~Leave() { --d; }
    } leave{depth_};
    if (eat("*"))
      return deref(unary());
    if (eat("&")) {
      TypedPlace v = unary();
      if (v.place.kind != Place::Memory)
        throw ExprError("cannot take the address of a value that is not in memory");
      TypedPlace r;
      r.place.kind = Place::Value;
      r.place.where = v.place.where;
      addressOf_ = true;
      return r;
    }
    if (eat("-")) {
      TypedPlace v = unary();
      uint32_t x = value(v);
      TypedPlace r;
      r.place.kind = Place::Value;
      r.place.where = 0u - x;
      return r;
    }
    return postfix(primary());
  }

  TypedPlace primary() {
    skipSpace();
    if (eat("(")) {
      TypedPlace v = unary();
      if (!eat(")"))
        throw ExprError("missing ')'");
      return v;
    }
    if (eat("$")) {
      std::string name = identifier();
      TypedPlace r;
      if (name == "pc") {
        r.place.kind = Place::Value;
        r.place.where = regs_.pc;
        pcValue_ = true;
        return r;
      }
      int reg = registerNumber(name);
      if (reg < 0)
        throw ExprError("no register $" + name + " (r0..r63, zero ra sp fp a0..a7 t0..t23 "
                        "s0..s27, pc)");
      if (!regs_.known[reg])
        throw ExprError("$" + name + " is not known in this frame (not saved)");
      r.place.kind = Place::Register;
      r.place.where = static_cast<uint32_t>(reg);
      return r;
    }
    if (at_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[at_]))) {
      TypedPlace r;
      r.place.kind = Place::Value;
      r.place.where = number();
      return r;
    }
    std::string name = identifier();
    for (DWARFDie d : vars_)
      if (dieName(d) == name) {
        TypedPlace r;
        r.type = dieType(d);
        r.place = variablePlace(d, s_, regs_, local_);
        return r; // a value without a place prints as <optimized out> (readBytes)
      }
    throw ExprError("no symbol \"" + name + "\" in the current frame");
  }

  TypedPlace postfix(TypedPlace v) {
    for (;;) {
      if (eat("->")) {
        v = member(deref(v), identifier());
      } else if (eat(".")) {
        v = member(v, identifier());
      } else if (eat("[")) {
        uint32_t index = number();
        if (!eat("]"))
          throw ExprError("missing ']'");
        DWARFDie t = stripType(v.type);
        if (t.isValid() && t.getTag() == dw::DW_TAG_array_type) {
          if (v.place.kind != Place::Memory)
            throw ExprError("the array is not in memory");
          DWARFDie et = t.getAttributeValueAsReferencedDie(dw::DW_AT_type);
          uint64_t total = typeSize(t), es = typeSize(et);
          if (es && (uint64_t(index) + 1) * es > total)
            throw ExprError("index " + std::to_string(index) + " is past the end of the array (" +
                            std::to_string(es ? total / es : 0) + " elements)");
          v.place.where += static_cast<uint32_t>(index * es);
          v.type = et;
        } else {
          TypedPlace p = deref(v);
          p.place.where += static_cast<uint32_t>(index * typeSize(p.type));
          v = p;
        }
      } else {
        return v;
      }
    }
  }

  uint32_t value(const TypedPlace &v) {
    std::vector<uint8_t> bytes;
    std::string why;
    if (!readBytes(v.place, 4, regs_, local_, bytes, why))
      throw ExprError(why);
    uint32_t w;
    std::memcpy(&w, bytes.data(), 4);
    return w;
  }

  TypedPlace deref(const TypedPlace &v) {
    DWARFDie t = stripType(v.type);
    TypedPlace r;
    if (t.isValid()) {
      if (t.getTag() != dw::DW_TAG_pointer_type && t.getTag() != dw::DW_TAG_reference_type &&
          t.getTag() != dw::DW_TAG_rvalue_reference_type)
        throw ExprError("cannot dereference a value of type " + typeName(v.type));
      r.type = t.getAttributeValueAsReferencedDie(dw::DW_AT_type);
    }
    r.place.kind = Place::Memory;
    r.place.where = value(v);
    return r;
  }

  TypedPlace member(const TypedPlace &v, const std::string &name) {
    DWARFDie t = stripType(v.type);
    if (!t.isValid() || (t.getTag() != dw::DW_TAG_structure_type &&
                         t.getTag() != dw::DW_TAG_class_type &&
                         t.getTag() != dw::DW_TAG_union_type))
      throw ExprError("." + name + ": not a structure (type " + typeName(v.type) + ")");
    if (v.place.kind != Place::Memory)
      throw ExprError("." + name + ": the structure is not in memory");
    for (DWARFDie m : t.children())
      if (m.getTag() == dw::DW_TAG_member && dieName(m) == name) {
        TypedPlace r;
        r.type = m.getAttributeValueAsReferencedDie(dw::DW_AT_type);
        r.place = v.place;
        r.place.where += static_cast<uint32_t>(
            dw::toUnsigned(m.find(dw::DW_AT_data_member_location)).value_or(0));
        return r;
      }
    throw ExprError("there is no member named " + name);
  }

  std::string_view text_;
  size_t at_ = 0;
  unsigned depth_ = 0;
  const FrameScope &s_;
  const FrameRegisters &regs_;
  const LocalReader &local_;
  const std::vector<DWARFDie> &vars_;

public:
  bool addressOf_ = false, pcValue_ = false;
};

} // namespace

std::string ProgramInfo::evaluate(const std::string &expression, const Frame &frame,
                                  const LocalReader &local, char format) const {
  FrameScope s = scopeOf(impl_.get(), frame, local);
  std::vector<DWARFDie> vars;
  if (s.scope.isValid()) {
    collectVariables(s.scope, s.lookupPc, vars);
    std::vector<DWARFDie> missing = originOnlyVariables(s.scope, vars);
    vars.insert(vars.begin(), missing.begin(), missing.end());
  }
  // Inner blocks' variables shadow outer ones: look them up last-declared first.
  std::reverse(vars.begin(), vars.end());
  try {
    ExprParser parser(expression, s, frame.regs, local, vars);
    TypedPlace v = parser.parse();
    if (parser.addressOf_ || parser.pcValue_)
      return formatScalar(v.place.where, 4, dw::DW_ATE_unsigned, format ? format : 'x');
    uint64_t size = typeSize(v.type);
    std::vector<uint8_t> bytes;
    std::string why;
    std::vector<uint8_t> valid;
    if (!readBytes(v.place, size, frame.regs, local, bytes, why, &valid))
      return why;
    return formatBytes(v.type, bytes.data(), size, format, 0, valid.data());
  } catch (const ExprError &e) {
    throw std::runtime_error(e.what());
  }
}

std::string ProgramInfo::sourceLines(const std::string &file, uint32_t first,
                                     uint32_t last) const {
  std::string path;
  for (size_t k = 0; k < files_.size(); ++k)
    if (files_[k] == file || fullPaths_[k] == file || fileMatches(fullPaths_[k], file)) {
      path = fullPaths_[k];
      break;
    }
  std::ifstream in(path.empty() ? file : path);
  if (!in)
    in.open(file);
  if (!in)
    return "";
  std::string out, text;
  for (uint32_t n = 1; std::getline(in, text) && n <= last; ++n)
    if (n >= first)
      out += std::to_string(n) + "\t" + text + "\n";
  return out;
}

} // namespace trax::debugger
