# Tests: one GoogleTest program per tests/unit/TARGET/test_*.cpp, CLI end-to-end scripts in tests/cli/,
# benchmarks (Google Benchmark) in tests/bench/, libFuzzer targets in tests/fuzz/.
find_package(GTest REQUIRED)
include(GoogleTest)

set(PEPTKIT_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data CACHE PATH
    "Folder with the shared real PEPT recordings (pept-example/)")

# Every library target, for the tests and benchmarks (peptkit::app: the front ends' scaffolding).
set(PEPTKIT_TEST_LIBS peptkit::core peptkit::locate peptkit::forward peptkit::fields
                      peptkit::plot peptkit::fields_figures peptkit::studies peptkit::sim
                      peptkit::sim_analysis peptkit::app OpenMP::OpenMP_CXX)

# What every test program is compiled with: include folders (white-box tests may also include
# a target's private headers, its src/ folder), libraries, definitions. Under the sanitizers
# the tests' own code is compiled at -O1 (the libraries they call keep the build's -O2) and
# with AddressSanitizer alone: the code under test (libraries, programs) carries the
# UndefinedBehaviorSanitizer's checks as well, the tests' own helpers and assertions do not.
# Those checks cost 40 % of a test file's compile (11.5 s of CPU against 7.1 s for
# tests/unit/sim/test_run.cpp), and the test files are most of that build.
function(peptkit_test_settings target)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support
                                                 ${PROJECT_SOURCE_DIR}/lib/forward/src
                                                 ${PROJECT_SOURCE_DIR}/lib/locate/src
                                                 ${PROJECT_SOURCE_DIR}/sim/src)
    target_link_libraries(${target} PRIVATE ${PEPTKIT_TEST_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE
        PEPTKIT_SHARED_DATA="${PEPTKIT_SHARED_DATA}"
        PEPTKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(PEPTKIT_SANITIZE)
        target_compile_options(${target} PRIVATE -O1 -fno-sanitize=undefined)
    endif()
endfunction()

# The headers every test parses (GoogleTest, Eigen, the standard library), precompiled once and
# shared by all test programs: a few seconds off each of some 70 files.
add_library(peptkit_test_pch OBJECT support/precompiled.cpp)
peptkit_test_settings(peptkit_test_pch)
target_precompile_headers(peptkit_test_pch PRIVATE support/precompiled.hpp)

# tests/unit/TARGET/test_CONCEPT.cpp, one folder per library target (core, locate, ...): one
# program per folder, test_TARGET, of all its files (a program per file linked 120 times in each
# of CI's two builds, the links and the test listings after them a third of the sanitizer
# build). ctest runs each test alone (--gtest_filter), so a test that crashes fails by itself.
file(GLOB_RECURSE unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
set(unit_folders "")
foreach(src IN LISTS unit_tests)
    get_filename_component(folder ${src} DIRECTORY)
    get_filename_component(folder ${folder} NAME)
    if(folder STREQUAL "unit")
        message(FATAL_ERROR "${src}: a unit test goes in tests/unit/TARGET/ (its library target's folder)")
    endif()
    list(APPEND unit_folders ${folder})
    list(APPEND unit_sources_${folder} ${src})
endforeach()
list(REMOVE_DUPLICATES unit_folders)
foreach(folder IN LISTS unit_folders)
    set(name test_${folder})
    add_executable(${name} ${unit_sources_${folder}})
    peptkit_test_settings(${name})
    target_precompile_headers(${name} REUSE_FROM peptkit_test_pch)
    # Each file compiled by itself (no unity batches): the files' helpers in their anonymous
    # namespaces share names, and two cores keep busy on 120 files.
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests
                                             UNITY_BUILD OFF)
    # Tests run two at a time on two cores: threads waiting at a barrier sleep instead of
    # spinning, or they would take the cores from the threads with work (tests time nothing).
    # One variable only: gtest_discover_tests splits a list value into separate property
    # arguments, and every property after it is lost (the label slow once was).
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-Slow*:Heavy*"
        PROPERTIES LABELS unit ENVIRONMENT "OMP_WAIT_POLICY=passive")
    # Test suites named Slow* take minutes: they carry the label slow (CI runs ctest -LE slow).
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "Slow*"
        PROPERTIES LABELS slow ENVIRONMENT "OMP_WAIT_POLICY=passive")
    # Suites named Heavy* are long computations over code the other tests also run: the label
    # heavy, which the sanitizer pass leaves out (scripts/test.sh). Only programs that have one.
    set(heavy "")
    foreach(src IN LISTS unit_sources_${folder})
        file(STRINGS ${src} heavy_here REGEX "^TEST(_F)?\\(Heavy")
        list(APPEND heavy ${heavy_here})
    endforeach()
    if(heavy)
        gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "Heavy*"
            PROPERTIES LABELS heavy ENVIRONMENT "OMP_WAIT_POLICY=passive")
    endif()
