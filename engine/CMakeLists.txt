# The engine: one static library per module. The link graph is the architecture:
#   core <- io, segment, scene, eval, ar, nav <- render <- app
foreach(module core io segment scene eval ar nav render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
