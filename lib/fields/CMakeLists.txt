# peptkit_fields: from located or simulated positions to what users publish: comparison with a
# known track, grids and fields (to come), figures (Cairo, private).
peptkit_library(fields
    SOURCES
        src/cairo_canvas.cpp
        src/colour_map.cpp
        src/compare.cpp
        src/fields_file.cpp
        src/heat_map.cpp
        src/plot.cpp
        src/profile_plot.cpp
        src/resample.cpp
        src/track_error.cpp
        src/xdmf.cpp
    PUBLIC peptkit::core)
if(CAIRO_FOUND)
    target_link_libraries(peptkit_fields PRIVATE PkgConfig::CAIRO)
    target_compile_definitions(peptkit_fields PRIVATE PEPTKIT_HAVE_CAIRO=1)
endif()
