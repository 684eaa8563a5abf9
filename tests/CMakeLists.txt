# Tests, grouped by what they need, each group a label: unit/ (`unit`: no GL, no files outside the repo), cli/
# (`cli`: the arsurf executable run end to end; those that draw are `render` too), render/ (`render`: OpenGL, golden
# images; `window`: a display), data/ (`data`: real clouds from ARSURF_DATA_DIR), bench/ (not tests).
# Without GL and the shared data: ctest -LE 'render|window|data'.
include(GoogleTest)

add_library(arsurf_test_support INTERFACE)
target_include_directories(arsurf_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(arsurf_test_support INTERFACE
  ARSURF_DATA_DIR_DEFAULT="${ARSURF_DATA_DIR}"
  ARSURF_BINARY_DIR="${CMAKE_BINARY_DIR}"
  ARSURF_CLI_PATH="$<TARGET_FILE:arsurf>")
target_link_libraries(arsurf_test_support INTERFACE GTest::gtest GTest::gtest_main arsurf::core)

# arsurf_test(NAME SOURCES ... LIBS ... [LABELS label] [TIMEOUT s]): one gtest executable, its tests discovered,
# with at most one label of its own. A folder's label is its directory property LABELS (unit/: unit, cli/: cli,
# render/: render, data/: data), which ctest gives every test of the folder and its subfolders: gtest_discover_tests
# cannot pass a property holding a list (it splits "cli;render" into a label and a property name).
function(arsurf_test name)
  cmake_parse_arguments(T "" "TIMEOUT;LABELS" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE arsurf_test_support ${T_LIBS})
  arsurf_warnings(${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set(props TIMEOUT ${T_TIMEOUT})
  if(T_LABELS)
    list(APPEND props LABELS ${T_LABELS})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${props})
endfunction()

# Golden-image comparison for the render tests (reads and writes PNG through arsurf_io).
add_library(arsurf_golden_support STATIC support/arsurf_test/golden.cpp)
target_link_libraries(arsurf_golden_support PUBLIC arsurf_test_support arsurf::io arsurf::render)
target_compile_definitions(arsurf_golden_support PUBLIC ARSURF_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
arsurf_warnings(arsurf_golden_support)

foreach(dir unit cli clients render data bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
