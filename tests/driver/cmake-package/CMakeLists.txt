# A student's project: builds its program with the installed TRaX package.
cmake_minimum_required(VERSION 3.25)
project(StudentRayTracer LANGUAGES NONE)
find_package(TRaX REQUIRED)
trax_add_executable(raytracer SOURCES raytracer.cpp HOST ${STUDENT_NO_TRAX})
