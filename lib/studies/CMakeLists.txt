# peptkit_studies: studies that chain the stages (track -> scanner model -> locations -> error;
# the DEM against its closed forms).
peptkit_library(studies
    SOURCES
        src/accuracy.cpp
        src/accuracy_report.cpp
        src/dem_validation.cpp
    PUBLIC peptkit::locate peptkit::forward peptkit::fields peptkit::sim)
