// trax-sim's scene options (simtrax spelling): --model, --view-file,
// --light-file, --ray-depth,
// --num-samples, --epsilon, --far-value, --background, --no-scene,
// --explain-layout. They add an image part that builds simtrax's global-memory
// layout with the scene library, limited to the header slots the program reads
// (.trax.slots).
#pragma once

#include "Options.h"

namespace trax::simtool {

void addSceneOptions(CLI::App &app, Options &options);

} // namespace trax::simtool
