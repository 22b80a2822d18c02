# peptkit_studies: studies that chain the stages (track -> scanner model -> locations -> error).
peptkit_library(studies
    SOURCES
        src/accuracy.cpp
        src/accuracy_report.cpp
        src/count_rate_report.cpp
        src/record_time.cpp
    PUBLIC peptkit::locate peptkit::forward peptkit::fields)
