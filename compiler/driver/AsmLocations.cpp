// Turns clang's !srcloc cookies into file:line:col that outlive the front end
// (see AsmLocations.h for why).
#include "AsmLocations.h"

#include <clang/Basic/SourceManager.h>
#include <llvm/ADT/DenseMap.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Metadata.h>
#include <llvm/Support/xxhash.h>

#include <limits>
#include <unordered_set>

namespace trax::driver {

namespace {

// !trax.srclocs = !{!{i64 cookie, !"file", i32 line, i32 column}, ...}. Named
// metadata: linking modules appends their tables.
constexpr const char *tableName = "trax.srclocs";

// A hash of the location: cookies of different translation units, even of
// separately compiled bitcode objects, do not collide, and equal locations
// share one cookie. Never 0, which means "no location" to LLVM.
uint64_t cookieOf(const AsmLocation &location) {
  std::string key = location.file + ":" + std::to_string(location.line) + ":" +
                    std::to_string(location.column);
  uint64_t hash = llvm::xxh3_64bits(key);
  return hash ? hash : 1;
}

class Recorder {
public:
  Recorder(llvm::Module &module, const clang::SourceManager &sources)
      : module_(module), sources_(sources),
        int64_(llvm::Type::getInt64Ty(module.getContext())),
        int32_(llvm::Type::getInt32Ty(module.getContext())) {}

  // The node with each clang location replaced by its cookie; operands that
  // are no clang location stay.
  llvm::MDNode *rewrite(const llvm::MDNode &node) {
    llvm::SmallVector<llvm::Metadata *, 4> operands;
    for (const llvm::MDOperand &operand : node.operands()) {
      llvm::Metadata *kept = operand.get();
      auto *value =
          llvm::mdconst::dyn_extract_or_null<llvm::ConstantInt>(kept);
      std::optional<AsmLocation> location;
      if (value)
        location = decode(value->getZExtValue());
      if (location)
        kept = llvm::ConstantAsMetadata::get(
            llvm::ConstantInt::get(int64_, record(*location)));
      operands.push_back(kept);
    }
    return llvm::MDNode::get(module_.getContext(), operands);
  }

private:
  std::optional<AsmLocation> decode(uint64_t raw) const {
    using Encoding = clang::SourceLocation::UIntTy;
    if (raw == 0 || raw > std::numeric_limits<Encoding>::max())
      return std::nullopt;
    auto location = clang::SourceLocation::getFromRawEncoding(
        static_cast<Encoding>(raw));
    if (location.isInvalid())
      return std::nullopt;
    // A macro's asm statement is the user's where the macro is used.
    clang::PresumedLoc presumed =
        sources_.getPresumedLoc(sources_.getExpansionLoc(location));
    if (presumed.isInvalid())
      return std::nullopt;
    return AsmLocation{presumed.getFilename(), presumed.getLine(),
                       presumed.getColumn()};
  }

  uint64_t record(const AsmLocation &location) {
    uint64_t cookie = cookieOf(location);
    if (!recorded_.insert(cookie).second)
      return cookie;
    llvm::LLVMContext &context = module_.getContext();
    llvm::Metadata *entry[] = {
        llvm::ConstantAsMetadata::get(llvm::ConstantInt::get(int64_, cookie)),
        llvm::MDString::get(context, location.file),
        llvm::ConstantAsMetadata::get(
            llvm::ConstantInt::get(int32_, location.line)),
        llvm::ConstantAsMetadata::get(
            llvm::ConstantInt::get(int32_, location.column))};
    module_.getOrInsertNamedMetadata(tableName)->addOperand(
        llvm::MDNode::get(context, entry));
    return cookie;
  }

  llvm::Module &module_;
  const clang::SourceManager &sources_;
  llvm::Type *int64_;
  llvm::Type *int32_;
  std::unordered_set<uint64_t> recorded_;
};

} // namespace

void recordAsmLocations(llvm::Module &module,
                        const clang::SourceManager &sources) {
  unsigned srcloc = module.getContext().getMDKindID("srcloc");
  Recorder recorder(module, sources);
  llvm::DenseMap<const llvm::MDNode *, llvm::MDNode *> rewritten;
  for (llvm::Function &function : module)
    for (llvm::Instruction &instruction : llvm::instructions(function)) {
      const llvm::MDNode *node = instruction.getMetadata(srcloc);
      if (!node)
        continue;
      auto [entry, fresh] = rewritten.try_emplace(node, nullptr);
      if (fresh)
        entry->second = recorder.rewrite(*node);
      instruction.setMetadata(srcloc, entry->second);
    }
}

std::unordered_map<uint64_t, AsmLocation>
asmLocations(const llvm::Module &module) {
  std::unordered_map<uint64_t, AsmLocation> locations;
  const llvm::NamedMDNode *table = module.getNamedMetadata(tableName);
  if (!table)
    return locations;
  for (const llvm::MDNode *entry : table->operands()) {
    auto integer = [&](unsigned i) {
      return llvm::mdconst::dyn_extract_or_null<llvm::ConstantInt>(
          entry->getOperand(i));
    };
    if (entry->getNumOperands() != 4)
      continue;
    auto *file = llvm::dyn_cast_or_null<llvm::MDString>(entry->getOperand(1));
    if (!integer(0) || !file || !integer(2) || !integer(3))
      continue;
    locations.try_emplace(
        integer(0)->getZExtValue(),
        AsmLocation{file->getString().str(),
                    static_cast<unsigned>(integer(2)->getZExtValue()),
                    static_cast<unsigned>(integer(3)->getZExtValue())});
  }
  return locations;
}

} // namespace trax::driver
