# peptkit_studies: studies that chain the stages (track -> scanner model -> locations -> error),
# the comparison of located positions with known tracks, and the studies' tables and figures.
peptkit_library(studies
    SOURCES
        src/accuracy.cpp
        src/accuracy_report.cpp
        src/count_rate_report.cpp
        src/multi_track_score.cpp
        src/record_time.cpp
        src/record_tracks.cpp
        src/track_error.cpp
    PUBLIC peptkit::locate peptkit::forward peptkit::fields peptkit::plot)
