# Scene library tests: simtrax layout compatibility on the Cornell box, BVH validity,
# slot-mask skipping, bad input files.
set(TRAX_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Read-only shared test data (scenes/cornell)")
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(TBB REQUIRED)

add_executable(trax_scene_tests
  BadSceneFilesTest.cpp
  BvhTest.cpp
  CornellLayoutTest.cpp
  SampleCornellTest.cpp
  SlotMaskTest.cpp
  TablesTest.cpp
  TextureTest.cpp)
target_link_libraries(trax_scene_tests PRIVATE trax_scene GTest::gtest_main
                      PkgConfig::OpenImageIO TBB::tbb)
target_compile_definitions(trax_scene_tests PRIVATE
  TRAX_CORNELL_DIR="${TRAX_SHARED_DIR}/scenes/cornell"
  TRAX_SAMPLE_CORNELL_DIR="${CMAKE_SOURCE_DIR}/samples/cornell")
gtest_discover_tests(trax_scene_tests DISCOVERY_TIMEOUT 30)

# trax-sim's scene options end to end, on the mandelbrot demo program (no .trax.slots, so
# every part is built).
if(TARGET trax-sim AND TARGET trax-mkdemo)
  set(demo ${CMAKE_CURRENT_BINARY_DIR}/scene-demo.elf)
  set(sample ${CMAKE_SOURCE_DIR}/samples/cornell)
  add_test(NAME scene.trax-sim.explain-layout
    COMMAND sh -c "$<TARGET_FILE:trax-mkdemo> -o ${demo} && $<TARGET_FILE:trax-sim> ${demo} \
      --model ${sample}/cornell.obj --view-file ${sample}/cornell.view \
      --light-file ${sample}/cornell.light --width 16 --height 8 --explain-layout")
  set_tests_properties(scene.trax-sim.explain-layout PROPERTIES PASS_REGULAR_EXPRESSION
    "frame buffer +built +41 +384.*BVH nodes +built.*triangles +built +[0-9]+ +352.*camera +built.*Hammersley table +built")
  add_test(NAME scene.trax-sim.runs-with-scene
    COMMAND sh -c "$<TARGET_FILE:trax-mkdemo> -o ${demo}.run && $<TARGET_FILE:trax-sim> \
      ${demo}.run --tms 1 --tps 2 --width 8 --height 8 --model ${sample}/cornell.obj \
      --view-file ${sample}/cornell.view")
  set_tests_properties(scene.trax-sim.runs-with-scene PROPERTIES PASS_REGULAR_EXPRESSION
    "32 triangles, 5 materials")
  # A program whose .trax.slots says it reads XRES, YRES, START_FB, START_SCENE, START_CAMERA
  # and START_LIGHT: no z-buffer, materials, tables, normals or texture coordinates.
  if(EXISTS ${TRAX_LLVM_TOOLS_DIR}/llvm-objcopy)
    add_test(NAME scene.trax-sim.slot-mask
      COMMAND sh -c "$<TARGET_FILE:trax-mkdemo> -o ${demo}.nomask && \
        ${Python3_EXECUTABLE} -c 'import struct,sys; sys.stdout.buffer.write(struct.pack(\"<Q\", 0x1592))' > ${demo}.mask && \
        ${TRAX_LLVM_TOOLS_DIR}/llvm-objcopy --add-section .trax.slots=${demo}.mask ${demo}.nomask ${demo}.mask.elf && \
        $<TARGET_FILE:trax-sim> ${demo}.mask.elf --model ${sample}/cornell.obj \
        --view-file ${sample}/cornell.view --width 16 --height 8 --explain-layout")
    set_tests_properties(scene.trax-sim.slot-mask PROPERTIES PASS_REGULAR_EXPRESSION
      "z-buffer \\(START_ZBUFFER not read\\) +skipped.*materials \\(START_MATLS not read\\) +skipped.*BVH nodes +built.*camera +built.*light position +built.*Hammersley table \\(START_HAMMERSLEY not read\\) +skipped")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad-face.obj "v 0 0 0\nv 1 0 0\nf 1 2 3\n")
  add_test(NAME scene.trax-sim.bad-model
    COMMAND sh -c "$<TARGET_FILE:trax-mkdemo> -o ${demo}.bad && $<TARGET_FILE:trax-sim> \
      ${demo}.bad --model ${CMAKE_CURRENT_BINARY_DIR}/bad-face.obj; echo \"exit status $?\"")
  set_tests_properties(scene.trax-sim.bad-model PROPERTIES PASS_REGULAR_EXPRESSION
    "bad-face.obj:3: vertex index 3 is out of range.*exit status 2")
endif()

# Layout compatibility seen from a TRaX program: programs/layout_walk.cpp, built with trax-cc,
# prints every header slot and structure of the Cornell box; check_layout_walk.py compares it
# with values it works out itself from the scene files. Run on trax-sim and as the --host
# build, whose outputs must also be identical.
if(TARGET trax-cc AND TARGET trax_host AND EXISTS ${TRAX_SHARED_DIR}/scenes/cornell)
  include(${CMAKE_SOURCE_DIR}/cmake/TRaXFunctions.cmake)
  set(TRAX_CC $<TARGET_FILE:trax-cc>)
  set(TRAX_CC_DEPENDS trax-cc trax_runtime trax_host)
  set(walk_no_trax NO_TRAX)
  if(TARGET TRaX AND TARGET trax-ld AND TARGET trax-sim)
    list(APPEND TRAX_CC_DEPENDS TRaX trax-ld)
    set(walk_no_trax)
  endif()
  trax_add_executable(scene_layout_walk SOURCES programs/layout_walk.cpp HOST ${walk_no_trax})
  set(cornell ${TRAX_SHARED_DIR}/scenes/cornell)
  set(scene_args --tms 1 --tps 1 --width 8 --height 4 --model ${cornell}/CornellBox.obj
    --view-file ${cornell}/cornell.view --light-file ${cornell}/cornell.light)
  string(JOIN " " scene_args ${scene_args})
  set(check ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layout_walk.py
    --scene ${cornell} --width 8 --height 4)
  string(JOIN " " check ${check})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/layout-walk)
  add_test(NAME scene.layout-walk.host
    COMMAND sh -c "$<TARGET_PROPERTY:scene_layout_walk-host,TRAX_OUTPUT> ${scene_args} \\
      > ${out}.host.txt && ${check} --output ${out}.host.txt")
  if(NOT walk_no_trax)
    add_test(NAME scene.layout-walk.trax-sim
      COMMAND sh -c "$<TARGET_FILE:trax-sim> $<TARGET_PROPERTY:scene_layout_walk,TRAX_OUTPUT> \\
        ${scene_args} -q > ${out}.sim.txt && ${check} --output ${out}.sim.txt && \\
        $<TARGET_PROPERTY:scene_layout_walk-host,TRAX_OUTPUT> ${scene_args} > ${out}.cmp.txt \\
        && cmp ${out}.sim.txt ${out}.cmp.txt")
  endif()
endif()
