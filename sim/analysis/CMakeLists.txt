# peptkit_sim_analysis: `sim-tracer analyse`, the analysis of a DEM run's H5MD output that gives
# the Letter's observables (docs/analysis.md): the spectrum of E(t) (FFTW), the 1/cos^2 model
# fitted to it (GSL), the structure of its peaks, and the axial and radial segregation from the
# snapshots; its HDF5 file and figures. Above sim and plot (the charts), below the programs.
peptkit_library(sim_analysis
    SOURCES
        src/amplitude.cpp
        src/analysis_figures.cpp
        src/analysis_file.cpp
        src/analysis_run.cpp
        src/analysis_table.cpp
        src/cos2_fit.cpp
        src/peak_structure.cpp
        src/revolutions.cpp
        src/run_file.cpp
        src/section_table.cpp
        src/segregation_series.cpp
        src/spectrum.cpp
    PUBLIC peptkit::sim peptkit::plot)
# FFTW 3 (double): the spectrum (spectrum.cpp). Linked by its library paths, so that the
# installed package needs no FFTW target of its own.
pkg_check_modules(FFTW3 REQUIRED fftw3)
target_include_directories(peptkit_sim_analysis PRIVATE ${FFTW3_INCLUDE_DIRS})
target_link_libraries(peptkit_sim_analysis PRIVATE ${FFTW3_LINK_LIBRARIES})
# GSL: the nonlinear least squares of the 1/cos^2 fit (cos2_fit.cpp).
if(NOT GSL_FOUND)
    message(FATAL_ERROR "peptkit_sim_analysis needs GSL (Debian: libgsl-dev)")
endif()
target_link_libraries(peptkit_sim_analysis PRIVATE GSL::gsl)
