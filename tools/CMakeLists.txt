# Small tools of the project: make_assets writes assets/*.glb from the models built in code; arsurf_scene_dump writes
# a built-in scene's colours, labels and depth as PPM images, to look at the scenes while developing them.
add_executable(make_assets make_assets.cpp)
target_link_libraries(make_assets PRIVATE arsurf::io arsurf::scene)
arsurf_warnings(make_assets)

add_executable(arsurf_scene_dump scene_dump.cpp)
target_link_libraries(arsurf_scene_dump PRIVATE arsurf::scene)
arsurf_warnings(arsurf_scene_dump)
