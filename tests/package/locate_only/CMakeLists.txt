# A project of someone else's that only locates: find_package(peptkit COMPONENTS locate) must
# need HDF5 and OpenMP only (tests/cli/find_package.sh configures it with Eigen, GSL, toml++ and
# pkg-config, Cairo's finder, disabled).
cmake_minimum_required(VERSION 3.25)
project(peptkit_locate_consumer LANGUAGES CXX)
find_package(peptkit REQUIRED COMPONENTS locate)
add_executable(locate_consumer main.cpp)
target_link_libraries(locate_consumer PRIVATE peptkit::locate)
