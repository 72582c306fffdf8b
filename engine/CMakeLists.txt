add_library(popcard_engine
  src/gltf_loader.cpp
  src/gltf_schema.cpp
  src/mesh.cpp
  src/status.cpp
  src/plate_solver.cpp
  src/strength.cpp
  src/card.cpp
  src/placement.cpp
  src/maps.cpp
  src/segment.cpp
  src/plan.cpp src/motion.cpp src/plan_geometry.cpp src/foldability.cpp src/stability.cpp src/motion_checks.cpp src/check_plan.cpp src/rigidity.cpp src/plan_from_grid.cpp
  src/export_graph.cpp src/export_fold.cpp src/fold_reader.cpp src/export_svg.cpp src/export_pdf.cpp src/export_dxf.cpp src/export_gltf.cpp
  src/contour_image.cpp src/design.cpp src/design_names.cpp
  src/design/parallel/slice.cpp src/design/parallel/segment_slice.cpp src/design/parallel/connect_patches.cpp src/design/parallel/cut_holes.cpp src/design/parallel/stabilise.cpp
  src/design/parallel/strengthen.cpp src/design/parallel/smooth_holes.cpp src/design/parallel/sills.cpp
  src/design/parallel/extend.cpp src/design/parallel/widen.cpp src/design/parallel/fit.cpp
  src/fidelity.cpp src/fidelity_raster.cpp src/baseline.cpp src/grade.cpp src/design/vfold/vstage.cpp
  src/colour_map.cpp src/image_codec.cpp src/report_json.cpp
)
target_include_directories(popcard_engine
  PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_include_directories(popcard_engine SYSTEM
  PUBLIC "${POPCARD_EIGEN_INCLUDE}"
  PRIVATE "${POPCARD_DEPS_INCLUDE}")
target_link_libraries(popcard_engine PRIVATE popcard_compile_options)
# Natively the designer builds its second construction on a second thread (design.cpp); the
# wasm build has no threads and builds it after the first.
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
  target_link_libraries(popcard_engine PRIVATE Threads::Threads)
  target_compile_definitions(popcard_engine PRIVATE POPCARD_THREADS=1)
endif()
# Unoptimised Eigen makes the plate LU ~30x slower; keep Debug/sanitizer test runs short.
set_source_files_properties(src/plate_solver.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Debug>:-O2>")

if(POPCARD_BUILD_CLI AND NOT EMSCRIPTEN)
  add_executable(popcard cli/main.cpp)
  target_link_libraries(popcard PRIVATE popcard_engine popcard_compile_options)
  set_target_properties(popcard PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif()
# stb_image_write's JPEG encoder shifts negative values left: undefined before C++20 by the
# letter, two's complement on every compiler that builds Popcard. Only that third-party shift
# check is off, and only in the one file that holds stb; the rest stays fully checked.
if(POPCARD_SANITIZE)
  set_source_files_properties(src/image_codec.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=shift")
endif()
