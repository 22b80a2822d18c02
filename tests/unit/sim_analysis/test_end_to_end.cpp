// The whole analysis (analysis_run.hpp) of synthetic run files whose truth is known
// (synthetic_run_file.hpp), through its HDF5 output (analysis_file.hpp) read back here and its
// figures (analysis_figures.hpp): the dominant frequency at 5 f_rot, the model's A and theta_0,
// the counts and the drift, in both layouts (the translational energy and the section names,
// or the simulation writer's older file with the total energy and a note); and the clear
// errors for a missing file, a file that is not H5MD, one without observables, too few samples
// and an unknown section.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/sim_analysis/analysis_figures.hpp"
#include "peptkit/sim_analysis/analysis_file.hpp"
#include "peptkit/sim_analysis/analysis_run.hpp"
#include "peptkit/sim_analysis/analysis_table.hpp"
#include "synthetic_run_file.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit::sim_analysis;
using peptkit::core::h5::Dataset;
using peptkit::core::h5::File;
using peptkit::testing::CompositeTruth;

double attribute(const File& f, const std::string& group, const std::string& name) {
    const std::vector<double> v = f.open_group(group).numeric_attribute<double>(name);
    return v.empty() ? std::nan("") : v[0];
}

std::string error_of(const std::string& path, const AnalysisOptions& o = {}) {
    try {
        analyse_run(path, o);
    } catch (const peptkit::core::InputError& e) {
        return e.what();
    } catch (const peptkit::core::ParameterError& e) {
        return std::string("parameter: ") + e.what();
    }
    return "no error";
}

}  // namespace

