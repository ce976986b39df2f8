// The lookups the profiler and the debugger share (SourceMap.h): ELF function symbols, and
// file:line -> addresses from the DWARF line tables.
#include "SourceMapImpl.h"
#include "trax/debuginfo/SourceMap.h"

#include "llvm/BinaryFormat/ELF.h"
#include "llvm/DebugInfo/DWARF/DWARFCompileUnit.h"
#include "llvm/Demangle/Demangle.h"
#include "llvm/Object/ELFObjectFile.h"
#include "llvm/Support/Error.h"
#include "llvm/Support/MemoryBuffer.h"

#include <algorithm>

namespace trax::debuginfo {

bool SourceMap::hasDebugInfo() const {
  parse();
  return impl_ && impl_->dwarf;
}

const FunctionSymbol *SourceMap::symbolAt(uint32_t pc) const {
  if (!symbolsRead_) {
    symbolsRead_ = true;
    llvm::MemoryBufferRef buffer(
        llvm::StringRef(reinterpret_cast<const char *>(bytes_.data()), bytes_.size()), name_);
    auto object = llvm::object::ObjectFile::createObjectFile(buffer);
    if (!object) {
      llvm::consumeError(object.takeError());
      return nullptr;
    }
    for (const llvm::object::SymbolRef &s : (*object)->symbols()) {
      auto type = s.getType();
      auto name = s.getName();
      auto address = s.getAddress();
      if (!type || !name || !address) {
        if (!type)
          llvm::consumeError(type.takeError());
        if (!name)
          llvm::consumeError(name.takeError());
        if (!address)
          llvm::consumeError(address.takeError());
        continue;
      }
      if (*type != llvm::object::SymbolRef::ST_Function || name->empty())
        continue;
      uint64_t size = llvm::object::ELFSymbolRef(s).getSize();
      symbols_.push_back({llvm::demangle(name->str()), static_cast<uint32_t>(*address),
                          static_cast<uint32_t>(size)});
    }
    std::sort(symbols_.begin(), symbols_.end(),
              [](const FunctionSymbol &a, const FunctionSymbol &b) {
                return a.address < b.address || (a.address == b.address && a.name < b.name);
              });
  }
  auto above = std::upper_bound(symbols_.begin(), symbols_.end(), pc,
                                [](uint32_t p, const FunctionSymbol &s) { return p < s.address; });
  if (above == symbols_.begin())
    return nullptr;
  const FunctionSymbol &s = *(above - 1);
  if (s.size != 0 && pc - s.address >= s.size)
    return nullptr;
  return &s;
}

std::vector<uint32_t> SourceMap::addresses(const std::string &file, uint32_t line) const {
  std::vector<uint32_t> out;
  if (!hasDebugInfo() || file.empty())
    return out;
  auto matches = [&](const std::string &path) {
    return path == file || (path.size() > file.size() &&
                            path.compare(path.size() - file.size(), file.size(), file) == 0 &&
                            path[path.size() - file.size() - 1] == '/');
  };
  for (const auto &unit : impl_->dwarf->compile_units()) {
    const llvm::DWARFDebugLine::LineTable *table = impl_->dwarf->getLineTableForUnit(unit.get());
    if (!table)
      continue;
    std::string compDir;
    if (const char *dir = unit->getCompilationDir())
      compDir = dir;
    std::vector<int8_t> fileMatches; // per file index: -1 unknown, 0 no, 1 yes
    for (const llvm::DWARFDebugLine::Row &row : table->Rows) {
      if (row.EndSequence || !row.IsStmt || row.Line != line)
        continue;
      if (row.File >= fileMatches.size())
        fileMatches.resize(row.File + 1, -1);
      if (fileMatches[row.File] < 0) {
        std::string path;
        fileMatches[row.File] =
            table->getFileNameByIndex(
                row.File, compDir,
                llvm::DILineInfoSpecifier::FileLineInfoKind::AbsoluteFilePath, path) &&
            (matches(path) || matches(path.substr(std::min(path.size(), compDir.size() + 1))));
      }
      if (fileMatches[row.File])
        out.push_back(static_cast<uint32_t>(row.Address.Address));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace trax::debuginfo
