#include "peptkit/fields_figures/grid_heat_map.hpp"

#include <string>

#include "peptkit/core/error.hpp"

namespace peptkit::fields_figures {

using fields::Grid;

namespace {

const char* const axis_names[3] = {"x", "y", "z"};

void check_axes(int horizontal, int vertical, const char* what) {
    if (horizontal < 0 || horizontal > 2 || vertical < 0 || vertical > 2 ||
        horizontal == vertical) {
        throw core::ParameterError(std::string(what) +
                                   ": the map's axes must be two different of " +
                                   "0 (x), 1 (y), 2 (z); got " + std::to_string(horizontal) +
                                   " and " + std::to_string(vertical));
    }
}

// The grid index of map cell (i, j) on the plane (horizontal, vertical) of a projection.
std::size_t plane_index(const Grid& grid, int horizontal, int vertical, std::size_t i,
                        std::size_t j) {
    std::size_t ijk[3] = {0, 0, 0};
    ijk[horizontal] = i;
    ijk[vertical] = j;
    return grid.index(ijk[0], ijk[1], ijk[2]);
}

void check_plane(const Grid& grid, int horizontal, int vertical, const char* what) {
    check_axes(horizontal, vertical, what);
    const int third = 3 - horizontal - vertical;
    if (grid.shape[third] != 1) {
        throw core::ParameterError(std::string(what) + ": the grid has " +
                                   std::to_string(grid.shape[third]) + " cells along " +
                                   axis_names[third] +
                                   "; a map needs a projection along it (one cell) first");
    }
}

}  // namespace

plot::HeatMap heat_map_of(const Grid& grid, const std::vector<double>& values, int horizontal,
                          int vertical) {
    check_plane(grid, horizontal, vertical, "heat map");
    if (values.size() != grid.cells()) {
        throw core::ParameterError("heat map: " + std::to_string(values.size()) +
                                   " values for a grid of " + std::to_string(grid.cells()) +
                                   " cells");
    }
    plot::HeatMap m;
    m.x_label = std::string(axis_names[horizontal]) + " (mm)";
    m.y_label = std::string(axis_names[vertical]) + " (mm)";
    m.x0 = grid.origin[horizontal];
    m.y0 = grid.origin[vertical];
    m.dx = grid.spacing[horizontal];
    m.dy = grid.spacing[vertical];
    m.nx = grid.shape[horizontal];
    m.ny = grid.shape[vertical];
    m.values.resize(m.nx * m.ny);
    for (std::size_t i = 0; i < m.nx; ++i) {
        for (std::size_t j = 0; j < m.ny; ++j) {
            m.values[i * m.ny + j] = values[plane_index(grid, horizontal, vertical, i, j)];
        }
    }
    return m;
}

void add_arrows(plot::HeatMap& map, const Grid& grid, const std::vector<double>& vectors,
                int horizontal, int vertical, std::size_t every) {
    check_plane(grid, horizontal, vertical, "arrows");
    if (vectors.size() != 3 * grid.cells()) {
        throw core::ParameterError("arrows: " + std::to_string(vectors.size()) +
                                   " components for a grid of " + std::to_string(grid.cells()) +
                                   " cells (3 each expected)");
    }
    if (grid.shape[horizontal] != map.nx || grid.shape[vertical] != map.ny) {
        throw core::ParameterError("arrows: the grid's plane has " +
                                   std::to_string(grid.shape[horizontal]) + " x " +
                                   std::to_string(grid.shape[vertical]) + " cells, the map " +
                                   std::to_string(map.nx) + " x " + std::to_string(map.ny));
    }
    map.arrow_u.assign(map.nx * map.ny, 0.0);
    map.arrow_v.assign(map.nx * map.ny, 0.0);
    for (std::size_t i = 0; i < map.nx; ++i) {
        for (std::size_t j = 0; j < map.ny; ++j) {
            const std::size_t n = plane_index(grid, horizontal, vertical, i, j);
            map.arrow_u[i * map.ny + j] = vectors[3 * n + horizontal];
            map.arrow_v[i * map.ny + j] = vectors[3 * n + vertical];
        }
    }
    map.arrow_every = every;
}

}  // namespace peptkit::fields_figures
