# Small tools of the project: make_assets writes assets/*.glb from the models built in code.
add_executable(make_assets make_assets.cpp)
target_link_libraries(make_assets PRIVATE arsurf::io arsurf::scene)
arsurf_warnings(make_assets)
