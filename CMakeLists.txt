cmake_minimum_required(VERSION 3.25)
project(macromd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MACROMD_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(MACROMD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MACROMD_TESTS "Build the test suite" ON)
option(MACROMD_BENCH "Build the benchmarks" ON)
option(MACROMD_FUZZ "Build only the libFuzzer targets (clang; preset fuzz, fuzz/)" OFF)

# ccache, when installed, makes rebuilds after small edits (and of several checkouts) cheap.
find_program(MACROMD_CCACHE ccache)
if(MACROMD_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MACROMD_CCACHE})
endif()

# Distributed runs (src/macromd/parallel/, docs/engine.md): on when MPI is found. Without it the
# same code builds for one rank.
find_package(MPI COMPONENTS CXX QUIET)
option(MACROMD_MPI "Distributed runs through MPI (on by default when MPI is found)" ${MPI_CXX_FOUND})
if(MACROMD_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# H5MD trajectories (io/h5md_file.cpp and io/h5md_reader.cpp are the only users of the HDF5 C
# API).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
# The HTTP server of `macromd view` (app/view/ is the only user).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# Checkpoint checksums (io/checkpoint_file.cpp).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

add_compile_options(-Wall -Wextra -Wpedantic)
if(MACROMD_NATIVE)
  add_compile_options(-march=native)
endif()
if(MACROMD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The git commit goes into --version and every run manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE MACROMD_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT MACROMD_GIT_COMMIT)
  set(MACROMD_GIT_COMMIT "unknown")
endif()
configure_file(src/macromd/version.hpp.in ${CMAKE_BINARY_DIR}/generated/macromd/version.hpp @ONLY)

if(MACROMD_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

file(GLOB_RECURSE MACROMD_SOURCES CONFIGURE_DEPENDS src/macromd/*.cpp)
list(FILTER MACROMD_SOURCES EXCLUDE REGEX "src/macromd/app/main\\.cpp$")
add_library(macromd STATIC ${MACROMD_SOURCES})
target_include_directories(macromd PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(macromd PUBLIC OpenMP::OpenMP_CXX fmt::fmt PkgConfig::CAIRO)
target_link_libraries(macromd PRIVATE PkgConfig::HDF5 PkgConfig::XXHASH)
# Only app/view/ sees <httplib.h> and its defines (they change the library's class layout), so the
# flags go on those files alone and the rest of the build is untouched by them.
file(GLOB MACROMD_VIEW_SOURCES CONFIGURE_DEPENDS src/macromd/app/view/*.cpp)
set_source_files_properties(${MACROMD_VIEW_SOURCES} PROPERTIES COMPILE_OPTIONS "${HTTPLIB_CFLAGS}")
target_link_libraries(macromd PRIVATE ${HTTPLIB_LINK_LIBRARIES})

# parallel/communicator.cpp is the only file that includes <mpi.h> and sees MACROMD_HAVE_MPI.
if(MACROMD_MPI)
  target_link_libraries(macromd PRIVATE MPI::MPI_CXX)
  set_source_files_properties(src/macromd/parallel/communicator.cpp
                              PROPERTIES COMPILE_DEFINITIONS MACROMD_HAVE_MPI=1)
endif()

add_executable(macromd_cli src/macromd/app/main.cpp)
set_target_properties(macromd_cli PROPERTIES OUTPUT_NAME macromd)
target_link_libraries(macromd_cli PRIVATE macromd)

if(MACROMD_TESTS)
  enable_testing()
  add_subdirectory(fuzz)  # the replay builds of the fuzz targets, run by tests/fuzz
  add_subdirectory(tests)
endif()
# The page of `macromd view`, and its browser tests.
add_subdirectory(viewer)
if(MACROMD_BENCH)
  add_subdirectory(bench)
endif()
