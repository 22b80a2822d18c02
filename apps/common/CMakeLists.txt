# peptkit_app (alias peptkit::app): the scaffolding every command-line front end shares: one set
# of exit codes and the function that maps a program's errors to them, stop signals, the
# --threads option, the progress and summary lines on stderr, and typed CLI11 options with
# checks whose messages name the flag. For the programs in apps/ only: not installed.
add_library(peptkit_app STATIC
    src/number_checks.cpp
    src/parse_number.cpp
    src/run_program.cpp
    src/run_report.cpp
    src/stop_signals.cpp
    src/terminal_text.cpp
    src/threads_option.cpp
    src/width_height.cpp)
add_library(peptkit::app ALIAS peptkit_app)
target_include_directories(peptkit_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(peptkit_app PUBLIC cxx_std_20)
target_link_libraries(peptkit_app PUBLIC peptkit::core CLI11::CLI11 OpenMP::OpenMP_CXX)
