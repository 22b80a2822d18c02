# peptkit_plot: the figures: one canvas (Cairo, private), one colour type, the palettes, line
# charts and heat maps of values on a regular 2D lattice, written as PNG with their provenance.
# Knows nothing of grids or fields; without Cairo it builds, and writing a figure throws.
peptkit_library(plot
    SOURCES
        src/canvas.cpp
        src/chart.cpp
        src/colour.cpp
        src/heat_map.cpp
        src/palette.cpp
        src/ticks.cpp
    PUBLIC peptkit::core)
if(CAIRO_FOUND)
    target_link_libraries(peptkit_plot PRIVATE PkgConfig::CAIRO)
    target_compile_definitions(peptkit_plot PRIVATE PEPTKIT_HAVE_CAIRO=1)
endif()
