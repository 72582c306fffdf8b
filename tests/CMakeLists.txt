# One Catch2 binary; each suite is a file <suite>_test.cpp whose cases carry the tag [<suite>],
# registered as its own ctest test. Natively it runs directly; under Emscripten ctest runs the
# same binary through CMAKE_CROSSCOMPILING_EMULATOR (node), reading the data folders through
# NODERAWFS.
set(POPCARD_TEST_SUITES
  loader
  loader_fuzz
  loader_features
  plate
  strength
  correction
  placement
  maps
  segment
  plan checks motion
  exports
  design
  progress
  fidelity
  grade
  colour
  vstage
  stages
)

set(test_sources test_main.cpp)
foreach(suite IN LISTS POPCARD_TEST_SUITES)
  list(APPEND test_sources ${suite}_test.cpp)
endforeach()
add_executable(popcard_tests ${test_sources})
# Catch2's own runner (its main and reporters): neither its speed nor instrumenting it says
# anything about Popcard, and optimised and sanitized it took a minute of the build.
set_source_files_properties(test_main.cpp PROPERTIES
  COMPILE_OPTIONS "-O0;$<$<BOOL:${POPCARD_SANITIZE}>:-fno-sanitize=all>")
# The layering rules (scripts/check-layering) gate the test build.
add_custom_target(check_layering
  COMMAND "${CMAKE_SOURCE_DIR}/scripts/check-layering"
  WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}" VERBATIM)
add_dependencies(popcard_tests check_layering)
target_link_libraries(popcard_tests PRIVATE popcard_engine popcard_compile_options)
target_include_directories(popcard_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_SOURCE_DIR}/engine/src")
target_include_directories(popcard_tests SYSTEM PRIVATE "${POPCARD_DEPS_INCLUDE}")
set(POPCARD_ASSIMP_MODELS "/usr/share/assimp/models" CACHE PATH "Debian assimp-testmodels folder")
target_compile_definitions(popcard_tests PRIVATE
  POPCARD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  POPCARD_ASSIMP_MODELS="${POPCARD_ASSIMP_MODELS}")
if(EMSCRIPTEN)
  target_link_options(popcard_tests PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1
    -sMAXIMUM_MEMORY=2GB -sEXIT_RUNTIME=1 -sTOTAL_STACK=4MB)
endif()

foreach(suite IN LISTS POPCARD_TEST_SUITES)
  add_test(NAME ${suite} COMMAND popcard_tests "[${suite}]")
endforeach()

# Benchmarks (scripts/bench builds them by name, natively and as wasm); never run by ctest, so
# not part of the test builds.
add_executable(popcard_bench EXCLUDE_FROM_ALL bench/bench.cpp)
target_link_libraries(popcard_bench PRIVATE popcard_engine popcard_compile_options)
# The v-folds mode (--vfolds) measures the v-stage's structures and the tests' slanted models.
target_include_directories(popcard_bench PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_SOURCE_DIR}/engine/src")
# Pictures of the slanted models and their cards for docs/images (vfold_pictures.cpp).
add_executable(popcard_vfold_pictures EXCLUDE_FROM_ALL bench/vfold_pictures.cpp)
target_link_libraries(popcard_vfold_pictures PRIVATE popcard_engine popcard_compile_options)
target_include_directories(popcard_vfold_pictures PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_SOURCE_DIR}/engine/src")
if(EMSCRIPTEN)
  target_link_options(popcard_bench PRIVATE -sNODERAWFS=1 -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB)
endif()
