add_library(romie_common
  src/atomic_file.cc
  src/yaml_reader.cc
)
add_library(romie::common ALIAS romie_common)
target_include_directories(romie_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romie_common PUBLIC yaml-cpp)
