#include "scene/mtl_loader.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"
#include "scene/obj_text.h"

namespace illum {

namespace {

// One newmtl block being read: its name and line, and its statements.
struct MtlBlock {
    std::string name;
    int line = 0;
    MtlStatements statements;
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
                m_block = MtlBlock{std::string(name), s.line, {}};
                m_open = true;
                return;
            }
            bool used = true;
            MtlStatements& b = m_block.statements;
            if (s.keyword == "Ka")
                colour(s, b.Ka, kBrightest);
            else if (s.keyword == "Kd")
                colour(s, b.Kd, kBrightest);
            else if (s.keyword == "Ks")
                colour(s, b.Ks, kBrightest);
            else if (s.keyword == "Ke")
                colour(s, b.Ke, kBrightest);
            else if (s.keyword == "Tf")
                colour(s, b.Tf, 1);
            else if (s.keyword == "Ns")
                b.Ns = float(numbers(s, 1, 1, kLargestCoordinate)[0]);
            else if (s.keyword == "Ni")
                b.Ni = float(numbers(s, 1, 1, kLargestIor, Lowest::AboveZero)[0]);
            else if (s.keyword == "d")
                dissolve(s, false);
            else if (s.keyword == "Tr")
                dissolve(s, true);
            else if (s.keyword == "illum")
                b.illum = illumModel(s);
            else
                used = false; // map_Kd, ...: not used by illum, so not checked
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

    std::string_view firstToken(const ObjStatement& s) const {
        std::string_view first;
        forEachToken(m_text, s.rest, s.end, [&](std::size_t, std::string_view token) {
            if (first.empty())
                first = token;
        });
        return first;
    }

    // `Kd r g b`, or `Kd r` for grey (the MTL specification: g and b default to r), each channel
    // from 0 to `largest`.
    void colour(const ObjStatement& s, Colour& target, double largest) {
        const std::string_view first = firstToken(s);
        if (first == "spectral" || first == "xyz") {
            warn(s.line, std::string(s.keyword) + " " + excerpt(first) +
                             " is not supported; the colour stays black");
            return;
        }
        std::vector<double> values = numbers(s, 1, 3, largest);
        if (values.size() == 2)
            fail(s.start, of(s) + " needs 1 or 3 numbers, this one has 2");
        target = values.size() == 1 ? Colour(float(values[0]))
                                    : Colour(float(values[0]), float(values[1]), float(values[2]));
    }

    enum class Lowest { Zero, AboveZero };

    // From `fewest` to `most` numbers, each from 0 (or above 0) to `largest`.
    std::vector<double> numbers(const ObjStatement& s, std::size_t fewest, std::size_t most,
                                double largest, Lowest lowest = Lowest::Zero) const {
        std::vector<double> values;
        std::ostringstream range;
        if (lowest == Lowest::Zero)
            range << " must be a number from 0 to " << largest;
        else
            range << " must be a number greater than 0, at most " << largest;
        forEachToken(m_text, s.rest, s.end, [&](std::size_t at, std::string_view token) {
            if (values.size() == most)
                fail(at, of(s) + " has more than " + std::to_string(most) +
                             (most == 1 ? " number" : " numbers"));
            NumberToken number = readNumberToken(token);
            if (number.problem == NumberToken::Problem::NotANumber)
                fail(at, of(s) + ": \"" + excerpt(token) + "\" is not a number");
            if (number.problem != NumberToken::Problem::None ||
                !(lowest == Lowest::Zero ? number.value >= 0 : number.value > 0) ||
                !(number.value <= largest))
                fail(at, of(s) + range.str());
            values.push_back(number.value);
        });
        if (values.size() < fewest)
            fail(s.start, of(s) + " needs a number");
        return values;
    }

    // `d factor` (opaque at 1) or `Tr factor` (its complement, as some exporters write it); the
    // last of them in a block counts. `d -halo factor` is not supported: a warning, nothing read.
    void dissolve(const ObjStatement& s, bool complement) {
        if (firstToken(s) == "-halo") {
            warn(s.line, std::string(s.keyword) + " -halo is not supported; ignored");
            return;
        }
        const float factor = float(numbers(s, 1, 1, 1)[0]);
        m_block.statements.d = complement ? 1 - factor : factor;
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
        m_library.materials.push_back(materialFromMtl(b.name, b.statements));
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

Material materialFromMtl(const std::string& name, const MtlStatements& mtl) {
    Material m;
    m.name = name;
    m.colour = mtl.Kd;
    m.kd = Colour(1);
    m.ka = mtl.Ka;
    m.ks = mtl.Ks;
    m.ke = mtl.Ke;
    m.shininess = std::max(0.0f, mtl.Ns);
    // The MTL specification's illumination models: 3 ray-traced reflection (Ks), 4 glass (Ks,
    // and the dissolve passing straight through), 5 Fresnel reflection, 6 refraction, 7 Fresnel
    // refraction; where a model refracts or weighs by Fresnel, Ni is the index.
    const Colour transmitted = (1 - mtl.d) * mtl.Tf;
    switch (mtl.illum) {
    case 0: // constant colour: Kd, unlit
        m.ke += m.colour;
        m.ka = m.kd = m.ks = Colour(0);
        break;
    case 1: m.ks = Colour(0); break; // no highlights
    case 3: m.reflectivity = mtl.Ks; break;
    case 4:
        m.reflectivity = mtl.Ks;
        m.transparency = transmitted;
        break;
    case 5:
        m.fresnel = true;
        m.ior = mtl.Ni;
        break;
    case 6:
        m.reflectivity = mtl.Ks;
        m.transparency = transmitted;
        m.ior = mtl.Ni;
        break;
    case 7:
        m.fresnel = true;
        m.transparency = transmitted;
        m.ior = mtl.Ni;
        break;
    default: break; // 2, and 8 to 10 (reflection maps, which illum has not): the whole equation
    }
    return m;
}

} // namespace illum
