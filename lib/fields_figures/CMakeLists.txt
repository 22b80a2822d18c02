# peptkit_fields_figures: the figures of a fields file (pept-fields --png): a grid's plane as a
# heat map, a profile as a line chart, every map and chart of a FieldsFile or a comparison.
# The adapter between the fields (grids, projections) and the plot library (lattices, charts).
peptkit_library(fields_figures
    SOURCES
        src/field_figures.cpp
        src/grid_heat_map.cpp
        src/profile_chart.cpp
    PUBLIC peptkit::fields peptkit::plot)
