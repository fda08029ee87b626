cmake_minimum_required(VERSION 3.20)
project(mast VERSION 0.3.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
# NLopt (Debian libnlopt-dev): the derivative-free optimizers of mast worst
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(doctest REQUIRED)

set(MAST_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports -Wrestrict on plain std::string concatenation at -O2 (a false positive in
# libstdc++'s inlined copies, GCC bug 105329): off for GCC so that real warnings stand out
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND MAST_WARNINGS -Wno-restrict)
endif()

# version header generated from the project version
configure_file(engine/version.hpp.in ${CMAKE_BINARY_DIR}/generated/mast/version.hpp @ONLY)

# --- the engine in layers (docs/design.md "Layers"): each links only the layers below -------
# core: maths, environment, dynamics, geometry, the model (scenario types, assembly, validate)
# and the simulation; no JSON, no files, no processes (test layers.core_is_pure checks it)
set(MAST_MODEL_SOURCES ${CMAKE_SOURCE_DIR}/engine/scenario/assembly.cpp
    ${CMAKE_SOURCE_DIR}/engine/scenario/diagnostics.cpp
    ${CMAKE_SOURCE_DIR}/engine/scenario/validate.cpp
    ${CMAKE_SOURCE_DIR}/engine/scenario/check_actuation.cpp
    ${CMAKE_SOURCE_DIR}/engine/scenario/check_work.cpp
    ${CMAKE_SOURCE_DIR}/engine/scenario/dispersion_names.cpp)
file(GLOB MAST_CORE_SOURCES CONFIGURE_DEPENDS engine/core/*.cpp engine/environment/*.cpp
     engine/dynamics/*.cpp engine/geometry/*.cpp engine/sim/*.cpp)
list(APPEND MAST_CORE_SOURCES ${MAST_MODEL_SOURCES})
# io: the scenario loader (JSON), the output writers, the report
file(GLOB MAST_IO_SOURCES CONFIGURE_DEPENDS engine/scenario/*.cpp engine/output/*.cpp
     engine/report/*.cpp)
list(REMOVE_ITEM MAST_IO_SOURCES ${MAST_MODEL_SOURCES})
# campaigns: Monte Carlo draws, runs, statistics, campaign directories and workers
file(GLOB MAST_CAMPAIGN_SOURCES CONFIGURE_DEPENDS engine/mc/*.cpp)
# the MPI campaign is not in the library (libmast.so does not depend on MPI): mast_mpi below
list(FILTER MAST_CAMPAIGN_SOURCES EXCLUDE REGEX "/engine/mc/campaign_mpi(_none)?\\.cpp$")
# the visual report's page template, embedded in the library (engine/report/template/)
set(MAST_REPORT_TEMPLATE_DIR ${CMAKE_SOURCE_DIR}/engine/report/template)
set(MAST_REPORT_TEMPLATE_CPP ${CMAKE_BINARY_DIR}/generated/report_template.cpp)
file(GLOB MAST_REPORT_TEMPLATE_JS CONFIGURE_DEPENDS ${MAST_REPORT_TEMPLATE_DIR}/report_*.js)
add_custom_command(OUTPUT ${MAST_REPORT_TEMPLATE_CPP}
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${MAST_REPORT_TEMPLATE_DIR} -DOUT=${MAST_REPORT_TEMPLATE_CPP}
          -P ${CMAKE_SOURCE_DIR}/engine/report/embed_template.cmake
  DEPENDS ${MAST_REPORT_TEMPLATE_DIR}/report.html ${MAST_REPORT_TEMPLATE_DIR}/report.css
          ${MAST_REPORT_TEMPLATE_JS} ${CMAKE_SOURCE_DIR}/engine/report/embed_template.cmake
  COMMENT "Embedding the report template" VERBATIM)
set_source_files_properties(${MAST_REPORT_TEMPLATE_CPP} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)

add_library(mast_core OBJECT ${MAST_CORE_SOURCES})
target_include_directories(mast_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/engine>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)
target_link_libraries(mast_core PUBLIC PkgConfig::ODE PkgConfig::CCD Eigen3::Eigen)
add_library(mast_io OBJECT ${MAST_IO_SOURCES} ${MAST_REPORT_TEMPLATE_CPP})
target_link_libraries(mast_io PUBLIC mast_core nlohmann_json::nlohmann_json)
add_library(mast_campaigns OBJECT ${MAST_CAMPAIGN_SOURCES})
target_link_libraries(mast_campaigns PUBLIC mast_io PkgConfig::NLOPT)
set(MAST_LAYERS mast_core mast_io mast_campaigns)
set(MAST_LAYER_OBJECTS $<TARGET_OBJECTS:mast_core> $<TARGET_OBJECTS:mast_io>
    $<TARGET_OBJECTS:mast_campaigns>)
foreach(layer ${MAST_LAYERS})
  target_compile_options(${layer} PRIVATE ${MAST_WARNINGS})
endforeach()

add_library(mast_static STATIC ${MAST_LAYER_OBJECTS})
set_target_properties(mast_static PROPERTIES OUTPUT_NAME mast)
target_link_libraries(mast_static PUBLIC ${MAST_LAYERS})

add_library(mast_shared SHARED ${MAST_LAYER_OBJECTS})
set_target_properties(mast_shared PROPERTIES OUTPUT_NAME mast VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR})
target_link_libraries(mast_shared PUBLIC ${MAST_LAYERS})

# the command line
file(GLOB MAST_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(mast ${MAST_CLI_SOURCES})
target_compile_options(mast PRIVATE ${MAST_WARNINGS})

# MPI campaigns (mast mc --mpi; engine/mc/campaign_mpi.hpp), when MPI is found (Open MPI:
# Debian libopenmpi-dev, openmpi-bin); without it the build works and --mpi says so
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(mast_mpi STATIC engine/mc/campaign_mpi.cpp)
  target_link_libraries(mast_mpi PUBLIC mast_static PRIVATE MPI::MPI_CXX)
  message(STATUS "MPI campaigns: on (${MPIEXEC_EXECUTABLE})")
else()
  add_library(mast_mpi STATIC engine/mc/campaign_mpi_none.cpp)
  target_link_libraries(mast_mpi PUBLIC mast_static)
  message(STATUS "MPI campaigns: off (MPI not found; mast mc --mpi says so)")
endif()
target_compile_options(mast_mpi PRIVATE ${MAST_WARNINGS})
target_link_libraries(mast PRIVATE mast_mpi)

# benchmarks (off in the sanitizer builds, which never run them)
option(MAST_BUILD_BENCH "Build the benchmarks (mast_bench)" ON)
if(MAST_BUILD_BENCH)
file(GLOB MAST_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
add_executable(mast_bench ${MAST_BENCH_SOURCES})
target_compile_options(mast_bench PRIVATE ${MAST_WARNINGS})
target_compile_definitions(mast_bench PRIVATE MAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           MAST_CLI_PATH="$<TARGET_FILE:mast>")
target_link_libraries(mast_bench PRIVATE mast_static)
add_dependencies(mast_bench mast)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(mast_bench PRIVATE MAST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
endif()

# tests
enable_testing()
file(GLOB_RECURSE MAST_TEST_SOURCES CONFIGURE_DEPENDS test/*.cpp)
# a doctest executable of the suite: sources (and EXCLUDE_FROM_ALL) in ARGN
function(mast_test_executable name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${MAST_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    MAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MAST_BINARY_DIR="${CMAKE_BINARY_DIR}"
    MAST_CLI_PATH="$<TARGET_FILE:mast>")
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/test)
  target_link_libraries(${name} PRIVATE mast_static doctest::doctest)
  add_dependencies(${name} mast)
endfunction()
# the MPI campaign test runs mpirun when MPI was found (on that one file: the others' compile
# lines, and so their ccache entries, stay as they are)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  set_source_files_properties(test/mc/campaign_mpi_test.cpp PROPERTIES
                              COMPILE_DEFINITIONS "MAST_MPIEXEC=\"${MPIEXEC_EXECUTABLE}\"")
endif()
mast_test_executable(mast_tests ${MAST_TEST_SOURCES})
# the concurrent parts only (campaign workers, interrupts), for the ThreadSanitizer build
# (make test-tsan): the suite's other files need not be compiled there
file(GLOB MAST_MC_TEST_SOURCES CONFIGURE_DEPENDS test/mc/*.cpp)
mast_test_executable(mast_tests_mc EXCLUDE_FROM_ALL test/test_main.cpp ${MAST_MC_TEST_SOURCES})
# one CTest test per test source file (doctest's -sf filter): test names may hold commas and
# semicolons, which doctest_discover_tests would turn into filters that match nothing
foreach(test_source ${MAST_TEST_SOURCES})
  file(RELATIVE_PATH test_name ${CMAKE_SOURCE_DIR}/test ${test_source})
  get_filename_component(test_file ${test_source} NAME)
  if(NOT test_file STREQUAL "test_main.cpp")
    add_test(NAME ${test_name} COMMAND mast_tests -sf=*/${test_file})
  endif()
endforeach()

# the core layer includes no JSON, file or process header (and nothing of the layers above)
add_test(NAME layers.core_is_pure
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${CMAKE_SOURCE_DIR}/test/layers/check_core_includes.cmake)

# --- the C ABI (bindings_c/include/mast/mast.h): libmast.so exports only mast_ symbols -------
# the engine objects are hidden; the ABI functions are marked MAST_API, and a version script
# keeps the standard library's template instantiations local too
set_target_properties(${MAST_LAYERS} PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_sources(mast_shared PRIVATE bindings_c/mast_c.cpp)
# mast.h: dllexport while building the library, dllimport for its consumers (Windows)
target_compile_definitions(mast_shared PRIVATE MAST_BUILDING_LIBRARY)
target_compile_options(mast_shared PRIVATE ${MAST_WARNINGS})
target_include_directories(mast_shared PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/bindings_c/include>)
set_target_properties(mast_shared PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON
                      LINK_DEPENDS ${CMAKE_SOURCE_DIR}/bindings_c/mast.map)
target_link_options(mast_shared PRIVATE
                    "LINKER:--version-script=${CMAKE_SOURCE_DIR}/bindings_c/mast.map")
# the doctest in test/abi calls the C functions next to mast::Simulation
target_sources(mast_tests PRIVATE bindings_c/mast_c.cpp)

# the example host, in C
add_executable(mast_host bindings_c/examples/host.c)
set_target_properties(mast_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(mast_host PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(mast_host PRIVATE mast_shared)

# the host loop's CPU time in C (against bindings_c/python/bench_loop.py; not a test)
add_executable(mast_loop_cpu bindings_c/examples/loop_cpu.c)
set_target_properties(mast_loop_cpu PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(mast_loop_cpu PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(mast_loop_cpu PRIVATE mast_shared)

# C API tests: C99, strict warnings, against the shared library
find_package(Threads REQUIRED)
file(GLOB MAST_C_API_TESTS CONFIGURE_DEPENDS test/c_api/*.c)
foreach(src IN LISTS MAST_C_API_TESTS)
  get_filename_component(name ${src} NAME_WE)
  add_executable(c_api_${name} ${src})
  set_target_properties(c_api_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                        C_EXTENSIONS OFF)
  target_compile_options(c_api_${name} PRIVATE -Wall -Wextra -pedantic -Werror)
  target_compile_definitions(c_api_${name} PRIVATE MAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             MAST_CLI="$<TARGET_FILE:mast>")
  target_link_libraries(c_api_${name} PRIVATE mast_shared Threads::Threads m)
  add_dependencies(c_api_${name} mast)
  add_test(NAME c_api.${name} COMMAND c_api_${name})
endforeach()
add_test(NAME c_api.exports_only_mast
         COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:mast_shared> -DNM=${CMAKE_NM}
                 -P ${CMAKE_SOURCE_DIR}/test/c_api/check_exports.cmake)
add_test(NAME c_api.host_example
         COMMAND mast_host ${CMAKE_SOURCE_DIR}/scenarios/separation_demo.json)
set_tests_properties(c_api.host_example PROPERTIES PASS_REGULAR_EXPRESSION "minimum clearance")
add_test(NAME c_api.host_example_draw
         COMMAND mast_host ${CMAKE_SOURCE_DIR}/test/c_api/mc_small.json 7 2)
set_tests_properties(c_api.host_example_draw PROPERTIES
                     PASS_REGULAR_EXPRESSION "upper_stage.attitude_deg.x.*minimum clearance")

# the Python module over the ABI (ctypes), run when python3 is there
find_program(MAST_PYTHON3 python3)
if(MAST_PYTHON3)
  add_test(NAME c_api.python_example
           COMMAND ${MAST_PYTHON3} ${CMAKE_SOURCE_DIR}/bindings_c/python/example.py
                   ${CMAKE_SOURCE_DIR}/scenarios/separation_demo.json
                   ${CMAKE_SOURCE_DIR}/test/c_api/mc_small.json python_example_mc)
  set_tests_properties(c_api.python_example PROPERTIES
                       ENVIRONMENT "MAST_LIBRARY=$<TARGET_FILE:mast_shared>")
  # the module's test and its pip install with Debian's python3 when there (make deps gives it
  # numpy, pip, setuptools and wheel: the numpy arrays are tested, and pip works offline),
  # else with the python3 on the path (without numpy the test checks numpy=True's error)
  find_program(MAST_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  set(MAST_MODULE_PYTHON3 ${MAST_PYTHON3})
  if(MAST_DEBIAN_PYTHON3)
    set(MAST_MODULE_PYTHON3 ${MAST_DEBIAN_PYTHON3})
  endif()
  add_test(NAME c_api.python_module
           COMMAND ${MAST_MODULE_PYTHON3} ${CMAKE_SOURCE_DIR}/bindings_c/python/test_mast.py
                   ${CMAKE_SOURCE_DIR} python_module_work)
  set_tests_properties(c_api.python_module PROPERTIES
                       ENVIRONMENT "MAST_LIBRARY=$<TARGET_FILE:mast_shared>")
  if(NOT MAST_MODULE_PYTHON3 STREQUAL MAST_PYTHON3)
    # and the other Python too (numpy or not, the module works)
    add_test(NAME c_api.python_module_path_python
             COMMAND ${MAST_PYTHON3} ${CMAKE_SOURCE_DIR}/bindings_c/python/test_mast.py
                     ${CMAKE_SOURCE_DIR} python_module_work2)
    set_tests_properties(c_api.python_module_path_python PROPERTIES
                         ENVIRONMENT "MAST_LIBRARY=$<TARGET_FILE:mast_shared>")
  endif()
  # pip-installable from the checkout (a copy of bindings_c/python, so that the build's files
  # stay out of the source tree; offline: the installed setuptools, no index)
  add_test(NAME c_api.python_pip_install
           COMMAND sh ${CMAKE_SOURCE_DIR}/test/c_api/python_pip_install.sh ${MAST_MODULE_PYTHON3}
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(c_api.python_pip_install PROPERTIES
                       ENVIRONMENT "MAST_LIBRARY=$<TARGET_FILE:mast_shared>")
endif()

# the CLI's progress line is unit-tested (test/cli/progress_test.cpp)
target_sources(mast_tests PRIVATE cli/progress.cpp)
# read-backs by independent Python scripts: the CCSDS exports (a parser written from the
# standards) and the progress of mast mc on a pseudo-terminal
if(MAST_PYTHON3)
  add_test(NAME output.ccsds_read_back
           COMMAND ${MAST_PYTHON3} ${CMAKE_SOURCE_DIR}/test/output/ccsds_read_back.py
                   --mast $<TARGET_FILE:mast> --source ${CMAKE_SOURCE_DIR}
                   --out ${CMAKE_BINARY_DIR}/test_tmp/output/ccsds_read_back)
  add_test(NAME cli.progress_pty
           COMMAND ${MAST_PYTHON3} ${CMAKE_SOURCE_DIR}/test/cli/progress_pty.py $<TARGET_FILE:mast>
                   ${CMAKE_SOURCE_DIR}/scenarios/single_separation.json
                   ${CMAKE_BINARY_DIR}/test_tmp/cli/progress_pty)
endif()

# --- the libFuzzer target (make fuzz; clang only, in build-fuzz/) ---------------------------
# configured by `make fuzz` with CC=clang-14 CXX=clang++-14 and the engine compiled with
# -fsanitize=fuzzer-no-link,address,undefined; only this target is built there
option(MAST_FUZZ "Build the libFuzzer target mast_fuzz_scenario (needs clang)" OFF)
if(MAST_FUZZ)
  # only what the loader and the assembly use (not the simulation): a shorter build
  file(GLOB MAST_FUZZ_ENGINE_SOURCES CONFIGURE_DEPENDS engine/scenario/*.cpp engine/core/*.cpp
       engine/geometry/*.cpp engine/environment/*.cpp)
  add_executable(mast_fuzz_scenario EXCLUDE_FROM_ALL fuzz/scenario_fuzz.cpp
                 ${MAST_FUZZ_ENGINE_SOURCES} engine/dynamics/mass_properties.cpp
                 engine/mc/dispersion.cpp)
  target_include_directories(mast_fuzz_scenario PRIVATE ${CMAKE_SOURCE_DIR}/engine
                             ${CMAKE_BINARY_DIR}/generated ${CMAKE_SOURCE_DIR}/test)
  target_compile_definitions(mast_fuzz_scenario PRIVATE MAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(mast_fuzz_scenario PRIVATE -fsanitize=fuzzer)
  target_link_options(mast_fuzz_scenario PRIVATE -fsanitize=fuzzer)
  target_link_libraries(mast_fuzz_scenario PRIVATE PkgConfig::CCD Eigen3::Eigen
                        nlohmann_json::nlohmann_json)
endif()
