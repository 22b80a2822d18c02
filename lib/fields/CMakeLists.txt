# peptkit_fields: from located or simulated positions to what users publish: grids, cell sums
# and the fields, projections, profiles and indices derived from them; fields files, .xdmf and
# comparisons. Their figures are peptkit_fields_figures' (lib/fields_figures).
peptkit_library(fields
    SOURCES
        src/bin_paths.cpp
        src/cell_sums.cpp
        src/compare.cpp
        src/derive_fields.cpp
        src/field_maps.cpp
        src/flowing_layer.cpp
        src/field_inputs.cpp
        src/fields_file.cpp
        src/fields_run.cpp
        src/frame_transform.cpp
        src/grid.cpp
        src/h5md_species.cpp
        src/h5md_tracer_input.cpp
        src/liggghts_tracer_input.cpp
        src/location_tracer_input.cpp
        src/mixing.cpp
        src/path_filters.cpp
        src/projection.cpp
        src/resample.cpp
        src/snapshot_source.cpp
        src/snapshot_sums.cpp
        src/tracer_input_formats.cpp
        src/velocity_fit.cpp
        src/xdmf.cpp
    PUBLIC peptkit::core
    PRIVATE OpenMP::OpenMP_CXX)
# GSL: the least squares of the velocity fit (velocity_fit.cpp).
if(NOT GSL_FOUND)
    message(FATAL_ERROR "peptkit_fields needs GSL (Debian: libgsl-dev)")
endif()
target_link_libraries(peptkit_fields PRIVATE GSL::gsl)
