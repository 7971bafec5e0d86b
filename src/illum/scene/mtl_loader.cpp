#include "scene/mtl_loader.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"
#include "scene/model_textures.h"
#include "scene/obj_text.h"

namespace illum {

namespace {

// The texture map statements illum reads (the MTL specification's "Texture map statements"):
// which slot each drives, and whether its texels are colours (sRGB-decoded) or data.
struct MapKind {
    const char* keyword;
    TextureMap MaterialMaps::*slot;
    TextureValues values;
};
constexpr MapKind kMapKinds[] = {
    {"map_Kd", &MaterialMaps::colour, TextureValues::Srgb},
    {"map_Ka", &MaterialMaps::ka, TextureValues::Srgb},
    {"map_Ks", &MaterialMaps::ks, TextureValues::Srgb},
    {"map_Ke", &MaterialMaps::ke, TextureValues::Srgb},
    {"map_Ns", &MaterialMaps::shininess, TextureValues::AsStored},
    {"map_d", &MaterialMaps::alpha, TextureValues::AsStored},
    {"bump", &MaterialMaps::bump, TextureValues::AsStored},
    {"map_bump", &MaterialMaps::bump, TextureValues::AsStored},
    {"norm", &MaterialMaps::normal, TextureValues::AsStored},
};

// The options of the specification a map statement may have, with how many arguments each
// takes (-o, -s and -t one to three numbers); illum reads -o, -s, -clamp and a bump map's -bm.
struct MapOption {
    const char* name;
    int fewest, most;
};
constexpr MapOption kMapOptions[] = {
    {"-blendu", 1, 1}, {"-blendv", 1, 1},  {"-bm", 1, 1},   {"-boost", 1, 1}, {"-cc", 1, 1},
    {"-clamp", 1, 1},  {"-imfchan", 1, 1}, {"-mm", 2, 2},   {"-o", 1, 3},     {"-s", 1, 3},
    {"-t", 1, 3},      {"-texres", 1, 1},  {"-type", 1, 1},
};

// The largest texture coordinate offset or scale (the scene's "offset" and "scale" have it too).
inline constexpr double kLargestMapPlacement = 1e6;

// One newmtl block being read: its name and line, and its statements.
struct MtlBlock {
    std::string name;
    int line = 0;
    MtlStatements statements;
};

class MtlReader {
public:
    MtlReader(const std::string& text, const std::string& file, MtlLibrary& library,
              std::vector<std::string>& warnings, ModelTextures* textures)
        : m_text(text), m_file(file), m_library(library), m_warnings(warnings),
          m_textures(textures) {}

