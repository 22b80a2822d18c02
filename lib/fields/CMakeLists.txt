# peptkit_fields: from located or simulated positions to what users publish: comparison with a
# known track, grids and fields (to come), figures (Cairo, private).
peptkit_library(fields
    SOURCES
        src/bin_paths.cpp
        src/cell_sums.cpp
        src/derive_fields.cpp
        src/grid.cpp
        src/mixing.cpp
        src/plot.cpp
        src/projection.cpp
        src/snapshot_sums.cpp
        src/track_error.cpp
    PUBLIC peptkit::core
    PRIVATE OpenMP::OpenMP_CXX)
if(CAIRO_FOUND)
    target_link_libraries(peptkit_fields PRIVATE PkgConfig::CAIRO)
    target_compile_definitions(peptkit_fields PRIVATE PEPTKIT_HAVE_CAIRO=1)
endif()
