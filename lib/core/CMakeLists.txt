# peptkit_core: what every other target builds on. Depends on no other peptkit target.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/peptkit/core/version.hpp @ONLY)
peptkit_library(core
    SOURCES
        src/adac_reader.cpp
        src/atomic_file.cpp
        src/axis_rotations.cpp
        src/combined_track_reader.cpp
        src/csv_header.cpp
        src/csv_location_reader.cpp
        src/csv_location_writer.cpp
        src/csv_lor_reader.cpp
        src/csv_lor_writer.cpp
        src/csv_table_output.cpp
        src/csv_track_reader.cpp
        src/error.cpp
        src/format_table.cpp
        src/h5md_input.cpp
        src/input_head.cpp
        src/h5md_track_reader.cpp
        src/hdf5/dataset.cpp
        src/hdf5/file.cpp
        src/hdf5/handle.cpp
        src/hdf5/object.cpp
        src/hdf5_location_reader.cpp
        src/hdf5_location_writer.cpp
        src/hdf5_lor_reader.cpp
        src/hdf5_lor_writer.cpp
        src/hdf5_output.cpp
        src/liggghts_dump.cpp
        src/liggghts_track_reader.cpp
        src/location_block.cpp
        src/location_formats.cpp
        src/lor_block.cpp
        src/lor_formats.cpp
        src/lor_reader.cpp
        src/markdown_table.cpp
        src/memory_track_reader.cpp
        src/output_group.cpp
        src/output_plan.cpp
        src/printf_text.cpp
        src/progress.cpp
        src/provenance.cpp
        src/quoted_text.cpp
        src/random.cpp
        src/resource_limits.cpp
        src/same_file.cpp
        src/screens_lor_reader.cpp
        src/staging_lock.cpp
        src/text_items.cpp
        src/text_lines.cpp
        src/text_output.cpp
        src/time_order.cpp
        src/track_reader.cpp
        src/track_samples.cpp
        src/write_text_file.cpp
    PUBLIC hdf5::hdf5)
target_include_directories(peptkit_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/peptkit/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/peptkit/core)