    void run() {
        forEachStatement(m_text, [&](const ObjStatement& s) {
            if (s.keyword.empty() || s.keyword[0] == '#')
                return;
            if (s.keyword == "newmtl") {
                finish();
                std::string_view name = restOfLine(m_text, s.rest, s.end);
                m_block = MtlBlock{std::string(name), s.line, {}};
                m_open = true;
                m_nameless = name.empty();
                if (m_nameless)
                    warn(s.line, "newmtl without a name (no usemtl can pick it: a bare usemtl is "
                                 "the default material); its statements are skipped");
                return;
            }
            if (m_nameless)
                return;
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
                b.Ni = refractiveIndex(s);
            else if (s.keyword == "d")
                dissolve(s, false);
            else if (s.keyword == "Tr")
                dissolve(s, true);
            else if (s.keyword == "illum")
                b.illum = illumModel(s);
            else if (const MapKind* kind = mapKind(s.keyword))
                textureMap(s, *kind);
            else
                used = false; // refl, disp, decal...: not used by illum, so not checked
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

    void warnAt(std::size_t offset, const std::string& message) {
        const SourceLocation at = locate(m_file, m_text, offset);
        m_warnings.push_back(excerpt(m_file, kQuotedPath) + ":" + std::to_string(at.line) + ":" +
                             std::to_string(at.column) + ": " + printable(message));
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
            if (number.problem != NumberToken::Problem::None || !(number.value >= 0) ||
                !(number.value <= largest))
                fail(at, of(s) + range.str());
            values.push_back(number.value);
        });
        if (values.size() < fewest)
            fail(s.start, of(s) + " needs a number");
        return values;
    }

    // `Ni index`: the specification allows 0.001 to 10; exporters write 0 where no index was
    // set (assimp's regr_3429812.mtl), which is taken as 1, the vacuum's, with a warning.
    float refractiveIndex(const ObjStatement& s) {
        const double index = numbers(s, 1, 1, kLargestIor)[0];
        if (index > 0)
            return float(index);
        warn(s.line, of(s) + " is 0, which exporters write for no index; taken as 1");
        return 1;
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

    static const MapKind* mapKind(std::string_view keyword) {
        for (const MapKind& kind : kMapKinds)
            if (keyword == kind.keyword)
                return &kind;
        return nullptr;
    }

    // `map_Kd [options] file`: the options -o u [v [w]] (offset), -s u [v [w]] (scale) and
    // -clamp on|off (clamp or repeat) read, the specification's others passed over with a
    // warning, an unknown one warned of with the numbers and on/off after it; the file is the
    // rest of the line (it may hold spaces; v of -o and -s keeps its default where only u is
    // given), opened relative to the MTL file's folder.
    void textureMap(const ObjStatement& s, const MapKind& kind) {
        TextureMap map;
        std::optional<float> bumpScale; // -bm, a bump map's height multiplier
        std::size_t at = s.rest;
        auto token = [&](std::size_t& start) {
            while (at < s.end && isObjSpace(m_text[at]))
                ++at;
            start = at;
            while (at < s.end && !isObjSpace(m_text[at]))
                ++at;
            return std::string_view(m_text).substr(start, at - start);
        };
        auto isArgument = [](std::string_view t) {
            return t == "on" || t == "off" ||
                   readNumberToken(t).problem != NumberToken::Problem::NotANumber;
        };
        for (;;) {
            const std::size_t before = at;
            std::size_t start = 0;
            const std::string_view name = token(start);
            if (name.size() < 2 || name[0] != '-' || isArgument(name)) {
                at = before;
                break;
            }
            const MapOption* option = nullptr;
            for (const MapOption& o : kMapOptions)
                if (name == o.name)
                    option = &o;
            if (!option) {
                // Its arguments, if it has any, can only be told as the numbers and on/off after
                // it.
                warnAt(start, of(s) + ": unknown option " + excerpt(name) + "; ignored");
                for (std::size_t next = at, argumentStart = 0;; next = at)
                    if (!isArgument(token(argumentStart))) {
                        at = next;
                        break;
                    }
                continue;
            }
            std::vector<std::pair<std::size_t, std::string_view>> arguments;
            for (std::size_t next = at; int(arguments.size()) < option->most; next = at) {
                std::size_t argumentStart = 0;
                const std::string_view argument = token(argumentStart);
                // Its arguments up to the fewest it takes, whatever they are; then the numbers
                // (or on/off) that follow.
                if (argument.empty() ||
                    (int(arguments.size()) >= option->fewest && !isArgument(argument))) {
                    at = next;
                    break;
                }
                arguments.emplace_back(argumentStart, argument);
            }
            if (int(arguments.size()) < option->fewest)
                fail(start, of(s) + ": " + option->name + " needs " +
                                (option->fewest == 1 ? "a value" : "two values"));
            const std::string optionName = option->name;
            if (optionName == "-clamp") {
                const auto [argumentStart, value] = arguments[0];
                if (value != "on" && value != "off")
                    fail(argumentStart, of(s) + ": -clamp must be on or off");
                map.sampling.wrap = value == "on" ? TextureWrap::Clamp : TextureWrap::Repeat;
            } else if (optionName == "-o" || optionName == "-s") {
                TexCoord& target = optionName == "-o" ? map.offset : map.scale;
                for (std::size_t i = 0; i < arguments.size(); ++i) {
                    const auto [argumentStart, value] = arguments[i];
                    const NumberToken number = readNumberToken(value);
                    if (number.problem != NumberToken::Problem::None ||
                        !(std::abs(number.value) <= kLargestMapPlacement))
                        fail(argumentStart,
                             of(s) + ": " + optionName + " must be numbers from -1e+06 to 1e+06");
                    if (i < 2) // w, the third, places a 3D texture, which illum has not
                        target[int(i)] = float(number.value);
                }
            } else if (optionName == "-bm" && kind.slot == &MaterialMaps::bump) {
                const auto [argumentStart, value] = arguments[0];
                const NumberToken number = readNumberToken(value);
                if (number.problem != NumberToken::Problem::None ||
                    !(std::abs(number.value) <= kLargestMapPlacement))
                    fail(argumentStart, of(s) + ": -bm must be a number from -1e+06 to 1e+06");
                bumpScale = float(number.value);
            } else {
                warnAt(start, of(s) + ": option " + optionName + " is not supported; ignored");
            }
        }
        const std::string_view file = restOfLine(m_text, at, s.end);
        if (file.empty())
            fail(s.start, of(s) + " needs a file name");
        if (!m_textures || !m_open)
            return;
        const std::size_t fileAt = std::size_t(file.data() - m_text.data());
        map.texture =
            m_textures->file(std::string(file), std::filesystem::path(m_file).parent_path(),
                             locate(m_file, m_text, fileAt), of(s), kind.values);
        m_block.statements.maps.*kind.slot = map;
        if (kind.slot == &MaterialMaps::bump)
            m_block.statements.maps.bumpScale = bumpScale.value_or(1.0f);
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
        if (m_nameless)
            return;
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
    ModelTextures* m_textures;
    MtlBlock m_block;
    bool m_open = false;     // a newmtl block is being read
    bool m_nameless = false; // and it has no name, so its statements are skipped
};

} // namespace

void readMtl(const std::string& text, const std::string& file, MtlLibrary& library,
             std::vector<std::string>& warnings, ModelTextures* textures) {
    MtlReader(text, file, library, warnings, textures).run();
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
    m.maps = mtl.maps;
    // The MTL specification's illumination models: 3 ray-traced reflection (Ks), 4 glass (Ks,
    // and the dissolve passing straight through), 5 Fresnel reflection, 6 refraction, 7 Fresnel
    // refraction; where a model refracts or weighs by Fresnel, Ni is the index.
    const Colour transmitted = (1 - mtl.d) * mtl.Tf;
    switch (mtl.illum) {
    case 0: // constant colour: Kd, unlit
        m.ke += m.colour;
        m.ka = m.kd = m.ks = Colour(0);
        if (m.maps.colour && !m.maps.ke)
            m.maps.ke = m.maps.colour;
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
