# peptkit_locate: the Birmingham method, the separation of tracks, and the streaming locate
# pipeline. The Birmingham method's per-LOR columns (birmingham_columns.hpp) are a private
# header in src/.
peptkit_library(locate
    SOURCES
        src/birmingham.cpp
        src/hdbscan.cpp
        src/locate_pipeline.cpp
        src/segregate.cpp
    PUBLIC peptkit::core
    PRIVATE OpenMP::OpenMP_CXX)
