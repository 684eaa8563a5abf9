# arsurf_render: drawing the scene. So far the GL-free camera; the OpenGL renderer joins it here.
arsurf_module(render
  SOURCES src/camera.cpp
  PUBLIC arsurf::core)
