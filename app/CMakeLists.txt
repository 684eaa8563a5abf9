# The arsurf executable: the command line (and, later, the viewer). No algorithms here.
add_executable(arsurf main.cpp input.cpp detect_command.cpp eval_command.cpp render_command.cpp)
target_link_libraries(arsurf PRIVATE arsurf::core arsurf::io arsurf::segment arsurf::scene arsurf::eval arsurf::render CLI11::CLI11)
arsurf_warnings(arsurf)
