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
  SlotMaskTest.cpp
  TablesTest.cpp
  TextureTest.cpp)
target_link_libraries(trax_scene_tests PRIVATE trax_scene GTest::gtest_main
                      PkgConfig::OpenImageIO TBB::tbb)
target_compile_definitions(trax_scene_tests PRIVATE
  TRAX_CORNELL_DIR="${TRAX_SHARED_DIR}/scenes/cornell")
gtest_discover_tests(trax_scene_tests DISCOVERY_TIMEOUT 30)
