# Tests that run under mpirun (MACROMD_MPI): the halo and migration against a serial reference
# and failures agreed by every rank, on 2, 3 and 4 ranks, and whole runs through the binary
# (mpi_runs_test.py; operations: mpi_operations_test.py; checkpoints, damage outputs and
# failures: mpi_checkpoint_test.py). As root, OpenMPI needs the two OMPI_ALLOW_RUN_AS_ROOT
# variables; 4 ranks on 2 cores need --oversubscribe.
add_executable(test_parallel_mpi halo_migration_mpi.cpp load_balance_mpi.cpp agreed_failure_mpi.cpp)
target_link_libraries(test_parallel_mpi PRIVATE macromd GTest::gtest)
set(MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
foreach(ranks 2 3 4)
  add_test(NAME Parallel.HaloAndMigrationOn${ranks}Ranks
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                   $<TARGET_FILE:test_parallel_mpi>)
  set_tests_properties(Parallel.HaloAndMigrationOn${ranks}Ranks PROPERTIES TIMEOUT 120
                       ENVIRONMENT "${MPI_TEST_ENV}")
endforeach()
add_test(NAME Parallel.RunsOnRanks
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_runs_test.py
                 --binary $<TARGET_FILE:macromd_cli> --mpirun ${MPIEXEC_EXECUTABLE}
                 --data ${CMAKE_CURRENT_SOURCE_DIR}/../data
                 --out ${CMAKE_CURRENT_BINARY_DIR}/runs)
set_tests_properties(Parallel.RunsOnRanks PROPERTIES TIMEOUT 300 ENVIRONMENT "${MPI_TEST_ENV}")
add_test(NAME Parallel.OperationsOnRanks
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_operations_test.py
                 --binary $<TARGET_FILE:macromd_cli> --mpirun ${MPIEXEC_EXECUTABLE}
                 --data ${CMAKE_CURRENT_SOURCE_DIR}/../data
                 --examples ${PROJECT_SOURCE_DIR}/examples
                 --out ${CMAKE_CURRENT_BINARY_DIR}/operations)
set_tests_properties(Parallel.OperationsOnRanks PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${MPI_TEST_ENV}")
add_test(NAME Parallel.CheckpointsDamageAndFailuresOnRanks
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_checkpoint_test.py
                 --binary $<TARGET_FILE:macromd_cli> --mpirun ${MPIEXEC_EXECUTABLE}
                 --data ${CMAKE_CURRENT_SOURCE_DIR}/../data
                 --examples ${PROJECT_SOURCE_DIR}/examples
                 --out ${CMAKE_CURRENT_BINARY_DIR}/checkpoints)
set_tests_properties(Parallel.CheckpointsDamageAndFailuresOnRanks PROPERTIES TIMEOUT 600
                     ENVIRONMENT "${MPI_TEST_ENV}")
