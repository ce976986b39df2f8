// Included by picolibc's math.h after its declarations (TRaX builds): ends the
// renaming of picolibc's BSD infinity()/infinityf() that our math.h started
// (see there), then picolibc's own machine header.
#undef infinity
#undef infinityf
#include_next <machine/math.h>
