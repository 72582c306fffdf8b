cmake_minimum_required(VERSION 3.20)
project(popcard VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(CMakeDependentOption)
option(POPCARD_BUILD_TESTS "Build the Catch2 suite (native, or wasm under node when cross-compiling)" ON)
option(POPCARD_BUILD_CLI "Build the popcard command-line tool (native only)" ON)
option(POPCARD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POPCARD_STRICT "Treat compiler warnings as errors" OFF)
cmake_dependent_option(POPCARD_BUILD_WASM "Build the Embind module popcard.js + popcard.wasm" ON "EMSCRIPTEN" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Third-party headers come from Debian packages. Under Emscripten /usr/include must never be
# added as a whole (it would shadow the wasm sysroot with glibc headers), so each library gets
# a private folder of links to just its own headers.
set(POPCARD_SYSTEM_HEADERS "/usr/include" CACHE PATH "Where Debian's -dev packages put headers")
set(POPCARD_DEPS_INCLUDE "${CMAKE_BINARY_DIR}/deps-include")
file(MAKE_DIRECTORY "${POPCARD_DEPS_INCLUDE}")
foreach(dep tiny_gltf.h nlohmann catch2 stb)
  if(EXISTS "${POPCARD_SYSTEM_HEADERS}/${dep}" AND NOT EXISTS "${POPCARD_DEPS_INCLUDE}/${dep}")
    file(CREATE_LINK "${POPCARD_SYSTEM_HEADERS}/${dep}" "${POPCARD_DEPS_INCLUDE}/${dep}" SYMBOLIC)
  endif()
endforeach()
if(NOT EXISTS "${POPCARD_DEPS_INCLUDE}/tiny_gltf.h")
  message(FATAL_ERROR "tiny_gltf.h not found in ${POPCARD_SYSTEM_HEADERS}: run scripts/setup (libtinygltf-dev)")
endif()
set(POPCARD_EIGEN_INCLUDE "${POPCARD_SYSTEM_HEADERS}/eigen3" CACHE PATH "Eigen 3.4 headers")
if(NOT EXISTS "${POPCARD_EIGEN_INCLUDE}/Eigen/Core")
  message(FATAL_ERROR "Eigen not found in ${POPCARD_EIGEN_INCLUDE}: run scripts/setup (libeigen3-dev)")
endif()

# Warnings and sanitizers are applied per target through this interface library.
add_library(popcard_compile_options INTERFACE)
target_compile_options(popcard_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${POPCARD_STRICT}>:-Werror>
  # Identical floating-point results natively and in wasm, within rounding of each operation.
  -ffp-contract=off)
if(POPCARD_SANITIZE)
  target_compile_options(popcard_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(popcard_compile_options INTERFACE -fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's flow analysis under -fsanitize reports libstdc++'s own std::regex/std::function
    # internals as maybe-uninitialized (false positives, GCC bug 105562 and kin).
    target_compile_options(popcard_compile_options INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(EMSCRIPTEN)
  # Native wasm exceptions: zero cost until thrown; the engine still returns errors as values,
  # exceptions only guard against allocation failure and the JSON parser inside tinygltf.
  target_compile_options(popcard_compile_options INTERFACE -fwasm-exceptions
    # size_t is 32 bits in wasm32; 64-bit sizes are already range-checked by the native
    # -Wconversion build, and wasm memory cannot exceed 4 GiB anyway.
    -Wno-shorten-64-to-32)
  target_link_options(popcard_compile_options INTERFACE -fwasm-exceptions)
endif()

add_subdirectory(engine)
if(POPCARD_BUILD_WASM)
  add_subdirectory(wasm)
endif()
if(POPCARD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
