# Fuzz targets (docs/reliability.md). Two builds of the same four targets:
# - MACROMD_FUZZ=ON (preset `fuzz`, clang): libFuzzer binaries with ASan and UBSan over a small
#   library of just the code under test, for campaigns (scripts/fuzz);
# - otherwise (the normal build): the same targets with replay_main.cpp, which the test suite
#   runs over the seed corpus and every input that once crashed (fuzz/corpus/<target>/).
set(MACROMD_FUZZ_TARGETS scenario lammps_data extxyz checkpoint)
set(MACROMD_FUZZ_SOURCES
  ${CMAKE_SOURCE_DIR}/src/macromd/core/error.cpp
  ${CMAKE_SOURCE_DIR}/src/macromd/core/species.cpp
  ${CMAKE_SOURCE_DIR}/src/macromd/force/potentials.cpp
  ${CMAKE_SOURCE_DIR}/src/macromd/force/wall_kinds.cpp
  ${CMAKE_SOURCE_DIR}/src/macromd/io/atomic_file.cpp
  ${CMAKE_SOURCE_DIR}/src/macromd/io/checkpoint_file.cpp
  ${CMAKE_SOURCE_DIR}/src/macromd/io/extxyz.cpp
  ${CMAKE_SOURCE_DIR}/src/macromd/io/lammps_data.cpp)
file(GLOB MACROMD_FUZZ_SCENARIO_SOURCES ${CMAKE_SOURCE_DIR}/src/macromd/scenario/*.cpp)

if(MACROMD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MACROMD_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  add_library(macromd_fuzzed STATIC ${MACROMD_FUZZ_SOURCES} ${MACROMD_FUZZ_SCENARIO_SOURCES})
  target_compile_options(macromd_fuzzed PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  target_include_directories(macromd_fuzzed PUBLIC ${CMAKE_SOURCE_DIR}/src
                             ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(macromd_fuzzed PUBLIC fmt::fmt PkgConfig::XXHASH)
  foreach(t ${MACROMD_FUZZ_TARGETS})
    add_executable(fuzz_${t} ${t}_fuzz.cpp)
    target_link_libraries(fuzz_${t} PRIVATE macromd_fuzzed)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
else()
  foreach(t ${MACROMD_FUZZ_TARGETS})
    add_executable(fuzz_replay_${t} ${t}_fuzz.cpp replay_main.cpp)
    target_link_libraries(fuzz_replay_${t} PRIVATE macromd)
    add_test(NAME FuzzReplay.${t} COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  endforeach()
  # libFuzzer itself for a few seconds a target, when clang is here (exit 77: skipped, and why).
  # It builds the code under test a second time with clang and sanitizers (preset fuzz, about 90 s
  # on 2 cores) inside the test; -DMACROMD_FUZZ_SMOKE=OFF leaves it out. A fixed seed and count
  # (scripts/fuzz) make it replay the same inputs on every machine.
  option(MACROMD_FUZZ_SMOKE "run a short libFuzzer campaign of every target in the test suite" ON)
  if(MACROMD_FUZZ_SMOKE)
    add_test(NAME FuzzSmoke.libFuzzer COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz --smoke)
    set_tests_properties(FuzzSmoke.libFuzzer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
  endif()
endif()
