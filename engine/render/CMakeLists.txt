# arsurf_render: the only GL code. The camera, palettes and layer geometry are GL-free; the renderer draws into its
# own framebuffer in whatever context is current (a GLFW window, or OSMesa through headless_context.cpp, the one
# file that includes GL/osmesa.h). Shaders (shaders/) and the legend's font are embedded at build time.
include(GlLoader)
include(EmbedFiles)

file(GLOB ARSURF_SHADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.vert ${CMAKE_SOURCE_DIR}/shaders/*.geom
                                           ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(_shaders_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
arsurf_embed_text(OUTPUT ${_shaders_cpp} NAMESPACE arsurf::render::shaders FILES ${ARSURF_SHADERS})

set(ARSURF_FONT_FILE /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf CACHE FILEPATH
    "TrueType font embedded for the renderer's legends (Debian: fonts-dejavu-core)")
if(NOT EXISTS ${ARSURF_FONT_FILE})
  message(FATAL_ERROR "ARSURF_FONT_FILE ${ARSURF_FONT_FILE} not found: install fonts-dejavu-core (scripts/install-deps)")
endif()

arsurf_module(render
  SOURCES src/camera.cpp src/palette.cpp src/view.cpp src/layers.cpp src/font.cpp src/font_data.cpp src/image_diff.cpp
          src/picking.cpp src/gl_util.cpp src/renderer.cpp src/renderer_sync.cpp src/renderer_overlay.cpp
          src/headless_context.cpp ${_shaders_cpp}
  PUBLIC arsurf::core arsurf::segment
  PRIVATE arsurf_glad PkgConfig::OSMESA stb)
target_include_directories(arsurf_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(arsurf_render PRIVATE ARSURF_FONT_FILE="${ARSURF_FONT_FILE}")
set_source_files_properties(src/font_data.cpp PROPERTIES OBJECT_DEPENDS ${ARSURF_FONT_FILE})
