# peptkit_fields: from located or simulated positions to what users publish: comparison with a
# known track, grids and fields (to come), figures (Cairo, private).
peptkit_library(fields
    SOURCES
        src/field_inputs.cpp
        src/frame_transform.cpp
        src/h5md_checks.cpp
        src/path_filters.cpp
        src/plot.cpp
        src/snapshot_source.cpp
        src/track_error.cpp
        src/velocity_fit.cpp
    PUBLIC peptkit::core
    PRIVATE OpenMP::OpenMP_CXX)
# GSL: the least squares of the velocity fit (velocity_fit.cpp).
if(NOT GSL_FOUND)
    message(FATAL_ERROR "peptkit_fields needs GSL (Debian: libgsl-dev)")
endif()
target_link_libraries(peptkit_fields PRIVATE GSL::gsl)
if(CAIRO_FOUND)
    target_link_libraries(peptkit_fields PRIVATE PkgConfig::CAIRO)
    target_compile_definitions(peptkit_fields PRIVATE PEPTKIT_HAVE_CAIRO=1)
endif()
