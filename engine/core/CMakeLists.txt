# arsurf_core: plain values (Cloud, Surface, parameters, Result), seeded RNG and geometry. Eigen only.
arsurf_module(core
  SOURCES src/geometry.cpp src/limits.cpp src/memory.cpp src/mesh.cpp src/param_table.cpp src/params.cpp src/parse.cpp src/rng.cpp src/surface.cpp
  PUBLIC Eigen3::Eigen)
target_compile_definitions(arsurf_core PUBLIC ARSURF_VERSION="${PROJECT_VERSION}")
