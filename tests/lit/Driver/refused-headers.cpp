// A standard header that needs what TRaX lacks is one error at the user's #include line that
// says why and what to use instead (never "file not found" or errors inside the library), for
// TRaX and --host builds alike; the same headers included by the library itself are fine.
// RUN: not trax-cc -fsyntax-only -DWHICH=1 %s 2>&1 | FileCheck %s --check-prefix=VECTOR
// RUN: not trax-cc -fsyntax-only -DWHICH=2 %s 2>&1 | FileCheck %s --check-prefix=STRING
// RUN: not trax-cc -fsyntax-only -DWHICH=3 %s 2>&1 | FileCheck %s --check-prefix=IOSTREAM
// RUN: not trax-cc -fsyntax-only -DWHICH=4 %s 2>&1 | FileCheck %s --check-prefix=THREAD
// RUN: not trax-cc -fsyntax-only -DWHICH=5 %s 2>&1 | FileCheck %s --check-prefix=EXCEPTION
// RUN: not trax-cc -fsyntax-only -DWHICH=6 %s 2>&1 | FileCheck %s --check-prefix=MEMORY
// RUN: not trax-cc -fsyntax-only -DWHICH=7 %s 2>&1 | FileCheck %s --check-prefix=BITS
// RUN: not trax-cc -fsyntax-only -DWHICH=8 %s 2>&1 | FileCheck %s --check-prefix=CHRONO
// RUN: not trax-cc -fsyntax-only -DWHICH=9 %s 2>&1 | FileCheck %s --check-prefix=GLMSTRING
// RUN: not trax-cc -O2 -DWHICH=1 %s -o %t 2>&1 | FileCheck %s --check-prefix=VECTOR
// RUN: not trax-cc --host -DWHICH=3 %s -o %t 2>&1 | FileCheck %s --check-prefix=IOSTREAM
// Every entry of the table, each one compile:
// RUN: %python %S/Inputs/every_refused_header.py trax-cc %trax_src/compiler/driver/RefusedHeaders.cpp %t.dir | FileCheck %s --check-prefix=EVERY
// EVERY: refused headers checked, 0 failures
// Allowed: <functional> includes parts of <memory> and <exception> internally.
// RUN: trax-cc -fsyntax-only -DWHICH=0 %s
// REQUIRES: trax-cc
#include <functional>
#include <utility>
#if WHICH == 1
#include <vector>
// VECTOR: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <vector> cannot be used in TRaX code: it allocates from a heap, which TRaX does not have; use std::array
// VECTOR-NOT: error:
// VECTOR: 1 error generated.
#elif WHICH == 2
#include <string>
// STRING: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <string> cannot be used in TRaX code: std::string allocates from a heap{{.*}}std::string_view
#elif WHICH == 3
#include <iostream>
// IOSTREAM: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <iostream> cannot be used in TRaX code: C++ streams{{.*}}use printf
// IOSTREAM-NOT: error:
#elif WHICH == 4
#include <thread>
// THREAD: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <thread> cannot be used in TRaX code: TRaX threads are the hardware's own{{.*}}atomicinc
#elif WHICH == 5
#include <exception>
// EXCEPTION: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <exception> cannot be used in TRaX code: TRaX has no exceptions
#elif WHICH == 6
#include <memory>
// MEMORY: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <memory> cannot be used in TRaX code: it allocates from a heap
#elif WHICH == 7
#include <bits/stdc++.h>
// BITS: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <bits/stdc++.h> cannot be used in TRaX code: <bits/stdc++.h> is GCC's internal header
#elif WHICH == 8
#include <chrono>
// CHRONO: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <chrono> cannot be used in TRaX code: TRaX has no wall clock
#elif WHICH == 9
#include <glm/gtx/string_cast.hpp>
// GLMSTRING: refused-headers.cpp:[[@LINE-1]]:10: fatal error: <glm/gtx/string_cast.hpp> cannot be used in TRaX code: glm::to_string builds a std::string
#endif

void trax_main() {}
