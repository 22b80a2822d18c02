# peptkit_locate: the Birmingham method, PEPT-ML (cutpoints, HDBSCAN, the two passes), the
# separation of tracks, and the streaming locate pipeline. Private headers (the Birmingham
# method's per-LOR columns, the cell grid of the cutpoints, the HDBSCAN trees, the clusters'
# centroids) are in src/.
peptkit_library(locate
    SOURCES
        src/birmingham.cpp
        src/cluster_centroids.cpp
        src/cutpoints.cpp
        src/hdbscan.cpp
        src/hdbscan_band_select.cpp
        src/hdbscan_core_distances.cpp
        src/hdbscan_kd_tree.cpp
        src/hdbscan_spanning_tree.cpp
        src/line_cell_grid.cpp
        src/line_pair_cutpoint.cpp
        src/locate_pipeline.cpp
        src/method_settings.cpp
        src/pept_ml.cpp
        src/pept_ml_pipeline.cpp
        src/sample_driver.cpp
        src/segregate.cpp
        src/track_linking.cpp
    PUBLIC peptkit::core
    PRIVATE OpenMP::OpenMP_CXX)
# The cutpoints' pair screen and pair formula must round alike in every search: no fused
# multiply-add, whatever the target (e.g. with PEPTKIT_NATIVE).
# HDBSCAN's distances likewise, so that every search computes them with the same bits.
set_source_files_properties(src/cutpoints.cpp src/line_pair_cutpoint.cpp src/hdbscan.cpp
                            src/hdbscan_core_distances.cpp src/hdbscan_kd_tree.cpp
                            src/hdbscan_spanning_tree.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The core distances' bounds take square roots in a vectorised loop: without errno (the values
# are never negative; the roots are correctly rounded either way).
set_source_files_properties(src/hdbscan_band_select.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
# The Birmingham method's kernel keeps a translation unit of its own in unity builds (its
# file-local types in a class of the peptkit namespace are only local to a main file).
set_source_files_properties(src/birmingham.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
