# peptkit_sim: the embedded DEM (particles, the contact law, wall shapes, neighbour search, the
# engine, scenarios, observables, runs) and its H5MD output. Depends on peptkit_core only: it
# writes tracks, the forward model reads them, sim-tracer chains the two.
peptkit_library(sim
    SOURCES
        src/bed_fill.cpp
        src/bed_filling.cpp
        src/box_walls.cpp
        src/checkpoint.cpp
        src/contact_model.cpp
        src/contact_scales.cpp
        src/contact_spec.cpp
        src/cross_section.cpp
        src/dem_hertz.cpp
        src/dem_linear.cpp
        src/drum.cpp
        src/drum_mesh.cpp
        src/drum_sections.cpp
        src/drum_spec.cpp
        src/h5md_file.cpp
        src/h5md_series.cpp
        src/hertz_normal.cpp
        src/linear_normal.cpp
        src/linear_tangential.cpp
        src/mesh_slab.cpp
        src/mesh_walls.cpp
        src/neighbour_list.cpp
        src/observables.cpp
        src/particles.cpp
        src/rolling_resistance.cpp
        src/run.cpp
        src/run_size.cpp
        src/scenario.cpp
        src/scenario_key_tables.cpp
        src/scenario_reference.cpp
        src/scenario_schema.cpp
        src/section_drum.cpp
        src/simulation.cpp
        src/species_counts.cpp
        src/stl_file.cpp
        src/toml_table_reader.cpp
        src/toml_writer.cpp
        src/triangle_mesh.cpp
        src/validation.cpp
        src/value_checker.cpp
        src/wall_contact.cpp
    PUBLIC peptkit::core Eigen3::Eigen
    PRIVATE OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus)

# The validation study's figures: a target of its own above sim and fields.
add_subdirectory(figures)
# The analysis of a run's output (sim-tracer analyse): a target of its own above sim and fields.
add_subdirectory(analysis)

# The engine's instantiations are the heaviest files to compile: each in a translation unit of
# its own, so that a parallel build compiles them side by side.
set_source_files_properties(src/dem_linear.cpp src/dem_hertz.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
