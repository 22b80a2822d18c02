#include "peptkit/core/hdf5/object.hpp"

#include "peptkit/core/error.hpp"

namespace peptkit::core::h5 {

void Object::fail(const std::string& what) const {
    std::string where = file_ + ": ";
    if (!path_.empty() && path_ != "/") where += path_ + ": ";
    const std::string message = where + what + error_cause();
    if (writable_) throw OutputError(message);
    throw InputError(message);
}

void Object::close() {
    if (valid() && !handle_.close()) fail("cannot write it to the file");
}

bool Object::has_attribute(const std::string& name) const {
    return H5Aexists(id(), name.c_str()) > 0;
}

void Object::set_attribute(const std::string& name, const std::string& value) {
    Handle type = utf8_string_type();
    if (!type.valid()) fail("cannot make a string type for attribute '" + name + "'");
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle attr(H5Acreate2(id(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail("cannot create attribute '" + name + "'");
    const char* text = value.c_str();
    if (H5Awrite(attr, type, &text) < 0) fail("cannot write attribute '" + name + "'");
    if (!attr.close()) fail("cannot close attribute '" + name + "'");
}

void Object::set_attribute(const std::string& name, const std::vector<std::string>& values) {
    Handle type = utf8_string_type();
    if (!type.valid()) fail("cannot make a string type for attribute '" + name + "'");
    const hsize_t dims[1] = {values.size()};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    Handle attr(H5Acreate2(id(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail("cannot create attribute '" + name + "'");
    std::vector<const char*> texts;
    for (const auto& v : values) texts.push_back(v.c_str());
    if (H5Awrite(attr, type, texts.data()) < 0) fail("cannot write attribute '" + name + "'");
    if (!attr.close()) fail("cannot close attribute '" + name + "'");
}

void Object::write_numeric(const std::string& name, const void* data, std::size_t n,
                           hid_t file_type, hid_t mem_type) {
    const hsize_t dims[1] = {n};
    Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    Handle attr(H5Acreate2(id(), name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
    if (!attr.valid()) fail("cannot create attribute '" + name + "'");
    if (H5Awrite(attr, mem_type, data) < 0) fail("cannot write attribute '" + name + "'");
    if (!attr.close()) fail("cannot close attribute '" + name + "'");
}

std::string Object::string_attribute(const std::string& name) const {
    if (!has_attribute(name)) return {};
    Handle attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail("cannot open attribute '" + name + "'");
    Handle type(H5Aget_type(attr), H5Tclose);
    Handle space(H5Aget_space(attr), H5Sclose);
    if (H5Tget_class(type) != H5T_STRING || H5Sget_simple_extent_npoints(space) != 1) return {};
    if (H5Tis_variable_str(type) > 0) {
        Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mem, H5T_VARIABLE);
        H5Tset_cset(mem, H5Tget_cset(type));
        char* s = nullptr;
        if (H5Aread(attr, mem, &s) < 0) fail("cannot read attribute '" + name + "'");
        std::string out = s != nullptr ? s : "";
        if (s != nullptr) H5free_memory(s);
        return out;
    }
    const std::size_t size = H5Tget_size(type);
    std::string out(size, '\0');
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem, size);
    if (H5Aread(attr, mem, out.data()) < 0) fail("cannot read attribute '" + name + "'");
    out.resize(out.find('\0') == std::string::npos ? size : out.find('\0'));
    return out;
}

std::size_t Object::numeric_size(const std::string& name) const {
    if (!has_attribute(name)) return 0;
    Handle attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
    Handle type(H5Aget_type(attr), H5Tclose);
    const H5T_class_t c = H5Tget_class(type);
    if (c != H5T_FLOAT && c != H5T_INTEGER) fail("attribute '" + name + "' is not numeric");
    Handle space(H5Aget_space(attr), H5Sclose);
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (n < 0) fail("cannot read attribute '" + name + "'");
    return static_cast<std::size_t>(n);
}

void Object::read_numeric(const std::string& name, void* out, hid_t mem_type) const {
    Handle attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
    if (!attr.valid() || H5Aread(attr, mem_type, out) < 0) {
        fail("cannot read attribute '" + name + "'");
    }
}

}  // namespace peptkit::core::h5
