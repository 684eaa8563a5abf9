# arsurf_nav: navigation over the real surfaces (docs/method.md §7) — a Szudzik-keyed voxel hash, randomized Hough
# normals per voxel, walkable voxels and their graph, A* and D* Lite. Depends on core only (no PCL).
arsurf_module(nav
  SOURCES src/szudzik.cpp src/voxels.cpp src/hough.cpp src/navmap.cpp src/navigation.cpp src/display.cpp
  PUBLIC arsurf::core)
