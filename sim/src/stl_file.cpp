#include "peptkit/sim/stl_file.hpp"

#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/core/resource_limits.hpp"
#include "peptkit/core/text_output.hpp"

namespace peptkit::sim {

namespace {

using Corners = std::vector<std::array<Vec3, 3>>;

constexpr std::uint64_t header_bytes = 80;
constexpr std::uint64_t record_bytes = 50;

// ---- Binary: little-endian words and the 50-byte records --------------------------------------

std::uint32_t u32_at(std::string_view b, std::uint64_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(b[at + k]);
    return v;
}

float f32_at(std::string_view b, std::uint64_t at) {
    return std::bit_cast<float>(u32_at(b, at));
}

void put_u32(std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
}

void put_f32(std::string& out, double v) {
    put_u32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
}

Corners read_binary(std::string_view b, const std::string& path) {
    const std::uint64_t n = u32_at(b, header_bytes);
    Corners corners(n);
    for (std::uint64_t t = 0; t < n; ++t) {
        const std::uint64_t record = header_bytes + 4 + record_bytes * t;
        for (int k = 0; k < 3; ++k) {
            for (int j = 0; j < 3; ++j) {
                const std::uint64_t at = record + 12 * (k + 1) + 4 * j;
                const float v = f32_at(b, at);
                if (!std::isfinite(v)) {
                    throw core::InputError::at_byte(path, at,
                                                    "triangle " + std::to_string(t + 1) +
                                                        ", corner " + std::to_string(k + 1) +
                                                        ": a non-finite coordinate");
                }
                corners[t][k][j] = v;
            }
        }
        if (degenerate_triangle(corners[t][0], corners[t][1], corners[t][2])) {
            throw core::InputError::at_byte(
                path, record,
                "triangle " + std::to_string(t + 1) + " is degenerate (its corners on one line)");
        }
    }
    return corners;
}

// ---- ASCII: whitespace-separated tokens with their line numbers ---------------------------------

class Tokens {
  public:
    explicit Tokens(std::string_view text) : text_(text) {}

    // The next token ("" at the end of the text); line() is then its line (at the end, that of
    // the last token).
    std::string_view next() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
            if (text_[pos_] == '\n') ++scan_line_;
            ++pos_;
        }
        if (pos_ < text_.size()) line_ = scan_line_;
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) {
            ++pos_;
        }
        return text_.substr(start, pos_ - start);
    }
    // Skips the rest of the current line (a solid's name).
    void skip_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    }
    std::uint64_t line() const { return line_; }

  private:
    std::string_view text_;
    std::size_t pos_ = 0;
    std::uint64_t line_ = 1, scan_line_ = 1;
};

bool is_keyword(std::string_view token, std::string_view word) {
    if (token.size() != word.size()) return false;
    for (std::size_t i = 0; i < word.size(); ++i) {
        if (std::tolower(static_cast<unsigned char>(token[i])) != word[i]) return false;
    }
    return true;
}

std::string shown(std::string_view token) {
    if (token.empty()) return "the end of the file";
    const std::size_t limit = 40;
    std::string out(1, '\'');
    out.append(token.substr(0, limit));
    out.append(token.size() > limit ? "...'" : "'");
    return out;
}

class AsciiParser {
  public:
    AsciiParser(std::string_view text, const std::string& path) : tok_(text), path_(path) {}

    Corners parse() {
        Corners corners;
        std::string_view t = tok_.next();
        if (!is_keyword(t, "solid")) fail("expected 'solid', found " + shown(t));
        while (!t.empty()) {
            if (!is_keyword(t, "solid")) {
                fail("expected 'solid' (another solid) or the end of the file, found " + shown(t));
            }
            tok_.skip_line();
            read_solid(corners);
            t = tok_.next();
        }
        return corners;
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw core::InputError::at_line(path_, tok_.line(), what);
    }

    void expect(std::string_view word, const char* context) {
        const std::string_view t = tok_.next();
        if (!is_keyword(t, word)) {
            fail("expected '" + std::string(word) + "'" + context + ", found " + shown(t));
        }
    }

    double number(bool finite) {
        std::string_view t = tok_.next();
        std::string_view digits = t;
        if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
        if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size()) {
            fail("expected a number, found " + shown(t));
        }
        if (finite && !std::isfinite(v)) fail("a non-finite coordinate " + shown(t));
        return v;
    }

    void read_solid(Corners& corners) {
        for (;;) {
            const std::string_view t = tok_.next();
            if (is_keyword(t, "endsolid")) {
                tok_.skip_line();
                return;
            }
            if (!is_keyword(t, "facet")) fail("expected 'facet' or 'endsolid', found " + shown(t));
            const std::uint64_t facet_line = tok_.line();
            expect("normal", " after 'facet'");
            for (int j = 0; j < 3; ++j) number(false);  // the stored normal is not used
            expect("outer", " (of 'outer loop')");
            expect("loop", " (of 'outer loop')");
            std::array<Vec3, 3> tri;
            for (int k = 0; k < 3; ++k) {
                expect("vertex", " (a facet has three)");
                for (int j = 0; j < 3; ++j) tri[k][j] = number(true);
            }
            expect("endloop", " (a facet has exactly three vertices)");
            expect("endfacet", " after 'endloop'");
            if (degenerate_triangle(tri[0], tri[1], tri[2])) {
                throw core::InputError::at_line(path_, facet_line,
                                                "facet " + std::to_string(corners.size() + 1) +
                                                    " is degenerate (its corners on one line)");
            }
            corners.push_back(tri);
        }
    }

    Tokens tok_;
    const std::string& path_;
};

