# arsurf_segment: supervoxels (VCCS adapter), seeds and growing, refinement, curvature, the staged pipeline.
arsurf_module(segment
  SOURCES src/supervoxel_graph.cpp src/vccs_supervoxels.cpp src/fast_supervoxels.cpp src/octree_supervoxels.cpp
          src/fast_common.cpp src/noise.cpp src/growing.cpp src/refinement.cpp
          src/description.cpp src/primitives.cpp src/kinds.cpp src/boundary.cpp src/pipeline.cpp src/edits.cpp src/tracking.cpp
  PUBLIC arsurf::core)
arsurf_use_pcl(arsurf_segment)
# description.cpp splits its per-point pass over DescribeParams::threads.
find_package(Threads REQUIRED)
target_link_libraries(arsurf_segment PRIVATE Threads::Threads)
