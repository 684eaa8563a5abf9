# Unit tests, one folder per engine module (no GL; no files outside the repository), every one labelled `unit`.
# The command line's end-to-end tests are in ../cli.
set_property(DIRECTORY PROPERTY LABELS unit)
foreach(module core io segment scene eval ar nav render app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
