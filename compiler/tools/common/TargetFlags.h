//===-- TargetFlags.h - -mcpu / -mattr checked against TRaX -----*- C++ -*-===//
//
// LLVM only warns about a processor or feature it does not know ("... is not a
// recognized feature for this target (ignoring feature)") and goes on, so a
// misspelt -mattr=+fam would silently build for a chip without FMA. The TRaX
// tools make it an error instead.
//
//===----------------------------------------------------------------------===//

#ifndef TRAX_TOOLS_TARGETFLAGS_H
#define TRAX_TOOLS_TARGETFLAGS_H

#include "llvm/ADT/STLExtras.h"
#include "llvm/ADT/SmallVector.h"
#include "llvm/ADT/StringRef.h"
#include "llvm/MC/MCSubtargetInfo.h"
#include "llvm/MC/TargetRegistry.h"

#include <memory>
#include <optional>
#include <string>

namespace trax::tools {

/// An error message when CPU or a feature of Features (comma-separated,
/// each +name or -name) is not the TRaX target's; nothing when all are.
inline std::optional<std::string> checkTargetFlags(const llvm::Target &T,
                                                   llvm::StringRef Triple,
                                                   llvm::StringRef CPU,
                                                   llvm::StringRef Features) {
  // No CPU and no features: creating it prints no warning.
  std::unique_ptr<llvm::MCSubtargetInfo> STI(
      T.createMCSubtargetInfo(Triple, "", ""));
  if (!STI)
    return "the TRaX target description is incomplete";
  auto Known = [](auto Table) {
    std::string Names;
    for (const auto &Entry : Table)
      Names += (Names.empty() ? "" : ", ") + std::string(Entry.Key);
    return Names;
  };
  if (!CPU.empty() && !STI->isCPUStringValid(CPU))
    return "unknown processor '" + CPU.str() + "' (TRaX has " +
           Known(STI->getAllProcessorDescriptions()) + ")";
  llvm::SmallVector<llvm::StringRef, 4> Parts;
  Features.split(Parts, ',', -1, /*KeepEmpty=*/false);
  for (llvm::StringRef Feature : Parts) {
    llvm::StringRef Name = Feature.trim();
    if (!Name.consume_front("+"))
      Name.consume_front("-");
    if (llvm::none_of(STI->getAllProcessorFeatures(),
                      [&](const llvm::SubtargetFeatureKV &KV) {
                        return Name == KV.Key;
                      }))
      return "unknown target feature '" + Feature.trim().str() +
             "' (TRaX has " + Known(STI->getAllProcessorFeatures()) + ")";
  }
  return std::nullopt;
}

} // namespace trax::tools

#endif
