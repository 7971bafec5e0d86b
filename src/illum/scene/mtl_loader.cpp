#include "scene/mtl_loader.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"
#include "scene/obj_text.h"

namespace illum {

namespace {

// The statements of one newmtl block illum uses, with the MTL specification's defaults where a
// block leaves one out: colours black, illum 2 (what exporters that leave it out mean), and
// illum's own shininess.
struct MtlBlock {
    std::string name;
    int line = 0;
    Colour Ka{0}, Kd{0}, Ks{0}, Ke{0};
    float Ns = Material{}.shininess;
    int illum = 2;
};

class MtlReader {
public:
    MtlReader(const std::string& text, const std::string& file, MtlLibrary& library,
              std::vector<std::string>& warnings)
        : m_text(text), m_file(file), m_library(library), m_warnings(warnings) {}

    void run() {
        forEachStatement(m_text, [&](const ObjStatement& s) {
            if (s.keyword.empty() || s.keyword[0] == '#')
                return;
            if (s.keyword == "newmtl") {
                finish();
                std::string_view name = restOfLine(m_text, s.rest, s.end);
                if (name.empty())
                    fail(s.start, "newmtl needs a material name");
                m_block = MtlBlock{std::string(name), s.line};
                m_open = true;
                return;
            }
            bool used = true;
            if (s.keyword == "Ka")
                colour(s, m_block.Ka);
            else if (s.keyword == "Kd")
                colour(s, m_block.Kd);
            else if (s.keyword == "Ks")
                colour(s, m_block.Ks);
            else if (s.keyword == "Ke")
                colour(s, m_block.Ke);
            else if (s.keyword == "Ns")
                m_block.Ns = float(numbers(s, 1, 1, kLargestCoordinate)[0]);
            else if (s.keyword == "illum")
                m_block.illum = illumModel(s);
            else
                used = false; // d, Ni, map_Kd, ...: not used by illum, so not checked
            if (used && !m_open)
                warn(s.line, std::string(s.keyword) + " comes before any newmtl; ignored");
        });
        finish();
    }

private:
    [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
        throw InputError(locate(m_file, m_text, offset), message);
    }

    void warn(int line, const std::string& message) {
        m_warnings.push_back(excerpt(m_file, kQuotedPath) + ":" + std::to_string(line) + ": " +
                             printable(message));
    }

    std::string of(const ObjStatement& s) const {
        return std::string(s.keyword) + (m_open ? " of material " + excerpt(m_block.name) : "");
    }

    // `Kd r g b`, or `Kd r` for grey (the MTL specification: g and b default to r).
    void colour(const ObjStatement& s, Colour& target) {
        std::string_view first;
        forEachToken(m_text, s.rest, s.end, [&](std::size_t, std::string_view token) {
            if (first.empty())
                first = token;
        });
        if (first == "spectral" || first == "xyz") {
            warn(s.line, std::string(s.keyword) + " " + excerpt(first) +
                             " is not supported; the colour stays black");
            return;
        }
        std::vector<double> values = numbers(s, 1, 3, kBrightest);
        if (values.size() == 2)
            fail(s.start, of(s) + " needs 1 or 3 numbers, this one has 2");
        target = values.size() == 1 ? Colour(float(values[0]))
                                    : Colour(float(values[0]), float(values[1]), float(values[2]));
    }

    // From `fewest` to `most` numbers, each from 0 to `largest`.
    std::vector<double> numbers(const ObjStatement& s, std::size_t fewest, std::size_t most,
                                double largest) const {
        std::vector<double> values;
        std::ostringstream range;
        range << " must be a number from 0 to " << largest;
        forEachToken(m_text, s.rest, s.end, [&](std::size_t at, std::string_view token) {
            if (values.size() == most)
                fail(at, of(s) + " has more than " + std::to_string(most) +
                             (most == 1 ? " number" : " numbers"));
            NumberToken number = readNumberToken(token);
            if (number.problem == NumberToken::Problem::NotANumber)
                fail(at, of(s) + ": \"" + excerpt(token) + "\" is not a number");
            if (number.problem != NumberToken::Problem::None ||
                !(number.value >= 0 && number.value <= largest))
                fail(at, of(s) + range.str());
            values.push_back(number.value);
        });
        if (values.size() < fewest)
            fail(s.start, of(s) + " needs a number");
        return values;
    }

    int illumModel(const ObjStatement& s) const {
        int model = -1, count = 0;
        forEachToken(m_text, s.rest, s.end, [&](std::size_t at, std::string_view token) {
            auto [stop, error] = std::from_chars(token.data(), token.data() + token.size(), model);
            if (++count > 1 || error != std::errc() || stop != token.data() + token.size() ||
                model < 0 || model > 10)
                fail(at, of(s) + " must be a whole number from 0 to 10");
        });
        if (count == 0)
            fail(s.start, of(s) + " must be a whole number from 0 to 10");
        return model;
    }

    void finish() {
        if (!m_open)
            return;
        m_open = false;
        const MtlBlock& b = m_block;
        if (m_library.index.count(b.name)) {
            warn(b.line,
                 "material " + excerpt(b.name) + " is defined again; the first definition is kept");
            return;
        }
        m_library.index.emplace(b.name, int(m_library.materials.size()));
        m_library.materials.push_back(
            materialFromMtl(b.name, b.Ka, b.Kd, b.Ks, b.Ke, b.Ns, b.illum));
    }

    const std::string& m_text;
    const std::string& m_file;
    MtlLibrary& m_library;
    std::vector<std::string>& m_warnings;
    MtlBlock m_block;
    bool m_open = false; // a newmtl block is being read
};

} // namespace

void readMtl(const std::string& text, const std::string& file, MtlLibrary& library,
             std::vector<std::string>& warnings) {
    MtlReader(text, file, library, warnings).run();
}

Material materialFromMtl(const std::string& name, const Colour& Ka, const Colour& Kd,
                         const Colour& Ks, const Colour& Ke, float Ns, int illum) {
    Material m;
    m.name = name;
    m.colour = Kd;
    m.kd = Colour(1);
    m.ka = Ka;
    m.ks = Ks;
    m.ke = Ke;
    m.shininess = std::max(0.0f, Ns);
    if (illum == 0) { // constant colour: Kd, unlit
        m.ke += m.colour;
        m.ka = m.kd = m.ks = Colour(0);
    } else if (illum == 1) { // no highlights
        m.ks = Colour(0);
    }
    return m;
}

} // namespace illum
