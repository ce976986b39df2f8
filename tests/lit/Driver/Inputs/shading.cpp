// Half of a two-file program (see ../multiple-files.cpp).
#include "trax.hpp"

float brightness(int pixel) { return 0.25f + 0.5f * trax::sin(0.01f * pixel); }
