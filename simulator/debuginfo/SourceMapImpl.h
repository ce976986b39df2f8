// SourceMap's parsed state, shared by SourceMap.cpp (fault-report lookups) and
// SourceLookups.cpp (profiler and debugger lookups). Private to trax_debuginfo.
#pragma once

#include "trax/debuginfo/SourceMap.h"

#include "llvm/DebugInfo/DWARF/DWARFContext.h"
#include "llvm/Object/ObjectFile.h"

namespace trax::debuginfo {

struct SourceMap::Impl {
  std::unique_ptr<llvm::object::ObjectFile> object;
  std::unique_ptr<llvm::DWARFContext> dwarf;
};

} // namespace trax::debuginfo
