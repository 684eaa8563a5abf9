# arsurf: surface detection for augmented reality on 3-D point clouds. Options, packages, subdirectories; no sources.
cmake_minimum_required(VERSION 3.25)
project(arsurf VERSION 0.1.0 LANGUAGES C CXX)  # C: VTK (behind PCL) looks for MPI_C

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ARSURF_BUILD_TESTS "Build the unit, data and render tests" ON)
option(ARSURF_BUILD_BENCH "Build the benchmarks (tests/bench)" ON)
set(ARSURF_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of third-party test clouds (MANIFEST.md); tests that need it skip when it is absent. ARSURF_DATA overrides it at run time.")

# AddressSanitizer + UndefinedBehaviorSanitizer over everything the project compiles (a separate build tree:
# scripts/test-sanitized). Any undefined behaviour aborts the test that hits it, rather than printing and going on.
option(ARSURF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets for the readers and the detector (tests/fuzz; clang only). Implies the sanitizers, and
# instruments every library for coverage.
option(ARSURF_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(ARSURF_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ARSURF_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  set(ARSURF_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ARSURF_SANITIZE)
  # -Wno-maybe-uninitialized: GCC 12 at -O1 with ASan reports std::function and std::regex internals falsely.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
  # Eigen assumes malloc is not 16-byte aligned under ASan and switches to its own aligned allocator, while PCL's
  # libraries (not instrumented) free with plain free(): memory from one freed by the other is a bad free. glibc's
  # and ASan's malloc both align to 16 on x86-64, so the ordinary assumption holds and both sides agree on it.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(ArsurfTarget)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
pkg_check_modules(JPEG REQUIRED IMPORTED_TARGET libjpeg)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)        # image decoding (and tinygltf's images)
find_package(TinyGLTF REQUIRED)                            # glTF models (header-only)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # headless rendering
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)     # the window
# PCL: only the components the engine links; its headers stay in the .cpp files that need them (PRIVATE).
find_package(PCL 1.13 REQUIRED COMPONENTS common io octree kdtree search features segmentation sample_consensus)

add_subdirectory(engine)
if(ARSURF_FUZZ)  # the fuzz targets need the engine only
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(app)
add_subdirectory(tools)

if(ARSURF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
