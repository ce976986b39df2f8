# A student's project whose shading lives in a header: editing only the header must rebuild
# the program (trax-cc -MD and DEPFILE in trax_add_executable); see cmake_depfile_test.sh.
cmake_minimum_required(VERSION 3.25)
project(StudentHeaders LANGUAGES NONE)
find_package(TRaX REQUIRED)
trax_add_executable(shade SOURCES main.cpp OPTIONS -I${CMAKE_CURRENT_SOURCE_DIR}/include
  HOST ${STUDENT_NO_TRAX})
