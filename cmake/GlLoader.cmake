# arsurf_glad: an OpenGL 3.3 core loader generated at build time by Debian's python3-glad from the Khronos registry
# it bundles (--reproducible: nothing is downloaded). gladLoadGL() takes the context's own getProcAddress, so the
# same binary draws in a GLFW window and in an OSMesa context.
find_program(GLAD_EXECUTABLE glad REQUIRED DOC "python3-glad's generator")
set(_glad_dir ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${_glad_dir}/include/glad/gl.h ${_glad_dir}/src/gl.c
  COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --extensions "" --reproducible --out-path ${_glad_dir} c
  COMMENT "Generating the OpenGL 3.3 core loader (glad)"
  VERBATIM)
add_library(arsurf_glad STATIC ${_glad_dir}/src/gl.c ${_glad_dir}/include/glad/gl.h)
target_include_directories(arsurf_glad SYSTEM PUBLIC ${_glad_dir}/include)
set_target_properties(arsurf_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
