# the version source is written at every build (cmake/version.cmake), changed only when the
# checkout's `git describe` does
set(ROMIE_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
add_custom_target(romie_version_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${ROMIE_VERSION_SOURCE}
          -DFALLBACK=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${ROMIE_VERSION_SOURCE}
  COMMENT "romie version")

add_library(romie_common
  src/atomic_file.cc
  src/base64.cc
  src/file_digest.cc
  src/text_file.cc
  src/yaml_reader.cc
  ${ROMIE_VERSION_SOURCE}
)
add_dependencies(romie_common romie_version_source)
add_library(romie::common ALIAS romie_common)
target_include_directories(romie_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romie_common PUBLIC yaml-cpp PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json)