endforeach()
# The validation study's figures come from sim_figures, a layer above the test libraries.
if(TARGET test_sim)
    target_link_libraries(test_sim PRIVATE peptkit::sim_figures)
endif()
foreach(figure_test IN ITEMS test_plot test_sim test_sim_analysis)
    if(TARGET ${figure_test})
        # Their figures' text: LeakSanitizer's suppression of fontconfig (support/).
        target_sources(${figure_test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/fontconfig_leak.cpp)
    endif()
    if(CAIRO_FOUND AND TARGET ${figure_test})
        # The figure tests read the PNG back with Cairo.
        target_link_libraries(${figure_test} PRIVATE PkgConfig::CAIRO)
        target_compile_definitions(${figure_test} PRIVATE PEPTKIT_HAVE_CAIRO=1)
    endif()
endforeach()

# CLI end-to-end tests: each tests/cli/*.sh gets the build's bin/ folder and the source folder.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script IN LISTS cli_tests)
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME cli.${name}
             COMMAND bash ${script} ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} ${PEPTKIT_SHARED_DATA})
    set_tests_properties(cli.${name} PROPERTIES LABELS cli ENVIRONMENT "OMP_WAIT_POLICY=passive")
endforeach()
# The longest tests start first, so that both cores stay busy to the end: ctest runs tests in
# order of COST, which a fresh build has no timings for (seconds under the sanitizers).
foreach(name_and_cost IN ITEMS write_faults:175 sim_tracer_run:140 naming:120 pept_fields:35
                               sim_tracer_lors:31 pept_ml:16 multi_tracer:10)
    string(REPLACE ":" ";" pair ${name_and_cost})
    list(GET pair 0 name)
    list(GET pair 1 cost)
    if(TEST cli.${name})
        set_tests_properties(cli.${name} PROPERTIES COST ${cost})
    endif()
endforeach()
# Checks of the build itself (the layers' includes, links, namespaces and symbols, the installed
# package, a test for every public header, the naming): the same in every build, so
# scripts/test.sh runs them in its first build only (label build).
foreach(name IN ITEMS layering find_package public_headers naming)
    if(TEST cli.${name})
        set_tests_properties(cli.${name} PROPERTIES LABELS "cli;build")
    endif()
endforeach()

if(PEPTKIT_BENCHMARKS AND NOT PEPTKIT_FUZZ)
    find_package(benchmark REQUIRED)
    file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
    foreach(src IN LISTS bench_sources)
        get_filename_component(name ${src} NAME_WE)
        add_executable(${name} ${src})
        target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
        target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib/forward/src)
        target_link_libraries(${name} PRIVATE ${PEPTKIT_TEST_LIBS} benchmark::benchmark)
        target_compile_definitions(${name} PRIVATE PEPTKIT_SHARED_DATA="${PEPTKIT_SHARED_DATA}")
        set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
    endforeach()
endif()

if(PEPTKIT_FUZZ)
    # `fuzz_targets` builds the fuzzers alone (what scripts/test.sh needs of this build).
    add_custom_target(fuzz_targets)
    file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
    foreach(src IN LISTS fuzz_sources)
        get_filename_component(name ${src} NAME_WE)
        add_executable(${name} ${src})
        target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
        target_link_libraries(${name} PRIVATE peptkit::core)
        if(name STREQUAL "fuzz_checkpoint")
            # The checkpoint reader is the DEM's; the target changes a valid checkpoint.
            target_link_libraries(${name} PRIVATE peptkit::sim)
            target_compile_definitions(${name} PRIVATE
                PEPTKIT_FUZZ_CHECKPOINT_BASE="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/checkpoint_base.h5")
        endif()
        target_link_options(${name} PRIVATE -fsanitize=fuzzer)
        set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
        add_dependencies(fuzz_targets ${name})
    endforeach()
endif()
