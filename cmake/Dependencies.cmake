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
# Debian's LEMON is a static library built with GLPK behind its LP interface (lemon/glpk.h)
find_library(GLPK_LIBRARY NAMES glpk REQUIRED)
add_library(romie_dep_lemon INTERFACE)
target_include_directories(romie_dep_lemon SYSTEM INTERFACE ${LEMON_INCLUDE_DIRS})
target_link_libraries(romie_dep_lemon INTERFACE ${LEMON_LIBRARIES} ${GLPK_LIBRARY})
add_library(LEMON::lemon ALIAS romie_dep_lemon)

if(ROMIE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# the micro-benchmarks (target `bench`)
find_package(benchmark REQUIRED CONFIG)

# Physics: Bullet in double precision (the Debian -float64 build): a field spans kilometres and
# single precision would leave ~0.1 mm steps in positions 2 km from the origin.
find_path(ROMIE_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
add_library(romie_dep_bullet INTERFACE)
target_include_directories(romie_dep_bullet SYSTEM INTERFACE ${ROMIE_BULLET_INCLUDE_DIR})
target_compile_definitions(romie_dep_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
  find_library(ROMIE_${lib}_LIB ${lib} REQUIRED)
  target_link_libraries(romie_dep_bullet INTERFACE ${ROMIE_${lib}_LIB})
endforeach()
add_library(Bullet::Bullet ALIAS romie_dep_bullet)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# URDF: urdfdom (parser), tinyxml (to give line numbers of bad elements), console_bridge (urdfdom's log)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom console_bridge tinyxml)
add_library(romie_dep_urdfdom INTERFACE)
target_link_libraries(romie_dep_urdfdom INTERFACE PkgConfig::URDFDOM)
add_library(urdfdom::urdfdom ALIAS romie_dep_urdfdom)

# Mapping: OctoMap's own CMake package (targets octomap, octomath)
find_package(octomap 1.9 REQUIRED CONFIG)
add_library(romie_dep_octomap INTERFACE)
target_include_directories(romie_dep_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(romie_dep_octomap INTERFACE ${OCTOMAP_LIBRARIES})
add_library(octomap::octomap ALIAS romie_dep_octomap)