bool begins_with_solid(std::string_view b) {
    std::size_t i = 0;
    while (i < b.size() && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
    return is_keyword(b.substr(i, 5), "solid");
}

}  // namespace

TriangleMesh parse_stl(std::string_view bytes, const std::string& path) {
    const std::uint64_t size = bytes.size();
    Corners corners;
    bool binary = false;
    if (size >= header_bytes + 4) {
        const std::uint64_t n = u32_at(bytes, header_bytes);
        binary = size == header_bytes + 4 + record_bytes * n;
        // An ASCII file has no NUL byte; a binary one beginning with "solid" has some (in its
        // count, its attribute words) and is then reported as a binary file of the wrong size.
        const bool text = begins_with_solid(bytes) && bytes.find('\0') == std::string_view::npos;
        if (!binary && !text) {
            const std::uint64_t expected = header_bytes + 4 + record_bytes * n;
            if (size < expected) {
                const std::uint64_t whole = (size - header_bytes - 4) / record_bytes;
                throw core::InputError::at_byte(
                    path, header_bytes + 4 + record_bytes * whole,
                    "binary STL cut short: triangle " + std::to_string(whole + 1) + " of " +
                        std::to_string(n) + " (50 bytes each after an 84-byte start, " +
                        std::to_string(expected) +
                        " bytes in all) ends past the end of the file (" + std::to_string(size) +
                        " bytes)");
            }
            throw core::InputError::at_byte(path, expected,
                                            "binary STL of " + core::counted(n, "triangle") +
                                                " ends here, but the file goes on to " +
                                                std::to_string(size) + " bytes");
        }
    } else if (!begins_with_solid(bytes)) {
        throw core::InputError::at_byte(
            path, size,
            "not an STL file: too short for a binary one (an 80-byte header "
            "and a 4-byte triangle count) and not beginning with 'solid'");
    }
    corners = binary ? read_binary(bytes, path) : AsciiParser(bytes, path).parse();
    if (corners.empty()) throw core::InputError::in_file(path, "holds no triangles");
    return TriangleMesh::from_corners(corners, path);
}

TriangleMesh read_stl(const std::string& path) {
    // A drum's mesh is a few MB; at 2 GB, some 40 million triangles, a device or the wrong file.
    return parse_stl(core::read_file_within(path, 2'000'000'000, "an STL mesh"), path);
}

void write_stl(const std::string& path, const TriangleMesh& mesh, StlEncoding encoding,
               const std::string& provenance) {
    core::ProvenanceFile side(path, provenance);
    core::TextOutput out(path);
    std::string& b = out.buffer();
    if (encoding == StlEncoding::binary) {
        const double limit = std::numeric_limits<float>::max();
        for (const Vec3& v : mesh.vertices()) {
            if (v.cwiseAbs().maxCoeff() > limit) {
                throw core::ParameterError(path + ": a coordinate beyond the range of a float (" +
                                           core::format_g(v.cwiseAbs().maxCoeff()) + " m)");
            }
        }
        std::string header = "peptkit triangle mesh, metres";
        header.resize(header_bytes, ' ');
        b.append(header);
        put_u32(b, static_cast<std::uint32_t>(mesh.triangle_count()));
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            const Vec3 n = mesh.unit_normal(t);
            for (int j = 0; j < 3; ++j) put_f32(b, n[j]);
            for (int k = 0; k < 3; ++k) {
                for (int j = 0; j < 3; ++j) put_f32(b, mesh.corner(t, k)[j]);
            }
            b.append(2, '\0');
            out.maybe_flush();
        }
    } else {
        auto put = [&](const Vec3& v) {
            for (int j = 0; j < 3; ++j) {
                b.push_back(' ');
                out.number(v[j]);
            }
            b.push_back('\n');
        };
        b.append("solid peptkit\n");
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
            b.append("  facet normal");
            put(mesh.unit_normal(t));
            b.append("    outer loop\n");
            for (int k = 0; k < 3; ++k) {
                b.append("      vertex");
                put(mesh.corner(t, k));
            }
            b.append("    endloop\n  endfacet\n");
            out.maybe_flush();
        }
        b.append("endsolid peptkit\n");
    }
    // The side file first: if the mesh then fails to move into place, it is withdrawn.
    side.commit();
    try {
        out.commit();
    } catch (...) {
        side.withdraw();
        throw;
    }
}

}  // namespace peptkit::sim
