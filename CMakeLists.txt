cmake_minimum_required(VERSION 3.20)
# VTK 9.1's config needs the C language enabled.
project(hexdom VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HEXDOM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HEXDOM_BUILD_BENCH "Build the benchmarks in bench/ (never run by ctest)" ON)

# ---- dependencies: Debian packages only (scripts/setup.sh installs them) ----
find_package(CGAL 5.4 REQUIRED)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 QUIET CONFIG)
find_package(nlohmann_json 3 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage FiltersVerdict FiltersExtraction
  FiltersGeometry RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle)
find_package(X11 REQUIRED)  # the pictures check the display before VTK's X window would abort on a bad one

# TetGen ships neither a CMake nor a pkg-config file.
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
add_library(hexdom::tetgen INTERFACE IMPORTED)
set_target_properties(hexdom::tetgen PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${TETGEN_LIBRARY}"
  INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

if(NOT TARGET CLI11::CLI11)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${CLI11_INCLUDE_DIR}")
endif()

set(HEXDOM_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# ---- the library: every stage ----
add_library(hexdom_core
  src/mixed_mesh.cpp
  src/quality.cpp
  src/faces.cpp
  src/stats.cpp
  src/validate.cpp
  src/inside.cpp
  src/tet_mesh.cpp
  src/tetrahedralize.cpp
  src/tetgen_run.cpp
  src/pipeline.cpp
  src/features.cpp
  src/cross_field.cpp
  src/frame.cpp
  src/frame_field.cpp
  src/frame_smoothing.cpp
  src/nearest.cpp
  src/point_insertion.cpp
  src/boundary_resample.cpp
  src/patch_map.cpp
  src/patch_triangulation.cpp
  src/patch_cuts.cpp
  src/patch_charts.cpp
  src/resample_measures.cpp
  src/recombine/candidates.cpp
  src/recombine/conflicts.cpp
  src/recombine/select.cpp
  src/recombine/leftover_pyramids.cpp
  src/recombine/closer.cpp
  src/recombine/conform.cpp
  src/recombine/recombine.cpp
  src/optimize.cpp
  src/report.cpp
  src/picture/picture.cpp
  src/picture/display.cpp
  src/io/atomic_file.cpp
  src/io/read_surface.cpp
  src/io/read_msh.cpp
  src/io/write_msh.cpp
  src/io/mesh_io.cpp
  src/io/vtk_io.cpp
)
target_include_directories(hexdom_core PUBLIC include)
target_compile_options(hexdom_core PRIVATE ${HEXDOM_WARNINGS})
target_compile_definitions(hexdom_core PUBLIC HEXDOM_VERSION="${PROJECT_VERSION}")
target_link_libraries(hexdom_core
  PUBLIC TBB::tbb
  PRIVATE CGAL::CGAL CGAL::TBB_support Eigen3::Eigen nlohmann_json::nlohmann_json hexdom::tetgen ${VTK_LIBRARIES} X11::X11)
vtk_module_autoinit(TARGETS hexdom_core MODULES ${VTK_LIBRARIES})

# ---- the command-line tool ----
add_executable(hexdom apps/hexdom.cpp)
target_compile_options(hexdom PRIVATE ${HEXDOM_WARNINGS})
target_link_libraries(hexdom PRIVATE hexdom_core CLI11::CLI11)

if(HEXDOM_BUILD_BENCH)
  add_executable(hexdom_bench_recombine bench/recombine_bench.cpp)
  target_link_libraries(hexdom_bench_recombine PRIVATE hexdom_core)
  add_executable(hexdom_bench_field bench/field_bench.cpp)
  target_link_libraries(hexdom_bench_field PRIVATE hexdom_core)
  add_executable(hexdom_bench_tetgen bench/tetgen_bench.cpp)
  target_link_libraries(hexdom_bench_tetgen PRIVATE hexdom_core)
endif()

if(HEXDOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
