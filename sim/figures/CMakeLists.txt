# peptkit_sim_figures: the figures of the DEM's validation study, drawn with the plot library's
# charts. Above sim and plot (neither depends on the other), below the programs.
peptkit_library(sim_figures
    SOURCES
        src/validation_charts.cpp
    PUBLIC peptkit::sim peptkit::plot)
