cmake_minimum_required(VERSION 3.22)
project(romie LANGUAGES CXX VERSION 0.1.0)

# One configure for everything; optional parts behind ROMIE_ options.
option(ROMIE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROMIE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(ROMIE_WERROR "Treat warnings as errors" OFF)
option(ROMIE_NO_SIMD "Build the portable loops only, without the x86 AVX-512 intrinsics" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(ROMIE_WERROR)
  add_compile_options(-Werror)
endif()
if(ROMIE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(ROMIE_NO_SIMD)
  add_compile_definitions(ROMIE_NO_SIMD)
endif()

include(cmake/Dependencies.cmake)

add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(robot)
add_subdirectory(sim)
add_subdirectory(tools)

if(ROMIE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
