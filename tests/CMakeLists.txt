# Tests, by ctest label: unit (no MPI or one rank, seconds), integration (whole runs, minutes),
# stability (hard cases), slow (not run by CI).
find_package(GTest REQUIRED)
include(GoogleTest)

set(GYRIFY_MPIEXEC ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG})
if(NOT DEFINED ENV{OMPI_ALLOW_RUN_AS_ROOT})
  # ctest runs as root on CI machines; Open MPI refuses that unless told.
  set(GYRIFY_MPI_ROOT_FLAGS --allow-run-as-root)
endif()

# A unit test executable with plain gtest_main.
function(gyrify_unit_test name)
  add_executable(${name} unit/${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GYRIFY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

gyrify_unit_test(test_scene gyrify_scene)
gyrify_unit_test(test_material gyrify_material)
gyrify_unit_test(test_material_laws gyrify_material)
gyrify_unit_test(test_law_registry gyrify_scene gyrify_assembly)
gyrify_unit_test(test_quad_element gyrify_assembly)
gyrify_unit_test(test_result_file gyrify_io)
gyrify_unit_test(test_mesh gyrify_mesh)
gyrify_unit_test(test_observables gyrify_observables)
gyrify_unit_test(test_plate_stability gyrify_plate)
gyrify_unit_test(test_bilayer_stability gyrify_plate)
gyrify_unit_test(test_sweep gyrify_jobs)
gyrify_unit_test(test_extrapolation gyrify_jobs)

# An MPI test executable (gtest with Tpetra's ScopeGuard), run on `ranks` ranks under one label.
add_library(gyrify_mpi_gtest_main STATIC mpi_gtest_main.cpp)
target_link_libraries(gyrify_mpi_gtest_main PUBLIC trilinos_iface GTest::gtest)
function(gyrify_mpi_test name dir label ranks)
  if(NOT TARGET ${name})
    add_executable(${name} ${dir}/${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARGN} gyrify_mpi_gtest_main)
    target_compile_definitions(${name} PRIVATE GYRIFY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               GYRIFY_BINARY="$<TARGET_FILE:gyrify>")
  endif()
  add_test(NAME ${name}_np${ranks}
           COMMAND ${GYRIFY_MPIEXEC} ${ranks} ${GYRIFY_MPI_ROOT_FLAGS} --oversubscribe
                   $<TARGET_FILE:${name}>)
  set_tests_properties(${name}_np${ranks} PROPERTIES LABELS ${label} PROCESSORS ${ranks})
endfunction()

gyrify_mpi_test(test_direct_solver unit unit 1 gyrify_solvers)
gyrify_mpi_test(test_direct_solver unit unit 2 gyrify_solvers)
gyrify_mpi_test(test_assembler unit unit 1 gyrify_effects)
gyrify_mpi_test(test_assembler unit unit 2 gyrify_effects)
gyrify_mpi_test(test_perturbation unit unit 1 gyrify_assembly)
gyrify_mpi_test(test_perturbation unit unit 2 gyrify_assembly)
gyrify_mpi_test(test_model_evaluator unit unit 1 gyrify_solvers)
gyrify_mpi_test(test_model_evaluator unit unit 2 gyrify_solvers)

gyrify_mpi_test(test_prebuckling integration integration 1 gyrify_solvers)
gyrify_mpi_test(test_prebuckling integration integration 2 gyrify_solvers)
gyrify_mpi_test(test_bifurcation integration integration 1 gyrify_solvers)
gyrify_mpi_test(test_bifurcation integration integration 2 gyrify_solvers)
gyrify_mpi_test(test_stop_request integration integration 1 gyrify_solvers)
gyrify_mpi_test(test_stop_request integration integration 2 gyrify_solvers)

# A test that runs the gyrify program (and mpirun) as separate processes: not itself an MPI
# program (tests/integration/GyrifyProcess.hpp).
function(gyrify_process_executable name)
  set(source integration/${name}.cpp)
  if(ARGC GREATER 1)
    set(source ${ARGV1})
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gyrify_io GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE GYRIFY_BINARY="$<TARGET_FILE:gyrify>"
                                             GYRIFY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} gyrify)
