# Every external dependency is found here, once, and exposed as an imported target.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/Geodesic.hpp REQUIRED)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
add_library(romie_dep_geographiclib INTERFACE)
target_include_directories(romie_dep_geographiclib SYSTEM INTERFACE ${GEOGRAPHICLIB_INCLUDE_DIR})
target_link_libraries(romie_dep_geographiclib INTERFACE ${GEOGRAPHICLIB_LIBRARY})
add_library(GeographicLib::GeographicLib ALIAS romie_dep_geographiclib)

find_package(lemon REQUIRED CONFIG)
add_library(romie_dep_lemon INTERFACE)
target_include_directories(romie_dep_lemon SYSTEM INTERFACE ${LEMON_INCLUDE_DIRS})
target_link_libraries(romie_dep_lemon INTERFACE ${LEMON_LIBRARIES})
add_library(LEMON::lemon ALIAS romie_dep_lemon)

if(ROMIE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
