# trax-cc: the compiler driver (sources in compiler/driver). The clang front end runs in
# process through libclang-cpp; the TRaX backend is loaded at run time (libTRaX.so), so the
# driver builds and its front-end tests run before the backend exists.
find_package(Clang REQUIRED CONFIG HINTS ${LLVM_LIBRARY_DIR}/cmake/clang)
set(driver_dir ${CMAKE_SOURCE_DIR}/compiler/driver)
add_executable(trax-cc
  ${driver_dir}/TraxCC.cpp
  ${driver_dir}/Options.cpp
  ${driver_dir}/Toolchain.cpp
  ${driver_dir}/FrontEnd.cpp
  ${driver_dir}/RefusedHeaders.cpp
  ${driver_dir}/TraxRules.cpp
  ${driver_dir}/Retarget.cpp
  ${driver_dir}/MathCalls.cpp
  ${driver_dir}/WholeProgram.cpp
  ${driver_dir}/Optimize.cpp
  ${driver_dir}/SlotMask.cpp
  ${driver_dir}/Backend.cpp
  ${driver_dir}/AsmLocations.cpp
  ${driver_dir}/HostBuild.cpp
  ${driver_dir}/HostGlobals.cpp
  ${driver_dir}/GlobalConstructors.cpp
  # Build integration (issue 15 item 5): -MD & co, -E, -save-temps, -mllvm, link
  # errors that name the sources.
  ${driver_dir}/DependencyFile.cpp
  ${driver_dir}/InvocationCapture.cpp
  ${driver_dir}/Preprocess.cpp
  ${driver_dir}/LLVMOptions.cpp
  ${driver_dir}/ReferenceOrigins.cpp)
target_include_directories(trax-cc PRIVATE ${driver_dir} ${CMAKE_SOURCE_DIR}/runtime/include)
target_include_directories(trax-cc SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
separate_arguments(trax_cc_llvm_defs NATIVE_COMMAND ${LLVM_DEFINITIONS})
target_compile_definitions(trax-cc PRIVATE ${trax_cc_llvm_defs}
  TRAX_SOURCE_RUNTIME_INCLUDE="${CMAKE_SOURCE_DIR}/runtime/include"
  TRAX_CLANG_RESOURCE_DIR="${LLVM_LIBRARY_DIR}/clang/${LLVM_VERSION_MAJOR}"
  TRAX_CLANG_EXECUTABLE="${LLVM_TOOLS_BINARY_DIR}/clang"
  TRAX_LIBCXX_INCLUDE="${TRAX_LIBCXX_INCLUDE}"
  TRAX_C_LIBRARY_INCLUDE="${TRAX_C_LIBRARY_INCLUDE}"
  TRAX_BUILD_GLM_INCLUDE="${TRAX_GLM_INCLUDE}")
# Debian's LLVM is built without exceptions and with RTTI.
target_compile_options(trax-cc PRIVATE -fno-exceptions)
target_link_libraries(trax-cc PRIVATE clang-cpp LLVM)
# Export symbols so that libTRaX.so, loaded at run time, shares this process's LLVM.
set_target_properties(trax-cc PROPERTIES ENABLE_EXPORTS ON)
install(TARGETS trax-cc RUNTIME DESTINATION bin)