endfunction()
function(gyrify_process_test name label)
  gyrify_process_executable(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

gyrify_process_test(test_run_cli integration)
target_link_libraries(test_run_cli PRIVATE gyrify_plate)  # the bilayer's theta_b, computed in the test
gyrify_process_test(test_output_safety integration)
gyrify_process_test(test_failures integration)

gyrify_mpi_test(test_contact unit unit 1 gyrify_effects)
gyrify_mpi_test(test_contact unit unit 2 gyrify_effects)

gyrify_process_test(test_onset integration)
gyrify_process_test(test_refinement integration)
gyrify_process_test(test_perturbation_amplitude integration)
target_link_libraries(test_refinement PRIVATE gyrify_plate)
gyrify_process_test(test_stress_fields integration)
target_link_libraries(test_stress_fields PRIVATE gyrify_assembly gyrify_scene)
gyrify_process_test(test_restart integration)
gyrify_process_test(test_sweep_resume integration)
gyrify_process_test(test_sweep_safety integration)

# Level 16 (about 130k DOFs) is left to the `slow` label.
gyrify_process_executable(test_krylov_levels)
gtest_discover_tests(test_krylov_levels TEST_FILTER "KrylovIterations.*" PROPERTIES LABELS integration
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(test_krylov_levels TEST_FILTER "KrylovIterationsSlow.*" PROPERTIES LABELS slow
                     DISCOVERY_TIMEOUT 60)

# The hard cases (configs/stability/, docs/stability.md): one executable per label.
gyrify_process_executable(test_hard_cases stability/test_hard_cases.cpp)
gtest_discover_tests(test_hard_cases PROPERTIES LABELS stability DISCOVERY_TIMEOUT 60)
gyrify_process_executable(test_hard_cases_slow stability/test_hard_cases.cpp)
target_compile_definitions(test_hard_cases_slow PRIVATE GYRIFY_SLOW_CASES)
# thin_uneven takes about 25 min of steps on a shared core, then its theta_bifurcation search.
gtest_discover_tests(test_hard_cases_slow PROPERTIES LABELS slow TIMEOUT 5400 DISCOVERY_TIMEOUT 60)

# The default solver settings on every shipped scene (tests/stability/test_default_settings.cpp):
# the shipped resolutions in CI, the finer ones slow.
gyrify_process_executable(test_default_settings stability/test_default_settings.cpp)
target_link_libraries(test_default_settings PRIVATE gyrify_scene)
gtest_discover_tests(test_default_settings PROPERTIES LABELS stability TIMEOUT 1800 DISCOVERY_TIMEOUT 60)
gyrify_process_executable(test_default_settings_slow stability/test_default_settings.cpp)
target_link_libraries(test_default_settings_slow PRIVATE gyrify_scene)
target_compile_definitions(test_default_settings_slow PRIVATE GYRIFY_SLOW_CASES)
gtest_discover_tests(test_default_settings_slow PROPERTIES LABELS slow TIMEOUT 5400 DISCOVERY_TIMEOUT 60)

# A real single-node SLURM cluster on this host runs the small phase-map sweep as a job array
# (tests/slurm/test_slurm_sweep.sh); CI runs it (label slurm).
add_test(NAME slurm_phase_map_small
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/test_slurm_sweep.sh $<TARGET_FILE:gyrify>
                 ${PROJECT_SOURCE_DIR}/configs/sweeps/phase_map_small.yaml
                 ${PROJECT_SOURCE_DIR}/tests/slurm/check_phase_map.py
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_work)
set_tests_properties(slurm_phase_map_small PROPERTIES LABELS slurm PROCESSORS 2 TIMEOUT 1800)
# The requeue path: a point longer than its time limit is signalled, checkpoints, requeues itself
# and resumes (SLURM holds a requeued task about two minutes, so this takes 10 minutes or more).
add_test(NAME slurm_requeue
         COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/test_slurm_sweep.sh $<TARGET_FILE:gyrify>
                 ${PROJECT_SOURCE_DIR}/tests/slurm/requeue_sweep.yaml
                 ${PROJECT_SOURCE_DIR}/tests/slurm/check_requeue.py
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_requeue_work)
set_tests_properties(slurm_requeue PROPERTIES LABELS "slurm;slow" TIMEOUT 3600)

# A tiny refinement study through tools/accuracy.py (docs/accuracy.md).
add_test(NAME accuracy_study COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/integration/test_accuracy_study.py
                                     $<TARGET_FILE:gyrify> ${CMAKE_CURRENT_BINARY_DIR}/accuracy_study)
set_tests_properties(accuracy_study PROPERTIES LABELS integration PROCESSORS 2 TIMEOUT 600)
add_test(NAME phase_map_pipeline COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/integration/test_phase_map_pipeline.py
                                         $<TARGET_FILE:gyrify> ${CMAKE_CURRENT_BINARY_DIR}/phase_map_pipeline)
set_tests_properties(phase_map_pipeline PROPERTIES LABELS integration PROCESSORS 2 TIMEOUT 600)

# One point of the phase map recomputed from scratch by tools/reproduce.py, against the map's runs and bars.
add_test(NAME reproduce_point COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/integration/test_reproduce_point.py
                                      $<TARGET_FILE:gyrify> ${CMAKE_CURRENT_BINARY_DIR}/reproduce_point)
set_tests_properties(reproduce_point PROPERTIES LABELS integration TIMEOUT 900)

# The phase map's error model against known limits, and docs/data/phase_map.csv against its runs.
add_test(NAME phase_map_errors COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/unit/test_phase_map_errors.py)
set_tests_properties(phase_map_errors PROPERTIES LABELS unit TIMEOUT 60)

# The map's continuation: the runs its ledger lacks, and the narrowed sweep that runs exactly those.
add_test(NAME map_continue COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/unit/test_map_continue.py $<TARGET_FILE:gyrify>)
set_tests_properties(map_continue PROPERTIES LABELS unit TIMEOUT 60)

# The conjecture decided on the map: the groupings by ratio and by gradient tell the variables apart.
add_test(NAME conjecture_map COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/unit/test_conjecture_map.py)
set_tests_properties(conjecture_map PROPERTIES LABELS unit TIMEOUT 60)

# The result as ParaView's default XDMF reader draws it (python3-paraview, tools/install-deps.sh).
find_program(GYRIFY_PVPYTHON pvpython)
if(GYRIFY_PVPYTHON)
  add_test(NAME paraview_reader COMMAND ${GYRIFY_PVPYTHON} ${PROJECT_SOURCE_DIR}/tests/integration/test_paraview_reader.py
                                        $<TARGET_FILE:gyrify> ${CMAKE_CURRENT_BINARY_DIR}/paraview_reader)
else()
  add_test(NAME paraview_reader COMMAND ${CMAKE_COMMAND} -E echo "pvpython not found: run tools/install-deps.sh")
  set_tests_properties(paraview_reader PROPERTIES WILL_FAIL TRUE)
endif()
set_tests_properties(paraview_reader PROPERTIES LABELS integration TIMEOUT 300)

# Rules of the repository itself (tests/repository/check_repository.py): no reference to a file
# outside it, every file named in it tracked, no function over 60 lines, every result name from the schema, the
# fresh-machine figures quoted as docs/install.md records them.
foreach(rule references paths functions schema quoted)
  add_test(NAME repository_${rule} COMMAND /usr/bin/python3
                                           ${PROJECT_SOURCE_DIR}/tests/repository/check_repository.py ${rule})
  set_tests_properties(repository_${rule} PROPERTIES LABELS unit)
endforeach()

# configs/README.md's key tables are those the key table prints (tools/key_tables.py writes them).
add_test(NAME repository_key_tables COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/key_tables.py --check --gyrify
                                            $<TARGET_FILE:gyrify>)
set_tests_properties(repository_key_tables PROPERTIES LABELS unit)

# The one rule of the Python tools (tests/repository/check_tools.py, tools/README.md): the rule on
# the tree, every tool under a Python without numpy (one line and exit 2, never a traceback), the
# package installed offline into a venv (skipped, exit 77, without python3-venv and python3-pip).
foreach(rule rule without_modules package)
  add_test(NAME python_tools_${rule} COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/repository/check_tools.py ${rule})
  set_tests_properties(python_tools_${rule} PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)
endforeach()
