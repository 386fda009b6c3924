cmake_minimum_required(VERSION 3.20)
project(gyrify LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)            # C++20 breaks a Trilinos 13.2 header (docs/install.md)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Trilinos 13.2 REQUIRED COMPONENTS
  Teuchos Tpetra Belos Ifpack2 Amesos2 MueLu Thyra ThyraTpetraAdapters Stratimikos NOX Anasazi)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
# MUMPS (libmumps-dev): the direct route's L D L^T factorisation, through its own C interface.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(DMUMPS_LIBRARY dmumps REQUIRED)
find_library(MUMPS_COMMON_LIBRARY mumps_common REQUIRED)

# Trilinos 13.2 targets carry no include directories: add them once, as SYSTEM (no warnings).
add_library(trilinos_iface INTERFACE)
target_include_directories(trilinos_iface SYSTEM INTERFACE
  ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
target_link_libraries(trilinos_iface INTERFACE ${Trilinos_LIBRARIES} MPI::MPI_CXX)

# --- one library per folder of engine/, jobs/ and solvers/ (docs/architecture.md) ------------------
# Trilinos-free (compile fast): files, scene, material, mesh, observables, the result schema.
# Reading inputs and writing outputs without following links (engine/files/SafeFiles.hpp): POSIX only.
add_library(gyrify_files STATIC engine/files/SafeFiles.cpp)
target_include_directories(gyrify_files PUBLIC ${PROJECT_SOURCE_DIR})

add_library(gyrify_material STATIC engine/material/MaterialLaw.cpp engine/material/NeoHookean.cpp
            engine/material/MooneyRivlin.cpp engine/material/MaterialLaws.cpp engine/material/LayerGrowth.cpp
            engine/material/CauchyStress.cpp)
target_include_directories(gyrify_material PUBLIC ${PROJECT_SOURCE_DIR})
add_library(gyrify_scene STATIC engine/scene/SceneLoader.cpp engine/scene/SceneHash.cpp engine/scene/YamlChecks.cpp
  engine/scene/SceneKeyTable.cpp)
target_include_directories(gyrify_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gyrify_scene PUBLIC gyrify_files gyrify_material yaml-cpp)


add_library(gyrify_mesh STATIC engine/mesh/ColumnPositions.cpp engine/mesh/ElementShape.cpp engine/mesh/SlabMesh.cpp engine/mesh/SeamView.cpp)
target_include_directories(gyrify_mesh PUBLIC ${PROJECT_SOURCE_DIR})

# The names of everything written for others to read (engine/io/ResultSchema.hpp): no dependency.
add_library(gyrify_schema STATIC engine/io/ResultSchema.cpp)
target_include_directories(gyrify_schema PUBLIC ${PROJECT_SOURCE_DIR})

add_library(gyrify_observables STATIC engine/observables/SurfaceObservables.cpp
  engine/observables/SelfIntersection.cpp engine/observables/StepObservables.cpp
  engine/observables/OnsetTracker.cpp engine/observables/ModeShape.cpp)
target_include_directories(gyrify_observables PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gyrify_observables PUBLIC gyrify_mesh gyrify_schema)

add_library(gyrify_io STATIC engine/io/Hdf5Arrays.cpp engine/io/ResultFile.cpp engine/io/XdmfIndex.cpp engine/io/OutputPath.cpp
  engine/io/Hdf5Support.cpp engine/io/ResultChecksums.cpp engine/io/FileRoom.cpp)
target_include_directories(gyrify_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gyrify_io PUBLIC gyrify_files gyrify_schema hdf5::hdf5 MPI::MPI_C)

# The plate stability model (docs/physics.md, The analytic model): dense LAPACK through Teuchos, no Tpetra;
# and the bilayer's 1-D linear stability (docs/bilayer_stability.md): pure C++.
add_library(gyrify_plate STATIC engine/plate/PlateStability.cpp engine/plate/BilayerStability.cpp
                                engine/plate/BilayerOperator.cpp engine/plate/LobattoBasis.cpp
                                engine/plate/BandedCholesky.cpp)
target_include_directories(gyrify_plate PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gyrify_plate PUBLIC trilinos_iface)

# Tpetra: the distributed DOFs, the terms of the energy and their sum.
add_library(gyrify_dofs STATIC engine/dofs/DofMap.cpp engine/dofs/RootGather.cpp engine/dofs/CellGather.cpp)
target_include_directories(gyrify_dofs PUBLIC ${PROJECT_SOURCE_DIR} ${METIS_INCLUDE_DIR})
target_link_libraries(gyrify_dofs PUBLIC gyrify_mesh trilinos_iface ${METIS_LIBRARY})

add_library(gyrify_assembly STATIC engine/assembly/Assembler.cpp engine/assembly/ElasticGrowthTerm.cpp
  engine/assembly/PerturbationField.cpp engine/assembly/PerturbationTerm.cpp engine/assembly/QuadElement.cpp)
target_link_libraries(gyrify_assembly PUBLIC gyrify_dofs gyrify_material gyrify_schema)

add_library(gyrify_contact STATIC engine/contact/SurfaceBarrier.cpp engine/contact/SurfaceContactTerm.cpp)
target_link_libraries(gyrify_contact PUBLIC gyrify_dofs gyrify_observables)  # and assembly's AssemblyTerm.hpp (header only)

# The terms of the effects a scene enables: the one library that sees both assembly and contact.
add_library(gyrify_effects STATIC engine/effects/SceneTerms.cpp)
target_link_libraries(gyrify_effects PUBLIC gyrify_assembly gyrify_contact)

# --- sweeps: expansion, SLURM scripts, local runner, phase maps (no Trilinos) -------------------
add_library(gyrify_jobs STATIC jobs/SweepSpec.cpp jobs/SweepPoints.cpp jobs/PointStatus.cpp
  jobs/SlurmScript.cpp jobs/LocalRunner.cpp jobs/Extrapolation.cpp jobs/PhaseMap.cpp)
target_include_directories(gyrify_jobs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gyrify_jobs PUBLIC gyrify_scene gyrify_mesh gyrify_io)

# --- NOX, Thyra, Stratimikos, Belos, MueLu, Anasazi: only here --------------------------------------------
add_library(gyrify_solvers STATIC
  solvers/SlabModelEvaluator.cpp solvers/LinearSolverSetup.cpp solvers/EnergyMerit.cpp
  solvers/StepSolver.cpp solvers/GrowthContinuation.cpp solvers/StiffnessEigenvalue.cpp
  solvers/UnfoldedBranch.cpp solvers/BranchSwitch.cpp solvers/SymmetricFactorization.cpp
  solvers/DirectLinearSolver.cpp solvers/InertiaDescent.cpp solvers/StopRequest.cpp solvers/CriticalMode.cpp)
target_include_directories(gyrify_solvers SYSTEM PRIVATE ${MUMPS_INCLUDE_DIR})
target_link_libraries(gyrify_solvers PUBLIC gyrify_effects gyrify_observables gyrify_schema gyrify_scene ${DMUMPS_LIBRARY}
  ${MUMPS_COMMON_LIBRARY} MPI::MPI_C)

# The run layer: probes, step observers, recorder (the last stage: step -> observables -> result file).
add_library(gyrify_run STATIC solvers/run/SurfaceProbe.cpp solvers/run/StressProbe.cpp solvers/run/RunRecorder.cpp
  solvers/run/OnsetBracket.cpp solvers/run/StepObservers.cpp)
target_link_libraries(gyrify_run PUBLIC gyrify_solvers gyrify_observables gyrify_io)

# --- the program ---------------------------------------------------------------------------------
set(GYRIFY_VERSION_CPP ${PROJECT_BINARY_DIR}/generated/Version.cpp)
add_custom_target(gyrify_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${GYRIFY_VERSION_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${GYRIFY_VERSION_CPP}
  COMMENT "Recording the git hash")
add_executable(gyrify
  apps/main.cpp apps/RunCommand.cpp apps/Simulation.cpp apps/CheckCommand.cpp apps/CommandLine.cpp
  apps/SceneArgument.cpp apps/ProgressLine.cpp apps/Provenance.cpp apps/StabilityCommand.cpp
  apps/BilayerStabilityCommand.cpp   apps/SweepCommand.cpp apps/StopSignal.cpp apps/MemoryEstimate.cpp apps/Help.cpp
  ${GYRIFY_VERSION_CPP})
add_dependencies(gyrify gyrify_version)
target_compile_definitions(gyrify PRIVATE GYRIFY_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(gyrify PRIVATE gyrify_run gyrify_solvers gyrify_scene gyrify_io gyrify_observables
  gyrify_plate gyrify_jobs)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# --- benchmarks (not built by default: cmake --build build --target bench_linear) ---------------
add_executable(bench_linear EXCLUDE_FROM_ALL tools/bench/linear_solver_bench.cpp)
target_link_libraries(bench_linear PRIVATE gyrify_solvers gyrify_scene MPI::MPI_CXX)
