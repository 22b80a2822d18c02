# The PEPT libraries, one target each with its own include root (docs/architecture.md):
#   peptkit_core     LOR and location types, readers and writers, HDF5 and text utilities,
#                    seeded random streams, errors and interrupts, progress
#   peptkit_locate   the Birmingham method and the locate pipeline          (core)
#   peptkit_forward  the scanner model: tracks to LORs                      (core)
#   peptkit_fields   trajectories, grids and fields, comparison             (core)
#   peptkit_plot     figures: canvas, colours, line charts, lattice heat maps (core; Cairo private)
#   peptkit_fields_figures  the figures of a fields file                    (fields, plot)
#   peptkit_studies  studies that chain the stages (the accuracy study), comparison with a
#                    known track                                            (locate, forward, fields, plot)
# A target sees only its own headers and those of the targets it links, so an include that
# points back up the layers does not compile.
add_subdirectory(core)
add_subdirectory(locate)
add_subdirectory(forward)
add_subdirectory(fields)
add_subdirectory(plot)
add_subdirectory(fields_figures)
add_subdirectory(studies)
