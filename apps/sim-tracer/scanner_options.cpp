#include "scanner_options.hpp"

#include <span>

#include "peptkit/app/number_checks.hpp"
#include "peptkit/app/parsed_by.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/forward/scanner_table.hpp"

namespace peptkit::sim_tracer {

void add_scanner_options(CLI::App& app, ScannerOptions& o) {
    using forward::ScannerOption;
    // "forte and plates: ...": the scanners an option applies to, from the scanner table.
    auto only = [](ScannerOption option, const char* text) {
        return forward::scanners_taking(option) + ": " + text;
    };
    app.add_option("--scanner", o.spec.name, "scanner: " + forward::scanner_help())
        ->capture_default_str();
    app.add_option("--separation", o.separation,
                   only(ScannerOption::separation,
                        "distance between the heads' front faces (mm; forte 250-800, default 600)"))
        ->transform(app::positive());
    app::add_width_height_option(
        app, "--area", o.area,
        only(ScannerOption::area, "active area WIDTHxHEIGHT (mm, default 380x510)"));
    app.add_option("--radius", o.radius,
                   only(ScannerOption::radius, "ring radius to the crystals (mm, default 412)"))
        ->transform(app::positive());
    app.add_option("--length", o.length,
                   only(ScannerOption::length, "active axial length (mm, default 155)"))
        ->transform(app::positive());
    app.add_option("--crystal-thickness", o.thickness,
                   "crystal thickness (mm; forte/plates 16 NaI, cylinder 30 BGO)")
        ->transform(app::positive());
    app.add_option("--mu", o.mu,
                   "crystal linear attenuation at 511 keV (1/mm; NaI 0.034, BGO 0.095)")
        ->transform(app::positive());
    app.add_option("--recorded-depth", o.recorded_depth,
                   "depth behind the front face where positions are recorded (mm, default 10)")
        ->transform(app::non_negative());
    app.add_option("--offset", o.offset,
                   "DX,DY,DZ: the track's origin relative to the FOV centre (mm, scanner axes)")
        ->delimiter(',')
        ->expected(3)
        ->type_name("FLOAT")
        ->transform(app::finite_number());
    app.add_option("--rotate", o.rotate,
                   "AXIS:DEG[,AXIS:DEG...]: rotate the track about the scanner axes, in order "
                   "(e.g. y:90)")
        ->delimiter(',')
        ->type_name("AXIS:DEG")
        ->check(app::parsed_by(
            [](const std::string& item) {
                return forward::parse_rotation(std::span<const std::string>(&item, 1));
            },
            "AXIS:DEG"));
    app.add_flag("--scanner-frame", o.scanner_frame,
                 "the track is already in scanner coordinates (no shift to the FOV centre)");
}

forward::ScannerSpec scanner_spec(const ScannerOptions& o) {
    forward::ScannerSpec s = o.spec;
    s.separation = o.separation;
    s.radius = o.radius;
    s.length = o.length;
    s.thickness = o.thickness;
    s.mu = o.mu;
    s.recorded_depth = o.recorded_depth;
    if (o.area) {
        s.width = o.area->width;
        s.height = o.area->height;
    }
    return s;
}

forward::Placement placement(const ScannerOptions& o) {
    forward::Placement p;
    p.rotation = forward::parse_rotation(std::span<const std::string>(o.rotate));
    if (!o.offset.empty()) p.offset = {o.offset[0], o.offset[1], o.offset[2]};
    p.centred = !o.scanner_frame;
    return p;
}

}  // namespace peptkit::sim_tracer
