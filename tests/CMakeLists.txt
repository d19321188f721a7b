find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(hexdom_tests
  test_core.cpp
  test_surface.cpp
  test_io.cpp
  test_cli.cpp
  test_tetgen.cpp
  test_recombine.cpp
  test_field.cpp
  test_insertion.cpp
  test_pipeline.cpp
  test_resample.cpp
  test_surface_slivers.cpp
  test_sizing.cpp
  test_picture.cpp
  test_report.cpp
  test_real_meshes.cpp
  test_optimize.cpp
  test_reliability.cpp
  test_cad.cpp
  test_cgns.cpp
  test_fit_remeshing.cpp
  scratch_main.cpp
)
target_include_directories(hexdom_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(hexdom_tests SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR} ${CGNS_INCLUDE_DIR})
# VTK checks our cells on its own, OpenCASCADE measures the distances to the CAD models and writes bad ones.
target_link_libraries(hexdom_tests PRIVATE hexdom_io hexdom_picture GTest::gtest nlohmann_json::nlohmann_json
  ${HEXDOM_VTK_IO_MODULES} VTK::FiltersVerdict ${HEXDOM_OCCT_LIBRARIES} TKPrim ${CGNS_LIBRARY})
target_compile_definitions(hexdom_tests PRIVATE
  HEXDOM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HEXDOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEXDOM_EXE="$<TARGET_FILE:hexdom>")
add_dependencies(hexdom_tests hexdom)
gtest_discover_tests(hexdom_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
  TEST_FILTER "-PaperSize.*")
# The paper's size (Table 1's row, ~16 k vertices): longer, labelled, still in the default run (`ctest -LE paper`
# leaves it out, `ctest -L paper` runs it alone).
gtest_discover_tests(hexdom_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60
  TEST_FILTER "PaperSize.*" TEST_SUFFIX ".paper" PROPERTIES LABELS paper)
# The readers' and the bad-input tests alone under the sanitizers (scripts/sanitize.sh): with the sanitized front
# (hexdom_io_asan, hexdom_asan) on the release core, or in a build sanitized whole (HEXDOM_SANITIZE).
if(HEXDOM_SANITIZE OR TARGET hexdom_io_asan)
  if(HEXDOM_SANITIZE)
    set(front "")
  else()
    set(front _asan)
  endif()
  add_executable(hexdom_sanitize_tests EXCLUDE_FROM_ALL test_io.cpp test_reliability.cpp scratch_main.cpp)
  target_include_directories(hexdom_sanitize_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  if(NOT HEXDOM_SANITIZE)
    target_compile_options(hexdom_sanitize_tests PRIVATE ${HEXDOM_ASAN_FLAGS})
  endif()
  target_link_libraries(hexdom_sanitize_tests PRIVATE hexdom_io${front} GTest::gtest
    ${HEXDOM_VTK_IO_MODULES} VTK::FiltersVerdict)
  target_compile_definitions(hexdom_sanitize_tests PRIVATE
    HEXDOM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    HEXDOM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEXDOM_EXE="$<TARGET_FILE:hexdom${front}>")
  add_dependencies(hexdom_sanitize_tests hexdom${front})
endif()
# The Python module and the batch tools (tests/python/), with Debian's pytest on the interpreter the module is built
# for: the module from the build tree, the data from the source tree.
if(HEXDOM_BUILD_PYTHON)
  foreach(suite module batch)
    add_test(NAME Python.${suite}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(Python.${suite} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;HEXDOM_EXE=$<TARGET_FILE:hexdom>;HEXDOM_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
  endforeach()
endif()
