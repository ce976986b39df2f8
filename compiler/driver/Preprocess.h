// -E (and -save-temps' .ii files): clang's preprocessor alone, on the
// invocation the TRaX front end uses for the source (InvocationCapture.h).
#pragma once

#include "InvocationCapture.h"
#include "Options.h"

#include <string>

namespace trax::driver {

// Writes the preprocessed source to `output` ("-": standard output), with -E's
// -P/-dM/-dD/-C from `options`. The invocation's dependency file is written too
// only with `writeDependencies`. False after clang's diagnostics.
bool preprocess(const CapturedInvocation &captured, const Options &options,
                const std::string &output, bool writeDependencies);

} // namespace trax::driver
