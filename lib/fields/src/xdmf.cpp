// The .xdmf beside a fields file (xdmf.hpp has the axis order and why).
#include "peptkit/fields/xdmf.hpp"

#include <filesystem>

#include "array_axes.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/write_text_file.hpp"

namespace peptkit::fields {

namespace {

// The axes of the XDMF copies: z slowest, x fastest.
const std::vector<int> xdmf_axes{2, 1, 0};

// One 3D field as the .xdmf shows it.
struct XdmfField {
    std::string name;  // the attribute's name and the dataset's under /xdmf
    const std::vector<double>* values;
    std::size_t components;
};

std::vector<XdmfField> xdmf_fields(const FieldSet& s) {
    std::vector<XdmfField> out{{"occupancy", &s.occupancy, 1}};
    if (!s.velocity.empty()) out.push_back({"velocity", &s.velocity, 3});
    if (!s.speed.empty()) out.push_back({"speed", &s.speed, 1});
    if (!s.phi_small.empty()) out.push_back({"phi_small", &s.phi_small, 1});
    for (std::size_t i = 0; i < s.species_occupancy.size() && i < s.species_names.size(); ++i)
        out.push_back({"occupancy_" + s.species_names[i], &s.species_occupancy[i], 1});
    return out;
}

// Text for XML character data and attribute values.
std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

// "a b c" of the three values of an axis-indexed array, z first.
std::string zyx(const std::array<double, 3>& v) {
    std::string out;
    for (int a = 2; a >= 0; --a) {
        core::append_number(out, v[a]);
        if (a > 0) out += ' ';
    }
    return out;
}

}  // namespace

std::string xdmf_path_for(const std::string& h5_path) {
    return std::filesystem::path(h5_path).replace_extension(".xdmf").string();
}

void write_xdmf_arrays(core::h5::File& file, const FieldSet& s) {
    file.create_group("/xdmf").close();
    const auto& n = s.grid.shape;
    for (const XdmfField& f : xdmf_fields(s)) {
        std::vector<hsize_t> shape{n[2], n[1], n[0]};
        if (f.components > 1) shape.push_back(f.components);
        core::h5::Dataset d =
            core::h5::Dataset::write(file, "/xdmf/" + f.name, shape,
                                     detail::to_array(s.grid, *f.values, f.components, xdmf_axes));
        d.set_attribute("axes", "z,y,x");
        d.close();
    }
}

std::string xdmf_text(const FieldSet& s, const std::string& h5_reference) {
    const auto& n = s.grid.shape;
    const std::string cells =
        std::to_string(n[2]) + " " + std::to_string(n[1]) + " " + std::to_string(n[0]);
    const std::string points =
        std::to_string(n[2] + 1) + " " + std::to_string(n[1] + 1) + " " + std::to_string(n[0] + 1);
    std::string x;
    x += "<?xml version=\"1.0\" ?>\n";
    x += "<!-- pept-fields: the 3D fields as cell data, mm; XDMF lists the axes z, y, x -->\n";
    x += "<Xdmf Version=\"3.0\">\n";
    x += "  <Domain>\n";
    x += "    <Grid Name=\"fields\" GridType=\"Uniform\">\n";
    x += "      <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" + points + "\"/>\n";
    x += "      <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n";
    x += "        <DataItem Name=\"Origin\" Dimensions=\"3\" NumberType=\"Float\" "
         "Precision=\"8\" Format=\"XML\">" +
         zyx(s.grid.origin) + "</DataItem>\n";
    x += "        <DataItem Name=\"Spacing\" Dimensions=\"3\" NumberType=\"Float\" "
         "Precision=\"8\" Format=\"XML\">" +
         zyx(s.grid.spacing) + "</DataItem>\n";
    x += "      </Geometry>\n";
    for (const XdmfField& f : xdmf_fields(s)) {
        const bool vector = f.components == 3;
        x += "      <Attribute Name=\"" + escaped(f.name) + "\" AttributeType=\"" +
             (vector ? "Vector" : "Scalar") + "\" Center=\"Cell\">\n";
        x += "        <DataItem Dimensions=\"" + cells + (vector ? " 3" : "") +
             "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + escaped(h5_reference) +
             ":/xdmf/" + escaped(f.name) + "</DataItem>\n";
        x += "      </Attribute>\n";
    }
    x += "    </Grid>\n";
    x += "  </Domain>\n";
    x += "</Xdmf>\n";
    return x;
}

void write_xdmf(const std::string& xdmf_path, const std::string& h5_path, const FieldSet& s) {
    namespace fs = std::filesystem;
    const fs::path h5 = fs::absolute(h5_path).lexically_normal();
    const fs::path dir = fs::absolute(xdmf_path).lexically_normal().parent_path();
    std::string reference = h5.lexically_relative(dir).generic_string();
    if (reference.empty()) reference = h5.generic_string();
    core::write_text_file(xdmf_path, xdmf_text(s, reference));
}

}  // namespace peptkit::fields