TEST(SimAnalysisEndToEnd, NewLayoutFileGivesTheKnownNumbersInTheOutput) {
    peptkit::testing::TempDir dir;
    const peptkit::testing::SyntheticRun r = peptkit::testing::composite_run(true);
    const std::string in = dir.file("run.h5"), out = dir.file("analysis.h5");
    peptkit::testing::write_run_file_new_layout(in, r);
    AnalysisOptions o;
    o.section = "pentagon";
    const Analysis a = analyse_run(in, o);
    EXPECT_TRUE(a.notes.empty());
    EXPECT_TRUE(a.translational);
    EXPECT_EQ(a.order, 5);
    write_analysis_file(out, a, "program: test\n");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"analysis.h5", "run.h5"}));

    const File f = File::open(out);
    EXPECT_EQ(f.string_attribute("input"), in);
    EXPECT_EQ(f.string_attribute("provenance"), "program: test\n");
    // E(t) as written, from the translational dataset.
    EXPECT_EQ(f.open_group("/energy").string_attribute("source"),
              "/observables/kinetic_energy_translational");
    EXPECT_EQ(Dataset::open(f, "/energy/value").read_all<double>(), r.energy_translational);
    EXPECT_EQ(Dataset::open(f, "/energy/time").string_attribute("unit"), "ms");
    // The spectrum: the model's fundamental, 5 f_rot, within the resolution 1 / T (T = 2.01 s,
    // f_rot = 1 Hz).
    const double resolution = attribute(f, "/spectrum", "resolution_f_rot");
    EXPECT_NEAR(resolution, 1.0 / 2.01, 1e-9);
    EXPECT_NEAR(attribute(f, "/spectrum", "dominant_frequency_f_rot"), 5.0, resolution);
    EXPECT_NEAR(attribute(f, "/spectrum", "f_rot"), 1.0, 1e-12);
    EXPECT_EQ(f.open_group("/spectrum").string_attribute("f_rot_unit"), "Hz");
    EXPECT_EQ(Dataset::open(f, "/spectrum/power").string_attribute("unit"), "J2 Hz-1");
    EXPECT_EQ(Dataset::open(f, "/spectrum/power").rows(), 1025u);  // 2048 / 2 + 1
    // The fit: A and theta_0 of the record, r = 1 (no noise).
    EXPECT_NEAR(attribute(f, "/fit", "amplitude"), CompositeTruth::amplitude, 1e-12);
    EXPECT_NEAR(attribute(f, "/fit", "theta_0"), CompositeTruth::theta0, 1e-9);
    EXPECT_NEAR(attribute(f, "/fit", "correlation"), 1.0, 1e-12);
    EXPECT_EQ(f.open_group("/fit").string_attribute("theta_0_unit"), "rad");
    EXPECT_EQ(Dataset::open(f, "/fit/revolution/amplitude").rows(), 3u);  // 0, 1 and t = 2 s
    // The peaks: the model's, one per period, no secondary maxima, the first like the others.
    EXPECT_EQ(attribute(f, "/peaks", "secondary_present"), 0.0);
    EXPECT_NEAR(attribute(f, "/peaks", "first_ratio"), 1.0, 0.01);
    // The segregation: the counts by z, the drift of the large beads, R in the pentagon.
    EXPECT_EQ(f.open_group("/segregation").string_attribute("section"), "pentagon");
    EXPECT_EQ(f.open_group("/segregation").string_attribute("large_species"), "large");
    const std::vector<double> count = Dataset::open(f, "/segregation/count").read_all<double>();
    EXPECT_EQ(Dataset::open(f, "/segregation/count").shape(), (std::vector<hsize_t>{21, 2, 2}));
    // The first and last snapshots by hand: pentagon (z < 0) large, small; pentagram large, small.
    EXPECT_EQ(std::vector<double>(count.begin(), count.begin() + 4),
              (std::vector<double>{2, 5, 4, 5}));
    EXPECT_EQ(std::vector<double>(count.end() - 4, count.end()), (std::vector<double>{4, 5, 2, 5}));
    const std::vector<double> ratio =
        Dataset::open(f, "/segregation/number_ratio").read_all<double>();
    EXPECT_NEAR(ratio.back(), (4.0 / 5.0) / (2.0 / 5.0), 1e-12);
    const std::vector<double> drift = Dataset::open(f, "/segregation/drift").read_all<double>();
    EXPECT_NEAR(drift[0], -2.0, 1e-9);
    EXPECT_EQ(Dataset::open(f, "/segregation/drift").string_attribute("unit"), "mm/revolution");
    EXPECT_EQ(attribute(f, "/segregation", "frames_differing"), 0.0);
    EXPECT_EQ(Dataset::open(f, "/segregation/section_name").read_strings(),
              (std::vector<std::string>{"pentagon", "pentagram"}));

    // The table names the numbers.
    const std::string table = analysis_table(a);
    EXPECT_NE(table.find("dominant frequency / f_rot"), std::string::npos);
    const std::size_t at = table.find("R final / R0, pentagon (snapshots)");
    ASSERT_NE(at, std::string::npos) << table;
    const std::size_t value = table.find_first_not_of(' ', table.find(')', at) + 1);
    EXPECT_EQ(table.substr(value, table.find('\n', value) - value), "2") << table;
    // The five figures, as PNG files.
    const AnalysisCharts charts = analysis_charts(a);
    ASSERT_EQ(charts.charts.size(), 5u);
    EXPECT_TRUE(charts.notes.empty());
    for (const NamedChart& c : charts.charts) {
        const std::string png = dir.file(c.file);
        c.chart.write_png(png, 900, 560);
        std::ifstream file(png, std::ios::binary);
        char magic[8] = {};
        file.read(magic, 8);
        EXPECT_EQ(std::string(magic + 1, 3), "PNG") << c.file;
    }
}

TEST(SimAnalysisEndToEnd, OlderFileUsesTheTotalEnergyAndSaysSo) {
    peptkit::testing::TempDir dir;
    const std::string in = dir.file("old.h5"), out = dir.file("analysis.h5");
    peptkit::testing::write_run_file_old_layout(in, peptkit::testing::composite_run(false));
    const Analysis a = analyse_run(in, {});
    EXPECT_FALSE(a.translational);
    EXPECT_EQ(a.energy_dataset, "/observables/kinetic_energy");
    // The total, 1.4 times the translational energy of the new file.
    ASSERT_TRUE(a.fit);
    EXPECT_NEAR(a.fit->amplitude, 1.4 * CompositeTruth::amplitude, 1e-12);
    write_analysis_file(out, a, "");
    const File f = File::open(out);
    EXPECT_EQ(attribute(f, "/energy", "translational"), 0.0);
    EXPECT_EQ(f.open_group("/segregation").string_attribute("section"), "section0");
    EXPECT_TRUE(f.has_attribute("notes"));
    EXPECT_EQ(a.notes.size(), 2u);
    bool rotation = false;
    for (const std::string& s : a.notes) rotation |= s.find("rotation") != std::string::npos;
    EXPECT_TRUE(rotation);
}

