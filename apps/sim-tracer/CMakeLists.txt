add_executable(sim-tracer main.cpp accuracy_command.cpp analyse_command.cpp count_rates_command.cpp
                          lors_command.cpp
                          medium_options.cpp physics_options.cpp
                          mesh_command.cpp run_command.cpp
                          scanner_options.cpp score_command.cpp table_and_figure.cpp
                          validate_command.cpp)
target_link_libraries(sim-tracer PRIVATE peptkit::app peptkit::forward peptkit::studies
                                         peptkit::fields peptkit::plot
                                         peptkit::sim peptkit::sim_figures
                                         peptkit::sim_analysis)
