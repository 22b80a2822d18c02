add_executable(pept-fields main.cpp)
target_link_libraries(pept-fields PRIVATE peptkit::app peptkit::fields peptkit::fields_figures peptkit::studies)
