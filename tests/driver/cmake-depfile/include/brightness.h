// Edited by cmake_depfile_test.sh (the value 1 becomes 2).
#pragma once
inline int brightness() { return 1; }
