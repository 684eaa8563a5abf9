# The exports opened by the tools their users open them with (README, "Third-party clients"): three.js's GLTFLoader
# and the Khronos glTF validator under Node.js, from the npm registry (pinned; scripts/install-deps puts them in
# ARSURF_CLIENTS, by default ~/.cache/arsurf-clients, outside the repository); Debian's CloudCompare (under Xvfb),
# pcl-tools and Open3D (python3-open3d). Each test skips, saying so, when its client is missing. Labelled `clients`.
set_property(DIRECTORY PROPERTY LABELS clients)
# Debian's python3 first (its python3-open3d), not a python3 of someone's own earlier in PATH.
find_program(ARSURF_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
foreach(tool NODE:node CLOUDCOMPARE:CloudCompare XVFB_RUN:xvfb-run PCL_PLY2PCD:pcl_ply2pcd PCL_PCD2PLY:pcl_pcd2ply
        PYTHON3:python3)
  string(REPLACE ":" ";" pair ${tool})
  list(GET pair 0 var)
  list(GET pair 1 program)
  find_program(ARSURF_${var} ${program})
  if(NOT ARSURF_${var})
    set(ARSURF_${var} "")
  endif()
endforeach()
arsurf_test(clients_tests SOURCES gltf_clients_test.cpp cloud_clients_test.cpp
            LIBS arsurf::io nlohmann_json::nlohmann_json)
target_include_directories(clients_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(clients_tests PRIVATE ARSURF_NODE="${ARSURF_NODE}"
                                                 ARSURF_CLOUDCOMPARE="${ARSURF_CLOUDCOMPARE}"
                                                 ARSURF_XVFB_RUN="${ARSURF_XVFB_RUN}"
                                                 ARSURF_PCL_PLY2PCD="${ARSURF_PCL_PLY2PCD}"
                                                 ARSURF_PCL_PCD2PLY="${ARSURF_PCL_PCD2PLY}"
                                                 ARSURF_PYTHON3="${ARSURF_PYTHON3}"
                                                 ARSURF_CLIENT_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}"
                                                 ARSURF_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(clients_tests arsurf)
