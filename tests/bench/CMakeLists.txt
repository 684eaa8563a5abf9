# arsurf_bench: the README's speed table (ours vs PCL's VCCS+LCCP, OrganizedMultiPlane, RegionGrowing). Not a test.
if(NOT ARSURF_BUILD_BENCH)
  return()
endif()

# The methods (ours and PCL's), compiled once for both benchmarks that run them. PCL is included by
# pcl_methods.cpp alone; the rest compiles without PCL's include paths' weight.
add_library(arsurf_bench_methods STATIC bench_method.cpp pcl_methods.cpp)
target_link_libraries(arsurf_bench_methods PUBLIC arsurf::core arsurf::segment)
arsurf_use_pcl(arsurf_bench_methods)
arsurf_warnings(arsurf_bench_methods)

# The clouds, the isolated runs and the report, shared by arsurf_bench and arsurf_type_bench.
add_library(arsurf_bench_report STATIC bench_clouds.cpp isolated_run.cpp bench_report.cpp)
target_link_libraries(arsurf_bench_report PUBLIC arsurf_bench_methods arsurf::core arsurf::segment arsurf::io
                                                 arsurf::scene arsurf::eval)
target_compile_definitions(arsurf_bench_report PRIVATE ARSURF_BENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
arsurf_use_pcl(arsurf_bench_report)
arsurf_warnings(arsurf_bench_report)

add_executable(arsurf_bench bench_main.cpp)
target_link_libraries(arsurf_bench PRIVATE arsurf_bench_report CLI11::CLI11)
target_compile_definitions(arsurf_bench PRIVATE ARSURF_DATA_DIR_DEFAULT="${ARSURF_DATA_DIR}")
arsurf_warnings(arsurf_bench)

# arsurf_type_bench: what each surface is, arsurf against CGAL's Efficient RANSAC on the built-in scenes (Debian's
# libcgal-dev, header-only; cgal_ransac.cpp is the only file that includes it). Not a test.
find_package(CGAL 5 REQUIRED)
add_executable(arsurf_type_bench type_bench.cpp cgal_ransac.cpp)
target_link_libraries(arsurf_type_bench PRIVATE arsurf_bench_report CGAL::CGAL CLI11::CLI11)
target_include_directories(arsurf_type_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
arsurf_warnings(arsurf_type_bench)
# GCC 12 warns of a null dereference inside CGAL's own cost function (a vector resize it inlines), not in our code.
set_source_files_properties(cgal_ransac.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)

# arsurf_render_bench: the renderer's frame and upload times (Google Benchmark). Not a test.
find_package(benchmark REQUIRED)
add_executable(arsurf_render_bench render_bench.cpp)
target_link_libraries(arsurf_render_bench PRIVATE arsurf::render arsurf::scene arsurf::segment arsurf_glad
                                                  benchmark::benchmark)
arsurf_warnings(arsurf_render_bench)

# arsurf_nav_bench: voxelization and Hough normals per frame against PCL's VoxelGrid and PCA normals; D* Lite
# re-planning against A* from scratch on a 100k-voxel floor (Google Benchmark). Not a test.
add_executable(arsurf_nav_bench nav_bench.cpp)
target_link_libraries(arsurf_nav_bench PRIVATE arsurf::nav arsurf::io arsurf::scene benchmark::benchmark)
target_compile_definitions(arsurf_nav_bench PRIVATE ARSURF_DATA_DIR_DEFAULT="${ARSURF_DATA_DIR}")
arsurf_use_pcl(arsurf_nav_bench)
arsurf_warnings(arsurf_nav_bench)

# arsurf_live_bench: sustained frame rates on 640×480 sequences, ours (detection + tracking) against PCL's
# OrganizedMultiPlane and VCCS+LCCP per frame, and the live session end to end. Not a test.
add_executable(arsurf_live_bench live_bench.cpp)
target_link_libraries(arsurf_live_bench PRIVATE arsurf_bench_methods arsurf_live CLI11::CLI11)
target_compile_definitions(arsurf_live_bench PRIVATE ARSURF_DATA_DIR_DEFAULT="${ARSURF_DATA_DIR}")
arsurf_warnings(arsurf_live_bench)

# arsurf_score: detection quality over whole sets with ground truth (mOSD learn and test, the built-in scenes), each
# supervoxel builder at default parameters — the README's quality tables. Not a test.
add_executable(arsurf_score score_main.cpp)
target_link_libraries(arsurf_score PRIVATE arsurf::core arsurf::segment arsurf::io arsurf::scene arsurf::eval
                                           CLI11::CLI11)
target_compile_definitions(arsurf_score PRIVATE ARSURF_DATA_DIR_DEFAULT="${ARSURF_DATA_DIR}")
arsurf_warnings(arsurf_score)