TEST(SimAnalysisEndToEnd, AConstantEnergyIsTheModelsFlatLimitAndHasNoSpectrumFigure) {
    // E = 1e-4 J throughout (a bed at rest relative to the drum): the spectrum is zero after the
    // detrend, the fit finds A = E (the model at its minimum) with no correlation to speak of,
    // and the figures leave the spectrum out, saying so.
    peptkit::testing::TempDir dir;
    peptkit::testing::SyntheticRun r = peptkit::testing::composite_run(true);
    std::fill(r.energy_translational.begin(), r.energy_translational.end(), 1e-4);
    peptkit::testing::write_run_file_new_layout(dir.file("flat.h5"), r);
    const Analysis a = analyse_run(dir.file("flat.h5"), {});
    for (double p : a.spectrum.power) EXPECT_LT(p, 1e-30);
    EXPECT_NEAR(a.amplitude.std_over_mean, 0.0, 1e-12);
    if (a.fit) {
        EXPECT_LE(a.fit->amplitude, 1e-4 * (1 + 1e-9));
        EXPECT_FALSE(a.fit->correlation > 0.5);
    }
    const AnalysisCharts charts = analysis_charts(a);
    EXPECT_EQ(charts.charts.size(), 4u);
    ASSERT_FALSE(charts.notes.empty());
    EXPECT_NE(charts.notes[0].find("no spectrum.png"), std::string::npos);
    write_analysis_file(dir.file("flat_analysis.h5"), a, "");
}

TEST(SimAnalysisEndToEnd, BadInputsGiveClearErrors) {
    peptkit::testing::TempDir dir;
    EXPECT_NE(error_of(dir.file("none.h5")).find("none.h5: no such file"), std::string::npos);
    EXPECT_NE(error_of(dir.write("text.h5", "not hdf5\n")).find("not a readable HDF5 file"),
              std::string::npos);
    {
        // An HDF5 file, but not H5MD: the LOR layout.
        File f = File::create(dir.file("lors.h5"));
        Dataset::write(f, "/lors", {1, 7}, std::vector<double>(7, 0.0));
        f.close();
    }
    EXPECT_NE(error_of(dir.file("lors.h5")).find("not an H5MD file"), std::string::npos);
    {
        // H5MD with parameters but no observables.
        peptkit::testing::SyntheticRun r = peptkit::testing::composite_run(true);
        File f = File::create(dir.file("bare.h5"));
        f.create_group("/h5md").set_attribute("version", std::vector<std::int32_t>{1, 1});
        f.create_group("/parameters").set_attribute("scenario", r.scenario);
        Dataset::write_strings(f, "/parameters/species_name", r.species_names);
        Dataset::write(f, "/parameters/species_diameter", {2}, r.species_diameter_mm);
        f.close();
    }
    const std::string bare = error_of(dir.file("bare.h5"));
    EXPECT_NE(bare.find("no kinetic energy"), std::string::npos) << bare;
    EXPECT_NE(bare.find("/observables/kinetic_energy_translational/value"), std::string::npos);
    {
        // Twelve records: too few for a spectrum.
        peptkit::testing::SyntheticRun r = peptkit::testing::composite_run(true);
        for (auto* v : {&r.time_ms, &r.energy_total, &r.energy_translational}) v->resize(12);
        r.step.resize(12);
        r.section_count.resize(12 * 4);
        peptkit::testing::write_run_file_new_layout(dir.file("short.h5"), r);
    }
    const std::string few = error_of(dir.file("short.h5"));
    EXPECT_NE(few.find("short.h5: /observables/kinetic_energy_translational: 12 samples"),
              std::string::npos)
        << few;
    peptkit::testing::write_run_file_new_layout(dir.file("run.h5"),
                                                peptkit::testing::composite_run(true));
    AnalysisOptions unknown;
    unknown.section = "square";
    EXPECT_NE(error_of(dir.file("run.h5"), unknown).find("pentagon, pentagram"), std::string::npos);
    AnalysisOptions two;
    two.order = 2;
    EXPECT_NE(error_of(dir.file("run.h5"), two).find("parameter: order 2"), std::string::npos);
}
