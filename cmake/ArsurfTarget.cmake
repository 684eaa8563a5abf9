# arsurf_module(NAME ...): a library target per engine module, with the project's warnings and include layout.
#   engine/<module>/include/arsurf/<module>/*.h is the public interface, engine/<module>/src/*.cpp the implementation.
function(arsurf_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
                                           -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion)
endfunction()

function(arsurf_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(arsurf_${name} STATIC ${M_SOURCES})
  add_library(arsurf::${name} ALIAS arsurf_${name})
  target_include_directories(arsurf_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(arsurf_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  arsurf_warnings(arsurf_${name})
endfunction()

# PCL as a PRIVATE dependency: its include directories and definitions stay inside the module's .cpp files.
function(arsurf_use_pcl target)
  target_include_directories(${target} SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(${target} PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(${target} PRIVATE ${PCL_LIBRARIES})
endfunction()
