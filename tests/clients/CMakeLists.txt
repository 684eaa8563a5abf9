# The exports opened by the tools their users open them with (README, "Third-party clients"): three.js's GLTFLoader
# and the Khronos glTF validator under Node.js, from the npm registry (pinned; scripts/install-deps puts them in
# ARSURF_CLIENTS, by default ~/.cache/arsurf-clients, outside the repository). Each test skips, saying so, when its
# client is missing. Labelled `clients`.
set_property(DIRECTORY PROPERTY LABELS clients)
find_program(ARSURF_NODE node)
if(NOT ARSURF_NODE)
  set(ARSURF_NODE "")
endif()
arsurf_test(clients_tests SOURCES gltf_clients_test.cpp LIBS arsurf::io nlohmann_json::nlohmann_json)
target_include_directories(clients_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_definitions(clients_tests PRIVATE ARSURF_NODE="${ARSURF_NODE}"
                                                 ARSURF_CLIENT_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}"
                                                 ARSURF_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(clients_tests arsurf)
