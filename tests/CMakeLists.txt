find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per layer (unit; physics against closed forms; scenario; command line).
foreach(layer unit physics scenario cli)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(layer_sources)
    add_executable(test_${layer} ${layer_sources})
    target_link_libraries(test_${layer} PRIVATE sandwall_core GTest::gtest_main)
    target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${layer} PRIVATE SANDWALL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                     SANDWALL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                     SANDWALL_BINARY="$<TARGET_FILE:sandwall>")
    # Only the command-line tests run the executable (the sanitizer build skips it).
    if(layer STREQUAL "cli")
      add_dependencies(test_${layer} sandwall)
    endif()
    gtest_discover_tests(test_${layer} PROPERTIES LABELS ${layer} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# The docs' references: every relative link and named docs/runs/ record exists, every
# command of the README's table answers --help (tools/docs/check_docs.py).
if(Python_EXECUTABLE)
  add_test(NAME Docs.LinksRecordsAndCommandsExist
           COMMAND ${Python_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/docs/check_docs.py ${CMAKE_SOURCE_DIR}
                   $<TARGET_FILE:sandwall>)
  set_tests_properties(Docs.LinksRecordsAndCommandsExist PROPERTIES LABELS cli)
endif()

# The domain decomposition against one process, under the MPI launcher with 1–4
# ranks (more ranks than cores: oversubscribed, one OpenMP thread each; and 2 ranks of
# 2 threads). The launcher's own settings travel in its environment: root may run it
# (the CI container), ranks may outnumber cores.
if(SANDWALL_HAVE_MPI)
  add_executable(test_mpi ${CMAKE_CURRENT_SOURCE_DIR}/mpi/decomposition_test.cpp)
  target_link_libraries(test_mpi PRIVATE sandwall_core GTest::gtest)
  set(mpi_environment OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
                      OMP_WAIT_POLICY=passive)
  # Each run leaves the state it saved on its rank count in one directory and resumes
  # those the runs before it left: states saved on R ranks resume on R' ≠ R. The
  # directory is emptied first, and the runs are ordered.
  set(mpi_states ${CMAKE_CURRENT_BINARY_DIR}/mpi_states)
  add_test(NAME Decomposition.ClearStates COMMAND ${CMAKE_COMMAND} -E rm -rf ${mpi_states})
  set_tests_properties(Decomposition.ClearStates PROPERTIES LABELS mpi FIXTURES_SETUP mpi_states)
  set(previous Decomposition.ClearStates)
  foreach(ranks 1 2 3 4)
    add_test(NAME Decomposition.Ranks${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:test_mpi>)
    set_tests_properties(Decomposition.Ranks${ranks} PROPERTIES LABELS mpi TIMEOUT 300
                         ENVIRONMENT "${mpi_environment};OMP_NUM_THREADS=1;SANDWALL_TEST_STATE_DIR=${mpi_states}"
                         FIXTURES_REQUIRED mpi_states DEPENDS ${previous})
    set(previous Decomposition.Ranks${ranks})
  endforeach()
  add_test(NAME Decomposition.Ranks2Threads2 COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:test_mpi>)
  set_tests_properties(Decomposition.Ranks2Threads2 PROPERTIES LABELS mpi TIMEOUT 300
                       ENVIRONMENT "${mpi_environment};OMP_NUM_THREADS=2;SANDWALL_TEST_STATE_DIR=${mpi_states}"
                       FIXTURES_REQUIRED mpi_states DEPENDS ${previous})
endif()
if(SANDWALL_HAVE_MPI)
  # What does not yet run across ranks says so, on every rank, and stops them all.
  # The wall shear test on 2 and 3 ranks, killed and resumed on another rank count, the
  # triaxial test on 3 ranks and the 2D mode on 2, the preparation on ranks (killed in
  # its growth, its settling, its μ_c search and resumed on another rank count), and both
  # tests with clumps, against one process: the run directories' files byte for byte.
  add_test(NAME Decomposition.LabTestsOnRanksAreTheOneProcessRuns
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/lab_tests_on_ranks.sh $<TARGET_FILE:sandwall> ${MPIEXEC_EXECUTABLE}
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_lab_tests)
  set_tests_properties(Decomposition.LabTestsOnRanksAreTheOneProcessRuns PROPERTIES LABELS mpi TIMEOUT 900
                       ENVIRONMENT "${mpi_environment};OMP_NUM_THREADS=1")
  add_test(NAME Decomposition.CheckRefusesRanks
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:sandwall> check
                   ${CMAKE_SOURCE_DIR}/examples/quick/wall_shear_Rn1.toml)
  set_tests_properties(Decomposition.CheckRefusesRanks PROPERTIES LABELS mpi TIMEOUT 120
                       ENVIRONMENT "${mpi_environment};OMP_NUM_THREADS=1"
                       PASS_REGULAR_EXPRESSION "only `sandwall run`, `resume` and `bench` run across MPI ranks")
  add_test(NAME Decomposition.AnErrorOnOneRankStopsAll
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:sandwall> bench --packing
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/no_such_packing.txt)
  set_tests_properties(Decomposition.AnErrorOnOneRankStopsAll PROPERTIES LABELS mpi TIMEOUT 120
                       ENVIRONMENT "${mpi_environment};OMP_NUM_THREADS=1"
                       PASS_REGULAR_EXPRESSION "sandwall \\(rank [01] of 2\\): error: .*no_such_packing")
endif()
