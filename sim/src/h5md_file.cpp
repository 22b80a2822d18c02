#include "peptkit/sim/h5md_file.hpp"

#include "peptkit/core/error.hpp"
#include "peptkit/core/version.hpp"
#include "peptkit/sim/units.hpp"

namespace peptkit::sim {

H5mdFile::H5mdFile(const std::string& final_path, const std::string& author) : out_(final_path) {
    core::h5::File& f = out_.file();
    core::h5::Group h5md = f.create_group("/h5md");
    h5md.set_attribute("version", std::vector<std::int32_t>{1, 1});
    h5md.close();
    core::h5::Group who = f.create_group("/h5md/author");
    who.set_attribute("name", author);
    who.close();
    core::h5::Group creator = f.create_group("/h5md/creator");
    creator.set_attribute("name", "peptkit");
    creator.set_attribute("version", core::version_string);
    creator.close();
}

void H5mdFile::add_particles(const std::string& name, const H5mdParticles& p) {
    const std::size_t n = p.species.size();
    if (p.diameter_m.size() != n || (!p.id.empty() && p.id.size() != n)) {
        throw core::ParameterError("H5MD particles '" + name +
                                   "': species, diameter and id differ " + "in length");
    }
    core::h5::File& f = out_.file();
    const std::string group = "/particles/" + name;
    core::h5::Group box = f.create_group(group + "/box");
    box.set_attribute("dimension", std::vector<std::int32_t>{3});
    std::vector<std::string> boundary;
    for (bool periodic : p.periodic) boundary.push_back(periodic ? "periodic" : "none");
    box.set_attribute("boundary", boundary);
    box.close();
    core::h5::Dataset::write(f, group + "/species", {n}, p.species).close();
    std::vector<double> mm(n);
    for (std::size_t i = 0; i < n; ++i) mm[i] = p.diameter_m[i] * mm_per_m;
    core::h5::Dataset diameter = core::h5::Dataset::write(f, group + "/diameter", {n}, mm);
    diameter.set_attribute("unit", "mm");
    diameter.close();
    if (!p.id.empty()) core::h5::Dataset::write(f, group + "/id", {n}, p.id).close();
}

void H5mdFile::set_parameters(const std::vector<std::string>& species_names,
                              const std::vector<double>& species_diameter_m,
                              const std::string& scenario, const std::string& scenario_text,
                              const std::string& provenance) {
    core::h5::File& f = out_.file();
    core::h5::Group parameters = f.create_group("/parameters");
    parameters.set_attribute("scenario", scenario);
    if (!scenario_text.empty()) parameters.set_attribute("scenario_text", scenario_text);
    if (!provenance.empty()) parameters.set_attribute("provenance", provenance);
    parameters.close();
    core::h5::Dataset::write_strings(f, "/parameters/species_name", species_names).close();
    std::vector<double> mm;
    for (double d : species_diameter_m) mm.push_back(d * mm_per_m);
    core::h5::Dataset diameter =
        core::h5::Dataset::write(f, "/parameters/species_diameter", {mm.size()}, mm);
    diameter.set_attribute("unit", "mm");
    diameter.close();
}

core::h5::Dataset H5mdFile::add_parameter(const std::string& name,
                                          const std::vector<hsize_t>& shape,
                                          const std::vector<double>& values,
                                          const std::string& unit, double scale) {
    std::vector<double> scaled(values);
    for (double& v : scaled) v *= scale;
    core::h5::Dataset d =
        core::h5::Dataset::write(out_.file(), "/parameters/" + name, shape, scaled);
    if (!unit.empty()) d.set_attribute("unit", unit);
    return d;
}

core::h5::Dataset H5mdFile::add_parameter(const std::string& name,
                                          const std::vector<std::int64_t>& values) {
    return core::h5::Dataset::write(out_.file(), "/parameters/" + name, {values.size()}, values);
}

core::h5::Dataset H5mdFile::add_parameter(const std::string& name,
                                          const std::vector<std::string>& values) {
    return core::h5::Dataset::write_strings(out_.file(), "/parameters/" + name, values);
}

H5mdSeries& H5mdFile::add_series(const std::string& path, const std::vector<hsize_t>& row_shape,
                                 const std::string& unit, double scale, hsize_t chunk_rows) {
    series_.push_back(
        std::make_unique<H5mdSeries>(out_.file(), path, row_shape, unit, scale, chunk_rows));
    return *series_.back();
}

void H5mdFile::commit() {
    for (auto& s : series_) s->close();
    out_.commit();
}

}  // namespace peptkit::sim
