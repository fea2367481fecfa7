find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per source folder, mirroring src/macromd/<folder>/.
file(GLOB TEST_FOLDERS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${TEST_FOLDERS})
  if(NOT IS_DIRECTORY ${folder})
    continue()
  endif()
  get_filename_component(name ${folder} NAME)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE macromd GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE
    MACROMD_TEST_DATA="${folder}"
    MACROMD_BINARY="$<TARGET_FILE:macromd_cli>"
    MACROMD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(test_${name} macromd_cli)
  # One thread per test by default: ctest runs two tests at once on two cores, and spinning
  # OpenMP threads of two processes on the same cores slow both down tenfold. Tests that need
  # threads (determinism) set them themselves.
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endforeach()

# Distributed runs under mpirun, when the build has MPI (else they do not exist, and the serial
# tests of tests/parallel/ still run).
if(MACROMD_MPI)
  add_subdirectory(parallel/mpi)
endif()
add_test(NAME Parallel.CheckRanks
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/parallel/check_ranks_test.py
          $<TARGET_FILE:macromd_cli> ${CMAKE_CURRENT_SOURCE_DIR}/parallel/data)
set_tests_properties(Parallel.CheckRanks PROPERTIES TIMEOUT 120
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")

# The folders of src/macromd/ include each other only in the order docs/architecture.md gives
# (## Layers); the self-test shows the check fails on an upward include and a cycle.
add_test(NAME layering COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py ${CMAKE_SOURCE_DIR})
add_test(NAME layering_selftest COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering_selftest.py)

# The Python package (python/macromd) on real run directories, under Debian's /usr/bin/python3
# (numpy, h5py, ASE).
add_test(NAME Python.MacromdPackage
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/macromd_package_test.py
          $<TARGET_FILE:macromd_cli> ${CMAKE_SOURCE_DIR})
set_tests_properties(Python.MacromdPackage PROPERTIES TIMEOUT 300
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
# ParaView itself (Debian's paraview + python3-paraview, whose pvpython runs without a display:
# nothing is rendered) reads the VTU trajectory and the VTI field series (docs/file-formats.md).
find_program(MACROMD_PVPYTHON pvpython)
# EXISTS as well: find_program keeps a path found once in the cache after the package is gone
# (installing python3-vtk9 removes python3-paraview).
if(MACROMD_PVPYTHON AND EXISTS "${MACROMD_PVPYTHON}")
  add_test(NAME ParaView.ReadsTrajectoryAndFieldSeries
    COMMAND ${MACROMD_PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/io/paraview_read_test.py
            $<TARGET_FILE:macromd_cli> ${CMAKE_CURRENT_BINARY_DIR}/paraview_read)
  set_tests_properties(ParaView.ReadsTrajectoryAndFieldSeries PROPERTIES TIMEOUT 300
    ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
else()
  message(STATUS "pvpython not found: ParaView's reading test is not registered (Debian's "
                 "python3-paraview, which conflicts with python3-vtk9; docs/file-formats.md)")
endif()
add_test(NAME Python.ExamplePlot
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/examples/python/plot_run.py
          --binary $<TARGET_FILE:macromd_cli> --out ${CMAKE_CURRENT_BINARY_DIR}/python_example)
set_tests_properties(Python.ExamplePlot PROPERTIES TIMEOUT 300
  ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive;MPLBACKEND=Agg")
