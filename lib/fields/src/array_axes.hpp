// Laying a field over a grid out as an array whose axes are the grid's axes in another order,
// and back: how the fields file stores a projection (the "zy" map as (nz, ny)) or a profile,
// and how the XDMF copies are stored (x fastest, as XDMF readers take them).
//
// A field over `grid` is flat in the grid's own order (grid.hpp: x, y, z, z fastest), with
// `components` values per cell. The array has the axes `axes` (a subset of {0, 1, 2} in any
// order; the grid must have one cell along every axis left out) followed by the components:
// element (i_axes[0], ..., i_axes[n - 1], c), C order.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "peptkit/fields/grid.hpp"

namespace peptkit::fields::detail {

// The array's shape (without the components): the grid's cell counts along `axes`.
inline std::vector<std::size_t> array_shape(const Grid& grid, const std::vector<int>& axes) {
    std::vector<std::size_t> shape;
    for (int a : axes) shape.push_back(grid.shape[a]);
    return shape;
}

// Calls visit(cell, element) for every cell: its flat index in the grid's order and in the
// array's.
template <class Visit>
void for_each_cell(const Grid& grid, const std::vector<int>& axes, Visit&& visit) {
    // The stride of each grid axis in the array (0 for an axis of one cell left out).
    std::array<std::size_t, 3> stride{0, 0, 0};
    std::size_t s = 1;
    for (std::size_t n = axes.size(); n-- > 0;) {
        stride[axes[n]] = s;
        s *= grid.shape[axes[n]];
    }
    std::size_t cell = 0;
    for (std::size_t i = 0; i < grid.shape[0]; ++i)
        for (std::size_t j = 0; j < grid.shape[1]; ++j)
            for (std::size_t k = 0; k < grid.shape[2]; ++k, ++cell)
                visit(cell, i * stride[0] + j * stride[1] + k * stride[2]);
}

// The field (grid order) as the array with `axes`.
inline std::vector<double> to_array(const Grid& grid, const std::vector<double>& field,
                                    std::size_t components, const std::vector<int>& axes) {
    std::vector<double> out(field.size());
    for_each_cell(grid, axes, [&](std::size_t cell, std::size_t element) {
        for (std::size_t c = 0; c < components; ++c)
            out[element * components + c] = field[cell * components + c];
    });
    return out;
}

// The array with `axes` back in the grid's order.
inline std::vector<double> from_array(const Grid& grid, const std::vector<double>& array,
                                      std::size_t components, const std::vector<int>& axes) {
    std::vector<double> out(array.size());
    for_each_cell(grid, axes, [&](std::size_t cell, std::size_t element) {
        for (std::size_t c = 0; c < components; ++c)
            out[cell * components + c] = array[element * components + c];
    });
    return out;
}

}  // namespace peptkit::fields::detail
