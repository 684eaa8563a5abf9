# Tests on real third-party clouds from ARSURF_DATA_DIR (../shared/data); each skips, saying so, when it is absent.
foreach(module io segment eval nav)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
