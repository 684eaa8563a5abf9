# The arsurf executable: the command line and the viewer. No algorithms here.

# Dear ImGui's OpenGL3 backend, compiled from the source Debian's libimgui-dev ships, with arsurf's GL loader
# (libimgui.a's own copy loads GL itself, which fails inside an OSMesa context). Third-party code: no -W flags.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKEND_SOURCE /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp CACHE FILEPATH
    "Dear ImGui's OpenGL3 backend source (Debian: libimgui-dev)")
add_library(arsurf_imgui_gl STATIC ${IMGUI_BACKEND_SOURCE})
target_include_directories(arsurf_imgui_gl SYSTEM PUBLIC /usr/include/imgui/backends)
target_compile_definitions(arsurf_imgui_gl PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(arsurf_imgui_gl PRIVATE -include glad/gl.h)
target_link_libraries(arsurf_imgui_gl PUBLIC PkgConfig::IMGUI arsurf_glad)

# What the front ends share, each in the library of its own: opening an input (a built-in scene, a file, an AR
# model), and following a live stream (recordings, the built-in walk, a depth camera). No GL in either.
add_library(arsurf_input STATIC input.cpp)
target_include_directories(arsurf_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arsurf_input PUBLIC arsurf::core arsurf::io arsurf::scene)
arsurf_warnings(arsurf_input)

# The AR scene as the front ends export it: the .glb in glTF's frame (ar_scene.h).
add_library(arsurf_ar_scene STATIC ar_scene.cpp)
target_include_directories(arsurf_ar_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(arsurf_ar_scene PUBLIC arsurf::core arsurf::io arsurf::segment arsurf::ar)
arsurf_warnings(arsurf_ar_scene)

find_package(Threads REQUIRED)
add_library(arsurf_live STATIC live/frame_source.cpp live/live_session.cpp)
target_link_libraries(arsurf_live PUBLIC arsurf_input arsurf::segment Threads::Threads)
arsurf_warnings(arsurf_live)

# The viewer's document, without a window, ImGui or GL calls: the detection worker, the undo history, the model
# loader, the navigation, the file dialog's model and the document that holds them (viewer/document.h), unit-tested
# without a display.
add_library(arsurf_document STATIC viewer/document.cpp viewer/detection_worker.cpp viewer/history.cpp
                                   viewer/model_loader.cpp viewer/navigation.cpp viewer/file_chooser.cpp)
target_link_libraries(arsurf_document PUBLIC arsurf_input arsurf_live arsurf_ar_scene arsurf::core arsurf::io
                                             arsurf::segment arsurf::scene arsurf::ar arsurf::nav arsurf::render)
arsurf_warnings(arsurf_document)

# The viewer: the document's views — the panels (viewer/panels/, one file each), the mouse and keys
# (viewer/interaction.cpp), the frame (viewer/viewer.cpp) and the GLFW window (viewer/window.cpp).
add_library(arsurf_viewer STATIC viewer/viewer.cpp viewer/interaction.cpp viewer/window.cpp
                                 viewer/panels/status_line.cpp viewer/panels/live_panel.cpp
                                 viewer/panels/open_panel.cpp viewer/panels/detect_panel.cpp
                                 viewer/panels/view_panel.cpp viewer/panels/surfaces_panel.cpp
                                 viewer/panels/ar_panel.cpp viewer/panels/navigation_panel.cpp
                                 viewer/panels/export_panel.cpp viewer/panels/file_dialog.cpp
                                 viewer/panels/help_window.cpp)
target_include_directories(arsurf_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
target_link_libraries(arsurf_viewer PUBLIC arsurf_document PRIVATE arsurf_imgui_gl PkgConfig::GLFW)
arsurf_warnings(arsurf_viewer)

# The command line: main.cpp dispatches to the commands, each in its own file registering its options
# (cli/command_line.h). The viewer is a command too (no command given: viewer_command.cpp).
add_executable(arsurf main.cpp cli/command_line.cpp cli/progress.cpp cli/expect.cpp viewer_command.cpp detect_command.cpp
                      eval_command.cpp render_command.cpp place_command.cpp path_command.cpp live_command.cpp)
target_link_libraries(arsurf PRIVATE arsurf_viewer arsurf_live arsurf_input arsurf::eval CLI11::CLI11
                                     nlohmann_json::nlohmann_json)
arsurf_warnings(arsurf)
