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
# The libraries go into the Python module too (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HEXDOM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HEXDOM_BUILD_BENCH "Build the benchmarks in bench/ (never run by ctest)" ON)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything built here (scripts/sanitize.sh); any report ends
# the program.
option(HEXDOM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets for every reader (fuzz/, scripts/fuzz.sh); needs clang.
option(HEXDOM_FUZZ "Build the libFuzzer targets in fuzz/" OFF)
if(HEXDOM_SANITIZE OR HEXDOM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies: Debian packages only (scripts/setup.sh installs them) ----
find_package(CGAL 5.4 REQUIRED)
find_package(TBB REQUIRED)
include(CGAL_TBB_support)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 QUIET CONFIG)
find_package(nlohmann_json 3 REQUIRED)
# VTK: the .vtu reader and writer (hexdom_io) need only its data model and XML I/O; the pictures (hexdom_picture)
# its rendering.
set(HEXDOM_VTK_IO_MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
set(HEXDOM_VTK_PICTURE_MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::FiltersExtraction
  VTK::FiltersGeometry VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
  VTK::InteractionStyle)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage FiltersExtraction FiltersGeometry FiltersVerdict
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle)
# OpenCASCADE: the CAD readers (hexdom_cad).
find_package(OpenCASCADE REQUIRED CONFIG)
set(HEXDOM_OCCT_LIBRARIES TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKShHealing TKMesh
  TKBO TKXSBase TKSTEPBase TKSTEP TKIGES)
find_package(X11 REQUIRED)
# The CGNS library (no CMake or pkg-config file in Debian's libcgns-dev): the .cgns writer.
find_path(CGNS_INCLUDE_DIR cgnslib.h REQUIRED)
find_library(CGNS_LIBRARY NAMES cgns REQUIRED)
# nettle: the SHA-256 of the inputs the reports record.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)  # the pictures check the display before VTK's X window would abort on a bad one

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

# ---- the libraries ----
# What every library shares: the public headers, the stage folders for the internal ones, the warnings.
function(hexdom_library_settings target)
  target_include_directories(${target} PUBLIC include PRIVATE src)
  target_compile_options(${target} PRIVATE ${HEXDOM_WARNINGS})
endfunction()

# hexdom_core: every stage and the in-memory API (hexdom/pipeline.hpp); no file formats, no VTK, no X11.
add_library(hexdom_core
  src/core/faces.cpp
  src/core/groups.cpp
  src/core/inside.cpp
  src/core/mixed_mesh.cpp
  src/core/nearest.cpp
  src/core/quality.cpp
  src/core/stats.cpp
  src/core/tet_mesh.cpp
  src/surface/cross_field.cpp
  src/surface/features.cpp
  src/surface/regions.cpp
  src/surface/validate.cpp
  src/sizing/curvature.cpp
  src/sizing/narrow_faces.cpp
  src/sizing/size_field.cpp
  src/resample/boundary_resample.cpp
  src/resample/remesh_patches.cpp
  src/resample/fit_remeshing.cpp
  src/resample/remesh_defects.cpp
  src/resample/resample_accept.cpp
  src/resample/resample_curves.cpp
  src/resample/resample_patch.cpp
  src/resample/patch_charts.cpp
  src/resample/patch_cuts.cpp
  src/resample/face_map.cpp
  src/resample/patch_map.cpp
  src/resample/surface_delaunay.cpp
  src/resample/onto_geometry.cpp
  src/resample/patch_triangulation.cpp
  src/resample/resample_measures.cpp
  src/resample/open_caps.cpp
  src/resample/collapse_needles.cpp
  src/field/frame.cpp
  src/field/frame_field.cpp
  src/field/frame_smoothing.cpp
  src/insertion/point_insertion.cpp
  src/tetgen/tetgen_run.cpp
  src/tetgen/tetrahedralize.cpp
  src/recombine/candidates.cpp
  src/recombine/closer.cpp
  src/recombine/conflicts.cpp
  src/recombine/conform.cpp
  src/recombine/covering.cpp
  src/recombine/iterated_search.cpp
  src/recombine/leftover_pyramids.cpp
  src/recombine/recombine.cpp
  src/recombine/select.cpp
  src/optimize/optimize.cpp
  src/optimize/snap_boundary.cpp
  src/optimize/peel_slivers.cpp
  src/optimize/collapse_slivers.cpp
  src/optimize/split_pyramids.cpp
  src/optimize/mobility.cpp
  src/optimize/tet_flips.cpp
  src/report/json.cpp
  src/report/summary.cpp
  src/report/tables.cpp
  src/pipeline.cpp
  src/pipeline_names.cpp
  src/pipeline_floor.cpp
)
hexdom_library_settings(hexdom_core)
target_compile_definitions(hexdom_core PUBLIC HEXDOM_VERSION="${PROJECT_VERSION}")
# TetGen's headers carry no version: Debian's package name does (libtet1.5-dev).
set(HEXDOM_BUILT_WITH "CGAL ${CGAL_VERSION}, TetGen 1.5, Eigen ${Eigen3_VERSION}, oneTBB ${TBB_VERSION}, \
VTK ${VTK_VERSION}, OpenCASCADE ${OpenCASCADE_VERSION}, nlohmann_json ${nlohmann_json_VERSION}, CLI11 ${CLI11_VERSION}")
set_source_files_properties(src/report/json.cpp PROPERTIES COMPILE_DEFINITIONS "HEXDOM_BUILT_WITH=\"${HEXDOM_BUILT_WITH}\"")
target_link_libraries(hexdom_core
  PUBLIC TBB::tbb
  PRIVATE CGAL::CGAL CGAL::TBB_support Eigen3::Eigen nlohmann_json::nlohmann_json hexdom::tetgen)

# Everything between the user's files and the pipeline: the CAD readers, the readers and writers, the pictures,
# the command line's options and the tool itself. hexdom_front("") makes them; hexdom_front("_asan") makes them again
# under AddressSanitizer and UndefinedBehaviorSanitizer, linked to the same hexdom_core (scripts/sanitize.sh).
function(hexdom_front suffix)
  # hexdom_cad: STEP, IGES and BREP through OpenCASCADE, triangulated, with the model for exact projection.
  add_library(hexdom_cad${suffix} ${ARGN}
    src/cad/exact_geometry.cpp
    src/cad/heal_model.cpp
    src/cad/read_cad.cpp
    src/cad/read_model.cpp
    src/cad/triangulate.cpp
  )
  target_include_directories(hexdom_cad${suffix} SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
  target_link_libraries(hexdom_cad${suffix} PUBLIC hexdom_core PRIVATE ${HEXDOM_OCCT_LIBRARIES})

  # hexdom_io: the readers and writers, and the commands on files (hexdom/pipeline_files.hpp).
  add_library(hexdom_io${suffix} ${ARGN}
    src/io/atomic_file.cpp
    src/io/contained.cpp
    src/io/mesh_io.cpp
    src/io/read_msh.cpp
    src/io/read_obj.cpp
    src/io/read_off.cpp
    src/io/read_ply.cpp
    src/io/read_stl.cpp
    src/io/read_surface.cpp
    src/io/scanner.cpp
    src/io/sha256.cpp
    src/io/vtk_io.cpp
    src/io/vtk_read.cpp
    src/io/write_msh.cpp
    src/io/write_inp.cpp
    src/io/write_cgns.cpp
    src/io/write_msh22.cpp
    src/io/write_soup.cpp
    src/pipeline_files.cpp
  )
  target_link_libraries(hexdom_io${suffix} PUBLIC hexdom_core
    PRIVATE hexdom_cad${suffix} ${HEXDOM_VTK_IO_MODULES} PkgConfig::NETTLE ${CGNS_LIBRARY})
  target_include_directories(hexdom_io${suffix} SYSTEM PRIVATE ${CGNS_INCLUDE_DIR})
  vtk_module_autoinit(TARGETS hexdom_io${suffix} MODULES ${HEXDOM_VTK_IO_MODULES})

  # hexdom_picture: cut views rendered by VTK, headless through Xvfb.
  add_library(hexdom_picture${suffix} ${ARGN} src/picture/display.cpp src/picture/picture.cpp)
  target_link_libraries(hexdom_picture${suffix} PUBLIC hexdom_io${suffix} PRIVATE ${HEXDOM_VTK_PICTURE_MODULES} X11::X11)
  vtk_module_autoinit(TARGETS hexdom_picture${suffix} MODULES ${HEXDOM_VTK_PICTURE_MODULES})

  # hexdom_cli: the subcommands' options, defined once for the tool, its batch mode and the Python module.
  add_library(hexdom_cli${suffix} ${ARGN} src/cli/command_line.cpp src/cli/mesh_command.cpp)
  target_link_libraries(hexdom_cli${suffix} PUBLIC hexdom_io${suffix} hexdom_picture${suffix} CLI11::CLI11)

  # The command-line tool.
  add_executable(hexdom${suffix} ${ARGN} apps/hexdom.cpp apps/batch.cpp apps/manifest.cpp)
  target_include_directories(hexdom${suffix} PRIVATE src)
  target_link_libraries(hexdom${suffix} PRIVATE hexdom_cli${suffix} nlohmann_json::nlohmann_json)

  foreach(target cad io picture cli)
    hexdom_library_settings(hexdom_${target}${suffix})
  endforeach()
  target_compile_options(hexdom${suffix} PRIVATE ${HEXDOM_WARNINGS})
endfunction()

hexdom_front("")
# The sanitized front, built only when asked for (scripts/sanitize.sh); a build with HEXDOM_SANITIZE on is
# sanitized whole instead.
set(HEXDOM_ASAN_FLAGS -O0 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
if(NOT HEXDOM_SANITIZE AND NOT HEXDOM_FUZZ)
  hexdom_front("_asan" EXCLUDE_FROM_ALL)
  foreach(target hexdom_cad_asan hexdom_io_asan hexdom_picture_asan hexdom_cli_asan hexdom_asan)
    target_compile_options(${target} PRIVATE ${HEXDOM_ASAN_FLAGS})
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endforeach()
endif()

# ---- install: the tool, its man page (made from its help), the public headers ----
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hexdom.1
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/man_page.sh $<TARGET_FILE:hexdom> ${CMAKE_CURRENT_BINARY_DIR}/hexdom.1
  DEPENDS hexdom ${CMAKE_CURRENT_SOURCE_DIR}/scripts/man_page.sh
  COMMENT "man page from hexdom --help")
add_custom_target(hexdom_man ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/hexdom.1)
include(GNUInstallDirs)
install(TARGETS hexdom RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexdom.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY include/hexdom DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# ---- the Python module (python/): on when pybind11 is found, for the interpreter the tests run ----
# Debian's modules (meshio, numpy, pytest) are /usr/bin/python3's; the module is built for that interpreter.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
include(CMakeDependentOption)
cmake_dependent_option(HEXDOM_BUILD_PYTHON "Build the Python module hexdom" ON "pybind11_FOUND;Python_FOUND" OFF)
if(HEXDOM_BUILD_PYTHON)
  pybind11_add_module(hexdom_python NO_EXTRAS python/hexdom_module.cpp)
  set_target_properties(hexdom_python PROPERTIES OUTPUT_NAME _hexdom LIBRARY_OUTPUT_DIRECTORY
    ${CMAKE_CURRENT_BINARY_DIR}/python/hexdom)
  target_compile_options(hexdom_python PRIVATE ${HEXDOM_WARNINGS})
  target_include_directories(hexdom_python PRIVATE src)
  target_link_libraries(hexdom_python PRIVATE hexdom_cli)
  # The package's Python half next to it, so that PYTHONPATH=<build>/python imports the build.
  add_custom_command(TARGET hexdom_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/python/hexdom/__init__.py
      ${CMAKE_CURRENT_BINARY_DIR}/python/hexdom/__init__.py)
  # Debian's Python looks in lib/python3/dist-packages under /usr, lib/python3.X/dist-packages under /usr/local.
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(HEXDOM_PYTHON_DIR_DEFAULT lib/python3/dist-packages)
  else()
    set(HEXDOM_PYTHON_DIR_DEFAULT lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
  endif()
  set(HEXDOM_PYTHON_INSTALL_DIR ${HEXDOM_PYTHON_DIR_DEFAULT} CACHE STRING "Where the Python package is installed")
  install(TARGETS hexdom_python LIBRARY DESTINATION ${HEXDOM_PYTHON_INSTALL_DIR}/hexdom)
  install(FILES python/hexdom/__init__.py DESTINATION ${HEXDOM_PYTHON_INSTALL_DIR}/hexdom)
endif()

if(HEXDOM_BUILD_BENCH)
  add_executable(hexdom_bench_recombine bench/recombine_bench.cpp)
  target_link_libraries(hexdom_bench_recombine PRIVATE hexdom_io)
  add_executable(hexdom_bench_field bench/field_bench.cpp)
  target_link_libraries(hexdom_bench_field PRIVATE hexdom_io)
  add_executable(hexdom_bench_tetgen bench/tetgen_bench.cpp)
  target_link_libraries(hexdom_bench_tetgen PRIVATE hexdom_io)
endif()

if(HEXDOM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HEXDOM_FUZZ)
  foreach(ext stl obj off ply msh vtu)
    add_executable(fuzz_${ext} fuzz/read_file_fuzzer.cpp)
    target_compile_definitions(fuzz_${ext} PRIVATE HEXDOM_FUZZ_EXT="${ext}")
    target_compile_options(fuzz_${ext} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${ext} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${ext} PRIVATE hexdom_io)
  endforeach()
endif()
