# peptkit_locate: the Birmingham method and the streaming locate pipeline. The Birmingham
# method's per-LOR columns (birmingham_columns.hpp) are a private header in src/.
peptkit_library(locate
    SOURCES
        src/birmingham.cpp
        src/cutpoints.cpp
        src/line_cell_grid.cpp
        src/line_pair_cutpoint.cpp
        src/locate_pipeline.cpp
    PUBLIC peptkit::core
    PRIVATE OpenMP::OpenMP_CXX)
# The cutpoints' pair screen and pair formula must round alike in every search: no fused
# multiply-add, whatever the target (e.g. with PEPTKIT_NATIVE).
set_source_files_properties(src/cutpoints.cpp src/line_pair_cutpoint.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
