// The standard headers TRaX code cannot use (they need a heap, threads,
// exceptions, files, locales or a clock): including one from the user's code is
// one fatal error at the user's #include line that says why and what to use
// instead, rather than "file not found" or errors deep inside the library.
#pragma once

#include <clang/Frontend/CompilerInstance.h>

#include <optional>
#include <string_view>

namespace trax::driver {

// Why `name` (as written between <> or "") cannot be used, and what to use
// instead; nullopt for headers TRaX code may include.
std::optional<std::string_view> refusedHeaderReason(std::string_view name);

// Installs the check on the compiler's preprocessor (call once the preprocessor
// exists, e.g. from an action's CreateASTConsumer).
void checkRefusedHeaders(clang::CompilerInstance &compiler);

} // namespace trax::driver
