# Scene loading (OBJ/MTL, .view, .light), the BVH builder and simtrax's global-memory layout;
# shared by trax-sim and by trax-cc --host programs.
find_package(TBB REQUIRED)
find_package(tinyobjloader REQUIRED)
# Debian's OpenImageIO CMake package names /usr/include/opencv4 even without OpenCV
# installed, which breaks the configure; its pkg-config file does not.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(trax_scene STATIC
  src/Bvh.cpp
  src/BvhTraversal.cpp
  src/ObjLoader.cpp
  src/ObjText.cpp
  src/SceneMemory.cpp
  src/Tables.cpp
  src/TextureLoader.cpp
  src/ViewFile.cpp)
target_include_directories(trax_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trax_scene PUBLIC trax_memory PRIVATE TBB::tbb PkgConfig::OpenImageIO
                      tinyobjloader::tinyobjloader)
set_target_properties(trax_scene PROPERTIES POSITION_INDEPENDENT_CODE ON)
