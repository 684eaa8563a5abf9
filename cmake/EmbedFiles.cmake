# arsurf_embed_text(OUTPUT file NAMESPACE ns FILES ...): a .cpp defining `std::string_view embeddedFile(name)` in
# namespace `ns` from text files (the shaders), so the binary runs from anywhere. Rebuilt when a file changes.
function(arsurf_embed_text)
  cmake_parse_arguments(E "" "OUTPUT;NAMESPACE" "FILES" ${ARGN})
  add_custom_command(
    OUTPUT ${E_OUTPUT}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${E_OUTPUT} -DNAMESPACE=${E_NAMESPACE} "-DFILES=${E_FILES}"
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${E_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${E_NAMESPACE} text files"
    VERBATIM)
endfunction()
