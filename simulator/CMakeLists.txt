# The memory-image library is shared by trax-sim and by --host programs.
add_library(trax_memory INTERFACE)
target_include_directories(trax_memory INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/memory/include ${CMAKE_SOURCE_DIR}/runtime/include)

# The `print` formatter, standalone so that --host programs print the same bytes.
add_library(trax_format STATIC format/Format.cpp)
target_include_directories(trax_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/format/include)
set_target_properties(trax_format PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Decoding, encoding and disassembly, generated from docs/isa.csv.
add_library(trax_isa STATIC isa/Isa.cpp isa/Disassembler.cpp)
target_include_directories(trax_isa PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/isa/include)
target_link_libraries(trax_isa PUBLIC trax_isa_headers)
set_target_properties(trax_isa PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Scene loading, BVH and simtrax's global-memory layout (trax_scene).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scene/CMakeLists.txt)
  add_subdirectory(scene)
endif()

# The functional simulator: loader, decoder, interpreters, machine; and the program builder.
add_library(trax_sim STATIC
  sim/Program.cpp sim/FloatOps.cpp sim/Interpreter.cpp sim/Step.cpp sim/Machine.cpp
  sim/ProgramBuilder.cpp sim/DemoPrograms.cpp sim/HostMemory.cpp)
target_include_directories(trax_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sim/include)
target_link_libraries(trax_sim PUBLIC trax_isa trax_format trax_memory Threads::Threads)

# Source locations from DWARF for fault reports (trax_debuginfo; libLLVM's reader).
add_subdirectory(debuginfo)

# The cycle-level model (trax_timing, docs/timing.md).
add_subdirectory(timing)

find_package(CLI11 CONFIG QUIET)
find_package(nlohmann_json REQUIRED)
# OpenImageIO's CMake package names /usr/include/opencv4, which Debian does not install
# without OpenCV: use the library directly.
find_library(TRAX_OIIO_LIBRARY OpenImageIO REQUIRED)
find_library(TRAX_OIIO_UTIL_LIBRARY OpenImageIO_Util REQUIRED)
# The source-level profiler (trax_profile, trax-sim --profile, docs/profiler.md).
add_subdirectory(profile)

# trax-sim --debug (trax_debugger, docs/debugger.md).
add_subdirectory(debugger)

add_executable(trax-sim tools/trax-sim/main.cpp tools/trax-sim/Options.cpp
  tools/trax-sim/ImageOutput.cpp tools/trax-sim/Report.cpp tools/trax-sim/SceneCli.cpp)
target_link_libraries(trax-sim PRIVATE trax_sim trax_debuginfo trax_debugger trax_timing_cli trax_scene nlohmann_json::nlohmann_json ${TRAX_OIIO_LIBRARY} ${TRAX_OIIO_UTIL_LIBRARY})
target_link_libraries(trax-sim PRIVATE trax_profile)

add_executable(trax-mkdemo tools/trax-mkdemo/main.cpp)
target_link_libraries(trax-mkdemo PRIVATE trax_sim)
