# peptkit_sim: the embedded DEM (to come: particles, contact laws, walls, neighbour search,
# integrator, scenario, observables) and its H5MD output. Depends on peptkit_core only: it
# writes tracks, the forward model reads them, sim-tracer chains the two.
peptkit_library(sim
    SOURCES
        src/h5md_file.cpp
        src/h5md_series.cpp
        src/neighbour_list.cpp
    PUBLIC peptkit::core Eigen3::Eigen
    PRIVATE OpenMP::OpenMP_CXX)
