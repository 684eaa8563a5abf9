# The arsurf executable: the command line (and, later, the viewer). No algorithms here.
add_executable(arsurf main.cpp)
target_link_libraries(arsurf PRIVATE arsurf::core)
arsurf_warnings(arsurf)
