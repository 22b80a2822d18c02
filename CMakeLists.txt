# peptkit: Positron Emission Particle Tracking and DEM comparison toolkit.
cmake_minimum_required(VERSION 3.25)
project(peptkit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PEPTKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PEPTKIT_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(PEPTKIT_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PEPTKIT_NATIVE "Tune for the build machine (-march=native)" OFF)
# Unity builds: each target's sources compiled 8 to a translation unit, which parses the heavy
# headers (Eigen, HDF5, CLI11, toml++) once per 8 files: a third off a clean build. So names in
# a source file's anonymous namespace must not clash with another file's of the same target.
option(PEPTKIT_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
if(PEPTKIT_UNITY_BUILD)
    set(CMAKE_UNITY_BUILD ON)
    set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic)
if(PEPTKIT_NATIVE)
    add_compile_options(-march=native)
endif()
if(PEPTKIT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()
if(PEPTKIT_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "PEPTKIT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    # Every object carries coverage instrumentation; the fuzz targets add the libFuzzer driver.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus REQUIRED)
find_package(GSL QUIET)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO IMPORTED_TARGET cairo)

enable_testing()

include(GNUInstallDirs)
include(cmake/PeptkitLibrary.cmake)
add_subdirectory(lib)
add_subdirectory(sim)
add_subdirectory(apps)
add_subdirectory(tests)
include(cmake/PeptkitPackage.cmake)
