#include "peptkit/core/hdf5/file.hpp"

#include "peptkit/core/error.hpp"
#include "peptkit/core/quoted_text.hpp"

namespace peptkit::core::h5 {

namespace {

// What in a file would make the library read another file: a link to an object in another file,
// a dataset stored in external files or made of other files' data (a virtual dataset). The first
// found, as a message; empty if none.
struct ExternalSearch {
    std::string found;
};

herr_t find_external(hid_t group, const char* name, const H5L_info_t* info, void* data) {
    auto& search = *static_cast<ExternalSearch*>(data);
    const std::string shown = quoted_text(name, 200);
    if (info->type == H5L_TYPE_EXTERNAL) {
        search.found = "'/" + shown + "' is an external link (to an object in another file)";
        return 1;
    }
    if (info->type != H5L_TYPE_HARD) return 0;  // a soft link names an object of this file
    Handle object(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
    if (!object.valid() || H5Iget_type(object) != H5I_DATASET) {
        H5Eclear2(H5E_DEFAULT);
        return 0;
    }
    Handle dcpl(H5Dget_create_plist(object), H5Pclose);
    if (!dcpl.valid()) {
        H5Eclear2(H5E_DEFAULT);
        return 0;
    }
    if (H5Pget_external_count(dcpl) > 0) {
        search.found =
            "the dataset '/" + shown + "' keeps its data in external files (HDF5 external storage)";
        return 1;
    }
    if (H5Pget_layout(dcpl) == H5D_VIRTUAL) {
        search.found = "the dataset '/" + shown + "' is a virtual dataset (made of other files)";
        return 1;
    }
    return 0;
}

}  // namespace

File File::create(const std::string& path, const std::string& display_name) {
    silence_errors();
    const std::string name = display_name.empty() ? path : display_name;
    // Closing the file closes whatever is still open in it (so an error path that leaves a
    // dataset open cannot leave the file to HDF5's exit handler).
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    // The file is a staged output (atomic_file.hpp) that its writer already holds an flock() on,
    // to show it is live; HDF5's own flock() on another descriptor would conflict with it.
    H5Pset_file_locking(fapl, false, true);
    hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    if (f < 0) throw OutputError(name + ": cannot create HDF5 file" + error_cause());
    return File(Handle(f, H5Fclose), name, "/", true);
}

File File::open(const std::string& path) {
    silence_errors();
    if (H5Fis_hdf5(path.c_str()) <= 0) {
        H5Eclear2(H5E_DEFAULT);
        throw InputError::in_file(path, "not a readable HDF5 file");
    }
    hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw InputError::in_file(path, "cannot open as HDF5" + error_cause());
    File file(Handle(f, H5Fclose), path, "/", false);
    // Another file reached through this one is an input nobody named: it could be an output of
    // the run (a link led pept-locate to overwrite the recording it read), or any file of the
    // machine, whose bytes a message would then show. Refused, never followed.
    ExternalSearch search;
    if (H5Lvisit(file.id(), H5_INDEX_NAME, H5_ITER_NATIVE, find_external, &search) < 0) {
        H5Eclear2(H5E_DEFAULT);
        throw InputError::in_file(path, "cannot list the objects in the file" + error_cause());
    }
    if (!search.found.empty()) {
        throw InputError::in_file(path, search.found +
                                            ": data in other files is not read (it could be a "
                                            "file this run writes, or any file); copy the data "
                                            "into this file (h5repack, h5copy)");
    }
    return file;
}

bool File::has(const std::string& path) const {
    // Check each level, since H5Lexists fails on a missing intermediate group.
    std::size_t pos = 0;
    while (true) {
        const std::size_t next = path.find('/', pos + 1);
        const std::string part = path.substr(0, next);
        if (!part.empty() && part != "/" && H5Lexists(id(), part.c_str(), H5P_DEFAULT) <= 0) {
            H5Eclear2(H5E_DEFAULT);
            return false;
        }
        if (next == std::string::npos) return true;
        pos = next;
    }
}

Group File::create_group(const std::string& path) {
    Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(lcpl, 1);
    Handle g(H5Gcreate2(id(), path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("cannot create group " + path);
    return Group(std::move(g), file_name(), path, true);
}

Group File::open_group(const std::string& path) const {
    if (!has(path)) throw InputError::in_file(file_name(), "no group '" + path + "'");
    Handle g(H5Gopen2(id(), path.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) throw InputError::in_file(file_name(), "'" + path + "' is not a group");
    return Group(std::move(g), file_name(), path, writable());
}

void File::close() {
    if (!valid()) return;
    const bool flushed = H5Fflush(id(), H5F_SCOPE_GLOBAL) >= 0;
    const std::string cause = flushed ? std::string() : error_cause();
    const bool closed = handle_.close();
    if (!flushed || !closed) {
        throw OutputError(file_name() + ": cannot write the file to disk" +
                          (cause.empty() ? error_cause() : cause));
    }
}

}  // namespace peptkit::core::h5
