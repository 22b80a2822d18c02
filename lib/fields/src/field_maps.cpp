#include "peptkit/fields/field_maps.hpp"

#include "peptkit/fields/projection.hpp"

namespace peptkit::fields {

FieldsFile field_maps(const CellSums& sums, const DeriveOptions& options) {
    FieldsFile f;
    f.kind = sums.kind;
    f.fields = derive_fields(sums, options);
    for (Plane p : planes) f.projections[plane_name(p)] = derive_fields(project(sums, p), options);
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) f.profiles[axes[a]] = derive_fields(profile(sums, a), options);
    return f;
}

}  // namespace peptkit::fields
